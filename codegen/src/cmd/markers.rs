//! `codegen markers`: what a C3D recording holds (markers and their
//! subjects, rate, frames, units, processor, analog channels, dropouts), to
//! write a marker map for it.

use std::path::PathBuf;

use clap::Parser;
use lrpd_core::demo::Recording;
use serde_json::json;

use crate::error::{CliError, Result};
use crate::input;

/// Lists what a C3D recording holds.
///
/// Prints the point rate, the frame count, the units, the processor type,
/// the analog channels, and for each marker its name, its subject (the
/// prefix before `:` that Vicon Nexus and others add: `Subject:LASI`) and
/// the share of frames in which it is missing. Problems that do not stop
/// the points from being read (analog data, force platforms) are printed
/// as warnings. Write a marker map from this (docs/marker-maps.md).
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The recording (`.c3d`).
    pub recording: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// The marker name without its subject prefix, and the subject.
fn split(label: &str) -> (&str, Option<&str>) {
    match Recording::subject_of(label) {
        Some(subject) => (&label[subject.len() + 1..], Some(subject)),
        None => (label, None),
    }
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let path = &args.recording;
    let is_c3d = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("c3d"));
    if !is_c3d {
        return Err(CliError::input(format!(
            "{}: not a .c3d recording (markers lists the markers of motion-capture files)",
            path.display()
        )));
    }
    let rec = input::recording(path)?;
    let frames = rec.frames();
    let seconds = frames as f64 / rec.rate;
    if args.json {
        let markers: Vec<_> = rec
            .labels
            .iter()
            .enumerate()
            .map(|(i, label)| {
                let (name, subject) = split(label);
                json!({
                    "label": label,
                    "name": name,
                    "subject": subject,
                    "missing": rec.missing_share(i),
                })
            })
            .collect();
        let value = json!({
            "file": path.display().to_string(),
            "rate": rec.rate,
            "frames": frames,
            "seconds": seconds,
            "units": rec.units,
            "metres_per_unit": rec.scale,
            "processor": rec.processor.name(),
            "markers": markers,
            "analog": {"channels": rec.analog_labels, "rate": rec.analog_rate},
            "warnings": rec.warnings,
        });
        let text = serde_json::to_string_pretty(&value)
            .map_err(|e| CliError::input(format!("cannot serialize: {e}")))?;
        say!("{text}");
        return Ok(());
    }
    say!("{}", path.display());
    say!(
        "  {} markers, {frames} frames at {} Hz ({seconds:.2} s), units {} ({} m per unit), processor {}",
        rec.labels.len(),
        rec.rate,
        if rec.units.is_empty() { "mm" } else { &rec.units },
        rec.scale,
        rec.processor.name()
    );
    if rec.analog_labels.is_empty() {
        say!("  analog: none");
    } else {
        say!(
            "  analog: {} channels at {} Hz: {}",
            rec.analog_labels.len(),
            rec.analog_rate,
            rec.analog_labels.join(", ")
        );
    }
    let mut subjects: Vec<(String, usize)> = Vec::new();
    for label in &rec.labels {
        let s = split(label).1.unwrap_or("").to_string();
        match subjects.iter_mut().find(|(n, _)| *n == s) {
            Some(entry) => entry.1 += 1,
            None => subjects.push((s, 1)),
        }
    }
    let described: Vec<String> = subjects
        .iter()
        .map(|(s, n)| {
            if s.is_empty() {
                format!("{n} without a subject prefix")
            } else {
                format!("{s} ({n})")
            }
        })
        .collect();
    say!("  subjects: {}", described.join(", "));
    let width = rec
        .labels
        .iter()
        .map(|l| split(l).0.chars().count())
        .max()
        .unwrap_or(0)
        .max(6);
    say!("  {:<width$}  {:<12}  missing", "marker", "subject");
    for (i, label) in rec.labels.iter().enumerate() {
        let (name, subject) = split(label);
        say!(
            "  {name:<width$}  {:<12}  {:5.1}%",
            subject.unwrap_or("-"),
            100.0 * rec.missing_share(i)
        );
    }
    Ok(())
}
