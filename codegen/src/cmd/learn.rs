//! `codegen learn`: a Playful script (and a learning report) from a
//! demonstration, or from every demonstration in a directory.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use clap::Parser;
use lrpd_core::demo::Demonstration;
use lrpd_core::{Evaluator, IntervalClassifier, LearnOptions, Learned, TreeClassifier};
use playful::Library;

use crate::error::{CliError, Result};
use crate::progress::Progress;
use crate::{input, output};

/// Learns a Playful script from a demonstration, or one script from
/// several pooled demonstrations of the same strategy.
///
/// DEMO is a CSV, JSON or C3D file (by extension). Several DEMOs are
/// pooled: one script is learned from all of them (different visitors,
/// start poses, people), and demonstrations that disagree with the pooled
/// script are reported. When DEMO is a directory, every demonstration file
/// in it is learned on its own, and -o (and --report) name directories:
/// `NAME.pf` (and `NAME.json`) per input; with --pool the directory's files
/// are pooled into one script instead.
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The demonstration file(s), or a directory of them.
    #[arg(required = true, num_args = 1..)]
    pub demo: Vec<PathBuf>,
    /// Pool the files of a directory into one script.
    #[arg(long)]
    pub pool: bool,
    /// Where to write the script (a directory when DEMO is one).
    #[arg(short, long, value_name = "SCRIPT.pf")]
    pub output: PathBuf,
    /// Δ: interval domains matching within this many metres are grouped
    /// into one branch.
    #[arg(long, value_name = "M", default_value_t = 0.3)]
    pub tolerance: f64,
    /// Also write the learning report as JSON (a directory when DEMO is one).
    #[arg(long, value_name = "REPORT.json")]
    pub report: Option<PathBuf>,
    /// How the `whenever` conditions are learned: `segment` (the default:
    /// the simplest segmentation of d per resource that explains the
    /// decoded activations, with each resource's reaction delay estimated),
    /// `interval` (the paper's intervals of d, majority per bin, 0.4 s delay)
    /// or `tree` (a depth-limited decision tree over d, 0.4 s delay).
    #[arg(long, value_enum, default_value_t = ClassifierKind::Segment)]
    pub classifier: ClassifierKind,
    /// Which markers of a C3D recording give the body, the yaws, the hand,
    /// the visitor and the stand (JSON; see docs/marker-maps.md). Default:
    /// Plug-in Gait names plus `VISITOR` and `STAND` markers. Ignored (with
    /// a warning) for CSV and JSON demonstrations.
    #[arg(long, value_name = "MAP.json")]
    pub markers: Option<PathBuf>,
    /// Decode the activations at this rate, Hz (0, the default: every
    /// frame): a recording sampled at least twice as fast is decoded at
    /// every k-th frame (`lrpd_core::LearnOptions::decode_rate_hz`). 50
    /// learns an hour at 100 Hz in about 0.6 of the time, and reproduces
    /// the demonstrated behavior in up to two runs in a hundred fewer (the
    /// README's "Speed, session 15").
    #[arg(long, value_name = "HZ", default_value_t = 0.0)]
    pub decode_rate: f64,
}

impl Args {
    /// The learner's options these arguments ask for.
    pub fn options(&self) -> LearnOptions {
        LearnOptions {
            tolerance: self.tolerance,
            decode_rate_hz: self.decode_rate,
            ..LearnOptions::default()
        }
    }
}

/// Which evaluation classifier learns the `whenever` conditions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ClassifierKind {
    /// `lrpd_core::Evaluator::Segments`, the segmentation of `d` (default).
    Segment,
    /// `lrpd_core::IntervalClassifier`.
    Interval,
    /// `lrpd_core::TreeClassifier`, depth 3.
    Tree,
}

