//! The differential test's harness and its generated modules: a world that
//! both the reference interpreter ([`playful::World`]) and every compiled
//! module (`mK::World`, implemented by the build script's glue) read the
//! same way, random world-state sequences (NaN, infinities, values exactly
//! on and next to every bound the script uses), and a tick-by-tick
//! comparison of commands, started / stopped transitions and sensors.
//!
//! The modules themselves come from `build.rs` (random scripts through
//! `playful_rustgen`); the paper's listings go through the `playful!`
//! macro in `tests/differential.rs`.

use std::collections::HashMap;
use std::fmt::Write as _;

use playful::library::Literal;
pub use playful::trace::{Recorder, TickRecord};
use playful::Command;
use playful::{Interpreter, Program};

/// An evaluation argument, as both sides pass it.
#[derive(Debug, Clone, Copy)]
pub enum Arg<'a> {
    /// A number.
    N(f64),
    /// A boolean.
    B(bool),
    /// A string.
    S(&'a str),
    /// A list of numbers.
    L(&'a [f64]),
}

/// The world state of one tick: feature values, and a seed from which every
/// evaluation's result is hashed (with the evaluation, its target and its
/// arguments), so both sides see the same answers.
#[derive(Debug, Clone, PartialEq)]
pub struct TestWorld {
    /// Feature values, by feature id.
    pub features: Vec<f64>,
    /// The evaluations' seed.
    pub seed: u64,
}

fn fnv(h: &mut u64, bytes: &[u8]) {
    for b in bytes {
        *h ^= u64::from(*b);
        *h = h.wrapping_mul(0x0100_0000_01b3);
    }
}

impl TestWorld {
    /// A feature's value (NaN when out of range).
    pub fn feature(&self, f: usize) -> f64 {
        self.features.get(f).copied().unwrap_or(f64::NAN)
    }

    /// An evaluation's result: a hash of the seed, the evaluation, the
    /// target and the arguments.
    pub fn eval(&self, e: usize, target: Option<usize>, args: &[Arg]) -> bool {
        let mut h = 0xcbf2_9ce4_8422_2325u64;
        fnv(&mut h, &self.seed.to_le_bytes());
        fnv(&mut h, &(e as u64).to_le_bytes());
        fnv(&mut h, &target.map_or(u64::MAX, |t| t as u64).to_le_bytes());
        for a in args {
            match a {
                Arg::N(v) => {
                    fnv(&mut h, b"n");
                    fnv(&mut h, &v.to_bits().to_le_bytes());
                }
                Arg::B(b) => fnv(&mut h, if *b { b"t" } else { b"f" }),
                Arg::S(s) => {
                    fnv(&mut h, b"s");
                    fnv(&mut h, s.as_bytes());
                    fnv(&mut h, b"\0");
                }
                Arg::L(l) => {
                    fnv(&mut h, b"l");
                    for v in *l {
                        fnv(&mut h, &v.to_bits().to_le_bytes());
                    }
                    fnv(&mut h, b"\0");
                }
            }
        }
        // Mix the high bits down; roughly half of the answers are true.
        (h ^ (h >> 29)) & 0x10 != 0
    }
}

impl playful::World for TestWorld {
    fn feature(&self, feature: usize) -> f64 {
        TestWorld::feature(self, feature)
    }

    fn evaluate(&self, eval: usize, target: Option<usize>, args: &[(String, Literal)]) -> bool {
        let args: Vec<Arg> = args
            .iter()
            .map(|(_, l)| match l {
                Literal::Number(v) => Arg::N(*v),
                Literal::Bool(b) => Arg::B(*b),
                Literal::Str(s) => Arg::S(s),
                Literal::List(v) => Arg::L(v),
            })
            .collect();
        self.eval(eval, target, &args)
    }
}

/// What a compiled module's tick reported, rendered for comparison.
#[derive(Debug, Default)]
pub struct Observed {
    /// Per resource: command, started, stopped (`{:?}` of the value).
    pub resources: Vec<[Option<String>; 3]>,
    /// Running sensors: (sensor, fed target).
    pub sensors: Vec<(usize, usize)>,
    spare: Vec<String>,
}

impl Observed {
    fn clear(&mut self) {
        for r in &mut self.resources {
            for s in r.iter_mut() {
                if let Some(buf) = s.take() {
                    self.spare.push(buf);
                }
            }
        }
        self.sensors.clear();
    }

    fn render(&mut self, v: Option<&dyn core::fmt::Debug>) -> Option<String> {
        v.map(|v| {
            let mut buf = self.spare.pop().unwrap_or_default();
            buf.clear();
            let _ = write!(buf, "{v:?}");
            buf
        })
    }

    /// Records resource `r`'s command, started and stopped values.
    pub fn resource(
        &mut self,
        r: usize,
        command: Option<&dyn core::fmt::Debug>,
        started: Option<&dyn core::fmt::Debug>,
        stopped: Option<&dyn core::fmt::Debug>,
    ) {
        while self.resources.len() <= r {
            self.resources.push([None, None, None]);
        }
        let c = self.render(command);
        let s = self.render(started);
        let t = self.render(stopped);
        self.resources[r] = [c, s, t];
    }

    /// Records a running sensor.
    pub fn sensor(&mut self, sensor: usize, target: usize) {
        self.sensors.push((sensor, target));
    }
}

/// A compiled behavior, driven through the glue the build script writes.
pub trait Compiled {
    /// Ticks once and records what the tick reported.
    fn step(&mut self, world: &TestWorld, out: &mut Observed);
    /// The same through `tick_traced`, recording into `rec`.
    fn step_traced(&mut self, world: &TestWorld, out: &mut Observed, rec: &mut Recorder);
    /// Back to tick 0.
    fn reset(&mut self);
}

/// Ticks `self` after clearing `out` (the glue's entry point).
pub fn observe(c: &mut dyn Compiled, world: &TestWorld, out: &mut Observed) {
    out.clear();
    c.step(world, out);
}

/// [`observe`] through `tick_traced`.
pub fn observe_traced(
    c: &mut dyn Compiled,
    world: &TestWorld,
    out: &mut Observed,
    rec: &mut Recorder,
) {
    out.clear();
    c.step_traced(world, out, rec);
}

/// Whether two tick records are equal (feature values compared by bits, so
/// NaN equals NaN).
fn same_record(a: &TickRecord, b: &TickRecord) -> bool {
    a.active == b.active
        && a.winners == b.winners
        && a.features.len() == b.features.len()
        && a.features
            .iter()
            .zip(&b.features)
            .all(|(x, y)| x.0 == y.0 && x.1.to_bits() == y.1.to_bits())
}

/// One generated script.
#[derive(Debug, Clone, Copy)]
pub struct Case {
    /// 0: Pepper, 1: the custom library (`custom.pfl`).
    pub library: usize,
    /// The script's text.
    pub script: &'static str,
}

/// The custom library's text.
pub const CUSTOM_LIBRARY: &str = include_str!("../custom.pfl");

/// Seeded SplitMix64 for world sequences.
#[derive(Debug, Clone)]
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }

    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The next float above `v` (for finite `v`).
