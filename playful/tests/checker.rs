//! The checker: one test per error class (message, line:column, help), all
//! errors at once in source order, and no cascades of follow-on errors.

mod common;

use common::{compile, errors, grasping, positions, script, test_lib};
use playful::{Diagnostic, Library};

fn pepper() -> Library {
    Library::pepper()
}

/// The only error of `text`.
fn one(text: &str, lib: &Library) -> Diagnostic {
    let e = errors(text, lib);
    assert_eq!(e.len(), 1, "expected one error, got {:#?}", positions(&e));
    e.into_iter().next().unwrap()
}

fn at(d: &Diagnostic) -> (usize, usize) {
    (d.span.line, d.span.col)
}

#[test]
fn the_listings_check() {
    compile(&script("listing2.pf"), &pepper());
    compile(&script("listing3-stand.pf"), &pepper());
    compile(&script("listing1.pf"), &grasping());
}

#[test]
fn listing3_names_a_primitive_where_a_target_belongs() {
    let d = one(&script("listing3.pf"), &pepper());
    assert_eq!(d.message, "`waving` is a primitive, not a target");
    assert_eq!(at(&d), (8, 11));
    assert_eq!(d.span.end - d.span.start, "waving".len());
    assert_eq!(
        d.help.as_deref(),
        Some("the targets are `visitor`, `stand`, `intercept`")
    );
}

#[test]
fn unknown_primitive() {
    let d = one("targeting visitor: turn_towrd\n", &pepper());
    assert_eq!(d.message, "unknown primitive or branch `turn_towrd`");
    assert_eq!(at(&d), (1, 20));
    assert_eq!(d.help.as_deref(), Some("did you mean `turn_toward`?"));
    // Aliases are candidates too.
    let d = one("targeting stand: pointin_at\n", &pepper());
    assert_eq!(d.help.as_deref(), Some("did you mean `pointing_at`?"));
    // Nothing close: no help.
    let d = one("fly_away\n", &pepper());
    assert_eq!(d.message, "unknown primitive or branch `fly_away`");
    assert_eq!(d.help, None);
}

#[test]
fn unknown_branch() {
    let d = one(
        "targeting visitor: Aa, whenever d > 1\n\nA:\n    turning_toward\n",
        &pepper(),
    );
    assert_eq!(d.message, "unknown primitive or branch `Aa`");
    assert_eq!(at(&d), (1, 20));
    assert_eq!(d.help.as_deref(), Some("did you mean `A`?"));
    // Inside a branch body.
    let d = one(
        "targeting visitor: B\n\nB:\n    approach\napproach_visitor:\n    go_toward\n",
        &pepper(),
    );
    assert_eq!(d.message, "unknown primitive or branch `approach`");
    assert_eq!(at(&d), (4, 5));
    assert_eq!(d.help.as_deref(), Some("did you mean `approach_visitor`?"));
}

#[test]
fn unknown_target() {
    let d = one("targeting vistor: look_at\n", &pepper());
    assert_eq!(d.message, "unknown target `vistor`");
    assert_eq!(at(&d), (1, 11));
    assert_eq!(d.help.as_deref(), Some("did you mean `visitor`?"));
    let d = one("targeting moon: look_at\n", &pepper());
    assert_eq!(
        d.help.as_deref(),
        Some("the targets are `visitor`, `stand`, `intercept`")
    );
    // `out=` of a sensor statement.
    let d = one("ball_detection | out=bal\n", &grasping());
    assert_eq!(d.message, "unknown target `bal`");
    assert_eq!(at(&d), (1, 22));
    assert_eq!(d.help.as_deref(), Some("did you mean `ball`?"));
}

#[test]
fn unknown_evaluation() {
    let d = one("targeting ball: look_at, whenever sen\n", &grasping());
    assert_eq!(d.message, "unknown evaluation `sen`");
    assert_eq!(at(&d), (1, 35));
    assert_eq!(d.help.as_deref(), Some("did you mean `seen`?"));
    let d = one("waving, whenever visitor_happy\n", &pepper());
    assert_eq!(d.message, "unknown evaluation `visitor_happy`");
    assert_eq!(d.help, None);
}

