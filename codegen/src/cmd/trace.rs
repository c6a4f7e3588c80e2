//! `codegen trace`: the reference interpreter ticked over a sweep of one
//! feature, as CSV.

use std::path::PathBuf;

use clap::Parser;

use crate::error::{CliError, Result};
use crate::score::{resource_names, sweep_recording, sweep_values};
use crate::{input, output};

/// Ticks the reference interpreter over a sweep of a feature.
///
/// Prints CSV `tick,FEATURE,resource,primitive,target`: one row per tick
/// and resource (library order), canonical primitive names, empty primitive
/// and target when the resource is free.
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The script.
    pub script: PathBuf,
    /// The sweep, `FEATURE=FROM:TO:STEP` (STEP > 0; FROM > TO sweeps down),
    /// e.g. `d=5.5:0.5:0.01`.
    #[arg(long, value_name = "FEATURE=FROM:TO:STEP")]
    pub sweep: String,
    /// Write to this file instead of standard output.
    #[arg(short, long, value_name = "TRACE.csv")]
    pub output: Option<PathBuf>,
    /// A library declaration file (default: the built-in Pepper library).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
    /// Makes every N-th tick's feature NaN (unknown), from tick N-1 on.
    #[arg(long, value_name = "N")]
    pub nan_every: Option<usize>,
    /// Evaluations that hold on every tick (comma-separated names; the
    /// others are false).
    #[arg(long = "true", value_name = "EVAL,EVAL", value_delimiter = ',')]
    pub truths: Vec<String>,
    /// Also write the tracer's full recording (features read, activations,
    /// winners) as a dump: CSV (`# playful-trace v1`) or JSON, by extension.
    #[arg(long, value_name = "DUMP.csv|json")]
    pub dump: Option<PathBuf>,
}

/// A parsed `--sweep`.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// The feature's name.
    pub feature: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Step (> 0).
    pub step: f64,
}

/// Parses `FEATURE=FROM:TO:STEP`.
pub fn parse_sweep(s: &str) -> Result<Sweep> {
    let bad = |why: &str| {
        CliError::usage(format!(
            "invalid --sweep `{s}`: {why} (expected FEATURE=FROM:TO:STEP, e.g. d=5.5:0.5:0.01)"
        ))
    };
    let (feature, range) = s.split_once('=').ok_or_else(|| bad("no `=`"))?;
    let parts: Vec<&str> = range.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("expected three numbers separated by `:`"));
    }
    let num = |p: &str| -> Result<f64> {
        match p.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(bad(&format!("`{p}` is not a finite number"))),
        }
    };
    let (from, to, step) = (num(parts[0])?, num(parts[1])?, num(parts[2])?);
    if step <= 0.0 {
        return Err(bad("the step must be positive"));
    }
    if (to - from).abs() / step > 1_000_000.0 {
        return Err(bad("more than a million ticks"));
    }
    if feature.trim().is_empty() {
        return Err(bad("no feature name"));
    }
    Ok(Sweep {
        feature: feature.trim().to_string(),
        from,
        to,
        step,
    })
}

/// Formats a number: rounded to 1e-6, shortest form; a value that is not
/// finite (a NaN feature: unknown) is an empty cell, never written as a
/// number.
pub fn num(v: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let r = (v * 1e6).round() / 1e6;
    if r == 0.0 {
        "0".to_string()
    } else {
        format!("{r}")
    }
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let sw = parse_sweep(&args.sweep)?;
    let library = input::library(args.library.as_deref())?;
    let program = input::script(&args.script, &library)?;
    let feature = program.library.feature(&sw.feature).ok_or_else(|| {
        let known: Vec<&str> = program
            .library
            .features
            .iter()
            .map(|f| f.name.as_str())
            .collect();
        CliError::input(format!(
            "--sweep: the library has no feature `{}` (it has: {})",
            sw.feature,
            known.join(", ")
        ))
    })?;
    let mut values = sweep_values(sw.from, sw.to, sw.step);
    if let Some(n) = args.nan_every {
        if n == 0 {
            return Err(CliError::usage("--nan-every must be at least 1"));
        }
        for (i, v) in values.iter_mut().enumerate() {
            if i % n == n - 1 {
                *v = f64::NAN;
            }
        }
    }
    let mut truths = Vec::new();
    for name in &args.truths {
        let e = program
            .library
            .evaluations
            .iter()
            .position(|e| e.name == *name)
            .ok_or_else(|| {
                CliError::input(format!("--true: the library has no evaluation `{name}`"))
            })?;
        truths.push(e);
    }
    let recording = sweep_recording(&program, feature, &values, &truths);
    let samples = recording.commands_named(&program);
    if let Some(path) = &args.dump {
        let text = if crate::cmd::replay::is_json(path) {
            crate::cmd::replay::to_json(&program, &recording)
        } else {
            recording.to_csv(&program)
        };
        output::write_atomic(path, text.as_bytes())?;
    }
    let resources = resource_names(&program);
    let mut out = format!("tick,{},resource,primitive,target\n", sw.feature);
    for (tick, (v, cmds)) in values.iter().zip(&samples).enumerate() {
        for (r, name) in resources.iter().enumerate() {
            let (p, t) = cmds.get(r).cloned().flatten().unwrap_or_default();
            out.push_str(&format!("{tick},{},{name},{p},{t}\n", num(*v)));
        }
    }
    match &args.output {
        Some(path) => output::write_atomic(path, out.as_bytes()),
        None => {
            say_raw!("{out}");
            Ok(())
        }
    }
}
