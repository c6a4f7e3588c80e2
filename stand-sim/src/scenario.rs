//! The experiment's runs, end to end: a human demonstrator executing a
//! ground-truth script for a slow visitor (a 30–60 s demonstration, recorded
//! with mocap noise and ground-truth labels), and the Pepper robot executing
//! a script for any visitor.
//!
//! Two demonstrator models ([`HumanKind`]): the realistic person of
//! [`PersonTraits`] with a realistic pedestrian visitor
//! ([`Pedestrian`]) and the human mocap preset
//! ([`MocapNoise::human`]), and the ideal demonstrator (the robot's
//! controllers plus a constant delay, [`HumanModel`](crate::HumanModel)) with today's slow
//! scripted visitor. [`demonstrate_as`] runs either. A third kind,
//! [`HumanKind::Wide`], is the realistic person drawn from trait ranges
//! twice as wide ([`Population::Wide`]): people the learner was not tuned on.
//!
//! Stop rule of a realistic demonstration ([`realistic_limits`]): 4 s after
//! the visitor is within 0.65 m of the stand (the realistic visitor stops
//! 0.47–0.58 m from it), but not before 20 s, and at most 60 s.

use crate::body::{BodyParams, Pose};
use crate::control::{Target, Translation};
use crate::drive::{DriveError, ScriptPolicy};
use crate::error::ConfigError;
use crate::pedestrian::Pedestrian;
use crate::person::{PersonRun, PersonTraits, RunLimits};
use crate::record::{record, MocapNoise, Recording};
use crate::sim::Observation;
use crate::sim::{simulate, AgentConfig, Policy, StopRule, Trajectory};
use crate::visitor::{Behavior, ScriptedVisitor, VisitorMotion, VisitorParams, VisitorVariation};
use crate::world::WorldConfig;
use crate::Population;
use playful::Program;

/// Errors of a scenario run.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// A configuration value is invalid.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The script cannot drive the simulated body.
    #[error(transparent)]
    Drive(#[from] DriveError),
}

/// How long a demonstration lasts at most, seconds.
pub const DEMONSTRATION_MAX_S: f64 = 60.0;

/// A slow visitor of `behavior` for demonstrations (0.15–0.25 m/s).
pub fn demonstration_visitor(
    behavior: Behavior,
    world: &WorldConfig,
    seed: u64,
) -> Result<ScriptedVisitor, ConfigError> {
    let params = VisitorParams::sample(behavior, &VisitorVariation::slow(behavior), seed)?;
    ScriptedVisitor::new(params, world)
}

/// A human demonstrator executing `truth` (through the reference
/// interpreter) for a slow visitor of `behavior`; recording stops 4 s after
/// the visitor reaches the stand (or at 60 s), captured with `noise`.
pub fn demonstrate(
    truth: &Program,
    behavior: Behavior,
    seed: u64,
    noise: &MocapNoise,
) -> Result<Recording, ScenarioError> {
    let world = WorldConfig::default();
    let mut visitor = demonstration_visitor(behavior, &world, seed)?;
    demonstrate_with(truth, &world, &mut visitor, seed, noise)
}

/// Where the human demonstrator starts and how fast they walk.
///
/// A demonstration can only show what the demonstrator visibly did: an
/// association whose motion another association explains equally well is
/// not identifiable. Standing still at the intercept point is both
/// `go_stop` and `go_toward intercept` after arrival, so a script that
/// switches from one to the other there (demonstrator 1's strategy) needs a
/// demonstrator who is still on the way when the switch happens:
/// [`DemonstratorSetup::from_entrance`].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DemonstratorSetup {
    /// The demonstrator's pose at `t = 0`.
    pub start: Pose,
    /// Walking pace: the body's top speed, m/s (at most the human's 1.3).
    pub pace: f64,
    /// The person gestures with the right arm (its shoulder, rest and
    /// waving poses mirrored to the right of the trunk) instead of the
    /// left; the realistic and wide humans only (the ideal demonstrator is
    /// the robot's own body).
    pub right_arm: bool,
}

