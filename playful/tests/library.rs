//! Library declaration files: the Pepper library of the paper, the grasping
//! library of Listing 1, and the reader's errors.

mod common;

use common::grasping;
use playful::library::{Literal, NameKind};
use playful::Library;

#[test]
fn pepper_matches_the_paper_table() {
    let lib = Library::pepper();
    assert_eq!(lib.name, "pepper");
    let res: Vec<&str> = lib.resources.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(
        res,
        ["wheels_rotation", "wheels_translation", "head", "arm"]
    );
    // Table "Motor Primitive descriptions": primitive -> resource.
    let table = [
        ("turn_toward", "wheels_rotation", true),
        ("turn_stop", "wheels_rotation", false),
        ("go_toward", "wheels_translation", true),
        ("go_stop", "wheels_translation", false),
        ("look_at", "head", true),
        ("point_toward", "arm", true),
        ("waving", "arm", false),
        ("arm_freeze", "arm", false),
    ];
    assert_eq!(lib.motors.len(), table.len());
    for (name, resource, targeted) in table {
        let m = &lib.motors[lib.motor(name).unwrap()];
        assert_eq!(lib.resources[m.resource].name, resource, "{name}");
        assert_eq!(m.targeted, targeted, "{name}");
    }
    assert_eq!(lib.target_names(), ["visitor", "stand", "intercept"]);
    assert_eq!(lib.feature("d"), Some(0));
    // The names Listings 2 and 3 use.
    for (alias, canonical) in [
        ("turning_toward", "turn_toward"),
        ("looking_at", "look_at"),
        ("pointing_at", "point_toward"),
        ("wheels_translation_freeze", "go_stop"),
    ] {
        assert_eq!(lib.motor(alias), lib.motor(canonical), "{alias}");
    }
    // 4 targeted primitives x 3 targets + 4 untargeted = 16 associations.
    let n: usize = lib
        .motors
        .iter()
        .map(|m| if m.targeted { lib.targets.len() } else { 1 })
        .sum();
    assert_eq!(n, 16);
    assert_eq!(lib.motors_on(lib.resource("arm").unwrap()).count(), 3);
}

#[test]
fn grasping_library() {
    let lib = grasping();
    assert_eq!(lib.lookup("ball"), Some(NameKind::Target(0)));
    assert!(matches!(
        lib.lookup("ball_detection"),
        Some(NameKind::Sensor(_))
    ));
    assert!(matches!(lib.lookup("seen"), Some(NameKind::Evaluation(_))));
    let close = &lib.evaluations[1];
    assert_eq!(close.name, "close");
    assert!(close.targeted);
    assert_eq!(close.params[0].default, Literal::Number(0.5));
    let grasp = &lib.motors[lib.motor("grasp").unwrap()];
    assert_eq!(grasp.params[0].name, "speed");
}

#[test]
fn declarations_of_every_kind() {
    let lib = Library::parse(
        "robot r\nresource a, b \"doc\"\ntarget t\nfeature f, g\nsensor s feeds t | rate=10\nmotor m on b targeted \"doc\" | speed=1; name=\"x\"; on=true; r=[1, 2]\nevaluation e | k=1\nalias mm = m\nalias mmm = mm\n",
    )
    .unwrap();
    assert_eq!(lib.resources.len(), 2);
    assert_eq!(lib.resources[1].doc.as_deref(), Some("doc"));
    assert_eq!(lib.features.len(), 2);
    assert_eq!(lib.motors[0].resource, 1);
    let types: Vec<&str> = lib.motors[0]
        .params
        .iter()
        .map(|p| p.default.type_name())
        .collect();
    assert_eq!(types, ["number", "string", "boolean", "list of numbers"]);
    assert_eq!(lib.motor("mmm"), Some(0));
    assert_eq!(lib.sensors[0].params[0].default, Literal::Number(10.0));
}

#[test]
fn reader_errors_in_source_order() {
    let text = "\
resourse legs
resource head, arm
motor look on hed targeted
target t
sensor s feeds q
alias x = lok
alias y = t
motor arm on arm
evaluation e | k=[1, \"a\"]
motor w on arm | k=1; k=2
";
    let e = Library::parse(text).unwrap_err();
    let got: Vec<(usize, usize, &str)> = e
        .iter()
        .map(|d| (d.span.line, d.span.col, d.message.as_str()))
        .collect();
    assert_eq!(
        got,
        [
            (1, 1, "unknown declaration `resourse`"),
            (3, 15, "unknown resource `hed`"),
            (5, 16, "unknown target `q`"),
            (6, 11, "unknown primitive `lok`"),
            (7, 11, "an alias must name a primitive, but `t` is a target"),
            (8, 7, "`arm` is declared twice"),
            (
                9,
                18,
                "a parameter default must be a number, boolean, string or list of numbers"
            ),
            (10, 23, "parameter `k` is declared twice"),
        ]
    );
    assert_eq!(e[0].help.as_deref(), Some("did you mean `resource`?"));
    assert_eq!(e[1].help.as_deref(), Some("did you mean `head`?"));
    assert_eq!(e[5].notes[0].1.map(|s| (s.line, s.col)), Some((2, 16)));
}

#[test]
fn library_files_render_errors() {
    let src = playful::Source::new("robot.pfl", "motor m on nowhere\n");
    let r = Library::parse_source(&src).unwrap_err();
    assert!(
        r.starts_with("robot.pfl:1:12: error: unknown resource `nowhere`\n"),
        "{r}"
    );
}
