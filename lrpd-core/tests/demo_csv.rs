//! CSV demonstration files: round trip, error messages (with row and column),
//! gap interpolation, loading by path.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use lrpd_core::demo::{
    load, read_csv, save_csv, DemoError, Demonstration, Frame, LoadOptions, COLUMNS,
};
use nalgebra::{Point2, Point3};
use proptest::prelude::*;

mod common;

const HEADER: &str =
    "t,body_x,body_y,body_yaw,head_yaw,hand_x,hand_y,hand_z,visitor_x,visitor_y,stand_x,stand_y";

/// A data row at time `t` with every value `v`.
fn row(t: f64, v: f64) -> String {
    let mut cells = vec![format!("{t}")];
    cells.extend((1..COLUMNS.len()).map(|_| format!("{v}")));
    cells.join(",")
}

/// Version line + header + rows (rows start at line 3).
fn file(rows: &[String]) -> String {
    let mut s = format!("# lrpd-demonstration v1\n{HEADER}\n");
    for r in rows {
        s.push_str(r);
        s.push('\n');
    }
    s
}

/// Replaces cell `column` of a row.
fn set(row: &str, column: &str, value: &str) -> String {
    let c = COLUMNS.iter().position(|&x| x == column).unwrap_or(0);
    let mut cells: Vec<String> = row.split(',').map(str::to_string).collect();
    if let Some(cell) = cells.get_mut(c) {
        *cell = value.to_string();
    }
    cells.join(",")
}

fn err(text: &str, options: &LoadOptions) -> String {
    match read_csv(text.as_bytes(), options) {
        Ok(d) => panic!("expected an error, got {} frames", d.frames.len()),
        Err(e) => e.with_path(Path::new("demo.csv")).to_string(),
    }
}

fn ok(text: &str, options: &LoadOptions) -> Demonstration {
    match read_csv(text.as_bytes(), options) {
        Ok(d) => d,
        Err(e) => panic!("unexpected error: {e}"),
    }
}

fn rows(n: usize) -> Vec<String> {
    (0..n).map(|i| row(i as f64 * 0.1, 1.0)).collect()
}

#[test]
fn reads_a_minimal_file_with_columns_in_any_order_and_extra_columns() {
    let text = "note,stand_y,stand_x,visitor_y,visitor_x,hand_z,hand_y,hand_x,head_yaw,body_yaw,body_y,body_x,t\n\
                a,12,11,10,9,8,7,6,0.5,0.25,2,1,0\n\
                b,12,11,10,9,8,7,6,0.5,0.25,2,1,0.5\n";
    let d = ok(text, &LoadOptions::default());
    assert_eq!(d.version, 1);
    assert_eq!(d.frames.len(), 2);
    let f = d.frames[1];
    assert_eq!(f.t, 0.5);
    assert_eq!(f.body, Point2::new(1.0, 2.0));
    assert_eq!((f.body_yaw, f.head_yaw), (0.25, 0.5));
    assert_eq!(f.hand, Point3::new(6.0, 7.0, 8.0));
    assert_eq!(f.visitor, Point2::new(9.0, 10.0));
    assert_eq!(f.stand, Point2::new(11.0, 12.0));
}

#[test]
fn not_a_number_names_line_and_column() {
    let mut r = rows(4);
    r[1] = set(&r[1], "hand_z", "abc");
    assert_eq!(
        err(&file(&r), &LoadOptions::default()),
        "demo.csv:4: column 'hand_z': value 'abc' is not a number"
    );
}

#[test]
fn line_numbers_count_comment_and_blank_lines() {
    let r = rows(3);
    let text = format!(
        "# lrpd-demonstration v1\n# a comment\n\n{HEADER}\n{}\n\n# another\n{}\n{}\n",
        r[0],
        r[1],
        set(&r[2], "body_x", "x")
    );
    assert_eq!(
        err(&text, &LoadOptions::default()),
        "demo.csv:9: column 'body_x': value 'x' is not a number"
    );
}

#[test]
fn nan_and_infinity_are_errors_not_dropouts() {
    let mut r = rows(4);
    r[2] = set(&r[2], "head_yaw", "NaN");
    assert_eq!(
        err(&file(&r), &LoadOptions::default()),
        "demo.csv:5: column 'head_yaw': value 'NaN' is not finite (NaN and infinities are \
         not allowed; leave the cell empty to mark a dropout)"
    );
    let mut r = rows(4);
    r[0] = set(&r[0], "stand_x", "-inf");
    let message = err(&file(&r), &LoadOptions::default());
    assert!(
        message.starts_with("demo.csv:3: column 'stand_x': value '-inf' is not finite"),
        "{message}"
    );
}