impl DemonstratorSetup {
    /// The default: waiting beside the stand ([`Pose::start`]) facing the end
    /// wall (+x), a pose no association explains, so that resources the
    /// script leaves free look free in the recording instead of looking like
    /// tracking the visitor by chance; walking at a human's full pace.
    pub fn beside_stand(world: &WorldConfig) -> Self {
        let mut start = Pose::start(world);
        start.yaw = 0.0;
        Self {
            start,
            pace: BodyParams::human().max_speed,
            right_arm: false,
        }
    }

    /// Starting near the entrance, on the stand's side of the corridor
    /// (0.5 m from the entrance and from that wall, facing the end wall),
    /// and strolling at a slow visitor's pace, 0.15 m/s: the demonstrator
    /// walks to the stand area as the visitor approaches, and for all but
    /// the slowest demonstration visitors is still on the way to the
    /// intercept point when the visitor is 2.6 m from the stand.
    pub fn from_entrance(world: &WorldConfig) -> Self {
        Self {
            start: Pose::new(0.5, world.corridor_width - 0.5, 0.0),
            pace: 0.15,
            right_arm: false,
        }
    }

    /// The human body and model of this set-up under `seed`.
    pub fn agent(&self, world: &WorldConfig, seed: u64) -> Result<AgentConfig, ConfigError> {
        let mut agent = AgentConfig::human(world, seed);
        let top = agent.body.max_speed;
        if !(self.pace.is_finite() && self.pace > 0.0 && self.pace <= top) {
            return Err(ConfigError::Invalid {
                field: "pace".to_string(),
                reason: format!("{} m/s is not in (0, {top}] m/s", self.pace),
            });
        }
        let p = self.start.position;
        let inside = (0.0..=world.corridor_length).contains(&p.x)
            && (0.0..=world.corridor_width).contains(&p.y)
            && self.start.yaw.is_finite();
        if !inside {
            return Err(ConfigError::Invalid {
                field: "start".to_string(),
                reason: format!(
                    "({}, {}, yaw {}) is not a pose inside the {} m x {} m corridor",
                    p.x, p.y, self.start.yaw, world.corridor_length, world.corridor_width
                ),
            });
        }
        agent.body.max_speed = self.pace;
        agent.start = self.start;
        Ok(agent)
    }
}

/// [`demonstrate`] with any visitor, from [`DemonstratorSetup::beside_stand`].
pub fn demonstrate_with<V: VisitorMotion + ?Sized>(
    truth: &Program,
    world: &WorldConfig,
    visitor: &mut V,
    seed: u64,
    noise: &MocapNoise,
) -> Result<Recording, ScenarioError> {
    let setup = DemonstratorSetup::beside_stand(world);
    demonstrate_from(truth, world, visitor, &setup, seed, noise)
}

/// [`demonstrate`] with any visitor and demonstrator set-up.
pub fn demonstrate_from<V: VisitorMotion + ?Sized>(
    truth: &Program,
    world: &WorldConfig,
    visitor: &mut V,
    setup: &DemonstratorSetup,
    seed: u64,
    noise: &MocapNoise,
) -> Result<Recording, ScenarioError> {
    let agent = setup.agent(world, seed)?;
    let mut policy = ScriptPolicy::new(truth.clone())?;
    let stop = StopRule {
        max_duration: DEMONSTRATION_MAX_S,
        visitor_reached: Some(0.6),
        linger: 4.0,
    };
    let run = simulate(world, visitor, &agent, &mut policy, &stop)?;
    Ok(record(
        &run,
        noise,
        format!("simulated demonstration, seed {seed}"),
    )?)
}

/// The Pepper robot running `policy` against `visitor` for `seconds`.
pub fn run_robot<V: VisitorMotion + ?Sized, P: Policy + ?Sized>(
    world: &WorldConfig,
    visitor: &mut V,
    policy: &mut P,
    seconds: f64,
) -> Result<Trajectory, ScenarioError> {
    let agent = AgentConfig::pepper(world);
    Ok(simulate(
        world,
        visitor,
        &agent,
        policy,
        &StopRule::duration(seconds),
    )?)
}

/// Which demonstrator model executes the truth script.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HumanKind {
    /// The realistic person of [`PersonTraits`] (the default).
    #[default]
    Realistic,
    /// The ideal demonstrator: the robot's controllers plus a constant
    /// reaction delay and velocity noise ([`HumanModel`](crate::HumanModel)).
    Ideal,
    /// The realistic person drawn from [`Population::Wide`]: every trait
    /// range twice as wide (a held-out population for the learner).
    Wide,
}

