//! Listing 2 of the paper, compiled by `playful-rustgen` (the `codegen` path).
//! Generated from examples/scripts/listing2.pf: do not edit; regenerate with
//! `PLAYFUL_BLESS=1 cargo test --test golden`.
#![allow(
    dead_code,
    unused,
    unused_results,
    unused_qualifications,
    unreachable_pub,
    missing_docs,
    missing_copy_implementations,
    trivial_casts,
    trivial_numeric_casts,
    non_camel_case_types,
    non_snake_case,
    non_upper_case_globals,
    clippy::all,
    clippy::pedantic,
    clippy::nursery
)]
/// The script this module was compiled from.
pub const SCRIPT: &str = "\nwheels_translation_freeze, whenever d in [2.1,2.5]\ntargeting stand: go_toward, whenever d in [0.6,2.0]\ntargeting visitor: A, whenever d > 2.7\ntargeting intercept: go_toward, whenever d > 2.7\narm_freeze, whenever d > 4.7\nwaving, whenever d in [2.9,4.6]\ntargeting stand: B, whenever d < 2.7\n\nA:\n    turning_toward\n    looking_at\n\nB:\n    A\n    pointing_at\n\n";
/// The targets of the library: sensory items primitives are associated with.
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq,
    ::core::cmp::Eq,
    ::core::hash::Hash,
    ::core::cmp::PartialOrd,
    ::core::cmp::Ord
)]
pub enum Target {
    /// the human detected by the cameras
    Visitor,
    /// the stand, tracked by odometry
    Stand,
    /// a virtual fixed point in front of the stand, tracked by odometry
    Intercept,
}
impl Target {
    /// Every target, in library order.
    pub const ALL: [Target; 3usize] = [
        Target::Visitor,
        Target::Stand,
        Target::Intercept,
    ];
    /// The target's name in the library.
    pub const fn name(self) -> &'static str {
        match self {
            Target::Visitor => "visitor",
            Target::Stand => "stand",
            Target::Intercept => "intercept",
        }
    }
    /// The target's position in the library (and in [`Target::ALL`]).
    pub const fn index(self) -> usize {
        match self {
            Target::Visitor => 0usize,
            Target::Stand => 1usize,
            Target::Intercept => 2usize,
        }
    }
}
/// The primitives of resource `wheels_rotation` (the base's angular velocity).
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq
)]
pub enum WheelsRotation {
    /// rotates the body to face the target
    TurnToward { target: Target },
    /// angular velocity set to 0
    TurnStop,
}
impl WheelsRotation {
    /// The primitive's name in the library.
    pub const fn name(&self) -> &'static str {
        match *self {
            WheelsRotation::TurnToward { .. } => "turn_toward",
            WheelsRotation::TurnStop => "turn_stop",
        }
    }
    /// The target the primitive is associated with, for targeted primitives.
    pub const fn target(&self) -> ::core::option::Option<Target> {
        match *self {
            WheelsRotation::TurnToward { target, .. } => {
                ::core::option::Option::Some(target)
            }
            WheelsRotation::TurnStop => ::core::option::Option::None,
        }
    }
}
/// The primitives of resource `wheels_translation` (the base's linear velocity (holonomic)).
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq
)]
pub enum WheelsTranslation {
    /// moves toward the target, keeping a safety distance
    GoToward { target: Target },
    /// linear velocity set to 0
    GoStop,
}
impl WheelsTranslation {
    /// The primitive's name in the library.
    pub const fn name(&self) -> &'static str {
        match *self {
            WheelsTranslation::GoToward { .. } => "go_toward",
            WheelsTranslation::GoStop => "go_stop",
        }
    }
    /// The target the primitive is associated with, for targeted primitives.
    pub const fn target(&self) -> ::core::option::Option<Target> {
        match *self {
            WheelsTranslation::GoToward { target, .. } => {
                ::core::option::Option::Some(target)
            }
            WheelsTranslation::GoStop => ::core::option::Option::None,
        }
    }
}
/// The primitives of resource `head` (head yaw).
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq
)]
pub enum Head {
    /// keeps the target in the centre of the field of view
    LookAt { target: Target },
}
impl Head {
    /// The primitive's name in the library.
    pub const fn name(&self) -> &'static str {
        match *self {
            Head::LookAt { .. } => "look_at",
        }
    }
    /// The target the primitive is associated with, for targeted primitives.
    pub const fn target(&self) -> ::core::option::Option<Target> {
        match *self {
            Head::LookAt { target, .. } => ::core::option::Option::Some(target),
        }
    }
}
/// The primitives of resource `arm` (the left arm).
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq
)]
pub enum Arm {
    /// points the left arm toward the target
    PointToward { target: Target },
    /// waves the left arm
    Waving,
    /// stops moving the left arm
    ArmFreeze,
}
impl Arm {
    /// The primitive's name in the library.
    pub const fn name(&self) -> &'static str {
        match *self {
            Arm::PointToward { .. } => "point_toward",
            Arm::Waving => "waving",
            Arm::ArmFreeze => "arm_freeze",
        }
    }
    /// The target the primitive is associated with, for targeted primitives.
    pub const fn target(&self) -> ::core::option::Option<Target> {
        match *self {
            Arm::PointToward { target, .. } => ::core::option::Option::Some(target),
            Arm::Waving => ::core::option::Option::None,
            Arm::ArmFreeze => ::core::option::Option::None,
        }
    }
}
/// One command (or none) per resource.
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq,
    ::core::default::Default
)]
pub struct Commands {
    /// Resource `wheels_rotation`.
    pub wheels_rotation: ::core::option::Option<WheelsRotation>,
    /// Resource `wheels_translation`.
    pub wheels_translation: ::core::option::Option<WheelsTranslation>,
    /// Resource `head`.
    pub head: ::core::option::Option<Head>,
    /// Resource `arm`.
    pub arm: ::core::option::Option<Arm>,
}
impl Commands {
    /// No resource commanded.
    pub const NONE: Commands = Commands {
        wheels_rotation: ::core::option::Option::None,
        wheels_translation: ::core::option::Option::None,
        head: ::core::option::Option::None,
        arm: ::core::option::Option::None,
    };
}
/// The sensor primitives running this tick, per fed target.
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq,
    ::core::cmp::Eq,
    ::core::default::Default
)]
pub struct Sensors {
    /// `human_detection` runs, feeding `visitor`.
    pub human_detection: bool,
    /// `odometry` runs, feeding `stand`.
    pub odometry_stand: bool,
    /// `odometry` runs, feeding `intercept`.
    pub odometry_intercept: bool,
}
impl Sensors {
    /// No sensor running.
    pub const NONE: Sensors = Sensors {
        human_detection: false,
        odometry_stand: false,
        odometry_intercept: false,
    };
}
/// The result of one tick.
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq,
    ::core::default::Default
)]
pub struct Step {
    /// Per resource, the winning primitive (or none).
    pub commands: Commands,
    /// Per resource, the command that started this tick (the resource's
    /// command changed and the new one is not none).
    pub started: Commands,
    /// Per resource, the command that stopped this tick (the resource's
    /// command changed and the old one was not none).
    pub stopped: Commands,
    /// The sensor primitives running this tick.
    pub sensors: Sensors,
}
/// One node of the expanded behavior tree, for host tools decoding traces.
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq,
    ::core::cmp::Eq
)]
pub struct Node {
    /// The primitive's (canonical) or branch's name.
    pub name: &'static str,
    /// The target in effect at the node.
    pub target: ::core::option::Option<Target>,
    /// The enclosing branch use, as an index into [`NODES`].
    pub parent: ::core::option::Option<usize>,
    /// 1-based line of the statement in the script.
    pub line: u32,
    /// 1-based column of the statement's name in the script.
    pub column: u32,
}
/// What the behavior reads from the robot's world state: one method per feature and evaluation the script uses. Implement it on your robot's state.
pub trait World {
    /// distance from the visitor to the stand, metres
    /// A NaN value makes every comparison on the feature false.
    fn d(&self) -> f64;
}
/// The expanded tree, depth-first in declaration order (branch uses
/// are followed by their bodies).
pub const NODES: &[Node] = &[
    Node {
        name: "go_stop",
        target: ::core::option::Option::None,
        parent: ::core::option::Option::None,
        line: 2u32,
        column: 1u32,
    },
    Node {
        name: "go_toward",
        target: ::core::option::Option::Some(Target::Stand),
        parent: ::core::option::Option::None,
        line: 3u32,
        column: 18u32,
    },
    Node {
        name: "A",
        target: ::core::option::Option::Some(Target::Visitor),
        parent: ::core::option::Option::None,
        line: 4u32,
        column: 20u32,
    },
    Node {
        name: "turn_toward",
        target: ::core::option::Option::Some(Target::Visitor),
        parent: ::core::option::Option::Some(2usize),
        line: 11u32,
        column: 5u32,
    },
    Node {
        name: "look_at",
        target: ::core::option::Option::Some(Target::Visitor),
        parent: ::core::option::Option::Some(2usize),
        line: 12u32,
        column: 5u32,
    },
    Node {
        name: "go_toward",
        target: ::core::option::Option::Some(Target::Intercept),
        parent: ::core::option::Option::None,
        line: 5u32,
        column: 22u32,
    },
    Node {
        name: "arm_freeze",
        target: ::core::option::Option::None,
        parent: ::core::option::Option::None,
        line: 6u32,
        column: 1u32,
    },
    Node {
        name: "waving",
        target: ::core::option::Option::None,
        parent: ::core::option::Option::None,
        line: 7u32,
        column: 1u32,
    },
    Node {
        name: "B",
        target: ::core::option::Option::Some(Target::Stand),
        parent: ::core::option::Option::None,
        line: 8u32,
        column: 18u32,
    },
    Node {
        name: "A",
        target: ::core::option::Option::Some(Target::Stand),
        parent: ::core::option::Option::Some(8usize),
        line: 15u32,
        column: 5u32,
    },
    Node {
        name: "turn_toward",
        target: ::core::option::Option::Some(Target::Stand),
        parent: ::core::option::Option::Some(9usize),
        line: 11u32,
        column: 5u32,
    },
    Node {
        name: "look_at",
        target: ::core::option::Option::Some(Target::Stand),
        parent: ::core::option::Option::Some(9usize),
        line: 12u32,
        column: 5u32,
    },
    Node {
        name: "point_toward",
        target: ::core::option::Option::Some(Target::Stand),
        parent: ::core::option::Option::Some(8usize),
        line: 16u32,
        column: 5u32,
    },
];
/// The compiled behavior: holds the previous tick's commands (to report
/// what started and stopped), nothing else. `const`-constructible,
/// no heap.
#[derive(
    ::core::fmt::Debug,
    ::core::clone::Clone,
    ::core::marker::Copy,
    ::core::cmp::PartialEq
)]
pub struct Behavior {
    commands: Commands,
}
impl ::core::default::Default for Behavior {
    fn default() -> Behavior {
        Behavior::new()
    }
}
impl Behavior {
    /// A behavior at tick 0: every resource free.
    pub const fn new() -> Behavior {
        Behavior {
            commands: Commands::NONE,
        }
    }
    /// The commands of the last tick.
    pub const fn commands(&self) -> &Commands {
        &self.commands
    }
    /// Back to tick 0: every resource free, no transitions pending.
    pub fn reset(&mut self) {
        self.commands = Commands::NONE;
    }
    /// Evaluates the whole tree once against `world`: every statement
    /// is re-evaluated (fully reactive), each resource goes to its
    /// highest-priority active statement, and the commands that
    /// changed since the last tick are reported as stopped and
    /// started.
    pub fn tick<W: World + ?::core::marker::Sized>(&mut self, world: &W) -> Step {
        let f0: f64 = world.d();
        let n0: bool = (2.1f64 <= f0 && f0 <= 2.5f64);
        let n1: bool = (0.6f64 <= f0 && f0 <= 2f64);
        let n2: bool = (f0 > 2.7f64);
        let n5: bool = (f0 > 2.7f64);
        let n6: bool = (f0 > 4.7f64);
        let n7: bool = (2.9f64 <= f0 && f0 <= 4.6f64);
        let n8: bool = (f0 < 2.7f64);
        let r0: ::core::option::Option<WheelsRotation> = if n2 {
            ::core::option::Option::Some(WheelsRotation::TurnToward {
                target: Target::Visitor,
            })
        } else if n8 {
            ::core::option::Option::Some(WheelsRotation::TurnToward {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        let r1: ::core::option::Option<WheelsTranslation> = if n0 {
            ::core::option::Option::Some(WheelsTranslation::GoStop)
        } else if n1 {
            ::core::option::Option::Some(WheelsTranslation::GoToward {
                target: Target::Stand,
            })
        } else if n5 {
            ::core::option::Option::Some(WheelsTranslation::GoToward {
                target: Target::Intercept,
            })
        } else {
            ::core::option::Option::None
        };
        let r2: ::core::option::Option<Head> = if n2 {
            ::core::option::Option::Some(Head::LookAt {
                target: Target::Visitor,
            })
        } else if n8 {
            ::core::option::Option::Some(Head::LookAt {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        let r3: ::core::option::Option<Arm> = if n6 {
            ::core::option::Option::Some(Arm::ArmFreeze)
        } else if n7 {
            ::core::option::Option::Some(Arm::Waving)
        } else if n8 {
            ::core::option::Option::Some(Arm::PointToward {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        let commands = Commands {
            wheels_rotation: r0,
            wheels_translation: r1,
            head: r2,
            arm: r3,
        };
        let sensors = Sensors {
            human_detection: false,
            odometry_stand: false,
            odometry_intercept: false,
        };
        let old = self.commands;
        let mut started = Commands::NONE;
        let mut stopped = Commands::NONE;
        if commands.wheels_rotation != old.wheels_rotation {
            started.wheels_rotation = commands.wheels_rotation;
            stopped.wheels_rotation = old.wheels_rotation;
        }
        if commands.wheels_translation != old.wheels_translation {
            started.wheels_translation = commands.wheels_translation;
            stopped.wheels_translation = old.wheels_translation;
        }
        if commands.head != old.head {
            started.head = commands.head;
            stopped.head = old.head;
        }
        if commands.arm != old.arm {
            started.arm = commands.arm;
            stopped.arm = old.arm;
        }
        self.commands = commands;
        Step {
            commands,
            started,
            stopped,
            sensors,
        }
    }
    /// [`Behavior::tick`], telling `tracer` what happens: the
    /// features read, every node's activation (indices into
    /// [`NODES`]), every resource's winning node and whether its
    /// command changed — the calls the reference interpreter's
    /// `tick_traced` makes. With `::playful_trace::NoTracer` (not
    /// `enabled`) it is `tick`.
    pub fn tick_traced<
        W: World + ?::core::marker::Sized,
        T: ::playful_trace::Tracer + ?::core::marker::Sized,
    >(&mut self, world: &W, tracer: &mut T) -> Step {
        if !tracer.enabled() {
            return self.tick(world);
        }
        tracer.begin();
        let f0: f64 = world.d();
        tracer.feature(0usize, f0);
        let n0: bool = (2.1f64 <= f0 && f0 <= 2.5f64);
        let n1: bool = (0.6f64 <= f0 && f0 <= 2f64);
        let n2: bool = (f0 > 2.7f64);
        let n5: bool = (f0 > 2.7f64);
        let n6: bool = (f0 > 4.7f64);
        let n7: bool = (2.9f64 <= f0 && f0 <= 4.6f64);
        let n8: bool = (f0 < 2.7f64);
        tracer.activation(0usize, n0);
        tracer.activation(1usize, n1);
        tracer.activation(2usize, n2);
        tracer.activation(3usize, n2);
        tracer.activation(4usize, n2);
        tracer.activation(5usize, n5);
        tracer.activation(6usize, n6);
        tracer.activation(7usize, n7);
        tracer.activation(8usize, n8);
        tracer.activation(9usize, n8);
        tracer.activation(10usize, n8);
        tracer.activation(11usize, n8);
        tracer.activation(12usize, n8);
        let r0: ::core::option::Option<WheelsRotation> = if n2 {
            ::core::option::Option::Some(WheelsRotation::TurnToward {
                target: Target::Visitor,
            })
        } else if n8 {
            ::core::option::Option::Some(WheelsRotation::TurnToward {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        let r1: ::core::option::Option<WheelsTranslation> = if n0 {
            ::core::option::Option::Some(WheelsTranslation::GoStop)
        } else if n1 {
            ::core::option::Option::Some(WheelsTranslation::GoToward {
                target: Target::Stand,
            })
        } else if n5 {
            ::core::option::Option::Some(WheelsTranslation::GoToward {
                target: Target::Intercept,
            })
        } else {
            ::core::option::Option::None
        };
        let r2: ::core::option::Option<Head> = if n2 {
            ::core::option::Option::Some(Head::LookAt {
                target: Target::Visitor,
            })
        } else if n8 {
            ::core::option::Option::Some(Head::LookAt {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        let r3: ::core::option::Option<Arm> = if n6 {
            ::core::option::Option::Some(Arm::ArmFreeze)
        } else if n7 {
            ::core::option::Option::Some(Arm::Waving)
        } else if n8 {
            ::core::option::Option::Some(Arm::PointToward {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        let commands = Commands {
            wheels_rotation: r0,
            wheels_translation: r1,
            head: r2,
            arm: r3,
        };
        let sensors = Sensors {
            human_detection: false,
            odometry_stand: false,
            odometry_intercept: false,
        };
        let old = self.commands;
        let mut started = Commands::NONE;
        let mut stopped = Commands::NONE;
        if commands.wheels_rotation != old.wheels_rotation {
            started.wheels_rotation = commands.wheels_rotation;
            stopped.wheels_rotation = old.wheels_rotation;
        }
        if commands.wheels_translation != old.wheels_translation {
            started.wheels_translation = commands.wheels_translation;
            stopped.wheels_translation = old.wheels_translation;
        }
        if commands.head != old.head {
            started.head = commands.head;
            stopped.head = old.head;
        }
        if commands.arm != old.arm {
            started.arm = commands.arm;
            stopped.arm = old.arm;
        }
        let w0: ::core::option::Option<usize> = if n2 {
            ::core::option::Option::Some(3usize)
        } else if n8 {
            ::core::option::Option::Some(10usize)
        } else {
            ::core::option::Option::None
        };
        tracer.winner(0usize, w0, commands.wheels_rotation != old.wheels_rotation);
        let w1: ::core::option::Option<usize> = if n0 {
            ::core::option::Option::Some(0usize)
        } else if n1 {
            ::core::option::Option::Some(1usize)
        } else if n5 {
            ::core::option::Option::Some(5usize)
        } else {
            ::core::option::Option::None
        };
        tracer.winner(1usize, w1, commands.wheels_translation != old.wheels_translation);
        let w2: ::core::option::Option<usize> = if n2 {
            ::core::option::Option::Some(4usize)
        } else if n8 {
            ::core::option::Option::Some(11usize)
        } else {
            ::core::option::Option::None
        };
        tracer.winner(2usize, w2, commands.head != old.head);
        let w3: ::core::option::Option<usize> = if n6 {
            ::core::option::Option::Some(6usize)
        } else if n7 {
            ::core::option::Option::Some(7usize)
        } else if n8 {
            ::core::option::Option::Some(12usize)
        } else {
            ::core::option::Option::None
        };
        tracer.winner(3usize, w3, commands.arm != old.arm);
        self.commands = commands;
        Step {
            commands,
            started,
            stopped,
            sensors,
        }
    }
}
/// The names a trace dump needs (`::playful_trace::Ring::write_csv`):
/// library features and resources, and the expanded tree.
pub const TRACE_NAMES: ::playful_trace::Names<'static> = ::playful_trace::Names {
    features: &["d"],
    resources: &["wheels_rotation", "wheels_translation", "head", "arm"],
    nodes: &[
        ::playful_trace::NodeName {
            name: "go_stop",
            target: ::core::option::Option::None,
            resource: ::core::option::Option::Some(1usize),
            parent: ::core::option::Option::None,
        },
        ::playful_trace::NodeName {
            name: "go_toward",
            target: ::core::option::Option::Some("stand"),
            resource: ::core::option::Option::Some(1usize),
            parent: ::core::option::Option::None,
        },
        ::playful_trace::NodeName {
            name: "A",
            target: ::core::option::Option::Some("visitor"),
            resource: ::core::option::Option::None,
            parent: ::core::option::Option::None,
        },
        ::playful_trace::NodeName {
            name: "turn_toward",
            target: ::core::option::Option::Some("visitor"),
            resource: ::core::option::Option::Some(0usize),
            parent: ::core::option::Option::Some(2usize),
        },
        ::playful_trace::NodeName {
            name: "look_at",
            target: ::core::option::Option::Some("visitor"),
            resource: ::core::option::Option::Some(2usize),
            parent: ::core::option::Option::Some(2usize),
        },
        ::playful_trace::NodeName {
            name: "go_toward",
            target: ::core::option::Option::Some("intercept"),
            resource: ::core::option::Option::Some(1usize),
            parent: ::core::option::Option::None,
        },
        ::playful_trace::NodeName {
            name: "arm_freeze",
            target: ::core::option::Option::None,
            resource: ::core::option::Option::Some(3usize),
            parent: ::core::option::Option::None,
        },
        ::playful_trace::NodeName {
            name: "waving",
            target: ::core::option::Option::None,
            resource: ::core::option::Option::Some(3usize),
            parent: ::core::option::Option::None,
        },
        ::playful_trace::NodeName {
            name: "B",
            target: ::core::option::Option::Some("stand"),
            resource: ::core::option::Option::None,
            parent: ::core::option::Option::None,
        },
        ::playful_trace::NodeName {
            name: "A",
            target: ::core::option::Option::Some("stand"),
            resource: ::core::option::Option::None,
            parent: ::core::option::Option::Some(8usize),
        },
        ::playful_trace::NodeName {
            name: "turn_toward",
            target: ::core::option::Option::Some("stand"),
            resource: ::core::option::Option::Some(0usize),
            parent: ::core::option::Option::Some(9usize),
        },
        ::playful_trace::NodeName {
            name: "look_at",
            target: ::core::option::Option::Some("stand"),
            resource: ::core::option::Option::Some(2usize),
            parent: ::core::option::Option::Some(9usize),
        },
        ::playful_trace::NodeName {
            name: "point_toward",
            target: ::core::option::Option::Some("stand"),
            resource: ::core::option::Option::Some(3usize),
            parent: ::core::option::Option::Some(8usize),
        },
    ],
};
