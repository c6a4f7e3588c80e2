//! The main job (`codegen` with no subcommand): the whole pipeline on the
//! built-in demonstration of demonstrator 1.
//!
//! The demonstration (`codegen/data/demonstrator1.csv`) is the simulator's
//! human demonstrator executing demonstrator 1's strategy — the paper's
//! Listing 2 as a complete script (`examples/scripts/demonstrator1.pf`) —
//! for an approaching visitor, the demonstrator walking in from the
//! entrance at a stroll (`stand_sim::scenario::DemonstratorSetup::from_entrance`:
//! the strategy's freeze is only visible while they are still on their way
//! to the intercept), made with
//!
//! ```text
//! cargo run -p codegen -- demonstrate examples/scripts/demonstrator1.pf \
//!     --visitor approach --seed 1 --start 0.5,2.5,0 --pace 0.15 \
//!     -o codegen/data/demonstrator1.csv
//! ```
//!
//! (a test regenerates it and compares). The job learns a script from it,
//! prints the script and a summary of what was detected, and writes into
//! the output directory:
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

/// The built-in demonstration (CSV).
pub const DEMONSTRATION: &str = include_str!("../../data/demonstrator1.csv");
/// Its name in messages.
pub const DEMONSTRATION_NAME: &str = "codegen/data/demonstrator1.csv";
/// The ground truth: demonstrator 1's strategy (the paper's Listing 2 as a complete script).
pub const TRUTH: &str = include_str!("../../../examples/scripts/demonstrator1.pf");
/// The seed the built-in demonstration was made with.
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
fn summary(report: &Report, fidelity: &Fidelity) -> String {
    let mut out = format!(
        "demonstration: {} frames, {:.1} s, d from {:.2} to {:.2} m\n",
        report.frames, report.duration_s, report.d_range[0], report.d_range[1]
    );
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
        "fit: {:.1}% of frames agree with the decoded activations\n",
        100.0 * report.fit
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
    if report.ambiguities.is_empty() {
        out.push_str(
            "identifiability: every learned segment is singled out by the demonstration\n",
        );
    } else {
        out.push_str("identifiability: the demonstration cannot tell apart\n");
        for a in &report.ambiguities {
            out.push_str(&format!("  {}\n", a.line()));
        }
    }
    out.push_str("fidelity to demonstrator 1's strategy (examples/scripts/demonstrator1.pf):\n");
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
    let demo = read_csv(DEMONSTRATION.as_bytes(), &LoadOptions::default())
        .map_err(|e| CliError::input(format!("{DEMONSTRATION_NAME}: {e}")))?;
    let learned = learn::learn(
        &demo,
        args.tolerance,
        learn::ClassifierKind::Segment,
        DEMONSTRATION_NAME,
    )?;
    let library = Library::pepper();
    let truth = input::compile("examples/scripts/demonstrator1.pf", TRUTH, &library)?;
    let sweep = Sweep::over(learned.report.d_range[0], learned.report.d_range[1]);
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
        &format!("the script learned from the built-in demonstration `{DEMONSTRATION_NAME}` (`learned.pf` beside this file; `codegen --out DIR`)"),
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
    say_raw!("{}", summary(&learned.report, &fidelity));

    let out = &args.out;
    output::ensure_dir(out)?;
    let file = |name: &str| -> PathBuf { out.join(name) };
    let mut staged = Vec::new();
    both(
        &mut staged,
        plot::timeline_both(
            &plot::report_timeline(&learned.report),
            "demonstration: decoded activations",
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