/// Learns from `demo` with `options` and `classifier`; `name` names the
/// input in errors.
pub fn learn(
    demo: &Demonstration,
    options: &LearnOptions,
    classifier: ClassifierKind,
    name: &str,
) -> Result<Learned> {
    let evaluator = match classifier {
        ClassifierKind::Segment => Evaluator::default(),
        ClassifierKind::Interval => Evaluator::Intervals(IntervalClassifier::default()),
        ClassifierKind::Tree => Evaluator::Classifier(Arc::new(TreeClassifier::default())),
    };
    let options = LearnOptions {
        evaluator,
        ..options.clone()
    };
    lrpd_core::learn(demo, &Library::pepper(), &options)
        .map_err(|e| CliError::input(format!("{name}: cannot learn: {e}")))
}

/// The report as pretty JSON, with a `warnings` list.
pub fn report_json_with(learned: &Learned, warnings: &[String]) -> Result<String> {
    let err = |e: serde_json::Error| CliError::input(format!("cannot serialize the report: {e}"));
    let mut value = serde_json::to_value(&learned.report).map_err(err)?;
    if let Some(map) = value.as_object_mut() {
        map.insert("warnings".to_string(), serde_json::json!(warnings));
    }
    serde_json::to_string_pretty(&value)
        .map(|s| s + "\n")
        .map_err(err)
}

/// A fit below this is reported as a warning.
pub const LOW_FIT: f64 = 0.7;

/// Warnings about a learned script that is probably not what the user
/// wants: nothing learned, or a low fit.
pub fn warnings(learned: &Learned) -> Vec<String> {
    let mut out = Vec::new();
    if learned.report.associations.is_empty() {
        out.push(
            "nothing was learned: no association was detected in the demonstration (the script is empty)"
                .to_string(),
        );
    } else if learned.report.fit.is_nan() || learned.report.fit < LOW_FIT {
        out.push(format!(
            "low fit: the script commands what was detected on only {:.1}% of the frames (below {:.0}%)",
            100.0 * learned.report.fit,
            100.0 * LOW_FIT
        ));
    }
    out
}

fn learn_file(
    demo_path: &Path,
    script: &Path,
    report: Option<&Path>,
    args: &Args,
) -> Result<Learned> {
    let map = input::marker_map_opt(args.markers.as_deref())?;
    let demo = input::demonstration_unchecked_with(demo_path, map.as_ref())?;
    let name = demo_path.display().to_string();
    // The plausibility check runs beside the learner; its error (checked
    // first) is the one reported, exactly as when it ran before learning.
    let (plausible, learned) = std::thread::scope(|scope| {
        let check = scope.spawn(|| input::plausible(demo_path, &demo));
        let learned = learn(&demo, &args.options(), args.classifier, &name);
        let plausible = check
            .join()
            .unwrap_or_else(|_| input::plausible(demo_path, &demo));
        (plausible, learned)
    });
    plausible?;
    let learned = learned?;
    let warnings = warnings(&learned);
    for w in &warnings {
        note!("{name}: warning: {w}");
    }
    let json = report
        .map(|_| report_json_with(&learned, &warnings))
        .transpose()?;
    output::write_atomic(script, learned.text.as_bytes())?;
    if let (Some(path), Some(json)) = (report, json) {
        output::write_atomic(path, json.as_bytes())?;
    }
    Ok(learned)
}

/// What the learner could not identify, the reaction delays, the head's
/// share of the gaze and the gesturing arm's side, on stderr.
fn summary_notes(learned: &Learned) {
    let delays: Vec<String> = learned
        .report
        .delays
        .iter()
        .map(|d| format!("{} {:.2} s", d.resource, d.delay_s))
        .collect();
    if !delays.is_empty() {
        note!("reaction delays: {}", delays.join(", "));
    }
    for line in learned.report.calibration.lines("").lines() {
        note!("{line}");
    }
    for a in &learned.report.ambiguities {
        note!("cannot tell apart: {}", a.line());
    }
}