impl HumanKind {
    /// The two demonstrator models, realistic first.
    pub const ALL: [HumanKind; 2] = [HumanKind::Realistic, HumanKind::Ideal];

    /// Every kind: the two models and the wide population.
    pub const KNOWN: [HumanKind; 3] = [HumanKind::Realistic, HumanKind::Ideal, HumanKind::Wide];

    /// Canonical name: `realistic`, `ideal` or `wide`.
    pub fn name(self) -> &'static str {
        match self {
            HumanKind::Realistic => "realistic",
            HumanKind::Ideal => "ideal",
            HumanKind::Wide => "wide",
        }
    }

    /// The kind with this canonical name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::KNOWN.into_iter().find(|k| k.name() == s)
    }

    /// The population a person of this kind is drawn from (`None`: the
    /// ideal demonstrator, who is no person).
    pub fn population(self) -> Option<Population> {
        match self {
            HumanKind::Realistic => Some(Population::Typical),
            HumanKind::Wide => Some(Population::Wide),
            HumanKind::Ideal => None,
        }
    }
}

/// The demonstration visitor of `kind` (realistic: the realistic pedestrian;
/// ideal: today's `demonstration_visitor`).
pub fn visitor_for(
    kind: HumanKind,
    behavior: Behavior,
    world: &WorldConfig,
    seed: u64,
) -> Result<Box<dyn VisitorMotion>, ConfigError> {
    Ok(match kind {
        HumanKind::Realistic | HumanKind::Wide => {
            Box::new(Pedestrian::sampled(behavior, world, seed)?)
        }
        HumanKind::Ideal => Box::new(demonstration_visitor(behavior, world, seed)?),
    })
}

/// The limits of a realistic demonstration (see the module documentation).
pub fn realistic_limits() -> RunLimits {
    RunLimits {
        stop: StopRule {
            max_duration: DEMONSTRATION_MAX_S,
            visitor_reached: Some(0.65),
            linger: 4.0,
        },
        min_duration: 20.0,
    }
}

/// The target of the script's first walk: the first `go_toward` it decides
/// as `d` falls from 8 m to 0 (a visitor coming in), `None` if it never walks.
pub fn first_walk(truth: &Program) -> Result<Option<Target>, DriveError> {
    let mut policy = ScriptPolicy::new(truth.clone())?;
    let world = WorldConfig::default();
    for i in 0..=800 {
        let d = 8.0 - i as f64 * 0.01;
        let obs = Observation {
            t: i as f64 * 0.01,
            visitor: world.stand(),
            stand: world.stand(),
            intercept: world.intercept(),
            agent: Pose::start(&world),
            head_yaw: 0.0,
            d,
        };
        if let Some(Translation::GoToward(t)) = policy.decide(&obs).translation {
            return Ok(Some(t));
        }
    }
    Ok(None)
}

/// The set-up `kind` uses when none is given: realistic: the entrance side
/// ([`DemonstratorSetup::from_entrance`]'s pose) when the script's first walk
/// goes to the stand or the intercept point, otherwise
/// [`DemonstratorSetup::beside_stand`]'s pose, at the person's own peak
/// speed (drawn from `seed`); ideal: [`DemonstratorSetup::beside_stand`].
pub fn default_setup(
    kind: HumanKind,
    truth: &Program,
    world: &WorldConfig,
    seed: u64,
) -> Result<DemonstratorSetup, ScenarioError> {
    match kind.population() {
        None => {
            world.validate()?;
            Ok(DemonstratorSetup::beside_stand(world))
        }
        Some(population) => person_setup(population, truth, world, seed),
    }
}

/// [`default_setup`] of a person of `population`.
fn person_setup(
    population: Population,
    truth: &Program,
    world: &WorldConfig,
    seed: u64,
) -> Result<DemonstratorSetup, ScenarioError> {
    world.validate()?;
    let start = match first_walk(truth)? {
        Some(Target::Stand | Target::Intercept) => DemonstratorSetup::from_entrance(world).start,
        _ => DemonstratorSetup::beside_stand(world).start,
    };
    Ok(DemonstratorSetup {
        start,
        pace: PersonTraits::draw_from(seed, population).peak_speed,
        right_arm: false,
    })
}

