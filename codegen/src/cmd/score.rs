//! `codegen score`: fidelity of a learned script to a ground-truth script
//! (see [`crate::score`] and [`stand_sim::metrics`] for the metrics).

use std::path::PathBuf;

use clap::Parser;
use stand_sim::visitor::Behavior;

use crate::error::{CliError, Result};
use crate::input::{self, parse_visitor, VisitorSpec};
use crate::score::{self, Score};

/// Scores a learned script against the ground truth.
///
/// `structure_match`: same associations and branch uses; `max_boundary_error_m`:
/// largest distance between matching activation boundaries over a sweep of
/// d; open loop: per resource, share of a sweep of d (6.0 → 0.0 by 0.005)
/// where both scripts command the same; closed loop: per scenario, share of
/// ticks in which the Pepper running each script does the same (per
/// resource and on all four), the mean and max distance between the two
/// robots, and whether the strategy is reproduced (every resource agrees on
/// ≥ 85 % of the ticks and the mean distance is ≤ 0.3 m).
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The learned script.
    pub learned: PathBuf,
    /// The ground-truth script.
    #[arg(long, value_name = "TRUTH.pf")]
    pub truth: PathBuf,
    /// Closed-loop scenarios (repeatable; default: approach, pass-by and return).
    #[arg(long, value_parser = parse_visitor, value_name = "approach|pass-by|return|TRACK.csv")]
    pub visitor: Vec<VisitorSpec>,
    /// Seed of the visitors.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print the metrics as JSON.
    #[arg(long)]
    pub json: bool,
}

/// The three scripted scenarios.
pub fn all_scenarios() -> Vec<VisitorSpec> {
    [Behavior::Approach, Behavior::PassBy, Behavior::Return]
        .into_iter()
        .map(VisitorSpec::Scripted)
        .collect()
}

/// A human-readable rendering of `s`.
pub fn render(s: &Score) -> String {
    let mut out = format!("structure_match: {}\n", s.structure_match);
    for a in &s.missing_associations {
        out.push_str(&format!("  missing: {a}\n"));
    }
    for a in &s.extra_associations {
        out.push_str(&format!("  extra:   {a}\n"));
    }
    match s.max_boundary_error_m {
        Some(e) => out.push_str(&format!("max_boundary_error_m: {e:.2}\n")),
        None => out.push_str("max_boundary_error_m: none (no shared association)\n"),
    }
    out.push_str("open loop (sweep of d 6.0 -> 0.0 by 0.005):\n");
    for o in &s.open_loop {
        out.push_str(&format!(
            "  {:<20} {:5.1}%\n",
            o.resource,
            100.0 * o.agreement
        ));
    }
    out.push_str("closed loop:\n");
    for c in &s.closed_loop {
        out.push_str(&format!(
            "  {:<10} agreement {:5.1}% (lowest resource {:5.1}%)  mean distance {:.2} m (max {:.2} m)  strategy reproduced: {}\n",
            c.scenario,
            100.0 * c.agreement,
            100.0 * c.min_resource_agreement(),
            c.mean_distance_m,
            c.max_distance_m,
            c.strategy_reproduced
        ));
    }
    out.push_str(&format!("strategy reproduced: {}\n", s.strategy_reproduced));
    out
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let library = input::library(None)?;
    let learned = input::script(&args.learned, &library)?;
    let truth = input::script(&args.truth, &library)?;
    let scenarios = if args.visitor.is_empty() {
        all_scenarios()
    } else {
        args.visitor.clone()
    };
    let s = score::score(&learned, &truth, &scenarios, args.seed)?;
    if args.json {
        let text = serde_json::to_string_pretty(&s).map_err(|e| CliError::input(e.to_string()))?;
        say!("{text}");
    } else {
        say_raw!("{}", render(&s));
    }
    Ok(())
}
