//! Listing 2 of the paper, compiled by `playful-rustgen` (the `codegen` path).
//! Generated from examples/scripts/listing2.pf: do not edit; regenerate with
//! `PLAYFUL_BLESS=1 cargo test --test golden`.
#![allow(
    dead_code,
    unused,
    unused_results,
    unused_qualifications,
    unused_doc_comments,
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
        let f0_d: f64 = world.d();
        /// line 2: `go_stop`, whenever d in [2.1,2.5]
        let n0_go_stop: bool = (2.1f64 <= f0_d && f0_d <= 2.5f64);
        /// line 3: `go_toward stand`, whenever d in [0.6,2]
        let n1_go_toward_stand: bool = (0.6f64 <= f0_d && f0_d <= 2f64);
        /// line 4: `A`, whenever d > 2.7
        let n2_a: bool = (f0_d > 2.7f64);
        /// line 11: `turn_toward visitor` (in `A`)
        let n3_turn_toward_visitor: bool = n2_a;
        /// line 12: `look_at visitor` (in `A`)
        let n4_look_at_visitor: bool = n2_a;
        /// line 5: `go_toward intercept`, whenever d > 2.7
        let n5_go_toward_intercept: bool = (f0_d > 2.7f64);
        /// line 6: `arm_freeze`, whenever d > 4.7
        let n6_arm_freeze: bool = (f0_d > 4.7f64);
        /// line 7: `waving`, whenever d in [2.9,4.6]
        let n7_waving: bool = (2.9f64 <= f0_d && f0_d <= 4.6f64);
        /// line 8: `B`, whenever d < 2.7
        let n8_b: bool = (f0_d < 2.7f64);
        /// line 15: `A` (in `B`)
        let n9_a: bool = n8_b;
        /// line 11: `turn_toward stand` (in `A`)
        let n10_turn_toward_stand: bool = n9_a;
        /// line 12: `look_at stand` (in `A`)
        let n11_look_at_stand: bool = n9_a;
        /// line 16: `point_toward stand` (in `B`)
        let n12_point_toward_stand: bool = n8_b;
        /// Resource `wheels_rotation`: the command of its highest-priority active statement.
        let r0_wheels_rotation: ::core::option::Option<WheelsRotation> = if n3_turn_toward_visitor {
            ::core::option::Option::Some(WheelsRotation::TurnToward {
                target: Target::Visitor,
            })
        } else if n10_turn_toward_stand {
            ::core::option::Option::Some(WheelsRotation::TurnToward {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        /// Resource `wheels_translation`: the command of its highest-priority active statement.
        let r1_wheels_translation: ::core::option::Option<WheelsTranslation> = if n0_go_stop {
            ::core::option::Option::Some(WheelsTranslation::GoStop)
        } else if n1_go_toward_stand {
            ::core::option::Option::Some(WheelsTranslation::GoToward {
                target: Target::Stand,
            })
        } else if n5_go_toward_intercept {
            ::core::option::Option::Some(WheelsTranslation::GoToward {
                target: Target::Intercept,
            })
        } else {
            ::core::option::Option::None
        };
        /// Resource `head`: the command of its highest-priority active statement.
        let r2_head: ::core::option::Option<Head> = if n4_look_at_visitor {
            ::core::option::Option::Some(Head::LookAt {
                target: Target::Visitor,
            })
        } else if n11_look_at_stand {
            ::core::option::Option::Some(Head::LookAt {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        /// Resource `arm`: the command of its highest-priority active statement.
        let r3_arm: ::core::option::Option<Arm> = if n6_arm_freeze {
            ::core::option::Option::Some(Arm::ArmFreeze)
        } else if n7_waving {
            ::core::option::Option::Some(Arm::Waving)
        } else if n12_point_toward_stand {
            ::core::option::Option::Some(Arm::PointToward {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        let commands = Commands {
            wheels_rotation: r0_wheels_rotation,
            wheels_translation: r1_wheels_translation,
            head: r2_head,
            arm: r3_arm,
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
        let f0_d: f64 = world.d();
        tracer.feature(0usize, f0_d);
        /// line 2: `go_stop`, whenever d in [2.1,2.5]
        let n0_go_stop: bool = (2.1f64 <= f0_d && f0_d <= 2.5f64);
        /// line 3: `go_toward stand`, whenever d in [0.6,2]
        let n1_go_toward_stand: bool = (0.6f64 <= f0_d && f0_d <= 2f64);
        /// line 4: `A`, whenever d > 2.7
        let n2_a: bool = (f0_d > 2.7f64);
        /// line 11: `turn_toward visitor` (in `A`)
        let n3_turn_toward_visitor: bool = n2_a;
        /// line 12: `look_at visitor` (in `A`)
        let n4_look_at_visitor: bool = n2_a;
        /// line 5: `go_toward intercept`, whenever d > 2.7
        let n5_go_toward_intercept: bool = (f0_d > 2.7f64);
        /// line 6: `arm_freeze`, whenever d > 4.7
        let n6_arm_freeze: bool = (f0_d > 4.7f64);
        /// line 7: `waving`, whenever d in [2.9,4.6]
        let n7_waving: bool = (2.9f64 <= f0_d && f0_d <= 4.6f64);
        /// line 8: `B`, whenever d < 2.7
        let n8_b: bool = (f0_d < 2.7f64);
        /// line 15: `A` (in `B`)
        let n9_a: bool = n8_b;
        /// line 11: `turn_toward stand` (in `A`)
        let n10_turn_toward_stand: bool = n9_a;
        /// line 12: `look_at stand` (in `A`)
        let n11_look_at_stand: bool = n9_a;
        /// line 16: `point_toward stand` (in `B`)
        let n12_point_toward_stand: bool = n8_b;
        tracer.activation(0usize, n0_go_stop);
        tracer.activation(1usize, n1_go_toward_stand);
        tracer.activation(2usize, n2_a);
        tracer.activation(3usize, n3_turn_toward_visitor);
        tracer.activation(4usize, n4_look_at_visitor);
        tracer.activation(5usize, n5_go_toward_intercept);
        tracer.activation(6usize, n6_arm_freeze);
        tracer.activation(7usize, n7_waving);
        tracer.activation(8usize, n8_b);
        tracer.activation(9usize, n9_a);
        tracer.activation(10usize, n10_turn_toward_stand);
        tracer.activation(11usize, n11_look_at_stand);
        tracer.activation(12usize, n12_point_toward_stand);
        /// Resource `wheels_rotation`: the command of its highest-priority active statement.
        let r0_wheels_rotation: ::core::option::Option<WheelsRotation> = if n3_turn_toward_visitor {
            ::core::option::Option::Some(WheelsRotation::TurnToward {
                target: Target::Visitor,
            })
        } else if n10_turn_toward_stand {
            ::core::option::Option::Some(WheelsRotation::TurnToward {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        /// Resource `wheels_translation`: the command of its highest-priority active statement.
        let r1_wheels_translation: ::core::option::Option<WheelsTranslation> = if n0_go_stop {
            ::core::option::Option::Some(WheelsTranslation::GoStop)
        } else if n1_go_toward_stand {
            ::core::option::Option::Some(WheelsTranslation::GoToward {
                target: Target::Stand,
            })
        } else if n5_go_toward_intercept {
            ::core::option::Option::Some(WheelsTranslation::GoToward {
                target: Target::Intercept,
            })
        } else {
            ::core::option::Option::None
        };
        /// Resource `head`: the command of its highest-priority active statement.
        let r2_head: ::core::option::Option<Head> = if n4_look_at_visitor {
            ::core::option::Option::Some(Head::LookAt {
                target: Target::Visitor,
            })
        } else if n11_look_at_stand {
            ::core::option::Option::Some(Head::LookAt {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        /// Resource `arm`: the command of its highest-priority active statement.
        let r3_arm: ::core::option::Option<Arm> = if n6_arm_freeze {
            ::core::option::Option::Some(Arm::ArmFreeze)
        } else if n7_waving {
            ::core::option::Option::Some(Arm::Waving)
        } else if n12_point_toward_stand {
            ::core::option::Option::Some(Arm::PointToward {
                target: Target::Stand,
            })
        } else {
            ::core::option::Option::None
        };
        let commands = Commands {
            wheels_rotation: r0_wheels_rotation,
            wheels_translation: r1_wheels_translation,
            head: r2_head,
            arm: r3_arm,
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
        let w0: ::core::option::Option<usize> = if n3_turn_toward_visitor {
            ::core::option::Option::Some(3usize)
        } else if n10_turn_toward_stand {
            ::core::option::Option::Some(10usize)
        } else {
            ::core::option::Option::None
        };
        tracer.winner(0usize, w0, commands.wheels_rotation != old.wheels_rotation);
        let w1: ::core::option::Option<usize> = if n0_go_stop {
            ::core::option::Option::Some(0usize)
        } else if n1_go_toward_stand {
            ::core::option::Option::Some(1usize)
        } else if n5_go_toward_intercept {
            ::core::option::Option::Some(5usize)
        } else {
            ::core::option::Option::None
        };
        tracer.winner(1usize, w1, commands.wheels_translation != old.wheels_translation);
        let w2: ::core::option::Option<usize> = if n4_look_at_visitor {
            ::core::option::Option::Some(4usize)
        } else if n11_look_at_stand {
            ::core::option::Option::Some(11usize)
        } else {
            ::core::option::Option::None
        };
        tracer.winner(2usize, w2, commands.head != old.head);
        let w3: ::core::option::Option<usize> = if n6_arm_freeze {
            ::core::option::Option::Some(6usize)
        } else if n7_waving {
            ::core::option::Option::Some(7usize)
        } else if n12_point_toward_stand {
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
