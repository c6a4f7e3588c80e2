//! `codegen replay`: a tracer dump (the ring buffer's CSV, or JSON) turned
//! into the activation timeline figure; also the JSON form of a dump.
//!
//! The CSV format is `playful_trace`'s (`# playful-trace v1`, documented in
//! docs/tracing.md). The JSON form holds the same: `{"format":
//! "playful-trace", "version": 1, "features": [NAME...], "resources":
//! [NAME...], "nodes": [{"name", "target", "resource", "parent"}...],
//! "events": [{"kind": "tick", "tick": N} | {"kind": "feature", "feature":
//! F, "value": V|null} | {"kind": "active", "node": N, "active": B} |
//! {"kind": "winner", "resource": R, "node": N|null, "changed": B}...]}`,
//! a non-finite value written as `null`.

use std::path::{Path, PathBuf};

use clap::Parser;
use playful::trace::{OwnedNames, Recorder, DUMP_MAGIC};
use playful::Program;
use serde::{Deserialize, Serialize};
use stand_sim::{plot_timeline, Timeline, TimelineSample};

use crate::cmd::plot::one_figure;
use crate::error::{CliError, Result};
use crate::input;

/// Draws the activation timeline of a recorded trace.
///
/// DUMP is what the ring-buffer recorder wrote (`Ring::write_csv`, CSV
/// starting `# playful-trace v1`) or its JSON form (`.json`), e.g. from
/// `codegen trace --dump`. Each tick becomes one sample at the value of the
/// feature `d` (or --feature); ticks where it is not finite are left out.
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The dump, `.csv` or `.json`.
    pub dump: PathBuf,
    /// The figure, `.svg` or `.png`.
    #[arg(short, long, value_name = "TIMELINE.svg|png")]
    pub output: PathBuf,
    /// The feature on the horizontal axis (default `d`, else the first).
    #[arg(long)]
    pub feature: Option<String>,
}

/// One node of a dump's header.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DumpNode {
    /// Canonical primitive or branch name.
    pub name: String,
    /// The command's (or fed, or inherited) target.
    pub target: Option<String>,
    /// The resource a motor node drives.
    pub resource: Option<usize>,
    /// The enclosing branch use.
    pub parent: Option<usize>,
}

/// One event of a dump.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum DumpEvent {
    /// A tick begins.
    Tick {
        /// Its number.
        tick: u64,
    },
    /// A feature read (`null`: not finite).
    Feature {
        /// Library index.
        feature: usize,
        /// The value.
        value: Option<f64>,
    },
    /// A node's activation.
    Active {
        /// Node index.
        node: usize,
        /// Whether active.
        active: bool,
    },
    /// A resource's winner.
    Winner {
        /// Resource index.
        resource: usize,
        /// The winning node, none when free.
        node: Option<usize>,
        /// Whether its command changed.
        changed: bool,
    },
}

/// A whole dump.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dump {
    /// `"playful-trace"`.
    pub format: String,
    /// 1.
    pub version: u32,
    /// Library features.
    pub features: Vec<String>,
    /// Library resources.
    pub resources: Vec<String>,
    /// The expanded tree.
    pub nodes: Vec<DumpNode>,
    /// The events, oldest first.
    pub events: Vec<DumpEvent>,
}

