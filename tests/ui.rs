//! The `playful!` macro's compile-time errors (one `tests/ui/fail/*.rs` with
//! its `.stderr` snapshot per error class) and the paper's listings compiled
//! and run through it (`tests/ui/pass/*.rs`).
//!
//! Regenerate the snapshots with `TRYBUILD=overwrite cargo test --test ui`,
//! then read each `.stderr`: the caret must sit under the offending token.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/fail/*.rs");
    t.pass("tests/ui/pass/*.rs");
}
