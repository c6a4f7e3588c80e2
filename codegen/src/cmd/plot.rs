//! `codegen plot`: the activation timeline and the top-down trajectory
//! figures, SVG or PNG by the output's extension.

use std::path::{Path, PathBuf};

use clap::{Parser, Subcommand};
use lrpd_core::demo::Demonstration;
use lrpd_core::report::{Report, IDLE};
use playful::Program;
use stand_sim::{plot_timeline, plot_top_down, PlotError, Timeline, TimelineSample, TopDown};

use crate::error::{CliError, Result};
use crate::input::{self, parse_visitor, VisitorSpec};
use crate::output::Staged;
use crate::score;

/// Draws a figure (SVG or PNG, by the output's extension).
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// Which figure.
    #[command(subcommand)]
    pub figure: Figure,
}

/// The figures.
#[derive(Debug, Subcommand)]
pub enum Figure {
    /// The activation timeline: per resource, what runs at each visitor–stand
    /// distance. From a demonstration replayed through a script (--demo and
    /// --script), or from a learning report (--report: the decoded activations).
    Timeline {
        /// A demonstration (CSV, JSON or C3D).
        #[arg(long, requires = "script", conflicts_with = "report")]
        demo: Option<PathBuf>,
        /// The script replayed on the demonstration's d.
        #[arg(long, requires = "demo")]
        script: Option<PathBuf>,
        /// The marker map of a C3D demonstration (docs/marker-maps.md).
        #[arg(long, requires = "demo", value_name = "MAP.json")]
        markers: Option<PathBuf>,
        /// A report written by `codegen learn --report`.
        #[arg(long, required_unless_present = "demo")]
        report: Option<PathBuf>,
        /// The figure, `.svg` or `.png`.
        #[arg(short, long, value_name = "FIGURE.svg|png")]
        output: PathBuf,
    },
    /// The corridor from above: the Pepper running a script, and the visitor.
    Trajectory {
        /// The script.
        script: PathBuf,
        /// The visitor: `approach`, `pass-by`, `return` or a `t,x,y` track CSV.
        #[arg(long, value_parser = parse_visitor, value_name = "approach|pass-by|return|TRACK.csv")]
        visitor: VisitorSpec,
        /// Seed of the visitor's variation.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Duration, s (default 40 for scripted visitors, the track's length for tracks).
        #[arg(long)]
        seconds: Option<f64>,
        /// The figure, `.svg` or `.png`.
        #[arg(short, long, value_name = "FIGURE.svg|png")]
        output: PathBuf,
    },
}

/// The labels `program` commands when replayed over `d`, as a timeline.
pub fn replay_timeline(program: &Program, d: &[f64]) -> Result<Timeline> {
    let lib = &program.library;
    let feature = lib
        .feature("d")
        .ok_or_else(|| CliError::input("the library has no feature `d`"))?;
    let samples = d
        .iter()
        .zip(score::sweep(program, feature, d))
        .map(|(&d, cmds)| TimelineSample {
            d,
            labels: cmds
                .into_iter()
                .map(|c| c.map(|(p, t)| if t.is_empty() { p } else { format!("{p} {t}") }))
                .collect(),
        })
        .collect();
    Ok(Timeline {
        resources: score::resource_names(program),
        samples,
    })
}

/// A demonstration's visitor–stand distance per frame.
pub fn demo_d(demo: &Demonstration) -> Vec<f64> {
    demo.frames.iter().map(|f| f.d()).collect()
}

/// The decoded activations of a report as a timeline (`d` interpolated
/// linearly within each segment).
pub fn report_timeline(report: &Report) -> Timeline {
    report_timeline_of(report, 0..report.frames)
}

/// [`report_timeline`] of the report's frames `frames` only (of a pooled
/// report: one of its demonstrations).
pub fn report_timeline_of(report: &Report, frames: std::ops::Range<usize>) -> Timeline {
    let n = frames.end.min(report.frames);
    let mut d = vec![f64::NAN; n];
    let mut labels = vec![vec![None; report.resources.len()]; n];
    for (r, res) in report.resources.iter().enumerate() {
        for seg in &res.segments {
            let end = seg.end.min(n.saturating_sub(1));
            for i in seg.start..=end {
                let frac = if seg.end > seg.start {
                    (i - seg.start) as f64 / (seg.end - seg.start) as f64
                } else {
                    0.0
                };
                if let Some(slot) = d.get_mut(i) {
                    if slot.is_nan() {
                        *slot = seg.d[0] + frac * (seg.d[1] - seg.d[0]);
                    }
                }
                if let Some(row) = labels.get_mut(i) {
                    row[r] = (!seg.association.is_empty()
                        && seg.association != IDLE
                        && res.states.contains(&seg.association))
                    .then(|| seg.association.clone());
                }
            }
        }
    }
    let samples = d
        .into_iter()
        .zip(labels)
        .skip(frames.start)
        .filter(|(d, _)| d.is_finite())
        .map(|(d, labels)| TimelineSample { d, labels })
        .collect();
    Timeline {
        resources: report
            .resources
            .iter()
            .map(|r| r.resource.clone())
            .collect(),
        samples,
    }
}

