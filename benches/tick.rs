//! One tick of the paper's Listing 2, four ways, on the same prepared
//! sequence of world states (the visitor's distance `d` sweeping from 6 m to
//! 0 with noise, a lost track now and then):
//!
//! 1. `compiled`: the `playful!` expansion;
//! 2. `hand_written`: the same logic as plain Rust `if`s, producing the same
//!    `Step` (transitions included);
//! 3. `interpreter`: `playful::Interpreter` on the checked program;
//! 4. `bonsai_bt`: one bonsai-bt tree per resource, a reactive selector
//!    (re-run from its root every tick) over guard/action sequences.
//!
//! Beside them, the compiled behavior's `tick_traced` with the no-op tracer
//! (`compiled_traced_noop`, which must cost what `compiled` costs) and with
//! the firmware's ring-buffer recorder (`compiled_traced_ring`).
//!
//! Before measuring, all of them are run over the whole sequence and must
//! agree tick by tick. Run with `cargo bench --bench tick`.

use std::hint::black_box;

use bonsai_bt::{Action, Event, Select, Sequence, Status, UpdateArgs, BT};
use criterion::{criterion_group, criterion_main, Criterion};

playful_macro::playful! {
    mod listing2;
    library = pepper;
    file = "examples/scripts/listing2.pf";
}

use listing2::{Arm, Commands, Head, Step, Target, WheelsRotation, WheelsTranslation};

struct Visitor(f64);

impl listing2::World for Visitor {
    fn d(&self) -> f64 {
        self.0
    }
}

/// The compiled tick, behind the same call boundary as the hand-written one.
#[inline(never)]
fn compiled_tick(b: &mut listing2::Behavior, d: f64) -> Step {
    b.tick(&Visitor(d))
}

/// The traced tick with the no-op tracer, behind the same call boundary.
#[inline(never)]
fn compiled_tick_noop(b: &mut listing2::Behavior, d: f64) -> Step {
    b.tick_traced(&Visitor(d), &mut playful_trace::NoTracer)
}

/// The traced tick recording into a ring buffer.
#[inline(never)]
fn compiled_tick_ring(
    b: &mut listing2::Behavior,
    d: f64,
    ring: &mut playful_trace::Ring<4096>,
) -> Step {
    b.tick_traced(&Visitor(d), ring)
}

/// d from 6 to 0 over 1 000 ticks, with ±5 cm of noise and a lost track
/// (NaN) every 50 ticks.
fn states() -> Vec<f64> {
    let mut seed = 0x2545_F491_4F6C_DD1Du64;
    (0..1000)
        .map(|i| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let noise = ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.1;
            if i % 50 == 49 {
                f64::NAN
            } else {
                6.0 - 6.0 * f64::from(i) / 999.0 + noise
            }
        })
        .collect()
}

/// The transitions between two ticks' commands, as the compiled code
/// reports them.
fn transitions(commands: Commands, old: Commands) -> Step {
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
    Step {
        commands,
        started,
        stopped,
        sensors: listing2::Sensors::NONE,
    }
}

/// Listing 2 written by hand.
struct HandWritten {
    last: Commands,
}

impl HandWritten {
    #[inline(never)]
    fn tick(&mut self, d: f64) -> Step {
        let far = d > 2.7;
        let near = d < 2.7;
        let wheels_rotation = if far {
            Some(WheelsRotation::TurnToward {
                target: Target::Visitor,
            })
        } else if near {
            Some(WheelsRotation::TurnToward {
                target: Target::Stand,
            })
        } else {
            None
        };
        let wheels_translation = if (2.1..=2.5).contains(&d) {
            Some(WheelsTranslation::GoStop)
        } else if (0.6..=2.0).contains(&d) {
            Some(WheelsTranslation::GoToward {
                target: Target::Stand,
            })
        } else if far {
            Some(WheelsTranslation::GoToward {
                target: Target::Intercept,
            })
        } else {
            None
        };
        let head = if far {
            Some(Head::LookAt {
                target: Target::Visitor,
            })
        } else if near {
            Some(Head::LookAt {
                target: Target::Stand,
            })
        } else {
            None
        };
        let arm = if d > 4.7 {
            Some(Arm::ArmFreeze)
        } else if (2.9..=4.6).contains(&d) {
            Some(Arm::Waving)
        } else if near {
            Some(Arm::PointToward {
                target: Target::Stand,
            })
        } else {
            None
        };
        let commands = Commands {
            wheels_rotation,
            wheels_translation,
            head,
            arm,
        };
        let step = transitions(commands, self.last);
        self.last = commands;
        step
    }
}

