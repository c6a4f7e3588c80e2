//! Real C3D files (c3d.org sample library) against the reference reader
//! ezc3d 1.7.2: the files it reads are read here too, with the same points
//! and frames, and marker coordinates (metres) within 1e-4 m of the values
//! it gave (`tests/fixtures/c3d/ezc3d.json`, written by
//! `scripts/c3d_ezc3d_fixtures.py`).
//!
//! The default tests use the few files copied into
//! `tests/fixtures/c3d/samples/`; the ignored test
//! `whole_sample_library_matches_ezc3d` reads the whole library from the
//! folder named by `LRPD_C3D_SAMPLES` (`../shared/data/c3d-samples`) and
//! prints the figures.

use std::path::{Path, PathBuf};
use std::time::Instant;

use lrpd_core::demo::{read_recording, Processor, Recording};
use serde_json::Value;

/// Largest allowed coordinate difference from ezc3d, metres.
const TOLERANCE_M: f64 = 1e-4;

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/c3d")
}

fn ezc3d() -> Vec<Value> {
    let text = std::fs::read_to_string(fixtures().join("ezc3d.json")).expect("fixture");
    let v: Value = serde_json::from_str(&text).expect("fixture JSON");
    v["files"].as_array().expect("files").clone()
}

fn entry<'a>(all: &'a [Value], file: &str) -> &'a Value {
    all.iter()
        .find(|e| e["file"] == file)
        .unwrap_or_else(|| panic!("{file} is not in the ezc3d fixture"))
}

/// Compares a recording with ezc3d's entry; returns the largest coordinate
/// difference (metres) or what disagrees.
fn compare(rec: &Recording, e: &Value) -> Result<f64, String> {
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
const EZC3D_MISREADS: [(&str, &str); 4] = [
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

fn misread(name: &str) -> Option<&'static str> {
    EZC3D_MISREADS
        .iter()
        .find(|(f, _)| *f == name)
        .map(|(_, why)| *why)
}

/// The files copied into the repository, with the problem each one covers.
const IN_REPO: [(&str, &str); 8] = [
    (
        "sample_16_basketball.c3d",
        "no POINT:UNITS (millimetres by default)",
    ),
    (
        "sample_15_FP1.C3D",
        "POINT:UNITS 'mete' (metres cut to 4 characters)",
    ),
    ("sample_02_pc_int.c3d", "integer data"),
    ("sample_10_TYPE-4.C3D", "DEC processor, integer data"),
    (
        "sample_30_admarche2.c3d",
        "a real walk: the end-to-end learning test",
    ),
    (
        "sample_28_standing.C3D",
        "no POINT:FRAMES, analog without ANALOG:UNITS",
    ),
    ("sample_08_TESTBPI.c3d", "parameter section at block 11"),
    (
        "sample_01_Eb015si.c3d",
        "SGI/MIPS processor (ezc3d refuses it)",
    ),
];

fn sample(name: &str) -> Vec<u8> {
    std::fs::read(fixtures().join("samples").join(name)).expect("sample file")
}

#[test]
fn samples_in_the_repository_match_ezc3d() {
    let all = ezc3d();
    for (name, why) in IN_REPO {
        let e = entry(&all, name);
        let rec =
            read_recording(&sample(name)).unwrap_or_else(|err| panic!("{name} ({why}): {err}"));
        if e["ezc3d"] == "reads" && misread(name).is_none() {
            match compare(&rec, e) {
                Ok(worst) => assert!(worst <= TOLERANCE_M, "{name} ({why}): off by {worst} m"),
                Err(d) => panic!("{name} ({why}): {d}"),
            }
        } else {
            assert!(rec.frames() > 0 && !rec.labels.is_empty(), "{name}: {why}");
            if let Some(reason) = misread(name) {
                // Pinned: this file does differ from ezc3d (see the reason).
                assert!(compare(&rec, e).is_err(), "{name}: {reason}");
            }
        }
    }
}

#[test]
fn processor_types_and_units_are_reported() {
    let rec = read_recording(&sample("sample_01_Eb015si.c3d")).expect("reads");
    assert_eq!(rec.processor, Processor::SgiMips);
    let rec = read_recording(&sample("sample_10_TYPE-4.C3D")).expect("reads");
    assert_eq!(rec.processor, Processor::Dec);
    let rec = read_recording(&sample("sample_15_FP1.C3D")).expect("reads");
    assert_eq!((rec.units.as_str(), rec.scale), ("mete", 1.0));
    let rec = read_recording(&sample("sample_16_basketball.c3d")).expect("reads");
    assert_eq!(rec.scale, 1e-3);
}

#[test]
fn analog_problems_are_warnings_not_errors() {
    // standing.C3D lacks ANALOG:UNITS: the points are read, with a warning.
    let rec = read_recording(&sample("sample_28_standing.C3D")).expect("reads");
    assert_eq!((rec.labels.len(), rec.frames()), (38, 200));
    assert!(
        rec.warnings
            .iter()
            .any(|w| w.contains("analog") && w.contains("ANALOG:UNITS")),
        "{:?}",
        rec.warnings
    );
    assert!(rec
        .warnings
        .iter()
        .all(|w| !w.contains("{") && !w.contains("Parameter")));
}

#[test]
fn a_parameter_running_past_its_section_is_named() {
    // admarche2 with its data section moved up to block 3: the parameter
    // section is one block, and the parameter crossing its end is named.
    let mut bytes = sample("sample_30_admarche2.c3d");
    bytes[16..18].copy_from_slice(&3u16.to_le_bytes());
    let e = read_recording(&bytes)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.starts_with("invalid C3D: parameter "), "{e}");
    assert!(
        e.contains(':') && e.contains("runs past the parameter section"),
        "{e}"
    );
}

