//! Real C3D files (c3d.org sample library) against the reference reader
//! ezc3d 1.7.2: the files it reads are read here too, with the same points
//! and frames, and marker coordinates (metres) within 1e-4 m of the values
//! it gave (`tests/fixtures/c3d/ezc3d.json`, written by
//! `scripts/c3d_ezc3d_fixtures.py`).
//!
//! The tests use the few files copied into `tests/fixtures/c3d/samples/`.
//! The whole library (46 files, not in the repository) is compared by the
//! development tool `cargo run -p lrpd-core --example c3d_samples -- FOLDER`,
//! with the same comparison (`c3d_common`).

use lrpd_core::demo::{read_recording, Processor};

mod c3d_common;
use c3d_common::{compare, entry, ezc3d, fixtures, misread, TOLERANCE_M};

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