#[test]
fn unknown_feature() {
    let d = one("waving, whenever dd > 2.7\n", &pepper());
    assert_eq!(d.message, "unknown feature `dd`");
    assert_eq!(at(&d), (1, 18));
    assert_eq!(d.help.as_deref(), Some("did you mean `d`?"));
    let d = one("waving, whenever d < 1 or dist in [1, 2]\n", &pepper());
    assert_eq!(d.message, "unknown feature `dist`");
    assert_eq!(at(&d), (1, 27));
}

#[test]
fn targeted_primitive_without_target() {
    let d = one("go_toward, whenever d > 2\n", &pepper());
    assert_eq!(d.message, "`go_toward` needs a target");
    assert_eq!(at(&d), (1, 1));
    assert_eq!(
        d.help.as_deref(),
        Some("write `targeting TARGET: go_toward` (targets: `visitor`, `stand`, `intercept`)")
    );
    // Through a branch used without a target: reported at the primitive,
    // with a note at the use.
    let d = one("A, whenever d > 1\n\nA:\n    looking_at\n", &pepper());
    assert_eq!(d.message, "`looking_at` needs a target");
    assert_eq!(at(&d), (4, 5));
    assert_eq!(d.notes.len(), 1);
    let (note, span) = &d.notes[0];
    assert_eq!(note, "the enclosing branch is used here without a target");
    assert_eq!(span.map(|s| (s.line, s.col)), Some((1, 1)));
    // A targeted evaluation without a target.
    // One mistake, one error: the primitive's, not also its evaluation's.
    let d = one("grasp, whenever close\n", &grasping());
    assert_eq!(d.message, "`grasp` needs a target");
    let e = errors("head_search, whenever close\n", &grasping());
    assert_eq!(
        positions(&e),
        [(1, 23, "evaluation `close` needs a target".to_string())]
    );
}

#[test]
fn target_given_to_untargeted_primitive() {
    let d = one("targeting visitor: waving, whenever d > 3\n", &pepper());
    assert_eq!(d.message, "`waving` does not take a target");
    assert_eq!(at(&d), (1, 20));
    assert_eq!(
        d.notes[0].1.map(|s| (s.line, s.col)),
        Some((1, 11)),
        "the note points at the target"
    );
    // An inherited target is fine for an untargeted primitive.
    compile("targeting visitor: A\n\nA:\n    waving\n", &pepper());
    // A sensor is not targeted either.
    let d = one("targeting ball: ball_detection\n", &grasping());
    assert_eq!(
        d.message,
        "sensor `ball_detection` feeds a target; it is not targeted"
    );
    assert_eq!(at(&d), (1, 11));
}

#[test]
fn names_of_the_wrong_kind() {
    let lib = pepper();
    let cases: &[(&str, (usize, usize), &str)] = &[
        (
            "targeting waving: look_at\n",
            (1, 11),
            "`waving` is a primitive, not a target",
        ),
        (
            "targeting d: look_at\n",
            (1, 11),
            "`d` is a feature, not a target",
        ),
        (
            "targeting head: look_at\n",
            (1, 11),
            "`head` is a resource, not a target",
        ),
        (
            "targeting human_detection: look_at\n",
            (1, 11),
            "`human_detection` is a sensor primitive, not a target",
        ),
        (
            "targeting A: look_at\nA:\n    waving\n",
            (1, 11),
            "`A` is a branch, not a target",
        ),
        (
            "visitor\n",
            (1, 1),
            "`visitor` is a target, not a primitive or branch",
        ),
        (
            "d, whenever d > 1\n",
            (1, 1),
            "`d` is a feature, not a primitive or branch",
        ),
        (
            "arm\n",
            (1, 1),
            "`arm` is a resource, not a primitive or branch",
        ),
        (
            "arm_freeze, whenever waving\n",
            (1, 22),
            "`waving` is a primitive, not an evaluation",
        ),
        (
            "arm_freeze, whenever d\n",
            (1, 22),
            "`d` is a numeric feature, not an evaluation",
        ),
        (
            "arm_freeze, whenever stand > 1\n",
            (1, 22),
            "`stand` is a target, not a numeric feature",
        ),
        (
            "arm_freeze, whenever A\nA:\n    waving\n",
            (1, 22),
            "`A` is a branch, not an evaluation",
        ),
    ];
    for (text, pos, msg) in cases {
        let d = one(text, &lib);
        assert_eq!((at(&d), d.message.as_str()), (*pos, *msg), "{text}");
    }
    let d = one("visitor\n", &lib);
    assert_eq!(
        d.help.as_deref(),
        Some("to associate a primitive with `visitor`, write `targeting visitor: PRIMITIVE`")
    );
    let d = one("seen\n", &grasping());
    assert_eq!(
        d.message,
        "`seen` is an evaluation, not a primitive or branch"
    );
    let d = one("head_search, whenever seen > 1\n", &grasping());
    assert_eq!(d.message, "`seen` is an evaluation, not a numeric feature");
}

