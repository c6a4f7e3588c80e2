//! The paper's stand scenario as a physical simulation: a 5 m × 3 m corridor
//! with a stand at its end and side, a visitor who approaches, passes by or
//! comes back, and an agent (a human demonstrator or the Pepper robot) driven
//! through the paper's eight motor primitives on four resources.
//!
//! The public API is the re-exports below and four modules:
//!
//! * [`scenario`]: end-to-end runs (a demonstration, the robot) from scripts;
//! * [`fidelity`]: how well a learned script reproduces the truth: structure,
//!   boundaries, open-loop agreement, closed-loop behavior and command agreement;
//! * [`harness`]: the robustness grid (demonstrate, learn, score) over
//!   scripts, visitors and seeds;
//! * [`eth_ucy`]: recorded pedestrian tracks of the ETH/UCY data sets.
//!
//! The private modules and what they own:
//!
//! * `world`: corridor, stand, intercept point, time step ([`WorldConfig`]);
//! * `visitor`: the three scripted visitor behaviors ([`ScriptedVisitor`]);
//! * `track`: recorded visitor tracks as visitors ([`Track`], [`TrackVisitor`]);
//! * `body`: holonomic base, head and left arm with their limits ([`BodyParams`]);
//! * `control`: typed motor commands and one controller per primitive
//!   ([`MotorCommands`]; resources, primitives and targets from
//!   [`lrpd_core::vocabulary`]);
//! * `human`: the ideal human demonstrator's reaction delay and imperfect
//!   control ([`HumanModel`]);
//! * `person`: the realistic human demonstrator (perception, per-switch
//!   reactions, human walking, turning, gaze, arm and gait; [`PersonTraits`]);
//! * `pedestrian`: a realistic pedestrian visitor ([`Pedestrian`]);
//! * `sim`: the loop ([`simulate`], [`Policy`], [`Trajectory`]);
//! * `drive`: Playful scripts (reference interpreter) and compiled modules
//!   ([`compiled_policy!`]) as policies ([`ScriptPolicy`]);
//! * `nodes`: the paper's added safety and default nodes around any policy
//!   ([`ExtraNodes`]);
//! * `strategy`: the paper's two demonstrators as policies ([`Demonstrator1`]);
//! * `record`: motion capture (noise, dropouts), mocap and label CSVs ([`record()`]);
//! * `plot`: the "states" and "generalization" figures, SVG and PNG
//!   ([`plot_timeline`], [`plot_top_down`]);
//! * `error`: the error types.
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

pub mod eth_ucy;
pub mod fidelity;
pub mod harness;
pub mod scenario;

mod body;
mod control;
mod drive;
mod error;
mod human;
mod nodes;
mod pedestrian;
mod person;
mod plot;
mod record;
mod sim;
mod strategy;
mod track;
mod visitor;
mod world;

pub use body::{wrap_angle, BodyParams, BodyState, Pose, Setpoint};
pub use control::{
    Arm, Head, Label, MotorCommands, Primitive, Resource, Rotation, Target, Targets, Translation,
};
pub use drive::{apply, ScriptPolicy};
pub use error::{ConfigError, OutputError, PlotError, TrackError};
pub use human::{HumanModel, Imperfection, MAX_REACTION_DELAY};
pub use nodes::{ActiveNode, DefaultNode, ExtraNodes, FlagSource, Flags, Schedule};
pub use pedestrian::{Pedestrian, PedestrianParams};
pub use person::traits::Population;
pub use person::{PersonRun, PersonTraits};
pub use plot::{
    plot_timeline, plot_top_down, top_down_size, Timeline, TimelineSample, TopDown, TIMELINE_SIZE,
};
pub use record::{
    record, LabelRow, MocapNoise, MocapTable, Recording, LABEL_COLUMNS, MOCAP_COLUMNS,
};
pub use scenario::HumanKind;
pub use sim::{
    simulate, AgentConfig, Observation, Policy, StopReason, StopRule, Tick, Trajectory, MAX_TICKS,
};
pub use strategy::{Demonstrator1, Demonstrator2};
pub use track::{
    Placement, Track, TrackSample, TrackVisitor, MAX_RESAMPLED, MAX_TRACK_COORDINATE,
    MAX_TRACK_TIME,
};
pub use visitor::{Behavior, ScriptedVisitor, VisitorMotion, VisitorParams, VisitorVariation};
pub use world::{WorldConfig, MAX_DT, MIN_DT};
