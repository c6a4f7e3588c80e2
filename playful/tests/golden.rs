//! Golden tests of the paper's listings: each parses unedited, checks against
//! its library, and prints canonically to exactly `tests/golden/<name>.txt`;
//! Listing 3's error renders to exactly `tests/golden/listing3.err.txt`.
//!
//! `PLAYFUL_BLESS=1 cargo test -p playful --test golden` rewrites the files.

mod common;

use common::{grasping, script};
use playful::{check, parse, print, Library, Source};
use std::path::PathBuf;

fn golden(name: &str, actual: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("golden")
        .join(name);
    if std::env::var_os("PLAYFUL_BLESS").is_some() {
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        expected == actual,
        "{} differs.\n--- expected\n{expected}\n--- actual\n{actual}",
        path.display()
    );
}

/// Parses, checks and prints `file`; the printed text is a fixed point.
fn listing(file: &str, lib: &Library, golden_name: &str) {
    let text = script(file);
    let ast = parse(&text).unwrap_or_else(|e| panic!("{file}: {e:?}"));
    check(&ast, lib).unwrap_or_else(|e| {
        panic!(
            "{}",
            playful::render_all(&e, &Source::new(file, text.as_str()))
        )
    });
    let printed = print(&ast);
    golden(golden_name, &printed);
    assert_eq!(print(&parse(&printed).unwrap()), printed, "fixed point");
    assert_eq!(parse(&printed).unwrap(), ast, "same tree");
}

#[test]
fn listing1_grasping() {
    listing("listing1.pf", &grasping(), "listing1.txt");
}

#[test]
fn listing2_demonstrator1() {
    listing("listing2.pf", &Library::pepper(), "listing2.txt");
}

#[test]
fn listing3_with_the_stand_target() {
    listing(
        "listing3-stand.pf",
        &Library::pepper(),
        "listing3-stand.txt",
    );
}

#[test]
fn listing3_as_printed_in_the_paper() {
    let text = script("listing3.pf");
    // It parses and prints fine: the mistake is a semantic one.
    let ast = parse(&text).unwrap();
    golden("listing3.txt", &print(&ast));
    let rendered = playful::compile_str("listing3.pf", &text, &Library::pepper()).unwrap_err();
    golden("listing3.err.txt", &rendered);
    assert!(
        rendered.starts_with("listing3.pf:8:11: error: `waving` is a primitive, not a target\n")
    );
}

#[test]
fn listing_trees() {
    // Shape of the parsed listings, independent of the printer.
    let l2 = parse(&script("listing2.pf")).unwrap();
    assert_eq!(l2.statements.len(), 7);
    let names: Vec<&str> = l2.branches.iter().map(|b| b.name.name.as_str()).collect();
    assert_eq!(names, ["A", "B"]);
    let body: Vec<&str> = l2.branches[1]
        .body
        .iter()
        .map(|s| s.name.name.as_str())
        .collect();
    assert_eq!(body, ["A", "pointing_at"]);
    let l1 = parse(&script("listing1.pf")).unwrap();
    assert_eq!(l1.statements.len(), 4);
    assert_eq!(l1.statements[2].priority[0].value.value, 2.0);
    assert_eq!(l1.statements[0].args[0].name.name, "out");
    let l3 = parse(&script("listing3.pf")).unwrap();
    let t = l3.statements[6].target.as_ref().unwrap();
    assert_eq!(
        (t.name.as_str(), t.span.line, t.span.col),
        ("waving", 8, 11)
    );
}