#[test]
fn branch_cycles() {
    let text = "targeting visitor: A\n\nA:\n    B\nB:\n    looking_at\n    A\n";
    let d = one(text, &pepper());
    assert_eq!(d.message, "branch `A` uses itself: A -> B -> A");
    assert_eq!(at(&d), (7, 5));
    assert_eq!(
        d.help.as_deref(),
        Some("a branch cannot contain itself, directly or through other branches")
    );
    let d = one("A\nA:\n    A\n", &pepper());
    assert_eq!(d.message, "branch `A` uses itself: A -> A");
    assert_eq!(at(&d), (3, 5));
    // Unused cycles are reported too, once each.
    let e = errors("waving\nX:\n    Y\nY:\n    X\nZ:\n    Z\n", &pepper());
    assert_eq!(
        positions(&e),
        [
            (5, 5, "branch `X` uses itself: X -> Y -> X".to_string()),
            (7, 5, "branch `Z` uses itself: Z -> Z".to_string()),
        ]
    );
}

#[test]
fn duplicate_branches() {
    let text = "targeting visitor: A\n\nA:\n    looking_at\nA:\n    turning_toward\n";
    let d = one(text, &pepper());
    assert_eq!(d.message, "branch `A` is defined twice");
    assert_eq!(at(&d), (5, 1));
    assert_eq!(d.notes[0].0, "first defined here");
    assert_eq!(d.notes[0].1.map(|s| (s.line, s.col)), Some((3, 1)));
    // A branch may not take a library name either.
    let d = one("waving\nlook_at:\n    waving\n", &pepper());
    assert_eq!(
        d.message,
        "branch `look_at` has the name of a primitive of the library"
    );
    assert_eq!(at(&d), (2, 1));
}

#[test]
fn empty_interval() {
    let d = one("waving, whenever d in [3, 2]\n", &pepper());
    assert_eq!(
        d.message,
        "empty interval: the lower bound 3.0 is above the upper bound 2.0"
    );
    assert_eq!(at(&d), (1, 23));
    assert_eq!(d.span.end - d.span.start, "[3, 2]".len());
    assert_eq!(d.help.as_deref(), Some("did you mean `[2.0, 3.0]`?"));
    // A single point is not empty.
    compile("waving, whenever d in [2, 2]\n", &pepper());
    // In a priority condition too.
    let d = one("waving, priority of 2 if d in [0.5, -0.5]\n", &pepper());
    assert_eq!(at(&d), (1, 31));
}

