//! `codegen learn` from a file, end to end, as a whole process: wall time
//! and peak resident memory (`/usr/bin/time -f "%e %M"`) for 1, 10 and 60
//! minutes of 100 Hz demonstration as CSV, JSON and C3D.
//!
//! `cargo bench -p codegen --bench learn_file [-- --runs N] [--dir DIR]
//! [--minutes 1,10,60] [--codegen PATH] [--generate-only]`
//!
//! The demonstrations play one simulated 30–60 s recording of demonstrator
//! 2's strategy (`examples/scripts/demonstrator2.pf`, approach, seed 1,
//! motion-capture noise and dropouts: empty cells / `null`s / invalid C3D
//! points) forward and backward in turn (no jump at the seams), time running on. The files
//! are written once into DIR (default: `target/tmp/learn_file`) and reused.
//! A C3D file indexes at most 65 535 frames, so there is no 60-minute C3D.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use c3dio::prelude::*;
use lrpd_core::demo::{MarkerMap, COLUMNS};
use playful::Library;
use stand_sim::{scenario, Behavior, MocapNoise};

type Row = [Option<f64>; 12];

struct Args {
    runs: usize,
    dir: PathBuf,
    minutes: Vec<f64>,
    codegen: PathBuf,
    generate_only: bool,
}

fn parse_args() -> Args {
    let mut args = Args {
        runs: 5,
        dir: PathBuf::from(
            option_env!("CARGO_TARGET_TMPDIR")
                .unwrap_or(std::env::temp_dir().to_str().unwrap_or("/tmp")),
        )
        .join("learn_file"),
        minutes: vec![1.0, 10.0, 60.0],
        codegen: PathBuf::from(env!("CARGO_BIN_EXE_codegen")),
        generate_only: false,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--runs" => args.runs = it.next().and_then(|v| v.parse().ok()).unwrap_or(5),
            "--dir" => args.dir = it.next().map(PathBuf::from).unwrap_or(args.dir),
            "--codegen" => args.codegen = it.next().map(PathBuf::from).unwrap_or(args.codegen),
            "--minutes" => {
                args.minutes = it
                    .next()
                    .map(|v| v.split(',').filter_map(|m| m.parse().ok()).collect())
                    .unwrap_or_default()
            }
            "--generate-only" => args.generate_only = true,
            _ => {} // `--bench` and criterion-style flags
        }
    }
    args
}

/// The recorded rows (with dropouts) of the base demonstration.
fn base_rows() -> Vec<Row> {
    let lib = Library::pepper();
    let text = include_str!("../../examples/scripts/demonstrator2.pf");
    let truth = playful::compile_str("demonstrator2.pf", text, &lib).expect("truth checks");
    let rec = scenario::demonstrate(&truth, Behavior::Approach, 1, &MocapNoise::seeded(1))
        .expect("demonstration");
    rec.mocap.rows
}

/// `minutes` of rows: the base played forward, then backward, and so on
/// (so that nobody jumps at a seam and the plausibility checks pass), with
/// time running on at the base's frame rate.
fn tiled(base: &[Row], minutes: f64) -> Vec<Row> {
    let period = base.len();
    let t = |r: &Row| r[0].expect("time");
    let dt = (t(&base[period - 1]) - t(&base[0])) / (period as f64 - 1.0);
    let n = (minutes * 60.0 / dt).round() as usize;
    (0..n)
        .map(|i| {
            let lap = i / period;
            let at = if lap & 1 == 0 {
                i % period
            } else {
                period - 1 - i % period
            };
            let mut r = base[at];
            r[0] = Some(i as f64 * dt);
            r
        })
        .collect()
}

fn write_csv(path: &Path, rows: &[Row]) {
    let mut out = std::io::BufWriter::new(std::fs::File::create(path).expect("create"));
    writeln!(
        out,
        "# lrpd-demonstration v1\n# source: \"learn_file bench\""
    )
    .expect("write");
    writeln!(out, "{}", COLUMNS.join(",")).expect("write");
    for r in rows {
        let cells: Vec<String> = r
            .iter()
            .map(|c| c.map(|v| format!("{v}")).unwrap_or_default())
            .collect();
        writeln!(out, "{}", cells.join(",")).expect("write");
    }
    out.flush().expect("flush");
}

fn write_json(path: &Path, rows: &[Row]) {
    let mut out = std::io::BufWriter::new(std::fs::File::create(path).expect("create"));
    let v = |c: Option<f64>| c.map(|v| format!("{v:?}")).unwrap_or_else(|| "null".into());
    writeln!(
        out,
        "{{\"schema\":\"lrpd-demonstration\",\"version\":1,\"source\":\"learn_file bench\",\"frames\":["
    )
    .expect("write");
    for (i, r) in rows.iter().enumerate() {
        write!(
            out,
            "{{\"t\":{},\"body\":[{},{}],\"body_yaw\":{},\"head_yaw\":{},\"hand\":[{},{},{}],\"visitor\":[{},{}],\"stand\":[{},{}]}}",
            v(r[0]), v(r[1]), v(r[2]), v(r[3]), v(r[4]), v(r[5]), v(r[6]), v(r[7]), v(r[8]), v(r[9]), v(r[10]), v(r[11])
        )
        .expect("write");
        writeln!(out, "{}", if i + 1 < rows.len() { "," } else { "" }).expect("write");
    }
    writeln!(out, "]}}").expect("write");
    out.flush().expect("flush");
}

