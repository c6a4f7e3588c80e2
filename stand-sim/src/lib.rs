//! The paper's stand scenario as a physical simulation: a 5 m × 3 m corridor
//! with a stand at its end and side, a visitor who approaches, passes by or
//! comes back, and an agent (a human demonstrator or the Pepper robot) driven
//! through the paper's eight motor primitives on four resources.
//!
//! * [`world`]: corridor, stand, intercept point, time step.
//! * [`visitor`]: the three scripted visitor behaviors.
//! * [`track`], [`eth_ucy`]: recorded visitor tracks (CSV, ETH/UCY files).
//! * [`body`]: holonomic base, head and left arm with their limits.
//! * [`control`]: typed motor commands and one controller per primitive
//!   (resources, primitives and targets from [`lrpd_core::vocabulary`]).
//! * [`human`]: the ideal human demonstrator's reaction delay and imperfect control.
//! * [`person`]: the realistic human demonstrator (perception, per-switch
//!   reactions, human walking, turning, gaze, arm and gait).
//! * [`pedestrian`]: a realistic pedestrian visitor.
//! * [`sim`]: the loop, [`sim::Policy`], [`sim::Trajectory`].
//! * [`drive`]: Playful scripts (reference interpreter) as policies.
//! * [`scenario`]: end-to-end runs (a demonstration, the robot) from scripts.
//! * [`fidelity`]: how well a learned script reproduces the truth: structure,
//!   boundaries, open-loop agreement, closed-loop behavior and command agreement.
//! * [`nodes`]: the paper's added safety and default nodes around any policy.
//! * [`strategy`]: the paper's two demonstrators as hand-written policies.
//! * [`record`](mod@record): motion capture (noise, dropouts), mocap and label CSVs.
//! * [`plot`]: the "states" and "generalization" figures (SVG and PNG).
//!
//! Everything random is seeded (ChaCha8): one seed, one run.
//!
//! ```
//! use stand_sim::{record, simulate, AgentConfig, Behavior, Demonstrator1, MocapNoise,
//!     ScriptedVisitor, StopRule, WorldConfig};
//!
//! let world = WorldConfig::default();
//! let mut visitor = ScriptedVisitor::sampled(Behavior::Approach, &world, 7)?;
//! let agent = AgentConfig::human(&world, 7);
//! let run = simulate(&world, &mut visitor, &agent, &mut Demonstrator1::new(),
//!     &StopRule::visitor_at_stand(0.6, 60.0))?;
//! let capture = record(&run, &MocapNoise::seeded(7), "sim seed 7")?;
//! assert_eq!(capture.demonstration.frames.len(), run.ticks.len());
//! # Ok::<(), stand_sim::ConfigError>(())
//! ```

pub mod body;
pub mod control;
pub mod drive;
pub mod error;
pub mod eth_ucy;
pub mod fidelity;
pub mod harness;
pub mod human;
pub mod nodes;
pub mod pedestrian;
pub mod person;
pub mod plot;
pub mod record;
pub mod scenario;
pub mod sim;
pub mod strategy;
pub mod track;
pub mod visitor;
pub mod world;

pub use body::{wrap_angle, BodyParams, BodyState, Pose, Setpoint};
pub use control::{
    Arm, Head, Label, MotorCommands, Primitive, Resource, Rotation, Target, Targets, Translation,
};
pub use error::{ConfigError, OutputError, PlotError, TrackError};
pub use human::{HumanModel, Imperfection};
pub use pedestrian::{Pedestrian, PedestrianParams};
pub use person::{PersonRun, PersonTraits};
pub use plot::{plot_timeline, plot_top_down, Timeline, TimelineSample, TopDown};
pub use record::{
    record, LabelRow, MocapNoise, MocapTable, Recording, LABEL_COLUMNS, MOCAP_COLUMNS,
};
pub use scenario::HumanKind;
pub use sim::{simulate, AgentConfig, Observation, Policy, StopReason, StopRule, Tick, Trajectory};
pub use strategy::{Demonstrator1, Demonstrator2};
pub use track::{Placement, Track, TrackSample, TrackVisitor};
pub use visitor::{Behavior, ScriptedVisitor, VisitorMotion, VisitorParams, VisitorVariation};
pub use world::WorldConfig;