/// Which format a figure path asks for.
fn is_png(path: &Path) -> Result<bool> {
    match path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .as_deref()
    {
        Some("png") => Ok(true),
        Some("svg") => Ok(false),
        _ => Err(CliError::usage(format!(
            "{}: a figure must end in .svg or .png",
            path.display()
        ))),
    }
}

fn plot_err(e: PlotError) -> CliError {
    CliError::input(e.to_string())
}

/// Draws with `draw(svg, png)` into `output` only (the other format goes to
/// a scratch file), atomically.
pub(crate) fn one_figure(
    output: &Path,
    draw: impl FnOnce(&Path, &Path) -> std::result::Result<(), PlotError>,
) -> Result<()> {
    let png = is_png(output)?;
    let mut staged = Staged::new();
    let dest = staged.path_for(output)?;
    let (scratch, _keep) = staged.scratch(output, if png { "svg" } else { "png" })?;
    if png {
        draw(&scratch, &dest).map_err(plot_err)?;
    } else {
        draw(&dest, &scratch).map_err(plot_err)?;
    }
    staged.commit()
}

/// Draws `timeline` to `svg` and `png`, atomically.
pub fn timeline_both(timeline: &Timeline, title: &str, svg: &Path, png: &Path) -> Result<Staged> {
    let mut staged = Staged::new();
    let (s, p) = (staged.path_for(svg)?, staged.path_for(png)?);
    plot_timeline(timeline, title, &s, &p).map_err(plot_err)?;
    Ok(staged)
}

/// Draws `top` to `svg` and `png`, atomically.
pub fn top_down_both(top: &TopDown, title: &str, svg: &Path, png: &Path) -> Result<Staged> {
    let mut staged = Staged::new();
    let (s, p) = (staged.path_for(svg)?, staged.path_for(png)?);
    plot_top_down(top, title, &s, &p).map_err(plot_err)?;
    Ok(staged)
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    match &args.figure {
        Figure::Timeline {
            demo,
            script,
            markers,
            report,
            output,
        } => {
            is_png(output)?;
            let (timeline, title) = match (demo, script, report) {
                (Some(demo), Some(script), _) => {
                    let program = input::script(script, &input::library(None)?)?;
                    let map = input::marker_map_opt(markers.as_deref())?;
                    let d = demo_d(&input::demonstration_with(demo, map.as_ref())?);
                    (
                        replay_timeline(&program, &d)?,
                        format!("{} replayed on {}", script.display(), demo.display()),
                    )
                }
                (_, _, Some(report)) => {
                    let text = input::read_text(report)?;
                    let r: Report = serde_json::from_str(&text).map_err(|e| {
                        CliError::input(format!(
                            "{}:{}:{}: not a learning report: {e}",
                            report.display(),
                            e.line(),
                            e.column()
                        ))
                    })?;
                    (
                        report_timeline(&r),
                        format!("decoded activations: {}", r.source),
                    )
                }
                _ => return Err(CliError::usage("give --demo and --script, or --report")),
            };
            one_figure(output, |svg, png| {
                plot_timeline(&timeline, &title, svg, png)
            })?;
            say!("wrote {}", output.display());
            Ok(())
        }
        Figure::Trajectory {
            script,
            visitor,
            seed,
            seconds,
            output,
        } => {
            is_png(output)?;
            let program = input::script(script, &input::library(None)?)?;
            let traj = score::robot_run(&program, visitor, *seed, *seconds)?;
            let top = TopDown::from_trajectory(&traj, "robot");
            let title = format!("{} — {} visitor", script.display(), visitor.name());
            one_figure(output, |svg, png| plot_top_down(&top, &title, svg, png))?;
            say!("wrote {}", output.display());
            Ok(())
        }
    }
}
