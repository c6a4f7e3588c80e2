//! `codegen demonstrate`: a synthetic demonstration of a human executing a
//! script, with ground-truth labels.

use std::path::PathBuf;

use clap::Parser;
use playful::Program;
use stand_sim::scenario::{demonstrate, demonstrate_with};
use stand_sim::{MocapNoise, Recording, WorldConfig};

use crate::error::{CliError, Result};
use crate::input::{self, parse_visitor, VisitorSpec};
use crate::output;

/// Simulates a human demonstrator executing a script.
///
/// The demonstrator reacts with a human's delay and imperfect control to a
/// slow visitor; the run is captured with motion-capture noise and dropouts
/// (empty cells) and written as a demonstration CSV. Everything is seeded:
/// one seed, one file.
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The script the demonstrator executes.
    pub script: PathBuf,
    /// The visitor: `approach`, `pass-by`, `return` or a `t,x,y` track CSV.
    #[arg(long, value_parser = parse_visitor, value_name = "approach|pass-by|return|TRACK.csv")]
    pub visitor: VisitorSpec,
    /// Seed of the visitor, the demonstrator and the capture noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Where to write the demonstration CSV.
    #[arg(short, long, value_name = "DEMO.csv")]
    pub output: PathBuf,
    /// Also write the ground-truth labels (CSV `t,resource,primitive,target`).
    #[arg(long, value_name = "LABELS.csv")]
    pub labels: Option<PathBuf>,
    /// A library declaration file (default: the built-in Pepper library).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
}

/// The recording of a demonstrator executing `program` for `visitor`.
pub fn record(program: &Program, visitor: &VisitorSpec, seed: u64) -> Result<Recording> {
    let noise = MocapNoise::seeded(seed);
    let rec = match visitor {
        VisitorSpec::Scripted(b) => demonstrate(program, *b, seed, &noise),
        VisitorSpec::Track(path) => {
            let world = WorldConfig::default();
            let mut v = input::track_visitor(path, &world)?;
            demonstrate_with(program, &world, &mut v, seed, &noise)
        }
    };
    rec.map_err(|e| CliError::input(e.to_string()))
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let library = input::library(args.library.as_deref())?;
    let program = input::script(&args.script, &library)?;
    let rec = record(&program, &args.visitor, args.seed)?;
    output::write_atomic(&args.output, rec.mocap.to_csv_string().as_bytes())?;
    if let Some(labels) = &args.labels {
        output::write_atomic(labels, rec.labels_csv_string().as_bytes())?;
    }
    say!(
        "wrote {} ({} frames, {:.1} s)",
        args.output.display(),
        rec.demonstration.frames.len(),
        rec.demonstration.frames.last().map_or(0.0, |f| f.t)
    );
    Ok(())
}