#[test]
fn missing_columns_are_listed() {
    let header = "t,body_x,body_y,body_yaw,head_yaw,hand_x,hand_y,visitor_x,visitor_y,stand_x";
    let text = format!("{header}\n0,1,2,3,0,0,0,0,0,0\n");
    assert_eq!(
        err(&text, &LoadOptions::default()),
        "demo.csv:1: header is missing required columns: hand_z, stand_y"
    );
}

#[test]
fn duplicate_columns_are_rejected() {
    let text = format!("{HEADER},t\n");
    assert_eq!(
        err(&text, &LoadOptions::default()),
        "demo.csv:1: header names column 't' twice"
    );
}

#[test]
fn empty_inputs_are_rejected() {
    assert_eq!(
        err("", &LoadOptions::default()),
        "demo.csv: no frames: the input holds no data rows"
    );
    assert_eq!(
        err("# lrpd-demonstration v1\n", &LoadOptions::default()),
        "demo.csv: no frames: the input holds no data rows"
    );
    assert_eq!(
        err(&file(&[]), &LoadOptions::default()),
        "demo.csv: no frames: the input holds no data rows"
    );
}

#[test]
fn a_single_frame_is_rejected() {
    assert_eq!(
        err(&file(&rows(1)), &LoadOptions::default()),
        "demo.csv: only 1 frame; a demonstration needs at least 2 frames"
    );
}

#[test]
fn time_must_strictly_increase() {
    let mut r = rows(5);
    r[3] = set(&r[3], "t", "0.1");
    assert_eq!(
        err(&file(&r), &LoadOptions::default()),
        "demo.csv:6: column 't': time 0.1 goes backwards (it is before 0.2 at line 5)"
    );
    let mut r = rows(5);
    r[3] = set(&r[3], "t", "0.2");
    assert_eq!(
        err(&file(&r), &LoadOptions::default()),
        "demo.csv:6: column 't': time 0.2 repeats the time of line 5"
    );
}

#[test]
fn time_cannot_be_a_dropout() {
    let mut r = rows(3);
    r[1] = set(&r[1], "t", "");
    assert_eq!(
        err(&file(&r), &LoadOptions::default()),
        "demo.csv:4: column 't': time is missing (column 't' cannot have dropouts)"
    );
}

#[test]
fn a_gap_longer_than_the_maximum_names_its_rows() {
    let mut r = rows(8);
    for x in r.iter_mut().take(5).skip(2) {
        *x = set(x, "hand_x", "");
    }
    let options = LoadOptions {
        max_gap: 2,
        ..LoadOptions::default()
    };
    assert_eq!(
        err(&file(&r), &options),
        "demo.csv:5: column 'hand_x': 3 consecutive missing values (lines 5 to 7) exceed the \
         maximum gap of 2 frames"
    );
    // The same gap is fine with the default maximum of 10.
    assert_eq!(ok(&file(&r), &LoadOptions::default()).frames.len(), 8);
}

#[test]
fn the_default_maximum_gap_is_ten_frames() {
    let gap = |n: usize| {
        let mut r = rows(n + 2);
        for x in r.iter_mut().skip(1).take(n) {
            *x = set(x, "visitor_x", "");
        }
        read_csv(file(&r).as_bytes(), &LoadOptions::default())
    };
    assert!(gap(10).is_ok());
    match gap(11) {
        Err(DemoError::GapTooLong {
            length, max_gap, ..
        }) => assert_eq!((length, max_gap), (11, 10)),
        other => panic!("expected GapTooLong, got {other:?}"),
    }
}

#[test]
fn a_column_with_no_value_is_rejected() {
    let r: Vec<String> = rows(3).iter().map(|x| set(x, "stand_y", "")).collect();
    assert_eq!(
        err(&file(&r), &LoadOptions::default()),
        "demo.csv: column 'stand_y': every value is missing (3 frames)"
    );
}

#[test]
fn unsupported_versions_are_rejected() {
    let text = file(&rows(3)).replacen("v1", "v2", 1);
    assert_eq!(
        err(&text, &LoadOptions::default()),
        "demo.csv:1: unsupported schema version 'v2' (this build reads version 1)"
    );
    let text = file(&rows(3)).replacen("v1", "version one", 1);
    assert_eq!(
        err(&text, &LoadOptions::default()),
        "demo.csv:1: unsupported schema version 'version one' (this build reads version 1)"
    );
}

