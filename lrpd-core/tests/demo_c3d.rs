//! C3D motion capture: files are written with c3dio in the test (known
//! markers, an invalid point), then read back through `read_c3d` / `load`.

use std::f64::consts::FRAC_PI_2;
use std::path::{Path, PathBuf};

use c3dio::prelude::*;
use lrpd_core::demo::{load, read_c3d, DemoError, LoadOptions, MarkerMap, YawMarkers};
use proptest::prelude::*;

/// One marker's position at one frame (in the file's units), `None` = invalid.
type Sample = Option<[f32; 3]>;

/// Writes a float-format C3D file with `labels` and `frames[f][marker]`.
fn write_c3d(path: &Path, labels: &[&str], frames: &[Vec<Sample>], rate: f32, units: &str) {
    let names: Vec<String> = labels.iter().map(|l| l.to_string()).collect();
    let mut c3d = lrpd_core::demo::empty_c3d(&names, rate, frames.len() as u16);
    let mut u = [' '; 4];
    for (slot, c) in u.iter_mut().zip(units.chars()) {
        *slot = c;
    }
    c3d.points.units = u;
    for frame in frames {
        let row: Vec<MarkerPoint> = frame
            .iter()
            .map(|s| match s {
                Some([x, y, z]) => {
                    let mut p = MarkerPoint::new(*x, *y, *z);
                    p.residual = 1.0;
                    p
                }
                None => {
                    let mut p = MarkerPoint::new(0.0, 0.0, 0.0);
                    p.residual = -1.0;
                    p
                }
            })
            .collect();
        c3d.points.push_row(row);
    }
    c3d.write_path(path.to_path_buf())
        .expect("c3dio writes the file");
}

fn temp_path(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("lrpd-demo-c3d-{}-{name}.c3d", std::process::id()))
}

const LABELS: [&str; 10] = [
    "LASI", "RASI", "LPSI", "RPSI", "LFHD", "RFHD", "LFIN", "VISITOR", "STAND", "RFIN",
];

/// Frame `f` of a scene in millimetres: body at (100 f, 0) facing +x, head
/// facing +y, hand moving along x, visitor walking towards the stand.
fn scene(f: usize) -> Vec<Sample> {
    let x = 100.0 * f as f32;
    vec![
        Some([x + 100.0, 100.0, 1000.0]),                  // LASI
        Some([x + 100.0, -100.0, 1000.0]),                 // RASI
        Some([x - 100.0, 100.0, 1000.0]),                  // LPSI
        Some([x - 100.0, -100.0, 1000.0]),                 // RPSI
        Some([x - 50.0, 0.0, 1700.0]),                     // LFHD (left of RFHD when facing +y)
        Some([x + 50.0, 0.0, 1700.0]),                     // RFHD
        Some([1000.0 + 10.0 * f as f32, 500.0, 1200.0]),   // LFIN
        Some([5000.0 - 250.0 * f as f32, 1000.0, 1700.0]), // VISITOR
        Some([0.0, 3000.0, 1100.0]),                       // STAND
        Some([9.0, 9.0, 9.0]),                             // RFIN (unused)
    ]
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn reads_markers_in_metres_with_time_from_the_frame_rate() {
    let path = temp_path("basic");
    let mut frames: Vec<Vec<Sample>> = (0..5).map(scene).collect();
    frames[2][6] = None; // LFIN invalid at frame 2: interpolated
    write_c3d(&path, &LABELS, &frames, 100.0, "mm");

    let d = load(&path, &LoadOptions::default()).expect("loads");
    assert_eq!(d.frames.len(), 5);
    assert_eq!(d.source, path.display().to_string());
    for (f, frame) in d.frames.iter().enumerate() {
        assert!(close(frame.t, f as f64 / 100.0), "t = {}", frame.t);
        assert!(close(frame.body.x, 0.1 * f as f64) && close(frame.body.y, 0.0));
        assert!(close(frame.body_yaw, 0.0), "body yaw {}", frame.body_yaw);
        assert!(
            close(frame.head_yaw, FRAC_PI_2),
            "head yaw {}",
            frame.head_yaw
        );
        assert!(
            close(frame.hand.x, 1.0 + 0.01 * f as f64),
            "hand x {}",
            frame.hand.x
        );
        assert!(close(frame.hand.y, 0.5) && close(frame.hand.z, 1.2));
        assert!(close(frame.visitor.x, 5.0 - 0.25 * f as f64) && close(frame.visitor.y, 1.0));
        assert!(close(frame.stand.x, 0.0) && close(frame.stand.y, 3.0));
    }
    let _ = std::fs::remove_file(&path);
}

#[test]
fn units_other_than_millimetres_are_converted() {
    let path = temp_path("metres");
    let frames: Vec<Vec<Sample>> = (0..3)
        .map(|f| {
            scene(f)
                .into_iter()
                .map(|s| s.map(|p| p.map(|v| v / 1000.0)))
                .collect()
        })
        .collect();
    write_c3d(&path, &LABELS, &frames, 50.0, "m");
    let bytes = std::fs::read(&path).expect("readable");
    let d = read_c3d(&bytes, &LoadOptions::default()).expect("reads");
    assert!((d.frames[1].t - 0.02).abs() < 1e-12);
    assert!((d.frames[1].stand.y - 3.0).abs() < 1e-6);
    assert!((d.frames[2].body.x - 0.2).abs() < 1e-6);
    let _ = std::fs::remove_file(&path);
}

#[test]
fn a_missing_marker_lists_the_available_ones_and_suggests_the_closest() {
    let path = temp_path("missing");
    let mut labels = LABELS;
    labels[6] = "LFIN2";
    let frames: Vec<Vec<Sample>> = (0..3).map(scene).collect();
    write_c3d(&path, &labels, &frames, 100.0, "mm");
    let message = match load(&path, &LoadOptions::default()) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("expected an error"),
    };
    assert_eq!(
        message,
        format!(
            "{}: marker 'LFIN' (hand) not found; available markers: LASI, RASI, LPSI, RPSI, \
             LFHD, RFHD, LFIN2, VISITOR, STAND, RFIN; did you mean 'LFIN2'?",
            path.display()
        )
    );
    let _ = std::fs::remove_file(&path);
}