#[test]
fn overlapping_statements_on_one_resource() {
    let text = "waving, whenever d in [1, 3]\narm_freeze, whenever d in [2, 4]\n";
    let d = one(text, &pepper());
    assert_eq!(
        d.message,
        "ambiguous: `arm_freeze` and `waving` both drive `arm` with the same priority, and both hold e.g. at d = 2"
    );
    assert_eq!(at(&d), (2, 1));
    assert_eq!(d.notes[0].1.map(|s| (s.line, s.col)), Some((1, 1)));
    assert_eq!(
        d.help.as_deref(),
        Some("make the conditions disjoint or give one statement a higher `priority of`")
    );
    // Touching closed intervals overlap at the shared bound.
    let d = one(
        "waving, whenever d in [1, 2]\narm_freeze, whenever d in [2, 4]\n",
        &pepper(),
    );
    assert!(d.message.ends_with("e.g. at d = 2"), "{}", d.message);
    let d = one(
        "waving, whenever d >= 2\narm_freeze, whenever d <= 2\n",
        &pepper(),
    );
    assert!(d.message.ends_with("e.g. at d = 2"), "{}", d.message);
    // Unconditional statements always overlap.
    let d = one("waving\narm_freeze\n", &pepper());
    assert!(d.message.ends_with("both hold always"), "{}", d.message);
    // Conditions combine: `d > 1 and not d in [2, 3]` meets `d > 2.5` above 3.
    let d = one(
        "waving, whenever d > 1 and not d in [2, 3]\narm_freeze, whenever d > 2.5\n",
        &pepper(),
    );
    assert!(d.message.contains("e.g. at d = "), "{}", d.message);
}

#[test]
fn no_overlap_reported_when_disjoint_or_prioritized() {
    let lib = pepper();
    for text in [
        // Strict bounds do not meet.
        "waving, whenever d > 2\narm_freeze, whenever d < 2\n",
        "waving, whenever d in [1, 2]\narm_freeze, whenever d in [2.01, 4]\n",
        "waving, whenever d in [1, 2] or d > 5\narm_freeze, whenever d in [3, 4]\n",
        "waving, whenever not d > 1\narm_freeze, whenever d > 1\n",
        // Different priorities.
        "waving, whenever d in [1, 3], priority of 2\narm_freeze, whenever d in [2, 4]\n",
        // A negative priority never runs.
        "waving, priority of -1\narm_freeze\n",
        // Conditional priorities are resolved at run time.
        "waving, priority of 1 if d > 1, priority of 1\narm_freeze\n",
        // Different resources.
        "waving\ntargeting visitor: looking_at, whenever d > 0\n",
    ] {
        compile(text, &lib);
    }
    // Overlap that depends on an evaluation is not provable.
    compile("m1, whenever e\nm2, whenever not e\n", &test_lib());
    compile(
        "m1, whenever e and x > 1\nm2, whenever x > 0\n",
        &test_lib(),
    );
    // ...but a definite overlap is reported even next to an evaluation.
    let d = one("m1, whenever e or x > 1\nm2, whenever x > 0\n", &test_lib());
    assert!(d.message.ends_with("e.g. at x = 2"), "{}", d.message);
}

#[test]
fn overlap_through_branches() {
    // Both uses of A drive wheels_rotation and head with priority path [1, 1]
    // while 1 < d < 2: reported at the second use, where the paths part.
    let text = "targeting visitor: A, whenever d > 1\ntargeting stand: A, whenever d < 2\n\nA:\n    turning_toward\n    looking_at\n";
    let e = errors(text, &pepper());
    assert_eq!(e.len(), 2, "{:#?}", positions(&e));
    for d in &e {
        assert_eq!(at(d), (2, 18));
        assert!(d.message.contains("e.g. at d = 1.5"), "{}", d.message);
    }
    assert!(e[0].message.contains("`turn_toward`"));
    assert!(e[1].message.contains("`look_at`"));
    // Priority path [1] (root) against [1, 1] (inside A) ties too.
    let e = errors(
        "targeting visitor: A\ntargeting stand: look_at\n\nA:\n    looking_at\n",
        &pepper(),
    );
    assert_eq!(positions(&e).len(), 1);
    assert_eq!(at(&e[0]), (2, 18));
    // The parent's priority settles it.
    compile(
        "targeting visitor: A, priority of 2\ntargeting stand: look_at\n\nA:\n    looking_at\n",
        &pepper(),
    );
}

