//! C3D hardening: files the c3dio parser would overflow on (a group id of
//! 127, an inverted TRIAL range, a non-finite LONG_FRAMES) are refused by
//! the reader's checks with one clean message, and 1 000+ mutated files
//! (header fields, scale factor, pointers, truncation, group ids) never make
//! c3dio panic: a panic hook counts panics, even those the reader contains.

use std::cell::Cell;
use std::path::PathBuf;

use c3dio::prelude::*;
use c3dio::{Parameter, ParameterData};
use lrpd_core::demo::{empty_c3d, read_c3d, LoadOptions};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

thread_local! {
    /// Panics on this test's thread (the hook runs on the panicking thread).
    static PANICS: Cell<usize> = const { Cell::new(0) };
}

fn panics() -> usize {
    PANICS.with(Cell::get)
}

fn count_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            PANICS.with(|p| p.set(p.get() + 1));
            eprintln!("panic: {info}");
        }))
    });
}

fn temp_path(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("lrpd-fuzz-c3d-{}-{name}.c3d", std::process::id()))
}

const LABELS: [&str; 10] = [
    "LASI", "RASI", "LPSI", "RPSI", "LFHD", "RFHD", "LFIN", "VISITOR", "STAND", "RFIN",
];

/// A valid float C3D file of `n` frames (a visitor walking to the stand),
/// with a TRIAL group holding `trial` (ACTUAL_START_FIELD, ACTUAL_END_FIELD)
/// and a float POINT:LONG_FRAMES when given.
fn file(n: usize, trial: Option<([i16; 2], [i16; 2])>, long_frames: Option<f32>) -> Vec<u8> {
    let labels: Vec<String> = LABELS.iter().map(|l| l.to_string()).collect();
    let mut c3d = empty_c3d(&labels, 100.0, n as u16);
    c3d.parameters.insert_group("TRIAL", String::new());
    if let Some((start, end)) = trial {
        for (name, v) in [("ACTUAL_START_FIELD", start), ("ACTUAL_END_FIELD", end)] {
            // c3dio's `Parameter::new` checks dimensions against bytes.
            let mut p = Parameter::new(String::new(), vec![4], ParameterData::Integer(v.to_vec()))
                .expect("parameter");
            p.dimensions = vec![2];
            c3d.parameters.insert("TRIAL", name, p);
        }
    }
    if let Some(v) = long_frames {
        let mut p = Parameter::new(String::new(), vec![4], ParameterData::Float(vec![v]))
            .expect("parameter");
        p.dimensions = vec![1];
        c3d.parameters.insert("POINT", "LONG_FRAMES", p);
    }
    for f in 0..n {
        let x = 10.0 * f as f32;
        let row: Vec<MarkerPoint> = [
            [x + 100.0, 100.0, 1000.0],
            [x + 100.0, -100.0, 1000.0],
            [x - 100.0, 100.0, 1000.0],
            [x - 100.0, -100.0, 1000.0],
            [x - 50.0, 0.0, 1700.0],
            [x + 50.0, 0.0, 1700.0],
            [1000.0 + 10.0 * f as f32, 500.0, 1200.0],
            [5000.0 - 25.0 * f as f32, 1000.0, 1700.0],
            [0.0, 3000.0, 1100.0],
            [9.0, 9.0, 9.0],
        ]
        .iter()
        .map(|[x, y, z]| {
            let mut p = MarkerPoint::new(*x, *y, *z);
            p.residual = 1.0;
            p
        })
        .collect();
        c3d.points.push_row(row);
    }
    let path = temp_path(&format!("{n}-{trial:?}-{long_frames:?}"));
    c3d.write_path(path.clone()).expect("c3dio writes the file");
    let bytes = std::fs::read(&path).expect("readable");
    let _ = std::fs::remove_file(&path);
    bytes
}

/// The byte offsets of the parameter records' group-id bytes, with the
/// record's name, walking the parameter section as C3D lays it out.
fn records(bytes: &[u8]) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut pos = 512 * (usize::from(bytes[0]) - 1) + 4;
    while let (Some(&l), Some(_)) = (bytes.get(pos), bytes.get(pos + 1)) {
        let len = usize::from((l as i8).unsigned_abs());
        if len == 0 {
            break;
        }
        let name = String::from_utf8_lossy(&bytes[pos + 2..pos + 2 + len]).to_string();
        out.push((pos + 1, name));
        let at = pos + 2 + len;
        let offset = usize::from(u16::from_le_bytes([bytes[at], bytes[at + 1]]));
        if offset == 0 {
            break;
        }
        pos = at + offset;
    }
    out
}

/// Reads `bytes`; returns the error message, or "" when the file reads.
fn read(bytes: &[u8]) -> String {
    match read_c3d(bytes, &LoadOptions::default()) {
        Ok(_) => String::new(),
        Err(e) => e.to_string(),
    }
}

