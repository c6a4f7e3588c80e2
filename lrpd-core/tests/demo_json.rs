//! JSON demonstration files: round trip, dropouts as `null`, error messages.

use std::path::Path;

use lrpd_core::demo::{read_json, save_json, Demonstration, Frame, LoadOptions};
use nalgebra::{Point2, Point3};
use proptest::prelude::*;

mod common;

fn frame_json(t: &str, hand: &str) -> String {
    format!(
        "{{\"t\":{t},\"body\":[1.0,2.0],\"body_yaw\":0.5,\"head_yaw\":-0.5,\"hand\":{hand},\
         \"visitor\":[4.0,0.0],\"stand\":[0.0,3.0]}}"
    )
}

fn doc(frames: &[String]) -> String {
    format!(
        "{{\"schema\":\"lrpd-demonstration\",\"version\":1,\"source\":\"test\",\"frames\":[\n{}\n]}}",
        frames.join(",\n")
    )
}

fn err(text: &str) -> String {
    match read_json(text.as_bytes(), &LoadOptions::default()) {
        Ok(d) => panic!("expected an error, got {} frames", d.frames.len()),
        Err(e) => e.with_path(Path::new("demo.json")).to_string(),
    }
}

fn ok(text: &str) -> Demonstration {
    read_json(text.as_bytes(), &LoadOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn reads_frames_and_fills_null_dropouts() {
    let frames = vec![
        frame_json("0.0", "[1.0,1.0,1.0]"),
        frame_json("1.0", "null"),
        frame_json("2.0", "[3.0,null,3.0]"),
        frame_json("3.0", "[4.0,4.0,4.0]"),
    ];
    let d = ok(&doc(&frames));
    assert_eq!(d.source, "test");
    assert_eq!(d.frames.len(), 4);
    assert_eq!(d.frames[1].hand, Point3::new(2.0, 2.0, 2.0));
    assert_eq!(d.frames[2].hand, Point3::new(3.0, 3.0, 3.0));
    assert_eq!(d.frames[0].body, Point2::new(1.0, 2.0));
    assert_eq!((d.frames[0].body_yaw, d.frames[0].head_yaw), (0.5, -0.5));
}

#[test]
fn syntax_errors_carry_line_and_column() {
    let text = "{\"schema\":\"lrpd-demonstration\",\n\"version\":1,\n\"frames\":[oops]}";
    assert_eq!(err(text), "demo.json:3:11: invalid JSON: expected value");
}

#[test]
fn missing_keys_are_errors_not_dropouts() {
    let broken = frame_json("1.0", "[1.0,1.0,1.0]").replace(",\"stand\":[0.0,3.0]", "");
    let text = doc(&[frame_json("0.0", "[1.0,1.0,1.0]"), broken]);
    let message = err(&text);
    assert!(
        message.starts_with("demo.json:3:") && message.contains("missing field `stand`"),
        "{message}"
    );
}

#[test]
fn time_cannot_be_null() {
    let text = doc(&[
        frame_json("0.0", "[1.0,1.0,1.0]"),
        frame_json("null", "[1.0,1.0,1.0]"),
    ]);
    assert_eq!(
        err(&text),
        "demo.json: frame 1: column 't': time is missing (column 't' cannot have dropouts)"
    );
}

#[test]
fn validation_errors_name_the_frame_index() {
    let text = doc(&[
        frame_json("0.0", "[1.0,1.0,1.0]"),
        frame_json("0.5", "[1.0,1.0,1.0]"),
        frame_json("0.25", "[1.0,1.0,1.0]"),
    ]);
    assert_eq!(
        err(&text),
        "demo.json: frame 2: column 't': time 0.25 goes backwards (it is before 0.5 at frame 1)"
    );
    let mut frames: Vec<String> = (0..6)
        .map(|i| frame_json(&format!("{i}.0"), "null"))
        .collect();
    frames[0] = frame_json("0.0", "[1.0,1.0,1.0]");
    let options = LoadOptions {
        max_gap: 3,
        ..LoadOptions::default()
    };
    let message = match read_json(doc(&frames).as_bytes(), &options) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("expected an error"),
    };
    assert_eq!(
        message,
        "frame 1: column 'hand_x': 5 consecutive missing values (frames 1 to 5) exceed the \
         maximum gap of 3 frames"
    );
}

#[test]
fn schema_and_version_are_checked() {
    let text = doc(&[frame_json("0.0", "null")]).replace("\"version\":1", "\"version\":2");
    assert_eq!(
        err(&text),
        "demo.json:1:32: unsupported schema version '2' (this build reads version 1)"
    );
    let text = doc(&[]).replace("lrpd-demonstration", "something-else");
    assert_eq!(
        err(&text),
        "demo.json:1:2: not an LRPD demonstration: schema is 'something-else', expected \
         'lrpd-demonstration'"
    );
    let message = err("{\"frames\":[]}");
    assert!(message.contains("missing field `schema`"), "{message}");
}

#[test]
fn empty_and_single_frame_documents_are_rejected() {
    assert_eq!(
        err("  \n"),
        "demo.json: no frames: the input holds no data rows"
    );
    assert_eq!(
        err(&doc(&[])),
        "demo.json: no frames: the input holds no data rows"
    );
    assert_eq!(
        err(&doc(&[frame_json("0.0", "[1.0,1.0,1.0]")])),
        "demo.json: only 1 frame; a demonstration needs at least 2 frames"
    );
}

#[test]
fn writer_output_is_one_frame_per_line() {
    let demo = Demonstration {
        version: 1,
        source: "s".into(),
        frames: vec![
            Frame {
                t: 0.0,
                body: Point2::new(1.0, 2.0),
                body_yaw: 0.5,
                head_yaw: -0.5,
                hand: Point3::new(1.0, 1.0, 1.0),
                visitor: Point2::new(4.0, 0.0),
                stand: Point2::new(0.0, 3.0),
            };
            2
        ],
    };
    let mut demo = demo;
    demo.frames[1].t = 1.0;
    let mut out = Vec::new();
    save_json(&demo, &mut out).expect("writes");
    let text = String::from_utf8(out).expect("utf-8");
    assert_eq!(
        text,
        format!(
            "{{\"schema\":\"lrpd-demonstration\",\"version\":1,\"source\":\"s\",\"frames\":[\n{},\n{}\n]}}\n",
            frame_json("0.0", "[1.0,1.0,1.0]"),
            frame_json("1.0", "[1.0,1.0,1.0]")
        )
    );
}

proptest! {
    #[test]
    fn json_round_trip_is_exact(demo in common::demonstrations(common::finite())) {
        let mut bytes = Vec::new();
        prop_assert!(save_json(&demo, &mut bytes).is_ok());
        let back = read_json(bytes.as_slice(), &LoadOptions::default());
        prop_assert!(back.is_ok(), "{:?}", back.err().map(|e| e.to_string()));
        let back = back.unwrap_or_else(|_| demo.clone());
        prop_assert_eq!(&back.source, &demo.source);
        prop_assert_eq!(common::bits(&back), common::bits(&demo));
    }

    #[test]
    fn json_reader_never_panics(text in "[\\[\\]{}\":,a-z0-9.\\-\\n ]{0,300}") {
        let _ = read_json(text.as_bytes(), &LoadOptions::default());
    }
}