/// A person of `population` drawn from `seed` executing `truth` for
/// `visitor` (set-up: `setup`, or [`default_setup`]); the run before motion
/// capture.
pub fn person_run<V: VisitorMotion + ?Sized>(
    population: Population,
    truth: &Program,
    world: &WorldConfig,
    visitor: &mut V,
    setup: Option<&DemonstratorSetup>,
    seed: u64,
) -> Result<PersonRun, ScenarioError> {
    let setup = match setup {
        Some(s) => *s,
        None => person_setup(population, truth, world, seed)?,
    };
    // The same checks as the ideal demonstrator's (pace, pose inside).
    setup.agent(world, seed)?;
    let mut person = PersonTraits::draw_from(seed, population);
    person.peak_speed = setup.pace;
    if setup.right_arm {
        person.shoulder_left = -person.shoulder_left.abs();
    }
    let mut policy = ScriptPolicy::new(truth.clone())?;
    Ok(crate::person::simulate(
        world,
        visitor,
        &person,
        setup.start,
        &mut policy,
        &realistic_limits(),
        seed,
    )?)
}

/// A demonstration of `truth` by `kind` for `visitor`; `setup: None` = the
/// kind's default set-up (realistic: the entrance side when the script's
/// first walk goes to the stand or the intercept, otherwise beside the
/// stand; ideal: `DemonstratorSetup::beside_stand`); mocap noise = the
/// kind's preset seeded with `seed`.
pub fn demonstrate_as<V: VisitorMotion + ?Sized>(
    kind: HumanKind,
    truth: &Program,
    world: &WorldConfig,
    visitor: &mut V,
    setup: Option<&DemonstratorSetup>,
    seed: u64,
) -> Result<Recording, ScenarioError> {
    match kind.population() {
        None => {
            let setup = setup
                .copied()
                .unwrap_or(DemonstratorSetup::beside_stand(world));
            demonstrate_from(
                truth,
                world,
                visitor,
                &setup,
                seed,
                &MocapNoise::seeded(seed),
            )
        }
        Some(population) => {
            let run = person_run(population, truth, world, visitor, setup, seed)?;
            Ok(record(
                &run.trajectory,
                &MocapNoise::human(seed),
                format!(
                    "simulated demonstration ({} human), seed {seed}",
                    kind.name()
                ),
            )?)
        }
    }
}

/// `base` played end to end, again and again, to `minutes` of
/// demonstration (the frames repeated, time running on): a long recording
/// for the learner's benchmarks. An empty `base` gives an empty one.
pub fn tiled(
    base: &lrpd_core::demo::Demonstration,
    minutes: f64,
) -> lrpd_core::demo::Demonstration {
    let period = base.frames.len();
    if period < 2 {
        return base.clone();
    }
    let dt = (base.frames[period - 1].t - base.frames[0].t) / (period as f64 - 1.0);
    let n = (minutes * 60.0 / dt).round() as usize;
    let frames = (0..n)
        .map(|i| {
            let mut f = base.frames[i % period];
            f.t = i as f64 * dt;
            f
        })
        .collect();
    lrpd_core::demo::Demonstration {
        frames,
        ..base.clone()
    }
}

/// `demo` as recorded from a person whose head turns only `share` of the
/// gaze's offset from the trunk and lets the eyes do the rest (people's
/// heads take 60–100 % of a gaze shift): each frame's head yaw is the
/// trunk's plus `share` times its offset. The demonstrators of this crate
/// turn the head all the way (share 1); the robustness harness's
/// `--head-share` plays people who do not. `share` outside (0, 1] or not
/// finite leaves `demo` as it is.
pub fn with_head_share(demo: &mut lrpd_core::demo::Demonstration, share: f64) {
    if !(share > 0.0 && share < 1.0) {
        return;
    }
    for f in &mut demo.frames {
        let offset = crate::body::wrap_angle(f.head_yaw - f.body_yaw);
        f.head_yaw = crate::body::wrap_angle(f.body_yaw + share * offset);
    }
}