#[test]
fn argument_errors() {
    let lib = test_lib();
    let d = one("m1 | sped=2\n", &lib);
    assert_eq!(d.message, "unknown argument `sped` for `m1`");
    assert_eq!(at(&d), (1, 6));
    assert_eq!(d.help.as_deref(), Some("did you mean `speed`?"));
    let d = one("m2 | speed=2\n", &lib);
    assert_eq!(d.help.as_deref(), Some("`m2` takes no arguments"));
    let d = one("m1 | speed=\"fast\"\n", &lib);
    assert_eq!(
        d.message,
        "argument `speed` of `m1` is a number, found a string"
    );
    assert_eq!(at(&d), (1, 12));
    let d = one("targeting t: tn | flag=1\n", &lib);
    assert_eq!(
        d.message,
        "argument `flag` of `tn` is a boolean, found a number"
    );
    let d = one("targeting t: tn | range=[1, \"a\"]\n", &lib);
    assert_eq!(d.message, "a list argument may only hold numbers");
    let d = one("m1 | speed=1; speed=2\n", &lib);
    assert_eq!(d.message, "argument `speed` is given twice");
    assert_eq!(at(&d), (1, 15));
    // A name as a value is a parameter of the enclosing branch.
    let d = one("m1 | speed=speed\n", &lib);
    assert_eq!(d.message, "unknown parameter `speed`");
    let d = one("B\nB | velocity=1 :\n    m1 | speed=velocty\n", &lib);
    assert_eq!(d.message, "unknown parameter `velocty`");
    assert_eq!(at(&d), (3, 16));
    assert_eq!(d.help.as_deref(), Some("did you mean `velocity`?"));
    // Branch arguments are checked against its parameters.
    let d = one(
        "B | speed=true\nB | speed=1 :\n    m1 | speed=speed\n",
        &lib,
    );
    assert_eq!(
        d.message,
        "argument `speed` of `B` is a number, found a boolean"
    );
    // Evaluation arguments.
    let d = one("targeting t: tm, whenever near(treshold=1)\n", &lib);
    assert_eq!(d.message, "unknown argument `treshold` for `near`");
    assert_eq!(d.help.as_deref(), Some("did you mean `threshold`?"));
    // A branch parameter's default is a constant.
    let d = one("B\nB | speed=other :\n    m1\n", &lib);
    assert_eq!(
        d.message,
        "a branch parameter's default must be a number, boolean, string or list of numbers"
    );
}

#[test]
fn sensor_statements() {
    let lib = test_lib();
    compile("s1 | out=u\n", &lib);
    let d = one("s2 | out=t\n", &lib);
    assert_eq!(d.message, "sensor `s2` does not feed target `t`");
    assert_eq!(d.help.as_deref(), Some("it feeds `u`"));
    let d = one("s1 | out=m1\n", &lib);
    assert_eq!(d.message, "`m1` is a primitive, not a target");
    let d = one("s1 | out=1\n", &lib);
    assert_eq!(d.message, "`out` names the target the sensor feeds");
    let d = one("s1 | out=t; out=u\n", &lib);
    assert_eq!(d.message, "argument `out` is given twice");
    assert_eq!(at(&d), (1, 13));
}

#[test]
fn five_errors_all_reported_in_source_order() {
    let text = "\
targeting vistor: look_at
waving, whenever d in [4, 3]
go_toward, whenever d > 1
targeting stand: arm_freez
arm_freeze, whenever dist < 2
";
    let e = errors(text, &pepper());
    assert_eq!(
        positions(&e),
        [
            (1, 11, "unknown target `vistor`".to_string()),
            (
                2,
                23,
                "empty interval: the lower bound 4.0 is above the upper bound 3.0".to_string()
            ),
            (3, 1, "`go_toward` needs a target".to_string()),
            (4, 18, "unknown primitive or branch `arm_freez`".to_string()),
            (5, 22, "unknown feature `dist`".to_string()),
        ]
    );
    // The rendering shows all of them, each with its source line and caret.
    let rendered = playful::compile_str("five.pf", text, &pepper()).unwrap_err();
    assert_eq!(rendered.matches(": error: ").count(), 5);
    assert!(rendered.starts_with("five.pf:1:11: error: unknown target `vistor`\n"));
}