#[test]
fn files_c3dio_would_overflow_on_are_refused_cleanly() {
    count_panics();
    let base = file(20, Some(([1, 0], [20, 0])), None);
    let m = read(&base);
    assert!(m.is_empty(), "the base file reads: {m:?}");

    // A group id of 127 (valid C3D): c3dio numbers the groups it adds after it.
    let mut g127 = base.clone();
    let recs = records(&g127);
    let (at, _) = recs
        .iter()
        .find(|(at, _)| (g127[*at] as i8) < 0)
        .cloned()
        .expect("a group");
    let old = -(g127[at] as i8);
    g127[at] = (-127i8) as u8;
    for (p, _) in &recs {
        if g127[*p] as i8 == old {
            g127[*p] = 127;
        }
    }
    // With every standard group present, c3dio adds none: the file reads.
    let m = read(&g127);
    assert!(m.is_empty(), "{m}");
    // Without the SEG group, c3dio would number it 128.
    let (seg, _) = recs
        .iter()
        .find(|(_, name)| name == "SEG")
        .cloned()
        .expect("a SEG group");
    g127[seg + 3] = b'X';
    let m = read(&g127);
    assert!(
        m.contains("invalid C3D") && m.contains("group id 127"),
        "{m}"
    );

    // An inverted TRIAL range.
    let inverted = file(20, Some(([20, 0], [1, 0])), None);
    let m = read(&inverted);
    assert!(m.contains("inverted"), "{m}");

    // A high word c3dio would multiply in 16 bits.
    let high = file(20, Some(([1, 0], [20, 3])), None);
    let m = read(&high);
    assert!(
        m.contains("ACTUAL_END_FIELD") && m.contains("high word"),
        "{m}"
    );

    // Non-finite LONG_FRAMES.
    for v in [f32::NAN, f32::INFINITY, -1.0, 1e30] {
        let m = read(&file(20, None, Some(v)));
        assert!(m.contains("LONG_FRAMES"), "{v}: {m}");
    }
    assert_eq!(read(&file(20, None, Some(20.0))), "");
    assert_eq!(panics(), 0, "c3dio panicked");
}

#[test]
fn a_thousand_mutated_files_never_panic_and_every_error_is_located() {
    count_panics();
    let bases = [
        file(12, Some(([1, 0], [12, 0])), Some(12.0)),
        file(30, None, None),
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut cases = 0;
    let mut refused = 0;
    for case in 0..1200 {
        let base = &bases[case % 2];
        let mut b = base.clone();
        let recs = records(base);
        let header_words = [1usize, 2, 3, 4, 5, 6, 7, 8, 9, 10];
        match case % 6 {
            // Header fields: marker count, analog, first/last frame, scale, data block, rate.
            0 => {
                let w = header_words[rng.gen_range(0..header_words.len())];
                let v: u16 = match rng.gen_range(0..4) {
                    0 => 0,
                    1 => u16::MAX,
                    2 => rng.gen_range(0..64),
                    _ => rng.gen(),
                };
                b[2 * w..2 * w + 2].copy_from_slice(&v.to_le_bytes());
            }
            // The scale factor (header float at word 7, bytes 12..16), and POINT:SCALE.
            1 => {
                let v =
                    [0.0f32, -0.0, f32::NAN, f32::INFINITY, -1.0, 1e30, 1e-30][rng.gen_range(0..7)];
                b[12..16].copy_from_slice(&v.to_le_bytes());
            }
            // Pointers: the parameter block, the data block, record offsets.
            2 => match rng.gen_range(0..3) {
                0 => b[0] = rng.gen(),
                1 => b[16..18].copy_from_slice(&rng.gen::<u16>().to_le_bytes()),
                _ => {
                    let (at, name) = &recs[rng.gen_range(0..recs.len())];
                    let off = at + 1 + name.len();
                    b[off..off + 2].copy_from_slice(&rng.gen::<u16>().to_le_bytes());
                }
            },
            // Truncation anywhere.
            3 => {
                let cut = rng.gen_range(0..b.len());
                b.truncate(cut);
            }
            // Group ids and name lengths.
            4 => {
                let (at, _) = &recs[rng.gen_range(0..recs.len())];
                let at = if rng.gen_bool(0.5) { *at } else { at - 1 };
                b[at] = [0x80u8, 0x81, 0x7f, 0x7e, 0, 1, rng.gen()][rng.gen_range(0..7)];
            }
            // Random bytes in the parameter section.
            _ => {
                let start = 512 * (usize::from(base[0]) - 1);
                for _ in 0..rng.gen_range(1..6) {
                    let at = rng.gen_range(start..(start + 512).min(b.len()));
                    b[at] = rng.gen();
                }
            }
        }
        let m = read(&b);
        if !m.is_empty() {
            refused += 1;
            assert!(!m.contains("panicked"), "{m}");
            assert!(
                m.contains("C3D") || m.contains("frame") || m.contains("marker"),
                "case {case}: {m}"
            );
        }
        cases += 1;
    }
    assert_eq!(panics(), 0, "c3dio panicked");
    assert!(
        cases >= 1000 && refused > 100,
        "{cases} cases, {refused} refused"
    );
}