#[test]
fn a_missing_version_line_means_version_one() {
    let text = format!("{HEADER}\n{}\n{}\n", row(0.0, 1.0), row(1.0, 2.0));
    let d = ok(&text, &LoadOptions::default());
    assert_eq!((d.version, d.frames.len()), (1, 2));
}

#[test]
fn ragged_rows_are_rejected() {
    let mut r = rows(3);
    r[1].push_str(",99");
    assert_eq!(
        err(&file(&r), &LoadOptions::default()),
        "demo.csv:4: invalid CSV: row has 13 fields but the header has 12: field 13 (`99`) has no header column"
    );
    let mut r = rows(3);
    let cut = r[2].rfind(',').unwrap_or(0);
    r[2].truncate(cut);
    assert_eq!(
        err(&file(&r), &LoadOptions::default()),
        "demo.csv:5: column 'stand_y': invalid CSV: row has 11 fields but the header has 12: no value from here on"
    );
}

#[test]
fn interior_gaps_are_interpolated_linearly_in_time() {
    // hand_x: 1, _, _, 4 at t = 0, 1, 2, 3 -> 2, 3.
    let mut r: Vec<String> = (0..4).map(|i| row(i as f64, 0.0)).collect();
    for (i, v) in ["1", "", "", "4"].iter().enumerate() {
        r[i] = set(&r[i], "hand_x", v);
    }
    // body_y: non-uniform time: t = 0, 1, 2, 3 but gap between 0 and 3.
    for (i, v) in ["10", "", "", "40"].iter().enumerate() {
        r[i] = set(&r[i], "body_y", v);
    }
    let d = ok(&file(&r), &LoadOptions::default());
    let hand_x: Vec<f64> = d.frames.iter().map(|f| f.hand.x).collect();
    assert_eq!(hand_x, vec![1.0, 2.0, 3.0, 4.0]);
    let body_y: Vec<f64> = d.frames.iter().map(|f| f.body.y).collect();
    assert_eq!(body_y, vec![10.0, 20.0, 30.0, 40.0]);
}

#[test]
fn interpolation_follows_time_not_row_count() {
    let times = [0.0, 1.0, 4.0];
    let values = ["0", "", "8"];
    let r: Vec<String> = times
        .iter()
        .zip(values)
        .map(|(&t, v)| set(&row(t, 0.0), "visitor_y", v))
        .collect();
    let d = ok(&file(&r), &LoadOptions::default());
    assert_eq!(d.frames[1].visitor.y, 2.0);
}

#[test]
fn edge_gaps_take_the_nearest_valid_value() {
    let mut r: Vec<String> = (0..6).map(|i| row(i as f64, 0.0)).collect();
    for (i, v) in ["", "", "5", "6", "", ""].iter().enumerate() {
        r[i] = set(&r[i], "stand_x", v);
    }
    let d = ok(&file(&r), &LoadOptions::default());
    let xs: Vec<f64> = d.frames.iter().map(|f| f.stand.x).collect();
    assert_eq!(xs, vec![5.0, 5.0, 5.0, 6.0, 6.0, 6.0]);
}

#[test]
fn yaw_gaps_interpolate_along_the_shortest_arc() {
    // 170° -> _ -> -170°: the short way passes through 180°, not 0°.
    let a = 170f64.to_radians();
    let mut r: Vec<String> = (0..3).map(|i| row(i as f64, 0.0)).collect();
    let cells = [format!("{a}"), String::new(), format!("{}", -a)];
    for (i, v) in cells.iter().enumerate() {
        r[i] = set(&r[i], "body_yaw", v);
        r[i] = set(&r[i], "head_yaw", v);
    }
    // A quarter of the way: 170° + 5° = 175°.
    let t = ["0", "0.5", "2"];
    for (i, v) in t.iter().enumerate() {
        r[i] = set(&r[i], "t", v);
    }
    let d = ok(&file(&r), &LoadOptions::default());
    let mid = d.frames[1].body_yaw;
    assert!((mid - 175f64.to_radians()).abs() < 1e-12, "mid = {mid}");
    assert_eq!(d.frames[1].head_yaw, mid);
    assert!(d
        .frames
        .iter()
        .all(|f| f.body_yaw > -PI && f.body_yaw <= PI));
}