/// Whether a path names a JSON dump.
pub fn is_json(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

/// A host recording as a dump.
pub fn dump_of(program: &Program, recording: &Recorder) -> Dump {
    let (features, resources, nodes) = OwnedNames::new(program).with(|n| {
        (
            n.features.iter().map(|s| s.to_string()).collect(),
            n.resources.iter().map(|s| s.to_string()).collect(),
            n.nodes
                .iter()
                .map(|x| DumpNode {
                    name: x.name.to_string(),
                    target: x.target.map(str::to_string),
                    resource: x.resource,
                    parent: x.parent,
                })
                .collect(),
        )
    });
    let mut events = Vec::new();
    for (t, rec) in recording.ticks.iter().enumerate() {
        events.push(DumpEvent::Tick { tick: t as u64 });
        for &(feature, v) in &rec.features {
            events.push(DumpEvent::Feature {
                feature,
                value: v.is_finite().then_some(v),
            });
        }
        for (node, &active) in rec.active.iter().enumerate() {
            events.push(DumpEvent::Active { node, active });
        }
        for (resource, &(node, changed)) in rec.winners.iter().enumerate() {
            events.push(DumpEvent::Winner {
                resource,
                node,
                changed,
            });
        }
    }
    Dump {
        format: "playful-trace".into(),
        version: 1,
        features,
        resources,
        nodes,
        events,
    }
}

/// A host recording as a JSON dump.
pub fn to_json(program: &Program, recording: &Recorder) -> String {
    let mut s = serde_json::to_string_pretty(&dump_of(program, recording)).unwrap_or_default();
    s.push('\n');
    s
}

/// Reads a CSV dump; errors at `FILE:LINE:COL`.
pub fn parse_csv(name: &str, text: &str) -> Result<Dump> {
    let mut dump = Dump {
        format: "playful-trace".into(),
        version: 1,
        features: Vec::new(),
        resources: Vec::new(),
        nodes: Vec::new(),
        events: Vec::new(),
    };
    let mut seen_magic = false;
    for (ln, raw) in text.lines().enumerate() {
        let line = raw.trim_end_matches('\r');
        let lno = ln + 1;
        if !seen_magic {
            if line.trim().is_empty() {
                continue;
            }
            if line.trim() != DUMP_MAGIC {
                return Err(CliError::input(format!(
                    "{name}:{lno}:1: error: not a trace dump: expected `{DUMP_MAGIC}`"
                )));
            }
            seen_magic = true;
            continue;
        }
        if line.trim().is_empty() || line.starts_with('#') {
            continue;
        }
        // Fields with their 1-based columns.
        let mut fields: Vec<(usize, &str)> = Vec::new();
        let mut col = 1;
        for f in line.split(',') {
            fields.push((col, f));
            col += f.chars().count() + 1;
        }
        let end_col = col;
        let err =
            |c: usize, msg: String| CliError::input(format!("{name}:{lno}:{c}: error: {msg}"));
        let field = |i: usize| -> Result<(usize, &str)> {
            fields.get(i).copied().ok_or_else(|| {
                err(
                    end_col.saturating_sub(1).max(1),
                    format!("missing field {}", i + 1),
                )
            })
        };
        let index = |i: usize, what: &str, limit: Option<usize>| -> Result<usize> {
            let (c, f) = field(i)?;
            let v: usize = f
                .trim()
                .parse()
                .map_err(|_| err(c, format!("{what}: `{f}` is not an index")))?;
            if let Some(l) = limit {
                if v >= l {
                    return Err(err(
                        c,
                        format!("{what} {v} is out of range (the header declares {l})"),
                    ));
                }
            }
            Ok(v)
        };
        let opt_index = |i: usize, what: &str, limit: Option<usize>| -> Result<Option<usize>> {
            let (_, f) = field(i)?;
            if f.trim().is_empty() {
                Ok(None)
            } else {
                index(i, what, limit).map(Some)
            }
        };
        let flag = |i: usize| -> Result<bool> {
            let (c, f) = field(i)?;
            match f.trim() {
                "0" => Ok(false),
                "1" => Ok(true),
                _ => Err(err(c, format!("`{f}` is not 0 or 1"))),
            }
        };
        let arity = |n: usize| -> Result<()> {
            if fields.len() != n {
                let c = fields.get(n).map(|x| x.0).unwrap_or(end_col);
                return Err(err(
                    c,
                    format!("expected {n} fields, found {}", fields.len()),
                ));
            }
            Ok(())
        };
        let (_, kind) = field(0)?;
        let has_ticks = dump
            .events
            .iter()
            .any(|e| matches!(e, DumpEvent::Tick { .. }));
        match kind {
            "feature" | "resource" | "node" => {
                if has_ticks {
                    return Err(err(1, format!("a `{kind}` row after the first event")));
                }
                let expected = match kind {
                    "feature" => dump.features.len(),
                    "resource" => dump.resources.len(),
                    _ => dump.nodes.len(),
                };
                let i = index(1, kind, None)?;
                if i != expected {
                    return Err(err(
                        field(1)?.0,
                        format!("{kind} {i} out of order (expected {expected})"),
                    ));
                }
                match kind {
                    "feature" => {
                        arity(3)?;
                        dump.features.push(field(2)?.1.to_string());
                    }
                    "resource" => {
                        arity(3)?;
                        dump.resources.push(field(2)?.1.to_string());
                    }
                    _ => {
                        arity(6)?;
                        let target = field(3)?.1;
                        dump.nodes.push(DumpNode {
                            name: field(2)?.1.to_string(),
                            target: (!target.is_empty()).then(|| target.to_string()),
                            resource: opt_index(4, "resource", Some(dump.resources.len()))?,
                            parent: opt_index(5, "parent", None)?,
                        });
                    }
                }
            }
            "tick" => {
                arity(2)?;
                let (c, f) = field(1)?;
                let tick: u64 = f
                    .trim()
                    .parse()
                    .map_err(|_| err(c, format!("`{f}` is not a tick number")))?;
                dump.events.push(DumpEvent::Tick { tick });
            }
            "f" => {
                arity(3)?;
                let feature = index(1, "feature", Some(dump.features.len()))?;
                let (c, f) = field(2)?;
                // Empty: a value that was not finite (unknown).
                let value = if f.trim().is_empty() {
                    None
                } else {
                    let v: f64 = f
                        .trim()
                        .parse()
                        .map_err(|_| err(c, format!("`{f}` is not a number")))?;
                    v.is_finite().then_some(v)
                };
                dump.events.push(DumpEvent::Feature { feature, value });
            }
            "a" => {
                arity(3)?;
                let node = index(1, "node", Some(dump.nodes.len()))?;
                dump.events.push(DumpEvent::Active {
                    node,
                    active: flag(2)?,
                });
            }
            "w" => {
                arity(4)?;
                let resource = index(1, "resource", Some(dump.resources.len()))?;
                let node = opt_index(2, "node", Some(dump.nodes.len()))?;
                dump.events.push(DumpEvent::Winner {
                    resource,
                    node,
                    changed: flag(3)?,
                });
            }
            other => {
                return Err(err(
                    1,
                    format!(
                        "unknown row `{other}` (expected feature, resource, node, tick, f, a or w)"
                    ),
                ))
            }
        }
    }
    if !seen_magic {
        return Err(CliError::input(format!(
            "{name}:1:1: error: empty file: expected `{DUMP_MAGIC}`"
        )));
    }
    Ok(dump)
}

/// Reads a JSON dump; errors at `FILE:LINE:COL`.
pub fn parse_json(name: &str, text: &str) -> Result<Dump> {
    let d: Dump = serde_json::from_str(text).map_err(|e| {
        CliError::input(format!(
            "{name}:{}:{}: error: not a trace dump: {e}",
            e.line(),
            e.column()
        ))
    })?;
    if d.format != "playful-trace" || d.version != 1 {
        return Err(CliError::input(format!(
            "{name}:1:1: error: not a playful-trace v1 dump (format `{}`, version {})",
            d.format, d.version
        )));
    }
    for (i, e) in d.events.iter().enumerate() {
        let bad = match *e {
            DumpEvent::Feature { feature, .. } => feature >= d.features.len(),
            DumpEvent::Active { node, .. } => node >= d.nodes.len(),
            DumpEvent::Winner { resource, node, .. } => {
                resource >= d.resources.len() || node.is_some_and(|n| n >= d.nodes.len())
            }
            DumpEvent::Tick { .. } => false,
        };
        if bad {
            return Err(CliError::input(format!(
                "{name}: error: event {i} refers to an index the header does not declare"
            )));
        }
    }
    Ok(d)
}

/// The timeline of a dump: one sample per tick with a finite `feature`.
pub fn timeline(dump: &Dump, feature: usize) -> Timeline {
    let nres = dump.resources.len();
    let mut samples = Vec::new();
    let mut current: Option<(Option<f64>, Vec<Option<String>>)> = None;
    let flush = |cur: Option<(Option<f64>, Vec<Option<String>>)>, out: &mut Vec<TimelineSample>| {
        if let Some((Some(d), labels)) = cur {
            out.push(TimelineSample { d, labels });
        }
    };
    for e in &dump.events {
        match e {
            DumpEvent::Tick { .. } => {
                flush(current.take(), &mut samples);
                current = Some((None, vec![None; nres]));
            }
            // Events before the first tick (an overwritten ring) are skipped.
            DumpEvent::Feature { feature: f, value } => {
                if let Some(cur) = current.as_mut() {
                    if *f == feature {
                        cur.0 = *value;
                    }
                }
            }
            DumpEvent::Winner { resource, node, .. } => {
                if let Some(cur) = current.as_mut() {
                    if let (Some(slot), Some(n)) = (
                        cur.1.get_mut(*resource),
                        node.and_then(|n| dump.nodes.get(n)),
                    ) {
                        *slot = Some(match &n.target {
                            Some(t) => format!("{} {t}", n.name),
                            None => n.name.clone(),
                        });
                    }
                }
            }
            DumpEvent::Active { .. } => {}
        }
    }
    flush(current, &mut samples);
    Timeline {
        resources: dump.resources.clone(),
        samples,
    }
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let text = input::read_text(&args.dump)?;
    let name = args.dump.display().to_string();
    let dump = if is_json(&args.dump) {
        parse_json(&name, &text)?
    } else {
        parse_csv(&name, &text)?
    };
    let feature = match &args.feature {
        Some(f) => dump
            .features
            .iter()
            .position(|x| x == f)
            .ok_or_else(|| CliError::input(format!("{name}: the dump has no feature `{f}`")))?,
        None => dump.features.iter().position(|x| x == "d").unwrap_or(0),
    };
    let fname = dump.features.get(feature).cloned().unwrap_or_default();
    let tl = timeline(&dump, feature);
    if tl.samples.is_empty() {
        return Err(CliError::input(format!(
            "{name}: no tick with a finite `{fname}` to plot"
        )));
    }
    let title = format!("replay of {name}");
    one_figure(&args.output, |svg, png| {
        plot_timeline(&tl, &title, svg, png)
    })?;
    say!(
        "wrote {} ({} ticks)",
        args.output.display(),
        tl.samples.len()
    );
    Ok(())
}
