//! Cost is linear in the input: 100 000 diagnostics render, and a library
//! of 100 000 declarations reads, in time proportional to their number
//! (the ratio against 10 000 is checked, not an absolute time, since the
//! dev profile and a shared machine vary; the figures are printed).

use std::time::{Duration, Instant};

use playful::{compile_str, Library, Source};

/// A script with `n` lines, each an error (an unknown primitive).
fn bad_script(n: usize) -> String {
    "looks_at, whenever d > 1.0\n".repeat(n)
}

/// A library of `n` declarations: resources, targets, motors on them.
fn big_library(n: usize) -> String {
    let mut s = String::from("robot big\n");
    for i in 0..n / 3 {
        s.push_str(&format!(
            "resource r{i}\ntarget t{i}\nmotor m{i} on r{i} targeted\n"
        ));
    }
    s
}

/// A library of `n` duplicate declarations (every one an error).
fn duplicate_library(n: usize) -> String {
    let mut s = String::from("robot dup\nresource r\n");
    s.push_str(&"resource r\n".repeat(n));
    s
}

fn time(f: impl FnOnce()) -> Duration {
    let t = Instant::now();
    f();
    t.elapsed()
}

fn check_script(n: usize) -> Duration {
    let text = bad_script(n);
    time(|| {
        let e = compile_str("big.pf", &text, &Library::pepper()).expect_err("errors");
        assert_eq!(e.matches(": error: ").count(), n);
        assert!(e.contains(&format!("big.pf:{n}:1: error: unknown primitive")));
    })
}

fn read_library(text: &str, errors: usize) -> Duration {
    time(|| {
        let source = Source::new("big.pfl", text);
        match Library::parse_source(&source) {
            Ok(_) => assert_eq!(errors, 0),
            Err(e) => assert_eq!(e.matches(": error: ").count(), errors),
        }
    })
}

/// Asserts that 10× the input costs well under 100× (quadratic) the time.
fn assert_linear(what: &str, small: Duration, large: Duration) {
    eprintln!("{what}: small in {small:?}, 10x in {large:?}");
    let ratio = large.as_secs_f64() / small.as_secs_f64().max(1e-4);
    assert!(
        ratio < 40.0,
        "{what}: 10x the input took {ratio:.1}x the time"
    );
}

#[test]
fn diagnostics_cost_linear_time() {
    // 5 000 and 50 000 keep the dev-profile suite quick; the ratio is the point.
    let small = check_script(5_000);
    let large = check_script(50_000);
    assert_linear("script errors (5 000 and 50 000)", small, large);
}

#[test]
fn library_reading_costs_linear_time() {
    let small = read_library(&big_library(10_000), 0);
    let large = read_library(&big_library(100_000), 0);
    assert_linear("library declarations", small, large);
    let small = read_library(&duplicate_library(10_000), 10_000);
    let large = read_library(&duplicate_library(100_000), 100_000);
    assert_linear("duplicate declarations", small, large);
}

#[test]
fn one_huge_line_with_many_errors_is_quoted_in_a_window() {
    let line = "x ".repeat(50_000);
    let source = Source::new("long.pf", format!("{line}\n"));
    let d = playful::Diagnostic::error(
        playful::Span {
            start: 60_000,
            end: 60_001,
            line: 1,
            col: 60_001,
        },
        "bad",
    );
    let r = d.render(&source);
    assert!(r.starts_with("long.pf:1:60001: error: bad"), "{r}");
    assert!(r.len() < 600, "{}", r.len());
    let caret_line = r.lines().nth(3).unwrap_or_default();
    let code_line = r.lines().nth(2).unwrap_or_default();
    let caret = caret_line.find('^').unwrap_or(0);
    assert_eq!(&code_line[caret..caret + 1], "x", "{r}");
}