/// The default marker map's markers placed from a row (millimetres), an
/// entity's markers all invalid when it is a dropout.
fn write_c3d(path: &Path, rows: &[Row]) {
    let map = MarkerMap::default();
    let labels: Vec<String> = map
        .body
        .iter()
        .cloned()
        .chain(["LFHD".to_string(), "RFHD".to_string(), map.hand.clone()])
        .chain(map.visitor.iter().cloned())
        .chain(match &map.stand {
            lrpd_core::demo::StandMarkers::Markers(m) => m.clone(),
            lrpd_core::demo::StandMarkers::Fixed(_) => Vec::new(),
        })
        .collect();
    let mut c3d = lrpd_core::demo::empty_c3d(
        &labels,
        100.0,
        u16::try_from(rows.len()).expect("at most 65535 frames"),
    );
    let point = |p: Option<[f64; 3]>| match p {
        Some([x, y, z]) => {
            let mut m = MarkerPoint::new(
                (x * 1000.0) as f32,
                (y * 1000.0) as f32,
                (z * 1000.0) as f32,
            );
            m.residual = 1.0;
            m
        }
        None => {
            let mut m = MarkerPoint::new(0.0, 0.0, 0.0);
            m.residual = -1.0;
            m
        }
    };
    for r in rows {
        let pair = |x: Option<f64>, y: Option<f64>| x.zip(y);
        let body = pair(r[1], r[2]).zip(r[3]);
        // Pelvis: left/right ±0.15 m across the heading, front/back ±0.1 m.
        let pelvis = |fwd: f64, left: f64| {
            body.map(|((x, y), yaw)| {
                let (s, c) = yaw.sin_cos();
                [x + fwd * c - left * s, y + fwd * s + left * c, 1.0]
            })
        };
        let head = |left: f64| {
            body.zip(r[4]).map(|(((x, y), _), yaw)| {
                let (s, c) = yaw.sin_cos();
                [x - left * s, y + left * c, 1.7]
            })
        };
        let mut row = vec![
            point(pelvis(0.1, 0.15)),
            point(pelvis(0.1, -0.15)),
            point(pelvis(-0.1, 0.15)),
            point(pelvis(-0.1, -0.15)),
            point(head(0.08)),
            point(head(-0.08)),
            point(r[5].zip(r[6]).zip(r[7]).map(|((x, y), z)| [x, y, z])),
            point(pair(r[8], r[9]).map(|(x, y)| [x, y, 1.7])),
            point(pair(r[10], r[11]).map(|(x, y)| [x, y, 1.1])),
        ];
        row.truncate(labels.len());
        c3d.points.push_row(row);
    }
    c3d.write_path(path.to_path_buf())
        .expect("c3dio writes the file");
}

/// One run: (wall seconds, peak KB).
fn run_once(codegen: &Path, file: &Path, out: &Path) -> (f64, u64) {
    let output = Command::new("/usr/bin/time")
        .args(["-f", "%e %M"])
        .arg(codegen)
        .arg("learn")
        .arg(file)
        .arg("-o")
        .arg(out)
        .output()
        .expect("/usr/bin/time runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "codegen learn {} failed:\n{stderr}",
        file.display()
    );
    let last = stderr.lines().last().unwrap_or_default();
    let mut it = last.split_whitespace();
    let s = it.next().and_then(|v| v.parse().ok()).unwrap_or(f64::NAN);
    let kb = it.next().and_then(|v| v.parse().ok()).unwrap_or(0);
    (s, kb)
}

fn main() {
    let args = parse_args();
    std::fs::create_dir_all(&args.dir).expect("bench directory");
    let mut base = None;
    let mut files = Vec::new();
    for &minutes in &args.minutes {
        let mut rows = None;
        for ext in ["csv", "json", "c3d"] {
            let path = args.dir.join(format!("demo-{minutes}min.{ext}"));
            let frames = (minutes * 6000.0).round() as usize;
            if ext == "c3d" && frames > usize::from(u16::MAX) {
                continue;
            }
            if !path.exists() {
                let base = base.get_or_insert_with(base_rows);
                let rows = rows.get_or_insert_with(|| tiled(base, minutes));
                match ext {
                    "csv" => write_csv(&path, rows),
                    "json" => write_json(&path, rows),
                    _ => write_c3d(&path, rows),
                }
            }
            files.push((minutes, ext, path));
        }
    }
    if args.generate_only {
        for (_, _, f) in &files {
            println!("{}", f.display());
        }
        return;
    }
    println!(
        "codegen learn, whole process, best / median of {} runs ({})",
        args.runs,
        args.codegen.display()
    );
    println!("| length | format | file | best s | median s | peak MB (max) |");
    println!("|---|---|---|---|---|---|");
    for (minutes, ext, file) in &files {
        let out = args.dir.join(format!("learned-{minutes}min-{ext}.pf"));
        let mut times = Vec::new();
        let mut peak = 0;
        for _ in 0..args.runs.max(1) {
            let (s, kb) = run_once(&args.codegen, file, &out);
            times.push(s);
            peak = peak.max(kb);
        }
        times.sort_by(f64::total_cmp);
        let size = std::fs::metadata(file).map(|m| m.len()).unwrap_or(0);
        println!(
            "| {minutes} min | {ext} | {:.1} MB | {:.2} | {:.2} | {:.0} |",
            size as f64 / 1e6,
            times[0],
            times[times.len() / 2],
            peak as f64 / 1024.0
        );
    }
}