#[test]
fn errors_in_a_statement_with_a_bad_name_are_still_reported() {
    // The unknown primitive does not hide the condition's own error.
    let e = errors(
        "wavin, whenever dd > 1, priority of 2 if d in [2, 1]\n",
        &pepper(),
    );
    assert_eq!(
        positions(&e)
            .into_iter()
            .map(|(l, c, _)| (l, c))
            .collect::<Vec<_>>(),
        [(1, 1), (1, 17), (1, 47)]
    );
    // A targeted primitive without target still has its arguments checked.
    let e = errors("tm | sped=1\n", &test_lib());
    assert_eq!(e.len(), 2, "{:#?}", positions(&e));
}

#[test]
fn no_cascades() {
    let lib = pepper();
    // Listing 3 has one mistake and gets one error.
    assert_eq!(errors(&script("listing3.pf"), &lib).len(), 1);
    // A bad target on a branch use: no "needs a target" from its body.
    let body = "\nA:\n    turning_toward\n    looking_at\n    pointing_at\n";
    assert_eq!(errors(&format!("targeting vistor: A{body}"), &lib).len(), 1);
    assert_eq!(errors(&format!("targeting waving: A{body}"), &lib).len(), 1);
    // A misspelled branch use: its body is not then reported as lacking a target.
    assert_eq!(
        errors(&format!("targeting visitor: Aa{body}"), &lib).len(),
        1
    );
    // A bad condition on a branch use.
    assert_eq!(
        errors(
            &format!("targeting visitor: A, whenever dd > 1{body}"),
            &lib
        )
        .len(),
        1
    );
    // A duplicate definition: one error, its body checked without spurious errors.
    assert_eq!(
        errors(&format!("targeting visitor: A{body}{body}"), &lib).len(),
        1
    );
    // One error inside a branch used three times is reported once.
    let e = errors(
        "targeting visitor: A\ntargeting stand: A, priority of 2\ntargeting intercept: A, priority of 3\n\nA:\n    turn_towrd\n",
        &lib,
    );
    assert_eq!(
        positions(&e),
        [(6, 5, "unknown primitive or branch `turn_towrd`".to_string())]
    );
    // A cycle is reported once and does not also yield other errors.
    let e = errors("targeting visitor: A\nA:\n    looking_at\n    A\n", &lib);
    assert_eq!(e.len(), 1, "{:#?}", positions(&e));
    // Errors in branches nobody uses are still found (and only once).
    let e = errors(
        "waving\nUnused:\n    turn_towrd\n    looking_at, whenever dd > 1\n",
        &lib,
    );
    assert_eq!(
        positions(&e),
        [
            (3, 5, "unknown primitive or branch `turn_towrd`".to_string()),
            (4, 26, "unknown feature `dd`".to_string()),
        ]
    );
    // ...also behind a duplicate definition.
    let e = errors(
        "targeting visitor: A\nA:\n    looking_at\nA:\n    turn_towrd\n",
        &lib,
    );
    assert_eq!(
        positions(&e),
        [
            (4, 1, "branch `A` is defined twice".to_string()),
            (5, 5, "unknown primitive or branch `turn_towrd`".to_string()),
        ]
    );
}