#[test]
fn inconsistent_analog_dimensions_are_a_warning_not_an_allocation() {
    // pc_int.c3d with 0 analog samples per frame but 65 535 per channel in
    // its header: the points are read, the analog data is a warning.
    let mut bytes = sample("sample_02_pc_int.c3d");
    bytes[4..6].copy_from_slice(&0u16.to_le_bytes());
    bytes[18..20].copy_from_slice(&u16::MAX.to_le_bytes());
    let rec = read_recording(&bytes).expect("points are read");
    assert_eq!(rec.labels.len(), 36);
    assert!(
        rec.warnings
            .iter()
            .any(|w| w.starts_with("analog data ignored")),
        "{:?}",
        rec.warnings
    );
}

#[test]
fn mutated_real_files_never_panic() {
    // Cheap fuzzing of real files: flip bytes in the header and the
    // parameter section; every outcome is Ok or a plain error.
    let bytes = sample("sample_10_TYPE-4.C3D");
    let mut state = 0x2545_f491_4f6c_dd1du64;
    for _ in 0..300 {
        let mut b = bytes.clone();
        for _ in 0..4 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let at = (state as usize) % 2048.min(b.len());
            b[at] = (state >> 32) as u8;
        }
        if let Err(e) = read_recording(&b) {
            let text = e.to_string();
            assert!(text.starts_with("invalid C3D: "), "{text}");
            assert!(!text.contains("Parameter {"), "{text}");
        }
    }
}

/// `LRPD_C3D_SAMPLES=../shared/data/c3d-samples cargo test -p lrpd-core
/// --test c3d_samples -- --ignored --nocapture`
#[test]
#[ignore = "needs LRPD_C3D_SAMPLES pointing at the c3d.org sample library"]
fn whole_sample_library_matches_ezc3d() {
    let Ok(dir) = std::env::var("LRPD_C3D_SAMPLES") else {
        panic!("set LRPD_C3D_SAMPLES to the sample folder");
    };
    let all = ezc3d();
    let (mut read, mut refused, mut both, mut ezc3d_reads, mut compared) = (0, 0, 0, 0, 0);
    let (mut worst, mut worst_file, mut slowest) = (0.0f64, String::new(), (0.0f64, String::new()));
    let mut failures = Vec::new();
    for e in &all {
        let name = e["file"].as_str().unwrap_or_default().to_string();
        let bytes = std::fs::read(Path::new(&dir).join(&name)).expect("sample");
        let start = Instant::now();
        let rec = read_recording(&bytes);
        let seconds = start.elapsed().as_secs_f64();
        if seconds > slowest.0 {
            slowest = (seconds, name.clone());
        }
        let theirs = e["ezc3d"] == "reads";
        ezc3d_reads += usize::from(theirs);
        match rec {
            Ok(rec) => {
                read += 1;
                if theirs {
                    both += 1;
                }
                if let Some(reason) = misread(&name) {
                    println!("{name}: not compared, ezc3d misreads it: {reason}");
                } else if theirs {
                    compared += 1;
                    match compare(&rec, e) {
                        Ok(w) => {
                            if w > worst {
                                worst = w;
                                worst_file = name.clone();
                            }
                        }
                        Err(d) => failures.push(format!("{name}: {d}")),
                    }
                }
                println!("{name}: reads ({:.1} ms)", seconds * 1e3);
            }
            Err(err) => {
                refused += 1;
                println!("{name}: refuses: {err}");
                if theirs {
                    failures.push(format!("{name}: ezc3d reads it, we refuse: {err}"));
                }
            }
        }
    }
    println!(
        "read {read} / refused {refused} of {} (ezc3d 1.7.2 reads {ezc3d_reads}); \
         {both} read by both, {compared} compared (the others: ezc3d misreads them); \
         largest coordinate difference {worst:.3e} m ({worst_file}); \
         slowest {:.1} ms ({})",
        all.len(),
        slowest.0 * 1e3,
        slowest.1
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(worst <= TOLERANCE_M);
    assert!(slowest.0 < 1.0);
}