/// A bonsai-bt action: a guard on `d`, or "this resource runs command k".
#[derive(Clone, Debug, PartialEq)]
enum Act {
    Above(f64),
    Below(f64),
    Within(f64, f64),
    Run(u8),
}

/// Listing 2 as one reactive selector per resource.
struct Bonsai {
    trees: Vec<BT<Act, Option<u8>>>,
    last: Commands,
}

impl Bonsai {
    fn new() -> Bonsai {
        let branch = |guard: Act, k: u8| Sequence(vec![Action(guard), Action(Act::Run(k))]);
        let resources = vec![
            // wheels_rotation
            vec![branch(Act::Above(2.7), 0), branch(Act::Below(2.7), 1)],
            // wheels_translation
            vec![
                branch(Act::Within(2.1, 2.5), 2),
                branch(Act::Within(0.6, 2.0), 3),
                branch(Act::Above(2.7), 4),
            ],
            // head
            vec![branch(Act::Above(2.7), 5), branch(Act::Below(2.7), 6)],
            // arm
            vec![
                branch(Act::Above(4.7), 7),
                branch(Act::Within(2.9, 4.6), 8),
                branch(Act::Below(2.7), 9),
            ],
        ];
        Bonsai {
            trees: resources
                .into_iter()
                .map(|b| BT::new(Select(b), None))
                .collect(),
            last: Commands::NONE,
        }
    }

    #[inline(never)]
    fn tick(&mut self, d: f64) -> Step {
        let e: Event = UpdateArgs { dt: 0.0 }.into();
        let mut winners = [None; 4];
        for (r, tree) in self.trees.iter_mut().enumerate() {
            // Reactive: every tick re-evaluates the selector from its root.
            tree.reset_bt();
            *tree.blackboard_mut() = None;
            let _ = tree.tick(&e, &mut |args: bonsai_bt::ActionArgs<Event, Act>, bb| {
                let ok = match *args.action {
                    Act::Above(v) => d > v,
                    Act::Below(v) => d < v,
                    Act::Within(lo, hi) => lo <= d && d <= hi,
                    Act::Run(k) => {
                        *bb = Some(k);
                        true
                    }
                };
                let status = if ok { Status::Success } else { Status::Failure };
                (status, args.dt)
            });
            winners[r] = *tree.blackboard();
        }
        let stand = Target::Stand;
        let commands = Commands {
            wheels_rotation: winners[0].map(|k| WheelsRotation::TurnToward {
                target: if k == 0 { Target::Visitor } else { stand },
            }),
            wheels_translation: winners[1].map(|k| match k {
                2 => WheelsTranslation::GoStop,
                3 => WheelsTranslation::GoToward { target: stand },
                _ => WheelsTranslation::GoToward {
                    target: Target::Intercept,
                },
            }),
            head: winners[2].map(|k| Head::LookAt {
                target: if k == 5 { Target::Visitor } else { stand },
            }),
            arm: winners[3].map(|k| match k {
                7 => Arm::ArmFreeze,
                8 => Arm::Waving,
                _ => Arm::PointToward { target: stand },
            }),
        };
        let step = transitions(commands, self.last);
        self.last = commands;
        step
    }
}

fn interpreter() -> playful::Interpreter {
    let text = include_str!("../examples/scripts/listing2.pf");
    let program = playful::compile_str("listing2.pf", text, &playful::Library::pepper())
        .expect("listing 2 checks");
    playful::Interpreter::new(program)
}

