//! Helpers shared by the integration tests.
#![allow(dead_code)]

use playful::Command;
use playful::{Diagnostic, Library, Program};
use std::path::PathBuf;

/// The workspace's `examples/` directory.
pub fn examples_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("examples")
}

/// The text of `examples/scripts/<name>`.
pub fn script(name: &str) -> String {
    let p = examples_dir().join("scripts").join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The grasping library of Listing 1.
pub fn grasping() -> Library {
    let p = examples_dir().join("libraries").join("grasping.pfl");
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    Library::parse(&text).unwrap_or_else(|e| panic!("grasping.pfl: {e:?}"))
}

/// A small library for semantic tests: two resources, two targets, two
/// features, two evaluations.
pub const TEST_LIBRARY: &str = r#"
robot tester
resource r1 "first resource"
resource r2 "second resource"
target t
target u
feature x
feature y
evaluation e
evaluation f
evaluation near targeted | threshold=0.5
sensor s1 feeds t, u
sensor s2 feeds u
motor m1 on r1 | speed=1.0
motor m2 on r1
motor m3 on r1
motor tm on r1 targeted
motor n1 on r2
motor tn on r2 targeted | gain=2.0; label="g"; flag=true; range=[1, 2]
"#;

/// [`TEST_LIBRARY`], parsed.
pub fn test_lib() -> Library {
    Library::parse(TEST_LIBRARY).unwrap_or_else(|e| panic!("test library: {e:?}"))
}

/// Parses and checks, panicking with the rendered errors on failure.
pub fn compile(text: &str, lib: &Library) -> Program {
    playful::compile_str("test.pf", text, lib).unwrap_or_else(|e| panic!("{e}"))
}

/// Parses and checks, expecting errors; returns them.
pub fn errors(text: &str, lib: &Library) -> Vec<Diagnostic> {
    match playful::compile_diagnostics(text, lib) {
        Ok(_) => panic!("expected errors for:\n{text}"),
        Err(e) => e,
    }
}

/// `(line, col, message)` of each diagnostic.
pub fn positions(diags: &[Diagnostic]) -> Vec<(usize, usize, String)> {
    diags
        .iter()
        .map(|d| (d.span.line, d.span.col, d.message.clone()))
        .collect()
}

/// A command as `motor` or `motor target` (`-` for a free resource).
pub fn show(p: &Program, c: &Option<Command>) -> String {
    match c {
        None => "-".to_string(),
        Some(c) => {
            let m = &p.library.motors[c.motor].name;
            match c.target {
                Some(t) => format!("{m} {}", p.library.targets[t].name),
                None => m.clone(),
            }
        }
    }
}
