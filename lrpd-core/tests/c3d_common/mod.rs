//! Shared by `tests/c3d_samples.rs` and `examples/c3d_samples.rs`: the
//! ezc3d 1.7.2 fixture (`tests/fixtures/c3d/ezc3d.json`) and the comparison
//! of a recording with it.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use lrpd_core::demo::Recording;
use serde_json::Value;

/// Largest allowed coordinate difference from ezc3d, metres.
pub const TOLERANCE_M: f64 = 1e-4;

pub fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/c3d")
}

pub fn ezc3d() -> Vec<Value> {
    let text = std::fs::read_to_string(fixtures().join("ezc3d.json")).expect("fixture");
    let v: Value = serde_json::from_str(&text).expect("fixture JSON");
    v["files"].as_array().expect("files").clone()
}

pub fn entry<'a>(all: &'a [Value], file: &str) -> &'a Value {
    all.iter()
        .find(|e| e["file"] == file)
        .unwrap_or_else(|| panic!("{file} is not in the ezc3d fixture"))
}

/// Compares a recording with ezc3d's entry; returns the largest coordinate
/// difference (metres) or what disagrees.
pub fn compare(rec: &Recording, e: &Value) -> Result<f64, String> {
    let points = e["points"].as_u64().unwrap_or(0) as usize;
    let frames = e["frames"].as_u64().unwrap_or(0) as usize;
    if rec.labels.len() != points || rec.frames() != frames {
        return Err(format!(
            "{} points x {} frames, ezc3d {points} x {frames}",
            rec.labels.len(),
            rec.frames()
        ));
    }
    let mut worst = 0.0f64;
    for s in e["samples"].as_array().into_iter().flatten() {
        let f = s["frame"].as_u64().unwrap_or(0) as usize;
        let m = s["marker"].as_u64().unwrap_or(0) as usize;
        if let Some(label) = s["label"].as_str() {
            if rec.labels[m] != label {
                return Err(format!(
                    "point {m}: label '{}', ezc3d '{label}'",
                    rec.labels[m]
                ));
            }
        }
        let ours = rec.point(f, m);
        let theirs: Option<Vec<f64>> = s["m"]
            .as_array()
            .map(|a| a.iter().map(|v| v.as_f64().unwrap_or(f64::NAN)).collect());
        match (ours, theirs) {
            (None, None) => {}
            (Some(p), Some(q)) => {
                for k in 0..3 {
                    worst = worst.max((p[k] - q[k]).abs());
                }
            }
            (p, q) => {
                return Err(format!(
                    "frame {f}, point {m} ('{}'): {p:?}, ezc3d {q:?}",
                    rec.labels[m]
                ))
            }
        }
    }
    Ok(worst)
}

/// Files both read where ezc3d 1.7.2 is the one that misreads, with the
/// evidence (checked on the raw bytes): their samples are not compared.
pub const EZC3D_MISREADS: [(&str, &str); 4] = [
    (
        "sample_28_standing.C3D",
        "the header declares 6 analog samples per frame and the data section is exactly \
         200 frames of 38 points + 6 samples; ezc3d (ANALOG:USED = 0) drops the samples from \
         the frame stride, so from frame 1 on its points are shifted bytes",
    ),
    (
        "sample_27_kyowadengyo.c3d",
        "11 labels and 11 points in the header, POINT:USED says 12; with 12 per frame \
         (ezc3d) marker 1 jumps 7 m between frames, with 11 it moves 1 cm",
    ),
    (
        "sample_11_evart.c3d",
        "ezc3d's last frame: the raw point words of frame 242, point 0 are (0, 0, 0, -1), \
         an invalid point, where ezc3d gives (139.4, 139.1, 139.7) mm",
    ),
    (
        "sample_20_phasespace_sample.c3d",
        "POINT:USED and POINT:FRAMES are 0 but the header declares 40 points x 701 frames \
         and the data section holds exactly that; ezc3d reads nothing",
    ),
];

pub fn misread(name: &str) -> Option<&'static str> {
    EZC3D_MISREADS
        .iter()
        .find(|(f, _)| *f == name)
        .map(|(_, why)| *why)
}
