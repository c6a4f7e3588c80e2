//! `codegen convert`: a C3D recording through a marker map to the
//! demonstration file the learner would see, to check the mapping.

use std::path::PathBuf;

use clap::Parser;
use lrpd_core::demo;

use crate::error::{CliError, Result};
use crate::{input, output};

/// Converts a C3D recording to a demonstration CSV or JSON file.
///
/// The output holds exactly what the learner takes from the recording: the
/// schema columns (t, body_x, body_y, body_yaw, head_yaw, hand_x..z,
/// visitor_x/y, stand_x/y), in metres and radians, yaws in the world frame,
/// time from 0 at the point rate, and a missing marker left as an empty cell
/// (`null` in JSON), which the readers fill as they do for the recording.
/// What the learner would refuse (a gap too long, an implausible scene) is
/// printed as a warning; the file is still written, to be looked at.
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The recording (`.c3d`).
    pub recording: PathBuf,
    /// The marker map (JSON; see docs/marker-maps.md). Default: Plug-in
    /// Gait names plus `VISITOR` and `STAND` markers.
    #[arg(long, value_name = "MAP.json")]
    pub markers: Option<PathBuf>,
    /// Where to write the demonstration: `.csv` or `.json` (by extension).
    #[arg(short, long, value_name = "DEMO.csv|DEMO.json")]
    pub output: PathBuf,
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let path = &args.recording;
    if demo::Format::from_path(path).ok() != Some(demo::Format::C3d) {
        return Err(CliError::input(format!(
            "{}: not a .c3d recording (convert maps the markers of motion-capture files)",
            path.display()
        )));
    }
    output::check_not_input(&args.output)?;
    let format = output::demo_format(&args.output)?;
    let map = input::marker_map_opt(args.markers.as_deref())?.unwrap_or_default();
    let rec = input::recording(path)?;
    let in_file = |e: demo::DemoError| CliError::input(e.with_path(path).to_string());
    let rows = rec.rows(&map).map_err(in_file)?;
    let name = path.display().to_string();
    // What the learner would make of it.
    let learner_sees = rec.demonstration(&map, demo::DEFAULT_MAX_GAP);
    match &learner_sees {
        Ok(d) => {
            if let Err(e) = demo::check_plausible(d) {
                note!("warning: learn would refuse it: {}", e.with_path(path));
            }
        }
        Err(e) => note!("warning: learn would refuse it: {e}"),
    }
    let dropouts = rows
        .iter()
        .flat_map(|r| r.iter())
        .filter(|v| v.is_none())
        .count();
    let table = stand_sim::MocapTable {
        source: name.clone(),
        rows,
    };
    let bytes = output::demonstration_bytes(&args.output, format, &table)?;
    output::write_atomic(&args.output, &bytes)?;
    say!(
        "wrote {} ({} frames, {:.2} s, {dropouts} empty cells) from {name}",
        args.output.display(),
        table.rows.len(),
        table.rows.len() as f64 / rec.rate
    );
    Ok(())
}