#[test]
fn a_marker_map_can_be_deserialized_and_reassigns_entities() {
    let path = temp_path("custom");
    let frames: Vec<Vec<Sample>> = (0..3).map(scene).collect();
    write_c3d(&path, &LABELS, &frames, 100.0, "mm");
    let map: MarkerMap = serde_json::from_str(
        r#"{"hand": "RFIN", "stand": ["STAND", "VISITOR"],
            "head_yaw": {"front_back": {"front": "LFHD", "back": "RFHD"}}}"#,
    )
    .expect("valid marker map");
    assert_eq!(map.body, MarkerMap::default().body);
    assert_eq!(
        map.head_yaw,
        YawMarkers::FrontBack {
            front: "LFHD".into(),
            back: "RFHD".into()
        }
    );
    let options = LoadOptions {
        markers: map,
        ..LoadOptions::default()
    };
    let d = load(&path, &options).expect("loads");
    assert!(close(d.frames[0].hand.x, 0.009));
    // LFHD is at -x of RFHD: heading pi.
    assert!(close(d.frames[0].head_yaw.abs(), std::f64::consts::PI));
    // Centroid of the stand and the visitor at frame 0: (2.5, 2.0).
    assert!(close(d.frames[0].stand.x, 2.5) && close(d.frames[0].stand.y, 2.0));
    let _ = std::fs::remove_file(&path);
}

#[test]
fn long_marker_dropouts_name_the_frames_and_markers() {
    let path = temp_path("gap");
    let mut frames: Vec<Vec<Sample>> = (0..6).map(scene).collect();
    for f in frames.iter_mut().take(4).skip(1) {
        f[6] = None;
    }
    write_c3d(&path, &LABELS, &frames, 100.0, "mm");
    let options = LoadOptions {
        max_gap: 2,
        ..LoadOptions::default()
    };
    let message = match load(&path, &options) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("expected an error"),
    };
    assert_eq!(
        message,
        format!(
            "{}: frame 1: column 'hand_x' (marker 'LFIN'): 3 consecutive missing values \
             (frames 1 to 3) exceed the maximum gap of 2 frames",
            path.display()
        )
    );
    // One invalid body marker makes the body centroid a dropout too.
    let mut frames: Vec<Vec<Sample>> = (0..30).map(scene).collect();
    for f in frames.iter_mut().skip(5).take(12) {
        f[3] = None;
    }
    write_c3d(&path, &LABELS, &frames, 100.0, "mm");
    match load(&path, &LoadOptions::default()) {
        Err(DemoError::GapTooLong { loc, length, .. }) => {
            assert_eq!(length, 12);
            assert_eq!(loc.column.as_deref(), Some("body_x"));
            assert_eq!(
                loc.entity.as_deref(),
                Some("markers 'LASI', 'RASI', 'LPSI', 'RPSI'")
            );
        }
        other => panic!("expected a gap error, got {other:?}"),
    }
    let _ = std::fs::remove_file(&path);
}

#[test]
fn malformed_files_are_errors() {
    let check = |bytes: &[u8], expected: &str| match read_c3d(bytes, &LoadOptions::default()) {
        Err(e) => {
            let m = e.to_string();
            assert!(m.contains(expected), "{m}");
        }
        Ok(_) => panic!("expected an error"),
    };
    check(b"", "invalid C3D: file too short");
    check(&[0u8; 100], "invalid C3D: file too short");
    let mut not_c3d = vec![0u8; 1024];
    not_c3d[0] = 2;
    check(&not_c3d, "not a C3D file");

    let path = temp_path("valid");
    let frames: Vec<Vec<Sample>> = (0..40).map(scene).collect();
    write_c3d(&path, &LABELS, &frames, 100.0, "mm");
    let bytes = std::fs::read(&path).expect("readable");
    let _ = std::fs::remove_file(&path);
    let mut absurd = bytes.clone();
    absurd[8] = 0xff; // last frame 65xxx: far more data than the file holds
    absurd[9] = 0xff;
    check(&absurd, "header declares");
    let mut backwards = bytes.clone();
    backwards[6] = 50; // first frame after the last one
    check(&backwards, "invalid frame range");
    // Truncated in the middle of the data: fewer frames, still readable or an error.
    let _ = read_c3d(&bytes[..bytes.len() - 700], &LoadOptions::default());
}

fn valid_file() -> Vec<u8> {
    let path = temp_path("fuzz-base");
    let frames: Vec<Vec<Sample>> = (0..8).map(scene).collect();
    write_c3d(&path, &LABELS, &frames, 100.0, "mm");
    let bytes = std::fs::read(&path).expect("readable");
    let _ = std::fs::remove_file(&path);
    bytes
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Corrupting any bytes of a valid file never panics the reader.
    #[test]
    fn corrupt_files_never_panic(
        edits in prop::collection::vec((0usize..2048, any::<u8>()), 1..8),
        cut in 0usize..2048,
    ) {
        let mut bytes = valid_file();
        for (at, value) in edits {
            let n = bytes.len();
            if let Some(b) = bytes.get_mut(at % n) {
                *b = value;
            }
        }
        let n = bytes.len();
        bytes.truncate(n - cut.min(n));
        let _ = read_c3d(&bytes, &LoadOptions::default());
    }
}
