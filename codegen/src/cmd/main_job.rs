//! The main job (`codegen` with no subcommand): the whole pipeline on the
//! built-in demonstrations of demonstrator 1.
//!
//! The demonstrations (`codegen/data/demonstrator1-realistic-*.csv`) are
//! one simulated person (the realistic human model, seed 3: perception
//! latency and error, per-switch reaction delays, human walking, stepping
//! turns, saccades, gait sway, motion-capture noise and dropouts) executing
//! demonstrator 1's strategy — the paper's Listing 2 as a complete script
//! (`examples/scripts/demonstrator1.pf`) — three times: for an approaching,
//! a passing-by and a returning visitor, made with
//!
//! ```text
//! cargo run -p codegen -- demonstrate examples/scripts/demonstrator1.pf \
//!     --visitor approach --seed 3 -o codegen/data/demonstrator1-realistic-approach.csv
//! ```
//!
//! and the same with `--visitor pass-by` and `--visitor return` (a test
//! regenerates them and compares). The job learns one script from the
//! three pooled, prints the script, what was detected and what the
//! demonstrations could not tell apart, and writes into the output
//! directory:
//!
//! | file | content |
//! |---|---|
//! | `learned.pf` | the learned script |
//! | `learned.rs` | the generated Rust module |
//! | `demonstration-timeline.{svg,png}` | the decoded activations of the demonstration |
//! | `robot-timeline.{svg,png}` | what the Pepper running the learned script does, approach scenario |
//! | `robot-approach.{svg,png}` | its trajectory, from above |
//! | `metrics.json` | the learning report and the fidelity to demonstrator 1's strategy |

use std::path::{Path, PathBuf};

use lrpd_core::demo::{read_csv, LoadOptions};
use lrpd_core::report::Report;
use playful::Library;
use serde::Serialize;
use stand_sim::Behavior;
use stand_sim::{Timeline, TopDown};

use crate::cmd::{learn, plot, rust, score as score_cmd};
use crate::error::{CliError, Result};
use crate::input::{self, VisitorSpec};
use crate::output::{self, Staged};
use crate::score;
use stand_sim::fidelity::{Fidelity, Sweep};

/// The built-in demonstrations (CSV), with their names in messages: one
/// realistic person, an approaching, a passing-by and a returning visitor.
pub const DEMONSTRATIONS: [(&str, &str); 3] = [
    (
        "codegen/data/demonstrator1-realistic-approach.csv",
        include_str!("../../data/demonstrator1-realistic-approach.csv"),
    ),
    (
        "codegen/data/demonstrator1-realistic-pass-by.csv",
        include_str!("../../data/demonstrator1-realistic-pass-by.csv"),
    ),
    (
        "codegen/data/demonstrator1-realistic-return.csv",
        include_str!("../../data/demonstrator1-realistic-return.csv"),
    ),
];
/// The ground truth: demonstrator 1's strategy (the paper's Listing 2 as a complete script).
pub const TRUTH: &str = include_str!("../../../examples/scripts/demonstrator1.pf");
/// The seed of the visitors the learned script is scored against.
pub const SEED: u64 = 1;

/// Options of the main job.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// Output directory of the main job.
    #[arg(long, value_name = "DIR", default_value = "lrpd-out")]
    pub out: PathBuf,
    /// Δ of the main job's learner, m.
    #[arg(long, value_name = "M", default_value_t = 0.3)]
    pub tolerance: f64,
}

/// What `metrics.json` holds.
#[derive(Debug, Serialize)]
struct Metrics<'a> {
    /// The learning report.
    report: &'a Report,
    /// Fidelity to demonstrator 1's strategy.
    fidelity: &'a Fidelity,
}

/// The summary printed after the script.
fn summary(report: &Report, fidelity: &Fidelity, warnings: &[String]) -> String {
    let mut out = format!(
        "demonstrations: {} pooled (one person; approaching, passing-by and returning visitors), {} frames, {:.1} s, d from {:.2} to {:.2} m\n",
        report.demonstrations, report.frames, report.duration_s, report.d_range[0], report.d_range[1]
    );
    for w in warnings {
        out.push_str(&format!("warning: {w}\n"));
    }
    out.push_str(&format!("associations ({}):\n", report.associations.len()));
    for a in &report.associations {
        let intervals: Vec<String> = a
            .intervals
            .iter()
            .map(|[lo, hi]| match (lo, hi) {
                (Some(lo), Some(hi)) => format!("[{lo:.1}, {hi:.1}]"),
                (None, Some(hi)) => format!("d < {hi:.1}"),
                (Some(lo), None) => format!("d > {lo:.1}"),
                (None, None) => "always".to_string(),
            })
            .collect();
        out.push_str(&format!(
            "  {:<20} {:<24} {}{}\n",
            a.resource,
            a.association,
            intervals.join(" ∪ "),
            a.branch
                .as_ref()
                .map(|b| format!("  (branch {b})"))
                .unwrap_or_default()
        ));
    }
    out.push_str(&format!("branches ({}):\n", report.branches.len()));
    for b in &report.branches {
        out.push_str(&format!(
            "  {} targeting {}: {}\n",
            b.name,
            b.target,
            b.members.join(", ")
        ));
    }
    out.push_str(&format!(
        "fit: {:.1}% of frames agree with the decoded activations, {:.1}% explained as well\n",
        100.0 * report.fit,
        100.0 * report.explained
    ));
    let delays: Vec<String> = report
        .delays
        .iter()
        .map(|d| format!("{} {:.2} s", d.resource, d.delay_s))
        .collect();
    out.push_str(&format!(
        "reaction delays (estimated per resource): {}\n",
        delays.join(", ")
    ));
    out.push_str(&format!("{}\n", report.calibration.lines("")));
    if report.ambiguities.is_empty() {
        out.push_str(
            "identifiability: every learned segment is singled out by the demonstrations\n",
        );
    } else {
        out.push_str("identifiability: the demonstrations cannot tell apart\n");
        for a in &report.ambiguities {
            out.push_str(&format!("  {}\n", a.line()));
        }
    }
    out.push_str("fidelity to demonstrator 1's strategy (examples/scripts/demonstrator1.pf; open loop over the corridor, d 6 -> 0 m):\n");
    for line in score_cmd::render(fidelity).lines() {
        out.push_str(&format!("  {line}\n"));
    }
    out
}