fn next_up(v: f64) -> f64 {
    if v == 0.0 {
        return f64::from_bits(1);
    }
    let b = v.to_bits();
    f64::from_bits(if v > 0.0 { b + 1 } else { b - 1 })
}

/// The next float below `v` (for finite `v`).
fn next_down(v: f64) -> f64 {
    -next_up(-v)
}

/// Every bound each feature is compared with anywhere in the program.
pub fn bounds(program: &Program) -> Vec<Vec<f64>> {
    let mut out = vec![Vec::new(); program.library.features.len()];
    for c in program.conditions() {
        c.for_each_bound(&mut |f, v| out[f].push(v));
    }
    out
}

/// Draws the next world state: each feature exactly on a bound, just next
/// to one, NaN, infinite, unchanged, or uniform in [-2, 6]; the evaluation
/// seed new or unchanged.
pub fn next_world(rng: &mut Rng, bounds: &[Vec<f64>], world: &mut TestWorld) {
    for (f, v) in world.features.iter_mut().enumerate() {
        let bs = &bounds[f];
        let r = rng.below(100);
        *v = if r < 30 && !bs.is_empty() {
            bs[rng.below(bs.len())]
        } else if r < 42 && !bs.is_empty() {
            let b = bs[rng.below(bs.len())];
            if rng.below(2) == 0 {
                next_up(b)
            } else {
                next_down(b)
            }
        } else if r < 52 {
            f64::NAN
        } else if r < 55 {
            if rng.below(2) == 0 {
                f64::INFINITY
            } else {
                f64::NEG_INFINITY
            }
        } else if r < 65 {
            *v
        } else if r < 68 {
            -0.0
        } else {
            -2.0 + 8.0 * rng.unit()
        };
    }
    if rng.below(100) < 70 {
        world.seed = rng.next_u64();
    }
}

