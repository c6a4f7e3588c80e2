//! Rendering of diagnostics: `FILE:LINE:COL: error: ...`, the source line
//! and a caret under the offending token, then notes and help.

use playful::{compile_str, Library};

#[test]
fn rustc_style_rendering() {
    let text = "waving\ntargeting vistor: look_at, whenever d > 1\n";
    let r = compile_str("demo.pf", text, &Library::pepper()).unwrap_err();
    assert_eq!(
        r,
        "\
demo.pf:2:11: error: unknown target `vistor`
  |
2 | targeting vistor: look_at, whenever d > 1
  |           ^^^^^^
  = help: did you mean `visitor`?
"
    );
}

#[test]
fn notes_point_elsewhere() {
    let text = "A\nA:\n    waving\nA:\n    waving\n";
    let r = compile_str("n.pf", text, &Library::pepper()).unwrap_err();
    assert_eq!(
        r,
        "\
n.pf:4:1: error: branch `A` is defined twice
  |
4 | A:
  | ^
  = note: first defined here (at n.pf:2:1)
"
    );
}

#[test]
fn caret_width_and_wide_line_numbers() {
    let mut text = "\n".repeat(11);
    text.push_str("waving, whenever d in [3.5, 2.25]\n");
    let r = compile_str("w.pf", &text, &Library::pepper()).unwrap_err();
    assert_eq!(
        r,
        "\
w.pf:12:23: error: empty interval: the lower bound 3.5 is above the upper bound 2.25
   |
12 | waving, whenever d in [3.5, 2.25]
   |                       ^^^^^^^^^^^
   = help: did you mean `[2.25, 3.5]`?
"
    );
}

#[test]
fn caret_at_end_of_line_tabs_and_unicode() {
    // Missing priority: the caret sits just past the end of the line.
    let r = compile_str("e.pf", "x, priority of\n", &Library::pepper()).unwrap_err();
    assert_eq!(
        r,
        "\
e.pf:1:15: error: expected a number after `priority of`, found end of line
  |
1 | x, priority of
  |               ^
"
    );
    // Tabs before the token are kept so the caret lines up; columns count characters.
    let r = compile_str("t.pf", "A:\n\tlook_at\u{e9}\n", &Library::pepper()).unwrap_err();
    assert!(
        r.starts_with("t.pf:2:9: error: unexpected character `\u{e9}`\n"),
        "{r}"
    );
    assert!(r.contains("2 | \tlook_at\u{e9}\n  | \t       ^\n"), "{r}");
    // CRLF files show the line without the carriage return.
    let r = compile_str("c.pf", "waving\r\nfly\r\n", &Library::pepper()).unwrap_err();
    assert!(r.contains("2 | fly\n  | ^^^\n"), "{r:?}");
}

#[test]
fn several_errors_render_one_after_the_other() {
    let r = compile_str("m.pf", "fly\nwalk\n", &Library::pepper()).unwrap_err();
    let heads: Vec<&str> = r.lines().filter(|l| l.contains(": error: ")).collect();
    assert_eq!(
        heads,
        [
            "m.pf:1:1: error: unknown primitive or branch `fly`",
            "m.pf:2:1: error: unknown primitive or branch `walk`"
        ]
    );
}

#[test]
fn short_form_for_single_line_contexts() {
    let e = playful::compile_diagnostics("targeting vistor: look_at\n", &Library::pepper())
        .unwrap_err();
    assert_eq!(
        e[0].short(),
        "unknown target `vistor`\nhelp: did you mean `visitor`?"
    );
}
