//! End-to-end tests of the motion-capture commands, run as a user would:
//! `codegen markers`, `codegen convert`, `codegen learn --markers`, on real
//! c3d.org recordings (copied into `lrpd-core/tests/fixtures/c3d/samples`)
//! and on files written here with subject-prefixed names.

mod common;

use std::path::{Path, PathBuf};

use common::{assert_status, root, run, s, stderr, stdout, tmp};

use c3dio::prelude::*;

fn sample(name: &str) -> PathBuf {
    root()
        .join("lrpd-core/tests/fixtures/c3d/samples")
        .join(name)
}

fn walk() -> PathBuf {
    sample("sample_30_admarche2.c3d")
}

fn walk_map() -> PathBuf {
    root().join("docs/marker-maps/admarche2.json")
}

#[test]
fn markers_lists_what_a_recording_holds() {
    let o = run(&["markers", s(&walk())]);
    assert_status(&o, 0);
    let out = stdout(&o);
    for wanted in [
        "17 markers, 159 frames at 50 Hz",
        "units mm",
        "processor Intel",
        "analog: 8 channels",
        "17 without a subject prefix",
    ] {
        assert!(out.contains(wanted), "{wanted}:\n{out}");
    }
    // PD is missing in 6 of 159 frames.
    assert!(
        out.lines()
            .any(|l| l.trim_start().starts_with("PD") && l.ends_with("3.8%")),
        "{out}"
    );
}

#[test]
fn markers_json_has_subjects_rates_units_and_dropouts() {
    let o = run(&["markers", s(&walk()), "--json"]);
    assert_status(&o, 0);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(v["frames"], 159);
    assert_eq!(v["rate"], 50.0);
    assert_eq!(v["units"], "mm");
    assert_eq!(v["metres_per_unit"], 0.001);
    assert_eq!(v["processor"], "Intel");
    assert_eq!(v["analog"]["channels"].as_array().map(Vec::len), Some(8));
    let markers = v["markers"].as_array().expect("markers");
    assert_eq!(markers.len(), 17);
    let pd = &markers[0];
    assert_eq!(
        (pd["name"].as_str(), pd["subject"].as_str()),
        (Some("PD"), None)
    );
    let missing = pd["missing"].as_f64().unwrap_or(-1.0);
    assert!((missing - 6.0 / 159.0).abs() < 1e-12, "{missing}");
}

#[test]
fn markers_reads_dec_and_sgi_files_and_warns_about_analog_data() {
    let o = run(&["markers", s(&sample("sample_10_TYPE-4.C3D"))]);
    assert_status(&o, 0);
    assert!(stdout(&o).contains("processor DEC"), "{}", stdout(&o));
    let o = run(&["markers", s(&sample("sample_01_Eb015si.c3d"))]);
    assert_status(&o, 0);
    assert!(stdout(&o).contains("processor SGI/MIPS"), "{}", stdout(&o));
    let o = run(&["markers", s(&sample("sample_15_FP1.C3D")), "--json"]);
    assert_status(&o, 0);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(
        (v["units"].as_str(), v["metres_per_unit"].as_f64()),
        (Some("mete"), Some(1.0))
    );
    // Analog data that cannot be read does not block the points.
    let o = run(&["markers", s(&sample("sample_28_standing.C3D"))]);
    assert_status(&o, 0);
    assert!(
        stdout(&o).contains("38 markers, 200 frames"),
        "{}",
        stdout(&o)
    );
    let err = stderr(&o);
    assert!(
        err.contains("warning: analog data ignored: parameter ANALOG:UNITS is missing"),
        "{err}"
    );
}