#[test]
fn deep_and_large_branch_structures_are_errors_not_crashes() {
    let lib = pepper();
    // A chain of 2000 branches, each using the next.
    let mut text = String::from("targeting visitor: B0\n");
    for i in 0..2000 {
        text.push_str(&format!("B{i}:\n    B{}\n", i + 1));
    }
    text.push_str("B2000:\n    looking_at\n");
    let e = errors(&text, &lib);
    assert_eq!(e.len(), 1, "{:#?}", positions(&e));
    assert_eq!(
        e[0].message,
        format!(
            "branches are nested more than {} deep here",
            playful::MAX_BRANCH_DEPTH
        )
    );
    // 40 levels are fine.
    let mut text = String::from("targeting visitor: B0\n");
    for i in 0..40 {
        text.push_str(&format!("B{i}:\n    B{}\n", i + 1));
    }
    text.push_str("B40:\n    looking_at\n");
    let p = compile(&text, &lib);
    assert_eq!(p.nodes.len(), 42);
    assert_eq!(p.nodes[41].depth, 41);
    // Reuse doubling at each level: 2^20 leaves would be too many.
    let mut text = String::from("targeting visitor: B0\n");
    for i in 0..20 {
        text.push_str(&format!(
            "B{i}:\n    B{0}, priority of 1\n    B{0}, priority of 2\n",
            i + 1
        ));
    }
    text.push_str("B20:\n    waving\n");
    let e = errors(&text, &lib);
    assert_eq!(e.len(), 1, "{:#?}", positions(&e));
    assert!(e[0]
        .message
        .starts_with("the expanded behavior tree has more than"));
}

#[test]
fn expanded_tree_of_listing2() {
    let p = compile(&script("listing2.pf"), &pepper());
    let rows: Vec<String> = (0..p.nodes.len())
        .map(|i| format!("{}{}", "  ".repeat(p.nodes[i].depth), p.describe(i)))
        .collect();
    assert_eq!(
        rows,
        [
            "go_stop",
            "go_toward stand",
            "A",
            "  turn_toward visitor",
            "  look_at visitor",
            "go_toward intercept",
            "arm_freeze",
            "waving",
            "B",
            "  A",
            "    turn_toward stand",
            "    look_at stand",
            "  point_toward stand",
        ]
    );
    // Subtree ends.
    assert_eq!(p.nodes[2].end, 5);
    assert_eq!(p.nodes[8].end, 13);
    assert_eq!(p.nodes[9].end, 12);
}

#[test]
fn ambiguities_are_reported_alongside_other_errors() {
    let e = errors("waving\narm_freeze, whenever d > 1\nfly\n", &pepper());
    assert_eq!(
        positions(&e)
            .into_iter()
            .map(|(l, c, m)| (l, c, m.split(':').next().unwrap().to_string()))
            .collect::<Vec<_>>(),
        [
            (2, 1, "ambiguous".to_string()),
            (3, 1, "unknown primitive or branch `fly`".to_string()),
        ]
    );
    // A branch that takes a library name is rejected; the statements naming
    // it resolve to the primitive, and do not then yield ambiguities.
    let e = errors("waving\narm_freeze\narm_freeze:\n    waving\n", &pepper());
    assert_eq!(e.len(), 1, "{:#?}", positions(&e));
    assert!(e[0].message.starts_with("branch `arm_freeze` has the name"));
}

#[test]
fn ambiguities_are_capped() {
    let mut lib = String::from("resource r\n");
    let mut text = String::new();
    for i in 0..20 {
        lib.push_str(&format!("motor m{i} on r\n"));
        text.push_str(&format!("m{i}\n"));
    }
    let lib = Library::parse(&lib).unwrap();
    // 190 ambiguous pairs; the first 50 are reported.
    let e = errors(&text, &lib);
    assert_eq!(e.len(), playful::MAX_AMBIGUITIES);
    assert!(e.iter().all(|d| d.message.starts_with("ambiguous")));
}

#[test]
fn the_overlap_search_is_bounded_on_huge_trees() {
    // 2048 instances of `waving`, all with tied priorities and pairwise
    // disjoint conditions: 2 million pairs to compare.
    let mut text = String::from("B0\n");
    for i in 0..11 {
        text.push_str(&format!(
            "B{i}:\n    B{0}, whenever d > {i}\n    B{0}, whenever d < -{i}\n",
            i + 1
        ));
    }
    text.push_str("B11:\n    waving\n");
    let start = std::time::Instant::now();
    let p = compile(&text, &pepper());
    assert_eq!(p.nodes.len(), 1 + 4094 + 2048);
    assert!(start.elapsed().as_secs() < 20, "{:?}", start.elapsed());
}
