//! `codegen demonstrate`: a synthetic demonstration of a human executing a
//! script, with ground-truth labels.

use std::path::PathBuf;

use clap::Parser;
use playful::Program;
use stand_sim::scenario::{default_setup, demonstrate_as, visitor_for, DemonstratorSetup};
use stand_sim::{HumanKind, Pose, Recording, WorldConfig};

use crate::error::{CliError, Result};
use crate::input::{self, parse_visitor, VisitorSpec};
use crate::output;

/// Simulates a human demonstrator executing a script.
///
/// `--human realistic` (the default): a person drawn from the seed who
/// perceives with a latency and a drifting error, reacts with per-switch
/// delays and moves with human walking, turning, gaze, arm and gait, for a
/// realistic pedestrian visitor (0.3-1.3 m/s). `--human ideal`: the robot's
/// controllers plus a constant reaction delay and noise, for a slow scripted
/// visitor. `--human wide`: the realistic person drawn from trait ranges
/// twice as wide (slower and quicker reactions, walkers, wavers; a held-out
/// population for the learner). The run is captured with motion-capture noise and dropouts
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
    /// Where to write the demonstration: `.csv`, `.json` or `.c3d` (by
    /// extension; `.c3d` is a motion-capture recording with the markers of
    /// --markers).
    #[arg(short, long, value_name = "DEMO.csv|DEMO.json|DEMO.c3d")]
    pub output: PathBuf,
    /// For a `.c3d` output: which markers to write (a marker map, see
    /// docs/marker-maps.md; default: Plug-in Gait names plus `VISITOR` and
    /// `STAND`). Learning the file back with the same map gives the
    /// demonstration.
    #[arg(long, value_name = "MAP.json")]
    pub markers: Option<PathBuf>,
    /// Also write the ground-truth labels (CSV `t,resource,primitive,target`).
    #[arg(long, value_name = "LABELS.csv")]
    pub labels: Option<PathBuf>,
    /// A library declaration file (default: the built-in Pepper library).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
    /// Which demonstrator model: `realistic` (default) or `ideal`.
    #[arg(long, value_parser = parse_human, default_value = "realistic", value_name = "realistic|ideal|wide")]
    pub human: HumanKind,
    /// Where the demonstrator starts, `x,y,yaw` (metres, radians; default:
    /// ideal: beside the stand, `4.7,2.2,0`; realistic: the entrance side,
    /// `0.5,2.5,0`, when the script's first walk goes to the stand or the
    /// intercept point, otherwise beside the stand).
    #[arg(long, value_parser = parse_pose, value_name = "X,Y,YAW")]
    pub start: Option<Pose>,
    /// The demonstrator's walking pace (peak speed), m/s (default: ideal: a
    /// human's full 1.3; realistic: the person's own, 0.6-1.3).
    #[arg(long, value_name = "M/S")]
    pub pace: Option<f64>,
}

/// clap value parser for `--human`.
fn parse_human(s: &str) -> std::result::Result<HumanKind, String> {
    HumanKind::from_name(s)
        .ok_or_else(|| format!("expected `realistic`, `ideal` or `wide`, found `{s}`"))
}

/// clap value parser for `--start`: three comma-separated finite numbers.
fn parse_pose(s: &str) -> std::result::Result<Pose, String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [x, y, yaw] = parts.as_slice() else {
        return Err(format!(
            "expected `x,y,yaw` (three numbers), found {} field(s)",
            parts.len()
        ));
    };
    let number = |name: &str, v: &str| -> std::result::Result<f64, String> {
        match v.parse::<f64>() {
            Ok(n) if n.is_finite() => Ok(n),
            _ => Err(format!("{name}: `{v}` is not a finite number")),
        }
    };
    Ok(Pose::new(
        number("x", x)?,
        number("y", y)?,
        number("yaw", yaw)?,
    ))
}

/// The recording of a `kind` demonstrator set up as `setup` executing
/// `program` for `visitor`.
pub fn record(
    kind: HumanKind,
    program: &Program,
    visitor: &VisitorSpec,
    setup: &DemonstratorSetup,
    seed: u64,
) -> Result<Recording> {
    let world = WorldConfig::default();
    let rec = match visitor {
        VisitorSpec::Scripted(b) => {
            let mut v =
                visitor_for(kind, *b, &world, seed).map_err(|e| CliError::input(e.to_string()))?;
            demonstrate_as(kind, program, &world, &mut *v, Some(setup), seed)
        }
        VisitorSpec::Track(path) => {
            let mut v = input::track_visitor(path, &world)?;
            demonstrate_as(kind, program, &world, &mut v, Some(setup), seed)
        }
    };
    rec.map_err(|e| CliError::input(e.to_string()))
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let library = input::library(args.library.as_deref())?;
    let program = input::script(&args.script, &library)?;
    output::check_not_input(&args.output)?;
    let format = output::demo_format(&args.output)?;
    let mut setup = default_setup(args.human, &program, &WorldConfig::default(), args.seed)
        .map_err(|e| CliError::input(e.to_string()))?;
    if let Some(start) = args.start {
        setup.start = start;
    }
    if let Some(pace) = args.pace {
        setup.pace = pace;
    }
    let rec = record(args.human, &program, &args.visitor, &setup, args.seed)?;
    let bytes = if format == output::DemoFormat::C3d {
        let map = input::marker_map_opt(args.markers.as_deref())?.unwrap_or_default();
        lrpd_core::demo::write_c3d(&rec.mocap.rows, &map)
            .map_err(|e| CliError::input(format!("{}: {e}", args.output.display())))?
    } else {
        if args.markers.is_some() {
            return Err(CliError::usage(
                "--markers names the markers of a .c3d output (-o DEMO.c3d)".to_string(),
            ));
        }
        output::demonstration_bytes(&args.output, format, &rec.mocap)?
    };
    output::write_atomic(&args.output, &bytes)?;
    if let Some(labels) = &args.labels {
        output::write_atomic(labels, rec.labels_csv_string().as_bytes())?;
    }
    say!(
        "wrote {} ({} demonstrator, {} frames, {:.1} s)",
        args.output.display(),
        args.human.name(),
        rec.demonstration.frames.len(),
        rec.demonstration.frames.last().map_or(0.0, |f| f.t)
    );
    Ok(())
}