/// The interpreter's step, in the compiled module's terms.
fn as_commands(program: &playful::Program, step: &playful::Step) -> String {
    let names: Vec<Option<String>> = step
        .commands
        .iter()
        .map(|c| c.map(|c| playful_rustgen::command_debug(program, &c)))
        .collect();
    format!("{names:?}")
}

fn compiled_as_commands(step: &Step) -> String {
    let c = &step.commands;
    let names = [
        c.wheels_rotation.map(|x| format!("{x:?}")),
        c.wheels_translation.map(|x| format!("{x:?}")),
        c.head.map(|x| format!("{x:?}")),
        c.arm.map(|x| format!("{x:?}")),
    ];
    format!("{names:?}")
}

/// All four agree on every tick of the sequence.
fn check_agreement(ds: &[f64]) {
    let mut compiled = listing2::Behavior::new();
    let mut hand = HandWritten {
        last: Commands::NONE,
    };
    let mut bonsai = Bonsai::new();
    let mut interp = interpreter();
    let mut world = playful::SimpleWorld {
        features: vec![0.0],
        evaluations: Vec::new(),
    };
    let mut traced = listing2::Behavior::new();
    let mut ring = playful_trace::Ring::<4096>::new();
    let mut ringed = listing2::Behavior::new();
    for &d in ds {
        let a = compiled.tick(&Visitor(d));
        assert_eq!(
            a,
            compiled_tick_noop(&mut traced, d),
            "tick_traced differs at d = {d}"
        );
        assert_eq!(
            a,
            compiled_tick_ring(&mut ringed, d, &mut ring),
            "recorded tick differs at d = {d}"
        );
        let b = hand.tick(d);
        let c = bonsai.tick(d);
        assert_eq!(a, b, "hand-written differs at d = {d}");
        assert_eq!(a, c, "bonsai-bt differs at d = {d}");
        world.features[0] = d;
        let step = interp.tick(&world).clone();
        assert_eq!(
            compiled_as_commands(&a),
            as_commands(interp.program(), &step),
            "interpreter differs at d = {d}"
        );
    }
}

fn bench(c: &mut Criterion) {
    let ds = states();
    check_agreement(&ds);
    let mut g = c.benchmark_group("listing2_tick");
    {
        let mut b = listing2::Behavior::new();
        let mut i = 0usize;
        g.bench_function("compiled", |bench| {
            bench.iter(|| {
                i = (i + 1) % ds.len();
                black_box(compiled_tick(&mut b, black_box(ds[i])))
            })
        });
    }
    {
        let mut b = listing2::Behavior::new();
        let mut i = 0usize;
        g.bench_function("compiled_traced_noop", |bench| {
            bench.iter(|| {
                i = (i + 1) % ds.len();
                black_box(compiled_tick_noop(&mut b, black_box(ds[i])))
            })
        });
    }
    {
        let mut b = listing2::Behavior::new();
        let mut ring = playful_trace::Ring::<4096>::new();
        let mut i = 0usize;
        g.bench_function("compiled_traced_ring", |bench| {
            bench.iter(|| {
                i = (i + 1) % ds.len();
                black_box(compiled_tick_ring(&mut b, black_box(ds[i]), &mut ring))
            })
        });
    }
    {
        let mut h = HandWritten {
            last: Commands::NONE,
        };
        let mut i = 0usize;
        g.bench_function("hand_written", |bench| {
            bench.iter(|| {
                i = (i + 1) % ds.len();
                black_box(h.tick(black_box(ds[i])))
            })
        });
    }
    {
        let mut interp = interpreter();
        let mut world = playful::SimpleWorld {
            features: vec![0.0],
            evaluations: Vec::new(),
        };
        let mut i = 0usize;
        g.bench_function("interpreter", |bench| {
            bench.iter(|| {
                i = (i + 1) % ds.len();
                world.features[0] = ds[i];
                black_box(interp.tick(black_box(&world)).commands.len())
            })
        });
    }
    {
        let mut bt = Bonsai::new();
        let mut i = 0usize;
        g.bench_function("bonsai_bt", |bench| {
            bench.iter(|| {
                i = (i + 1) % ds.len();
                black_box(bt.tick(black_box(ds[i])))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
