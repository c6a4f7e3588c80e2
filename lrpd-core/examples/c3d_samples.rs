//! Development tool: reads every file of the c3d.org sample library that
//! the ezc3d 1.7.2 fixture lists (`tests/fixtures/c3d/ezc3d.json`) from
//! FOLDER, a copy of the library, and prints per file what the reader
//! makes of it and how long it took; then the figures: files read and
//! refused against ezc3d, the largest coordinate difference from ezc3d's
//! values, the slowest file. Exits with 1 when a file ezc3d reads is
//! refused, a coordinate differs by more than 1e-4 m or a file takes a
//! second. The tests check the files copied into the repository the same
//! way (`tests/c3d_samples.rs`).
//!
//! `cargo run --release -p lrpd-core --example c3d_samples -- FOLDER`

use std::path::Path;
use std::time::Instant;

use lrpd_core::demo::read_recording;

#[path = "../tests/c3d_common/mod.rs"]
mod c3d_common;
use c3d_common::{compare, ezc3d, misread, TOLERANCE_M};

fn main() {
    let Some(dir) = std::env::args().nth(1) else {
        eprintln!("usage: c3d_samples FOLDER");
        std::process::exit(2);
    };
    let all = ezc3d();
    let (mut read, mut refused, mut both, mut ezc3d_reads, mut compared) = (0, 0, 0, 0, 0);
    let (mut worst, mut worst_file, mut slowest) = (0.0f64, String::new(), (0.0f64, String::new()));
    let mut failures = Vec::new();
    for e in &all {
        let name = e["file"].as_str().unwrap_or_default().to_string();
        let Ok(bytes) = std::fs::read(Path::new(&dir).join(&name)) else {
            failures.push(format!("{name}: not in {dir}"));
            continue;
        };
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
    if worst > TOLERANCE_M {
        failures.push(format!(
            "coordinates differ by {worst:.3e} m > {TOLERANCE_M} m"
        ));
    }
    if slowest.0 >= 1.0 {
        failures.push(format!("{} takes {:.2} s", slowest.1, slowest.0));
    }
    if !failures.is_empty() {
        eprintln!("{}", failures.join("\n"));
        std::process::exit(1);
    }
}
