//! Driving the simulator from Playful: a script's commands (from the
//! reference interpreter, or from a compiled module through the same
//! canonical names) turned into [`MotorCommands`] for the Pepper body.

use crate::control::{Arm, Head, MotorCommands, Rotation, Target, Translation};
use crate::sim::{Observation, Policy};
use playful::trace::Recorder;
use playful::Program;
use playful::{Interpreter, SimpleWorld, Step};

/// Errors turning a script into a policy.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DriveError {
    /// The program's library has a primitive or target the simulated Pepper lacks.
    #[error("the simulated Pepper has no {kind} `{name}`")]
    Unsupported {
        /// "primitive", "target", "resource" or "feature".
        kind: &'static str,
        /// The name.
        name: String,
    },
}

/// The simulator's name for a target.
pub fn target_by_name(name: &str) -> Option<Target> {
    match name {
        "visitor" => Some(Target::Visitor),
        "stand" => Some(Target::Stand),
        "intercept" => Some(Target::Intercept),
        _ => None,
    }
}

/// Fills `out` with the command of `resource` given as canonical primitive
/// and target names; returns false for a combination the body lacks.
pub fn apply(out: &mut MotorCommands, primitive: &str, target: Option<&str>) -> bool {
    let t = target.and_then(target_by_name);
    match (primitive, t) {
        ("turn_toward", Some(t)) => out.rotation = Some(Rotation::TurnToward(t)),
        ("turn_stop", _) => out.rotation = Some(Rotation::TurnStop),
        ("go_toward", Some(t)) => out.translation = Some(Translation::GoToward(t)),
        ("go_stop", _) => out.translation = Some(Translation::GoStop),
        ("look_at", Some(t)) => out.head = Some(Head::LookAt(t)),
        ("point_toward", Some(t)) => out.arm = Some(Arm::PointToward(t)),
        ("waving", _) => out.arm = Some(Arm::Waving),
        ("arm_freeze", _) => out.arm = Some(Arm::ArmFreeze),
        _ => return false,
    }
    true
}

/// Converts one interpreter step into motor commands.
pub fn commands_of(program: &Program, step: &Step) -> MotorCommands {
    let lib = &program.library;
    let mut out = MotorCommands::default();
    for c in step.commands.iter().flatten() {
        let prim = lib
            .motors
            .get(c.motor)
            .map(|m| m.name.as_str())
            .unwrap_or("");
        let target = c
            .target
            .and_then(|t| lib.targets.get(t))
            .map(|t| t.name.as_str());
        apply(&mut out, prim, target);
    }
    out
}

/// A script run by the reference interpreter, as a simulator policy. The
/// only feature read is `d` (visitor–stand distance).
#[derive(Debug, Clone)]
pub struct ScriptPolicy {
    interp: Interpreter,
    world: SimpleWorld,
    d: usize,
    /// The host tracer (the one `codegen trace` uses), when recording.
    recorder: Option<Recorder>,
}

impl ScriptPolicy {
    /// Wraps a program checked against the Pepper library (or any library
    /// whose primitives and targets the simulated Pepper has).
    pub fn new(program: Program) -> Result<ScriptPolicy, DriveError> {
        let lib = &program.library;
        for m in &lib.motors {
            let mut probe = MotorCommands::default();
            if !apply(&mut probe, &m.name, Some("visitor")) {
                return Err(DriveError::Unsupported {
                    kind: "primitive",
                    name: m.name.clone(),
                });
            }
        }
        for t in &lib.targets {
            if target_by_name(&t.name).is_none() {
                return Err(DriveError::Unsupported {
                    kind: "target",
                    name: t.name.clone(),
                });
            }
        }
        let d = lib.feature("d").ok_or(DriveError::Unsupported {
            kind: "feature",
            name: "d".into(),
        })?;
        let world = SimpleWorld {
            features: vec![f64::NAN; lib.features.len()],
            evaluations: vec![false; lib.evaluations.len()],
        };
        Ok(ScriptPolicy {
            interp: Interpreter::new(program),
            world,
            d,
            recorder: None,
        })
    }

    /// Records every tick with the host tracer ([`Recorder`], the one
    /// `codegen trace` uses): features read, activations, winners.
    pub fn recording(mut self) -> ScriptPolicy {
        self.recorder = Some(Recorder::default());
        self
    }

    /// The recording so far, when [`ScriptPolicy::recording`] was asked for.
    pub fn recorder(&self) -> Option<&Recorder> {
        self.recorder.as_ref()
    }

    /// The interpreter (e.g. to read the last step's transitions).
    pub fn interpreter(&self) -> &Interpreter {
        &self.interp
    }
}

impl Policy for ScriptPolicy {
    fn decide(&mut self, obs: &Observation) -> MotorCommands {
        if let Some(v) = self.world.features.get_mut(self.d) {
            *v = obs.d;
        }
        self.interp.tick_traced(&self.world, &mut self.recorder);
        commands_of(self.interp.program(), self.interp.last())
    }
}

/// Makes a module generated by `playful!` (checked against the Pepper
/// library) drive the simulator: implements its `World` for
/// [`Observation`](crate::sim::Observation) (feature `d`) and defines
/// `[pub] struct $policy(pub $module::Behavior)` as a [`Policy`](crate::sim::Policy)
/// whose commands go through the canonical primitive and target names
/// ([`apply`]), the same path the interpreter's commands take.
///
/// ```text
/// playful_macro::playful! { mod learned; library = pepper; file = "learned.pf"; }
/// stand_sim::compiled_policy!(Learned, learned);
/// let mut policy = Learned(learned::Behavior::new());
/// ```
#[macro_export]
macro_rules! compiled_policy {
    ($vis:vis $policy:ident, $module:ident) => {
        impl $module::World for $crate::sim::Observation {
            fn d(&self) -> f64 {
                self.d
            }
        }

        /// The compiled behavior as a simulator policy.
        $vis struct $policy(pub $module::Behavior);

        impl $policy {
            /// The behavior at tick 0.
            pub const fn new() -> Self {
                Self($module::Behavior::new())
            }
        }

        impl ::core::default::Default for $policy {
            fn default() -> Self {
                Self::new()
            }
        }

        impl $crate::sim::Policy for $policy {
            fn decide(&mut self, obs: &$crate::sim::Observation) -> $crate::control::MotorCommands {
                let c = self.0.tick(obs).commands;
                let mut out = $crate::control::MotorCommands::FREE;
                if let Some(x) = c.wheels_rotation {
                    $crate::drive::apply(&mut out, x.name(), x.target().map(|t| t.name()));
                }
                if let Some(x) = c.wheels_translation {
                    $crate::drive::apply(&mut out, x.name(), x.target().map(|t| t.name()));
                }
                if let Some(x) = c.head {
                    $crate::drive::apply(&mut out, x.name(), x.target().map(|t| t.name()));
                }
                if let Some(x) = c.arm {
                    $crate::drive::apply(&mut out, x.name(), x.target().map(|t| t.name()));
                }
                out
            }
        }
    };
}
