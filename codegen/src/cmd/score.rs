//! `codegen score`: fidelity of a learned script to a ground-truth script
//! (every definition lives in [`stand_sim::fidelity`]).

use std::path::PathBuf;

use clap::Parser;
use stand_sim::fidelity::{BehaviorThresholds, Fidelity, Sweep};
use stand_sim::Behavior;

use crate::error::{CliError, Result};
use crate::input::{self, parse_visitor, VisitorSpec};
use crate::score;

/// Scores a learned script against the ground truth, at two levels.
///
/// Behavior level (closed loop, per scenario): the share of ticks on which
/// the Pepper running the learned script and the one running the truth are
/// within 0.25 m, 30° of heading, 30° of gaze and 0.25 m of hand
/// (`behavior_agreement`); the behavior is reproduced at >= 90 %, and the
/// strategy is reproduced when it is in every scenario. Command level: per
/// resource, the share of ticks with the same command or one that moves the
/// robot identically; open loop over a sweep of d (`--range`, default
/// 6.0 -> 0.0 by 0.005): `structure_match` (same associations and outermost
/// branch uses), `max_boundary_error_m` (largest Hausdorff distance between
/// the d values where an association switches), per-resource agreement.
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
    /// The range of d the open-loop measures sweep, `LO:HI` in metres (e.g.
    /// the demonstration's range; default 0:6).
    #[arg(long, value_parser = parse_range, value_name = "LO:HI")]
    pub range: Option<Sweep>,
    /// Print the metrics as JSON.
    #[arg(long)]
    pub json: bool,
}

/// clap value parser for `--range`: `LO:HI`, finite, LO < HI.
fn parse_range(s: &str) -> std::result::Result<Sweep, String> {
    let (lo, hi) = s
        .split_once(':')
        .ok_or_else(|| format!("expected `LO:HI` (e.g. 0.5:5.0), found `{s}`"))?;
    let number = |v: &str| match v.trim().parse::<f64>() {
        Ok(n) if n.is_finite() => Ok(n),
        _ => Err(format!("`{v}` is not a finite number")),
    };
    let (lo, hi) = (number(lo)?, number(hi)?);
    if !(hi > lo && hi - lo <= 1000.0) {
        return Err(format!(
            "expected LO < HI, at most 1000 m apart, found {lo}:{hi}"
        ));
    }
    Ok(Sweep::over(lo, hi))
}

/// The three scripted scenarios.
pub fn all_scenarios() -> Vec<VisitorSpec> {
    [Behavior::Approach, Behavior::PassBy, Behavior::Return]
        .into_iter()
        .map(VisitorSpec::Scripted)
        .collect()
}

/// A human-readable rendering of `s`.
pub fn render(s: &Fidelity) -> String {
    let o = &s.open;
    let mut out = format!("structure_match: {}\n", o.structure.structure_match);
    for a in &o.structure.missing_associations {
        out.push_str(&format!("  missing: {a}\n"));
    }
    for a in &o.structure.extra_associations {
        out.push_str(&format!("  extra:   {a}\n"));
    }
    for b in &o.structure.missing_branches {
        out.push_str(&format!("  missing branch use: {b}\n"));
    }
    for b in &o.structure.extra_branches {
        out.push_str(&format!("  extra branch use:   {b}\n"));
    }
    let sw = &o.sweep;
    match o.max_boundary_error_m {
        Some(e) => out.push_str(&format!("max_boundary_error_m: {e:.2}\n")),
        None => out.push_str("max_boundary_error_m: none (no shared association)\n"),
    }
    out.push_str(&format!(
        "open loop (sweep of d {:.2} -> {:.2} by {}):\n",
        sw.from, sw.to, sw.step
    ));
    for r in &o.open_loop {
        out.push_str(&format!(
            "  {:<20} {:5.1}%\n",
            r.resource,
            100.0 * r.agreement
        ));
    }
    let t = BehaviorThresholds::default();
    out.push_str(&format!(
        "closed loop (behavior: position <= {} m, heading <= {} deg, gaze <= {} deg, hand <= {} m; reproduced on >= {:.0}% of ticks):\n",
        t.position_m,
        t.heading_deg,
        t.gaze_deg,
        t.hand_m,
        100.0 * t.min_agreement
    ));
    for c in &s.closed_loop {
        out.push_str(&format!(
            "  {:<10} seed {:<3} behavior {:5.1}% reproduced: {:<5} | commands {:5.1}% (lowest resource {:5.1}%) | distance mean {:.2} m, max {:.2} m\n",
            c.scenario,
            c.seed,
            100.0 * c.behavior_agreement,
            c.behavior_reproduced,
            100.0 * c.command_agreement,
            100.0 * c.min_command_agreement(),
            c.mean_distance_m,
            c.max_distance_m,
        ));
    }
    out.push_str(&format!(
        "behavior agreement (mean): {:.1}%\n",
        100.0 * s.behavior_agreement
    ));
    out.push_str(&format!(
        "strategy reproduced (behavior level, every scenario): {}\n",
        s.strategy_reproduced
    ));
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
    let sweep = args.range.unwrap_or_default();
    let s = score::score(&learned, &truth, &scenarios, args.seed, &sweep)?;
    if args.json {
        let text = serde_json::to_string_pretty(&s).map_err(|e| CliError::input(e.to_string()))?;
        say!("{text}");
    } else {
        say_raw!("{}", render(&s));
    }
    Ok(())
}