/// The seed of the world sequences: `PLAYFUL_DIFF_SEED`, or a fixed default.
pub fn world_seed() -> u64 {
    std::env::var("PLAYFUL_DIFF_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0xD1FF_5EED)
}

/// Mixes the run seed with a case and a sequence number.
pub fn sequence_seed(seed: u64, case: usize, sequence: usize) -> u64 {
    let mut r = Rng(seed ^ (case as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    r.next_u64() ^ (sequence as u64).wrapping_mul(0xD6E8_FEB8_6659_FD93)
}

/// Runs `sequences` random world sequences of `ticks` ticks each through
/// the interpreter and the compiled behavior, comparing every tick. The
/// error describes the first difference and how to replay it (the caller
/// adds the script: the program keeps no copy of it).
pub fn compare(
    name: &str,
    program: &Program,
    compiled: &mut dyn Compiled,
    seed: u64,
    case: usize,
    sequences: usize,
    ticks: usize,
) -> Result<usize, String> {
    let bounds = bounds(program);
    let mut interp = Interpreter::new(program.clone());
    let mut expected: HashMap<Command, String> = HashMap::new();
    let mut out = Observed::default();
    let nres = program.library.resources.len();
    let mut compared = 0usize;
    for j in 0..sequences {
        interp.reset();
        compiled.reset();
        let mut rng = Rng(sequence_seed(seed, case, j));
        let mut world = TestWorld {
            features: vec![f64::NAN; program.library.features.len()],
            seed: 0,
        };
        for t in 0..ticks {
            next_world(&mut rng, &bounds, &mut world);
            // Odd sequences run through `tick_traced` on both sides, and
            // the tracers' records must agree too.
            let traced = j % 2 == 1;
            let mut want_rec = Recorder::default();
            let mut got_rec = Recorder::default();
            let step = if traced {
                observe_traced(compiled, &world, &mut out, &mut got_rec);
                interp.tick_traced(&world, &mut want_rec)
            } else {
                observe(compiled, &world, &mut out);
                interp.tick(&world)
            };
            let mut render = |c: &Command| {
                expected
                    .entry(*c)
                    .or_insert_with(|| playful_rustgen::command_debug(program, c))
                    .clone()
            };
            let mut diffs = Vec::new();
            for r in 0..nres {
                let want_cmd = step.commands.get(r).copied().flatten().map(|c| render(&c));
                let want_start = step
                    .started
                    .iter()
                    .find(|(x, _)| *x == r)
                    .map(|(_, c)| render(c));
                let want_stop = step
                    .stopped
                    .iter()
                    .find(|(x, _)| *x == r)
                    .map(|(_, c)| render(c));
                let got = out.resources.get(r).cloned().unwrap_or_default();
                let want = [want_cmd, want_start, want_stop];
                if got != want {
                    diffs.push(format!(
                        "resource {} ({}): interpreter {want:?}, compiled {got:?}",
                        r, program.library.resources[r].name
                    ));
                }
            }
            let mut want_sensors = step.sensors.clone();
            want_sensors.sort_unstable();
            let mut got_sensors = out.sensors.clone();
            got_sensors.sort_unstable();
            if want_sensors != got_sensors {
                diffs.push(format!(
                    "sensors: interpreter {want_sensors:?}, compiled {got_sensors:?}"
                ));
            }
            if traced {
                let (w, g) = (want_rec.ticks.first(), got_rec.ticks.first());
                let same = match (w, g) {
                    (Some(w), Some(g)) => {
                        want_rec.ticks.len() == 1 && got_rec.ticks.len() == 1 && same_record(w, g)
                    }
                    _ => false,
                };
                if !same {
                    diffs.push(format!("tracer: interpreter {w:?}, compiled {g:?}"));
                }
            }
            if !diffs.is_empty() {
                return Err(format!(
                    "{name}: compiled and interpreted differ at sequence {j}, tick {t}\n\
                     world: {world:?}\n{}\n\
                     replay: PLAYFUL_DIFF_SEED={seed} cargo test -p playful-differential",
                    diffs.join("\n"),
                ));
            }
            compared += 1;
        }
    }
    Ok(compared)
}

/// The modules the build script generated, with their glue.
#[allow(clippy::all)]
pub mod generated {
    use super::{Arg, Case, Compiled, Observed, Recorder, TestWorld};
    include!(concat!(env!("OUT_DIR"), "/modules.rs"));
    include!(concat!(env!("OUT_DIR"), "/cases.rs"));
}