/// The files of the pooled inputs: the given files, or a directory's
/// demonstration files (label files skipped), sorted.
fn pooled_files(args: &Args) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for d in &args.demo {
        if d.is_dir() {
            let entries = std::fs::read_dir(d).map_err(|e| CliError::io(d, e))?;
            let mut found: Vec<PathBuf> = entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| is_demo_file(p) && !is_label_file(p))
                .collect();
            found.sort();
            files.extend(found);
        } else {
            files.push(d.clone());
        }
    }
    if files.is_empty() {
        return Err(CliError::input(
            "no demonstration files (.csv, .json, .c3d) to pool".to_string(),
        ));
    }
    Ok(files)
}

/// A pooled demonstration disagrees with the pooled script when the script
/// it gives alone commands something else on a resource for more than this
/// share of the pooled range of `d`.
pub const CONFLICT_BELOW: f64 = 0.8;

/// `learn A B C -o S.pf` (or `learn DIR --pool`): one script from all.
/// Learns one script from `demos` (named `names` in messages) with
/// `options`, and the warnings about it: [`warnings`], and each
/// demonstration that, learned alone, conflicts with the pooled script.
pub fn pooled(
    demos: &[Demonstration],
    names: &[String],
    options: &LearnOptions,
) -> Result<(Learned, Vec<String>)> {
    let library = Library::pepper();
    let learned = lrpd_core::learn_pooled(demos, &library, options)
        .map_err(|e| CliError::input(format!("{}: cannot learn: {e}", names.join(" + "))))?;
    let mut warnings = warnings(&learned);
    // Conflicts: each demonstration alone against the pooled script.
    let [lo, hi] = learned.report.d_range;
    let sweep = stand_sim::fidelity::Sweep::over(lo, hi);
    for (demo, name) in demos.iter().zip(names) {
        let Ok(alone) = lrpd_core::learn(demo, &library, options) else {
            warnings.push(format!("{name}: cannot be learned on its own"));
            continue;
        };
        if let Ok(open) = stand_sim::fidelity::open_loop(&alone.program, &learned.program, &sweep) {
            for r in open
                .open_loop
                .iter()
                .filter(|r| r.agreement < CONFLICT_BELOW)
            {
                warnings.push(format!(
                    "{name} conflicts with the pooled script on {}: alone it commands the same on only {:.0}% of d in [{lo:.1}, {hi:.1}]",
                    r.resource,
                    100.0 * r.agreement
                ));
            }
        }
    }
    Ok((learned, warnings))
}

fn run_pooled(args: &Args) -> Result<()> {
    if args.classifier != ClassifierKind::Segment {
        return Err(CliError::usage(
            "pooling learns with the segmentation (--classifier segment)".to_string(),
        ));
    }
    let files = pooled_files(args)?;
    let map = input::marker_map_opt(args.markers.as_deref())?;
    let demos = files
        .iter()
        .map(|f| input::demonstration_with(f, map.as_ref()))
        .collect::<Result<Vec<_>>>()?;
    let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
    let (learned, warnings) = pooled(&demos, &names, &args.options())?;
    for w in &warnings {
        note!("warning: {w}");
    }
    let json = args
        .report
        .as_ref()
        .map(|_| report_json_with(&learned, &warnings))
        .transpose()?;
    output::write_atomic(&args.output, learned.text.as_bytes())?;
    if let (Some(path), Some(json)) = (&args.report, json) {
        output::write_atomic(path, json.as_bytes())?;
    }
    say_raw!("{}", learned.text);
    note!(
        "wrote {} from {} pooled demonstrations (fit {:.1}%)",
        args.output.display(),
        demos.len(),
        100.0 * learned.report.fit
    );
    summary_notes(&learned);
    Ok(())
}

/// Whether `p` is a ground-truth label CSV (`codegen demonstrate --labels`),
/// which a directory of demonstrations may hold beside them.
fn is_label_file(p: &Path) -> bool {
    use std::io::BufRead;
    let Ok(f) = std::fs::File::open(p) else {
        return false;
    };
    let mut first = String::new();
    let _ = std::io::BufReader::new(f).read_line(&mut first);
    first.trim_end() == stand_sim::LABEL_COLUMNS.join(",")
}