#[test]
fn out_of_range_yaws_are_wrapped() {
    let r: Vec<String> = (0..2)
        .map(|i| set(&row(i as f64, 0.0), "body_yaw", &format!("{}", 1.5 * PI)))
        .collect();
    let d = ok(&file(&r), &LoadOptions::default());
    assert!((d.frames[0].body_yaw + 0.5 * PI).abs() < 1e-12);
}

#[test]
fn the_writer_refuses_unreadable_demonstrations() {
    let mut demo = sample(3);
    demo.frames[1].hand.y = f64::NAN;
    let mut out = Vec::new();
    match save_csv(&demo, &mut out) {
        Err(e) => assert_eq!(
            e.to_string(),
            "frame 1: column 'hand_y': value 'NaN' is not finite (NaN and infinities are not \
             allowed; leave the cell empty to mark a dropout)"
        ),
        Ok(()) => panic!("NaN was written"),
    }
    demo.frames[1].hand.y = 0.0;
    demo.frames[2].t = demo.frames[1].t;
    assert!(matches!(
        save_csv(&demo, &mut out),
        Err(DemoError::TimeNotIncreasing { .. })
    ));
}

fn sample(n: usize) -> Demonstration {
    Demonstration {
        version: 1,
        source: "unit test, \"quoted\"\nsecond line".to_string(),
        frames: (0..n)
            .map(|i| {
                let x = i as f64;
                Frame {
                    t: x * 0.01,
                    body: Point2::new(x, -x),
                    body_yaw: 0.1 * x,
                    head_yaw: -0.1 * x,
                    hand: Point3::new(x, 2.0 * x, 1.0),
                    visitor: Point2::new(5.0 - x, 0.5),
                    stand: Point2::new(0.0, 3.0),
                }
            })
            .collect(),
    }
}

fn temp_path(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("lrpd-demo-csv-{}-{name}", std::process::id()))
}

#[test]
fn load_dispatches_on_extension_and_attaches_the_path() {
    let path = temp_path("demo.CSV");
    let mut bytes = Vec::new();
    save_csv(&sample(4), &mut bytes).expect("write");
    std::fs::write(&path, &bytes).expect("write temp file");
    let d = load(&path, &LoadOptions::default()).expect("load");
    assert_eq!(d, sample(4));

    let mut r = rows(3);
    r[2] = set(&r[2], "hand_y", "1.2.3");
    std::fs::write(&path, file(&r)).expect("write temp file");
    let message = match load(&path, &LoadOptions::default()) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("expected an error"),
    };
    assert_eq!(
        message,
        format!(
            "{}:5: column 'hand_y': value '1.2.3' is not a number",
            path.display()
        )
    );
    let _ = std::fs::remove_file(&path);
}

#[test]
fn load_uses_the_path_as_source_when_the_file_names_none() {
    let path = temp_path("nosource.csv");
    std::fs::write(&path, file(&rows(2))).expect("write temp file");
    let d = load(&path, &LoadOptions::default()).expect("load");
    assert_eq!(d.source, path.display().to_string());
    let _ = std::fs::remove_file(&path);
}

#[test]
fn load_reports_io_errors_and_unknown_extensions() {
    let missing = temp_path("does-not-exist.csv");
    let message = match load(&missing, &LoadOptions::default()) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("expected an error"),
    };
    assert!(
        message.starts_with(&format!("{}: I/O error: ", missing.display())),
        "{message}"
    );
    let message = match load("demo.xlsx", &LoadOptions::default()) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("expected an error"),
    };
    assert_eq!(
        message,
        "demo.xlsx: unsupported file format 'xlsx' (expected .csv, .json or .c3d)"
    );
}

proptest! {
    #[test]
    fn csv_round_trip_is_exact(demo in common::demonstrations(-1e9f64..1e9)) {
        let mut bytes = Vec::new();
        prop_assert!(save_csv(&demo, &mut bytes).is_ok());
        let back = read_csv(bytes.as_slice(), &LoadOptions::default());
        prop_assert!(back.is_ok(), "{:?}", back.err().map(|e| e.to_string()));
        let back = back.unwrap_or_else(|_| demo.clone());
        prop_assert_eq!(&back.source, &demo.source);
        prop_assert_eq!(back.version, 1);
        prop_assert_eq!(common::bits(&back), common::bits(&demo));
    }

    #[test]
    fn csv_reader_never_panics(text in "[#a-z0-9_,.\\-\\n ]{0,400}") {
        let _ = read_csv(text.as_bytes(), &LoadOptions::default());
    }
}