#[test]
fn unreadable_recordings_get_one_plain_message() {
    let dir = tmp();
    // The walk with its parameter section cut short.
    let mut bytes = std::fs::read(walk()).expect("sample");
    bytes.truncate(700);
    let cut = dir.path().join("cut.c3d");
    std::fs::write(&cut, &bytes).expect("write");
    let o = run(&["markers", s(&cut)]);
    assert_status(&o, 1);
    let err = stderr(&o);
    assert!(
        err.starts_with(&format!("error: {}: invalid C3D: ", cut.display())),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!err.contains('{'), "{err}");
    // Not a recording at all.
    let o = run(&["markers", s(&walk_map())]);
    assert_status(&o, 1);
    assert!(
        stderr(&o).contains("not a .c3d recording"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn convert_writes_what_the_learner_sees_and_learn_agrees() {
    let dir = tmp();
    let csv = dir.path().join("walk.csv");
    let o = run(&[
        "convert",
        s(&walk()),
        "--markers",
        s(&walk_map()),
        "-o",
        s(&csv),
    ]);
    assert_status(&o, 0);
    assert!(stdout(&o).contains("159 frames"), "{}", stdout(&o));
    let text = std::fs::read_to_string(&csv).expect("written");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    assert_eq!(
        lines.next(),
        Some("t,body_x,body_y,body_yaw,head_yaw,hand_x,hand_y,hand_z,visitor_x,visitor_y,stand_x,stand_y")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 159);
    for (f, row) in rows.iter().enumerate() {
        // Time from the point rate, the fixed stand in metres.
        let t: f64 = row[0].parse().expect("t");
        assert!((t - f as f64 / 50.0).abs() < 1e-12);
        assert_eq!((row[10], row[11]), ("2.5", "1.5"));
    }
    // Metres: the walk goes from x = -2.1 m to 2.0 m.
    let x0: f64 = rows[0][1].parse().expect("x");
    assert!((-2.2..-2.0).contains(&x0), "{x0}");
    // Dropouts are left empty (BD is missing in one frame).
    assert!(rows.iter().any(|r| r[1].is_empty()), "no empty cell");
    // JSON: null where a marker is missing.
    let json = dir.path().join("walk.json");
    let o = run(&[
        "convert",
        s(&walk()),
        "--markers",
        s(&walk_map()),
        "-o",
        s(&json),
    ]);
    assert_status(&o, 0);
    assert!(std::fs::read_to_string(&json)
        .expect("written")
        .contains("null"));

    // Learning from the recording and from its conversion gives one script,
    // and that script checks.
    let from_c3d = dir.path().join("c3d.pf");
    let report = dir.path().join("report.json");
    let o = run(&[
        "learn",
        s(&walk()),
        "--markers",
        s(&walk_map()),
        "-o",
        s(&from_c3d),
        "--report",
        s(&report),
    ]);
    assert_status(&o, 0);
    let from_csv = dir.path().join("csv.pf");
    let o = run(&["learn", s(&csv), "-o", s(&from_csv)]);
    assert_status(&o, 0);
    let script = std::fs::read_to_string(&from_c3d).expect("script");
    assert_eq!(script, std::fs::read_to_string(&from_csv).expect("script"));
    let o = run(&["check", s(&from_c3d)]);
    assert_status(&o, 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).expect("report")).expect("JSON");
    assert!(r["warnings"].is_array());
}

#[test]
fn convert_refuses_bad_maps_and_never_overwrites_an_input() {
    let dir = tmp();
    let out = dir.path().join("out.csv");
    let map = dir.path().join("map.json");
    std::fs::write(&map, "{\n  \"body\": [\"BD\"],\n  \"hand\": 7\n}\n").expect("write");
    let o = run(&["convert", s(&walk()), "--markers", s(&map), "-o", s(&out)]);
    assert_status(&o, 1);
    let err = stderr(&o);
    assert!(err.contains(&format!("{}:3:", map.display())), "{err}");
    assert!(err.contains("invalid marker map"), "{err}");
    assert!(!out.exists());
    // A marker the file does not have: listed with a suggestion.
    std::fs::write(&map, r#"{"body": ["BDX"]}"#).expect("write");
    let o = run(&["convert", s(&walk()), "--markers", s(&map), "-o", s(&out)]);
    assert_status(&o, 1);
    assert!(
        stderr(&o).contains("marker 'BDX' (body) not found"),
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).contains("did you mean 'BD'?"), "{}", stderr(&o));
    // The output is the map: refused, the map is untouched.
    std::fs::write(&map, r#"{"body": ["BD"]}"#).expect("write");
    let copy = dir.path().join("map.csv");
    std::fs::copy(&map, &copy).expect("copy");
    let o = run(&["convert", s(&walk()), "--markers", s(&copy), "-o", s(&copy)]);
    assert_status(&o, 1);
    assert_eq!(
        std::fs::read_to_string(&copy).ok().as_deref(),
        Some(r#"{"body": ["BD"]}"#)
    );
    // A write error is status 1.
    if Path::new("/dev/full").exists() {
        let o = run(&[
            "convert",
            s(&walk()),
            "--markers",
            s(&walk_map()),
            "-o",
            "/dev/full",
        ]);
        assert_status(&o, 1);
    }
}

/// Writes a C3D file of two subjects, `Demo:` and `Visitor:`, both with
/// head markers, plus a `STAND` marker: the demonstrator walks along x.
fn two_subjects(path: &Path) {
    let labels = [
        "Demo:LASI",
        "Demo:RASI",
        "Demo:LPSI",
        "Demo:RPSI",
        "Demo:LFHD",
        "Demo:RFHD",
        "Demo:LFIN",
        "Visitor:LFHD",
        "Visitor:RFHD",
        "STAND",
    ];
    let frames = 200u16;
    let names: Vec<String> = labels.iter().map(|l| l.to_string()).collect();
    let mut c3d = lrpd_core::demo::empty_c3d(&names, 50.0, frames);
    for f in 0..frames {
        let t = f32::from(f) / 50.0;
        let x = 500.0 * t;
        let v = 6000.0 - 800.0 * t;
        let at = |x: f32, y: f32, z: f32| {
            let mut p = MarkerPoint::new(x, y, z);
            p.residual = 1.0;
            p
        };
        c3d.points.push_row(vec![
            at(x + 100.0, 2100.0, 1000.0),
            at(x + 100.0, 1900.0, 1000.0),
            at(x - 100.0, 2100.0, 1000.0),
            at(x - 100.0, 1900.0, 1000.0),
            at(x + 50.0, 2080.0, 1700.0),
            at(x + 50.0, 1920.0, 1700.0),
            at(x + 200.0, 2250.0, 1000.0 + 100.0 * t),
            at(v, 1080.0, 1700.0),
            at(v, 920.0, 1700.0),
            at(0.0, 3000.0, 1100.0),
        ]);
    }
    c3d.write_path(path.to_path_buf())
        .expect("c3dio writes the file");
}

#[test]
fn subject_prefixes_are_stripped_and_ambiguity_is_an_error() {
    let dir = tmp();
    let rec = dir.path().join("two.c3d");
    two_subjects(&rec);
    let o = run(&["markers", s(&rec)]);
    assert_status(&o, 0);
    assert!(
        stdout(&o).contains("subjects: Demo (7), Visitor (2), 1 without a subject prefix"),
        "{}",
        stdout(&o)
    );
    // The built-in Plug-in Gait names find `Demo:LASI`..., but `LFHD` is
    // both `Demo:LFHD` and `Visitor:LFHD`.
    let map = dir.path().join("map.json");
    std::fs::write(&map, r#"{"visitor": ["Visitor:LFHD", "Visitor:RFHD"]}"#).expect("write");
    let out = dir.path().join("demo.csv");
    let o = run(&["convert", s(&rec), "--markers", s(&map), "-o", s(&out)]);
    assert_status(&o, 1);
    let err = stderr(&o);
    assert!(
        err.contains("marker 'LFHD' (head yaw) is ambiguous"),
        "{err}"
    );
    assert!(
        err.contains("'Demo:LFHD'") && err.contains("'Visitor:LFHD'"),
        "{err}"
    );
    // Written in full, the map works.
    std::fs::write(
        &map,
        r#"{"head_yaw": {"left": "Demo:LFHD", "right": "Demo:RFHD"},
            "visitor": ["Visitor:LFHD", "Visitor:RFHD"]}"#,
    )
    .expect("write");
    let o = run(&["convert", s(&rec), "--markers", s(&map), "-o", s(&out)]);
    assert_status(&o, 0);
    let text = std::fs::read_to_string(&out).expect("written");
    let first = text.lines().find(|l| l.starts_with('0')).expect("a frame");
    let v: Vec<f64> = first
        .split(',')
        .map(|c| c.parse().expect("number"))
        .collect();
    // Body at (0, 2) m facing +x; the visitor at (6, 1) m; stand (0, 3) m.
    assert!(
        v[1].abs() < 1e-9 && (v[2] - 2.0).abs() < 1e-9 && v[3].abs() < 1e-9,
        "{first}"
    );
    assert!(
        (v[8] - 6.0).abs() < 1e-9 && (v[9] - 1.0).abs() < 1e-9,
        "{first}"
    );
    assert!(v[10].abs() < 1e-9 && (v[11] - 3.0).abs() < 1e-9, "{first}");
    let script = dir.path().join("s.pf");
    let o = run(&["learn", s(&rec), "--markers", s(&map), "-o", s(&script)]);
    assert_status(&o, 0);
}

#[test]
fn demonstrate_writes_c3d_recordings_that_learn_like_the_csv() {
    let dir = tmp();
    let script = root().join("examples/scripts/demonstrator2.pf");
    let demo = |out: &Path, map: Option<&Path>| {
        let mut args = vec![
            "demonstrate",
            s(&script),
            "--visitor",
            "approach",
            "--seed",
            "3",
            "-o",
            s(out),
        ];
        if let Some(m) = map {
            args.extend(["--markers", s(m)]);
        }
        run(&args)
    };
    let csv = dir.path().join("d.csv");
    assert_status(&demo(&csv, None), 0);
    let vicon = root().join("docs/marker-maps/vicon-plug-in-gait.json");
    let c3d = dir.path().join("d.c3d");
    assert_status(&demo(&c3d, Some(&vicon)), 0);
    let o = run(&["markers", s(&c3d)]);
    assert_status(&o, 0);
    assert!(
        stdout(&o).contains("Demonstrator (7), Stand (3), Visitor (4)"),
        "{}",
        stdout(&o)
    );
    let learn = |input: &Path, map: Option<&Path>, out: &Path| {
        let mut args = vec!["learn", s(input), "-o", s(out)];
        if let Some(m) = map {
            args.extend(["--markers", s(m)]);
        }
        let o = run(&args);
        assert_status(&o, 0);
        std::fs::read_to_string(out).expect("script")
    };
    let from_csv = learn(&csv, None, &dir.path().join("a.pf"));
    let from_c3d = learn(&c3d, Some(&vicon), &dir.path().join("b.pf"));
    assert_eq!(from_csv, from_c3d);
    // --markers only applies to a .c3d output; a fixed stand elsewhere
    // than the demonstration's is refused.
    let o = demo(&dir.path().join("e.csv"), Some(&vicon));
    assert_status(&o, 2);
    let map = dir.path().join("fixed.json");
    std::fs::write(&map, r#"{"stand": {"fixed": [0, 0]}}"#).expect("write");
    let o = demo(&dir.path().join("f.c3d"), Some(&map));
    assert_status(&o, 1);
    assert!(stderr(&o).contains("fixed stand"), "{}", stderr(&o));
    assert!(!dir.path().join("f.c3d").exists());
}
