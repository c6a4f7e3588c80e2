//! Development tool: reads every `.c3d` file of a folder (the c3d.org
//! sample library, `../shared/data/c3d-samples`) and prints, per file,
//! what the reader makes of it and how long it took. Not used by the tests.
//!
//! `cargo run -p lrpd-core --example c3d_samples -- FOLDER`

use std::time::Instant;

fn main() {
    let Some(dir) = std::env::args().nth(1) else {
        eprintln!("usage: c3d_samples FOLDER");
        std::process::exit(2);
    };
    let mut paths: Vec<_> = match std::fs::read_dir(&dir) {
        Ok(entries) => entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("c3d")))
            .collect(),
        Err(e) => {
            eprintln!("{dir}: {e}");
            std::process::exit(1);
        }
    };
    paths.sort();
    let (mut read, mut refused, mut slowest) = (0, 0, 0.0f64);
    for p in paths {
        let name = p
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let Ok(bytes) = std::fs::read(&p) else {
            println!("{name}\tcannot read");
            continue;
        };
        let t = Instant::now();
        let r = lrpd_core::demo::read_recording(&bytes);
        let ms = t.elapsed().as_secs_f64() * 1e3;
        slowest = slowest.max(ms);
        match r {
            Ok(rec) => {
                read += 1;
                println!(
                    "{name}\treads: {} points x {} frames, {} ({}), {} analog, {:.1} ms{}",
                    rec.labels.len(),
                    rec.frames(),
                    rec.units,
                    rec.processor.name(),
                    rec.analog_labels.len(),
                    ms,
                    rec.warnings
                        .iter()
                        .map(|w| format!("\n\twarning: {w}"))
                        .collect::<String>()
                );
            }
            Err(e) => {
                refused += 1;
                println!("{name}\trefuses: {e}\t{ms:.1} ms");
            }
        }
    }
    println!("read {read}, refused {refused}, slowest {slowest:.1} ms");
}