fn is_demo_file(p: &Path) -> bool {
    p.is_file()
        && p.extension()
            .map(|e| {
                matches!(
                    e.to_string_lossy().to_ascii_lowercase().as_str(),
                    "csv" | "json" | "c3d"
                )
            })
            .unwrap_or(false)
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    if !(args.tolerance.is_finite() && args.tolerance >= 0.0) {
        return Err(CliError::usage(format!(
            "--tolerance {}: expected a non-negative number of metres",
            args.tolerance
        )));
    }
    if !(args.decode_rate.is_finite() && args.decode_rate >= 0.0) {
        return Err(CliError::usage(format!(
            "--decode-rate {}: expected a non-negative rate in Hz (0: every frame)",
            args.decode_rate
        )));
    }
    let single_dir = args.demo.len() == 1 && args.demo[0].is_dir();
    if args.demo.len() > 1 || (single_dir && args.pool) {
        return run_pooled(args);
    }
    let demo_dir = &args.demo[0];
    if !single_dir {
        let learned = learn_file(demo_dir, &args.output, args.report.as_deref(), args)?;
        say_raw!("{}", learned.text);
        note!(
            "wrote {} (fit {:.1}%)",
            args.output.display(),
            100.0 * learned.report.fit
        );
        summary_notes(&learned);
        return Ok(());
    }
    let args_demo = demo_dir;
    let entries = std::fs::read_dir(args_demo).map_err(|e| CliError::io(args_demo, e))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| is_demo_file(p))
        .collect();
    files.sort();
    files.retain(|f| {
        let labels = is_label_file(f);
        if labels {
            note!(
                "skipping {}: a label file, not a demonstration",
                f.display()
            );
        }
        !labels
    });
    if files.is_empty() {
        return Err(CliError::input(format!(
            "{}: no demonstration files (.csv, .json, .c3d) in this directory",
            args_demo.display()
        )));
    }
    if let Some(r) = &args.report {
        // Reports in the input folder would be read as demonstrations next time.
        if r.is_dir() && input::file_id(r) == input::file_id(args_demo) {
            return Err(CliError::input(format!(
                "--report {}: refusing to write reports into the folder of demonstrations, which is an input of the command (they would be read as demonstrations next time); choose another directory",
                r.display()
            )));
        }
    }
    output::ensure_dir(&args.output)?;
    if let Some(r) = &args.report {
        output::ensure_dir(r)?;
    }
    // Two inputs with one stem (`a.csv`, `a.c3d`) would write one `a.pf`.
    let mut by_stem: std::collections::HashMap<String, &PathBuf> = Default::default();
    for f in &files {
        let stem = f
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        if let Some(first) = by_stem.insert(stem.clone(), f) {
            return Err(CliError::input(format!(
                "{} and {} would both be learned into {stem}.pf; rename one of them",
                first.display(),
                f.display()
            )));
        }
    }
    let mut progress = Progress::new(files.len());
    let mut failures = Vec::new();
    for file in &files {
        let stem = file
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        progress.start(&file.display().to_string());
        let script = args.output.join(format!("{stem}.pf"));
        let report = args.report.as_ref().map(|r| r.join(format!("{stem}.json")));
        match learn_file(file, &script, report.as_deref(), args) {
            Ok(l) => progress.println(&format!(
                "{} -> {} (fit {:.1}%)",
                file.display(),
                script.display(),
                100.0 * l.report.fit
            )),
            Err(e) => {
                progress.println(&format!("error: {e}"));
                failures.push(e.message);
            }
        }
        progress.finish_one();
    }
    progress.finish();
    if failures.is_empty() {
        say!(
            "learned {} demonstrations into {}",
            files.len(),
            args.output.display()
        );
        Ok(())
    } else {
        Err(CliError::input(format!(
            "{} of {} demonstrations failed; nothing was written",
            failures.len(),
            files.len()
        )))
    }
}