fn both(staged: &mut Vec<Staged>, s: Staged) {
    staged.push(s);
}

/// Runs the main job.
pub fn run(args: &Args) -> Result<()> {
    if !(args.tolerance.is_finite() && args.tolerance >= 0.0) {
        return Err(CliError::usage(format!(
            "--tolerance {}: expected a non-negative number",
            args.tolerance
        )));
    }
    let demos = DEMONSTRATIONS
        .iter()
        .map(|(name, text)| {
            read_csv(text.as_bytes(), &LoadOptions::default())
                .map_err(|e| CliError::input(format!("{name}: {e}")))
        })
        .collect::<Result<Vec<_>>>()?;
    let names: Vec<String> = DEMONSTRATIONS.iter().map(|(n, _)| n.to_string()).collect();
    let options = lrpd_core::LearnOptions {
        tolerance: args.tolerance,
        ..lrpd_core::LearnOptions::default()
    };
    let (learned, warnings) = learn::pooled(&demos, &names, &options)?;
    let library = Library::pepper();
    let truth = input::compile("examples/scripts/demonstrator1.pf", TRUTH, &library)?;
    // The truth is written for the corridor (the visitor within 6 m); the
    // pass-by and return recordings reach 65 m, where only standing is
    // seen (the identifiability lines say what it cannot tell apart).
    let sweep = Sweep::default();
    let fidelity = score::score(
        &learned.program,
        &truth,
        &score_cmd::all_scenarios(),
        SEED,
        &sweep,
    )?;
    let module = rust::module_text(
        &learned.program,
        &learned.text,
        "the script learned from the built-in demonstrations `codegen/data/demonstrator1-realistic-*.csv` (`learned.pf` beside this file; `codegen --out DIR`)",
    )?;
    let approach = VisitorSpec::Scripted(Behavior::Approach);
    let robot = score::robot_run(&learned.program, &approach, SEED, None)?;
    let metrics = serde_json::to_string_pretty(&Metrics {
        report: &learned.report,
        fidelity: &fidelity,
    })
    .map_err(|e| CliError::input(format!("cannot serialize the metrics: {e}")))?;

    say!("{}", learned.text.trim_end());
    say!();
    say_raw!("{}", summary(&learned.report, &fidelity, &warnings));

    let out = &args.out;
    output::ensure_dir(out)?;
    let file = |name: &str| -> PathBuf { out.join(name) };
    let mut staged = Vec::new();
    both(
        &mut staged,
        plot::timeline_both(
            &plot::report_timeline_of(&learned.report, 0..demos[0].frames.len()),
            "demonstration (the approach): decoded activations",
            &file("demonstration-timeline.svg"),
            &file("demonstration-timeline.png"),
        )?,
    );
    both(
        &mut staged,
        plot::timeline_both(
            &Timeline::from_trajectory(&robot),
            "Pepper running the learned script (approach)",
            &file("robot-timeline.svg"),
            &file("robot-timeline.png"),
        )?,
    );
    both(
        &mut staged,
        plot::top_down_both(
            &TopDown::from_trajectory(&robot, "robot"),
            "Pepper running the learned script (approach)",
            &file("robot-approach.svg"),
            &file("robot-approach.png"),
        )?,
    );
    for s in staged {
        s.commit()?;
    }
    write(&file("learned.pf"), &learned.text)?;
    write(&file("learned.rs"), &module)?;
    write(&file("metrics.json"), &(metrics + "\n"))?;
    say!();
    say!("wrote {}/{{learned.pf, learned.rs, metrics.json, *-timeline.{{svg,png}}, robot-approach.{{svg,png}}}}", out.display());
    Ok(())
}

fn write(path: &Path, text: &str) -> Result<()> {
    output::write_atomic(path, text.as_bytes())
}
