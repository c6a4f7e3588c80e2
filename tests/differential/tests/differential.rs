//! Compiled == interpreted: every generated module (random scripts through
//! `playful_rustgen`) and the paper's Listings 1-3 (through the `playful!`
//! macro itself) give the reference interpreter's commands, transitions and
//! sensors on every tick of 1 000 random world sequences each.
//!
//! Replay a failure with the `PLAYFUL_DIFF_SEED` it prints; draw other
//! scripts with `PLAYFUL_DIFF_SCRIPT_SEED` (read by the build script).

use playful::{Library, Program};
use playful_differential::generated::{compiled, CASES, FOLD_MODULES, SCRIPT_SEED};
use playful_differential::{
    compare, world_seed, Arg, Compiled, Observed, Recorder, TestWorld, CUSTOM_LIBRARY,
};

/// World sequences per script, ticks per sequence.
const SEQUENCES: usize = 1000;
const TICKS: usize = 8;

fn library(which: usize) -> Library {
    match which {
        0 => Library::pepper(),
        _ => Library::parse(CUSTOM_LIBRARY).expect("custom library"),
    }
}

fn run_cases(part: usize, parts: usize) {
    let seed = world_seed();
    let libs = [library(0), library(1)];
    let mut failures = Vec::new();
    let mut ticks = 0;
    let mut scripts = 0;
    for (k, case) in CASES.iter().enumerate().filter(|(k, _)| k % parts == part) {
        scripts += 1;
        let program = playful::compile_diagnostics(case.script, &libs[case.library])
            .unwrap_or_else(|e| panic!("case {k} no longer checks: {e:?}"));
        let mut c = compiled(k).expect("a module per case");
        match compare(
            &format!("module m{k}"),
            &program,
            c.as_mut(),
            seed,
            k,
            SEQUENCES,
            TICKS,
        ) {
            Ok(n) => ticks += n,
            Err(e) => failures.push(format!("{e}\nscript:\n{}", case.script)),
        }
    }
    assert!(
        failures.is_empty(),
        "{} of the scripts differ (script seed {SCRIPT_SEED}, world seed {seed}):\n\n{}",
        failures.len(),
        failures.join("\n\n")
    );
    println!("{scripts} scripts, {ticks} ticks compared");
    assert_eq!(ticks, scripts * SEQUENCES * TICKS);
}

#[test]
fn random_scripts_part_1_of_4() {
    run_cases(0, 4);
}

#[test]
fn random_scripts_part_2_of_4() {
    run_cases(1, 4);
}

#[test]
fn random_scripts_part_3_of_4() {
    run_cases(2, 4);
}

#[test]
fn random_scripts_part_4_of_4() {
    run_cases(3, 4);
}

#[test]
fn the_generated_scripts_cover_the_language() {
    assert!(CASES.len() >= 500, "{} scripts", CASES.len());
    let custom = CASES.iter().filter(|c| c.library == 1).count();
    assert!(
        custom >= 100 && CASES.len() - custom >= 100,
        "{custom} custom-library scripts"
    );
    // Both code shapes for resource winners are exercised.
    let fold = std::hint::black_box(FOLD_MODULES);
    assert!(fold >= 50, "{fold} modules use the run-time fold");
    assert!(CASES.len() - fold >= 50);
    let has = |s: &str| CASES.iter().filter(|c| c.script.contains(s)).count();
    for feature in [
        "not ",
        " and ",
        " or ",
        " in [",
        "priority of -1",
        " if ",
        "targeting ",
        "| p=",
        "(",
        "out=",
    ] {
        assert!(
            has(feature) >= 10,
            "only {} scripts contain {feature:?}",
            has(feature)
        );
    }
}

// ---- The paper's listings, through the macro. ----

playful_macro::playful! {
    mod listing1;
    library = "../../examples/libraries/grasping.pfl";
    file = "../../examples/scripts/listing1.pf";
}

playful_macro::playful! {
    mod listing2;
    library = pepper;
    file = "../../examples/scripts/listing2.pf";
}

playful_macro::playful! {
    mod listing3;
    library = pepper;
    file = "../../examples/scripts/listing3-stand.pf";
}

fn dbg(v: &Option<impl core::fmt::Debug>) -> Option<&dyn core::fmt::Debug> {
    v.as_ref().map(|c| c as &dyn core::fmt::Debug)
}

