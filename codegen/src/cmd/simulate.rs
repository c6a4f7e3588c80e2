//! `codegen simulate`: the simulated Pepper executing a script through the
//! reference interpreter.

use std::path::PathBuf;

use clap::Parser;
use stand_sim::{Resource, Trajectory};

use crate::cmd::trace::num;
use crate::error::{CliError, Result};
use crate::input::{self, parse_visitor, VisitorSpec};
use crate::{output, score};

/// Simulates the Pepper robot executing a script.
///
/// Writes the trajectory as CSV: time, robot pose, head yaw, hand, visitor
/// position, visitor–stand distance `d`, and the command of every resource.
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The script.
    pub script: PathBuf,
    /// The visitor: `approach`, `pass-by`, `return` or a `t,x,y` track CSV.
    #[arg(long, value_parser = parse_visitor, value_name = "approach|pass-by|return|TRACK.csv")]
    pub visitor: VisitorSpec,
    /// Seed of the visitor's variation.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Duration, s (default 40 for scripted visitors, the track's length for tracks).
    #[arg(long)]
    pub seconds: Option<f64>,
    /// Where to write the trajectory CSV.
    #[arg(short, long, value_name = "TRAJ.csv")]
    pub output: PathBuf,
    /// A library declaration file (default: the built-in Pepper library).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
}

/// The trajectory as CSV text.
pub fn trajectory_csv(traj: &Trajectory) -> String {
    let mut out = String::from("t,x,y,yaw,head_yaw,hand_x,hand_y,hand_z,visitor_x,visitor_y,d");
    for r in Resource::ALL {
        out.push(',');
        out.push_str(r.name());
    }
    out.push('\n');
    for (k, d) in traj.ticks.iter().zip(traj.d()) {
        let cells = [
            k.t,
            k.pose.position.x,
            k.pose.position.y,
            k.pose.yaw,
            k.head_yaw,
            k.hand.x,
            k.hand.y,
            k.hand.z,
            k.visitor.x,
            k.visitor.y,
            d,
        ];
        let mut line: Vec<String> = cells.iter().map(|v| num(*v)).collect();
        for l in k.commands.labels() {
            line.push(l.map(|l| l.to_string()).unwrap_or_default());
        }
        out.push_str(&line.join(","));
        out.push('\n');
    }
    out
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    if let Some(s) = args.seconds {
        if !(s.is_finite() && s > 0.0 && s <= 3600.0) {
            return Err(CliError::usage(format!(
                "--seconds {s}: expected a duration in (0, 3600]"
            )));
        }
    }
    let library = input::library(args.library.as_deref())?;
    let program = input::script(&args.script, &library)?;
    let traj = score::robot_run(&program, &args.visitor, args.seed, args.seconds)?;
    output::write_atomic(&args.output, trajectory_csv(&traj).as_bytes())?;
    say!(
        "wrote {} ({} ticks, {:.1} s)",
        args.output.display(),
        traj.ticks.len(),
        traj.duration()
    );
    Ok(())
}
