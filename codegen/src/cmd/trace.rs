//! `codegen trace`: the reference interpreter ticked over a sweep of one
//! feature, as CSV.

use std::path::PathBuf;

use clap::Parser;

use crate::error::{CliError, Result};
use crate::score::{resource_names, sweep, sweep_values};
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

/// Formats a number: rounded to 1e-6, shortest form.
pub fn num(v: f64) -> String {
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
    let values = sweep_values(sw.from, sw.to, sw.step);
    let samples = sweep(&program, feature, &values);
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