impl listing1::World for TestWorld {
    fn seen(&self, target: listing1::Target) -> bool {
        self.eval(0, Some(target.index()), &[])
    }
    fn close(&self, target: listing1::Target, threshold: f64) -> bool {
        self.eval(1, Some(target.index()), &[Arg::N(threshold)])
    }
}

impl Compiled for listing1::Behavior {
    fn step(&mut self, w: &TestWorld, o: &mut Observed) {
        let s = self.tick(w);
        listing1_record(&s, o);
    }
    fn step_traced(&mut self, w: &TestWorld, o: &mut Observed, rec: &mut Recorder) {
        let s = self.tick_traced(w, rec);
        listing1_record(&s, o);
    }
    fn reset(&mut self) {
        listing1::Behavior::reset(self)
    }
}

fn listing1_record(s: &listing1::Step, o: &mut Observed) {
    {
        o.resource(
            0,
            dbg(&s.commands.head),
            dbg(&s.started.head),
            dbg(&s.stopped.head),
        );
        o.resource(
            1,
            dbg(&s.commands.arm),
            dbg(&s.started.arm),
            dbg(&s.stopped.arm),
        );
        if s.sensors.ball_detection {
            o.sensor(0, 0);
        }
    }
}

macro_rules! pepper_record {
    ($s:ident, $o:ident) => {{
        let (c, st, sp) = (&$s.commands, &$s.started, &$s.stopped);
        $o.resource(
            0,
            dbg(&c.wheels_rotation),
            dbg(&st.wheels_rotation),
            dbg(&sp.wheels_rotation),
        );
        $o.resource(
            1,
            dbg(&c.wheels_translation),
            dbg(&st.wheels_translation),
            dbg(&sp.wheels_translation),
        );
        $o.resource(2, dbg(&c.head), dbg(&st.head), dbg(&sp.head));
        $o.resource(3, dbg(&c.arm), dbg(&st.arm), dbg(&sp.arm));
        let sensors = [
            $s.sensors.human_detection,
            $s.sensors.odometry_stand,
            $s.sensors.odometry_intercept,
        ];
        for (k, (sensor, target)) in [(0, 0), (1, 1), (1, 2)].into_iter().enumerate() {
            if sensors[k] {
                $o.sensor(sensor, target);
            }
        }
    }};
}

macro_rules! pepper_glue {
    ($m:ident) => {
        impl $m::World for TestWorld {
            fn d(&self) -> f64 {
                self.feature(0)
            }
        }
        impl Compiled for $m::Behavior {
            fn step(&mut self, w: &TestWorld, o: &mut Observed) {
                let s = self.tick(w);
                pepper_record!(s, o);
            }
            fn step_traced(&mut self, w: &TestWorld, o: &mut Observed, rec: &mut Recorder) {
                let s = self.tick_traced(w, rec);
                pepper_record!(s, o);
            }
            fn reset(&mut self) {
                $m::Behavior::reset(self)
            }
        }
    };
}

pepper_glue!(listing2);
pepper_glue!(listing3);

fn program(script: &str, lib: &Library) -> Program {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/");
    let text = std::fs::read_to_string(format!("{root}{script}")).expect("listing");
    playful::compile_str(script, &text, lib).expect("listing checks")
}

fn run_listing(name: &str, program: &Program, c: &mut dyn Compiled, case: usize) {
    let seed = world_seed();
    match compare(name, program, c, seed, case, SEQUENCES, 20) {
        Ok(n) => assert_eq!(n, SEQUENCES * 20),
        Err(e) => panic!("{e}"),
    }
}

#[test]
fn listing1_through_the_macro() {
    let lib_text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/libraries/grasping.pfl"
    ))
    .expect("grasping library");
    let lib = Library::parse(&lib_text).expect("grasping library parses");
    let p = program("scripts/listing1.pf", &lib);
    run_listing("listing1", &p, &mut listing1::Behavior::new(), 1_000_001);
}

#[test]
fn listing2_through_the_macro() {
    let p = program("scripts/listing2.pf", &Library::pepper());
    run_listing("listing2", &p, &mut listing2::Behavior::new(), 1_000_002);
}

#[test]
fn listing3_through_the_macro() {
    let p = program("scripts/listing3-stand.pf", &Library::pepper());
    run_listing(
        "listing3-stand",
        &p,
        &mut listing3::Behavior::new(),
        1_000_003,
    );
}
