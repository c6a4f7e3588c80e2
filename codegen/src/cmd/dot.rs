//! `codegen dot`: the behavior tree as Graphviz DOT.

use std::path::PathBuf;

use clap::Parser;
use playful::ir::{Cond, NodeKind};
use playful::Program;

use crate::error::Result;
use crate::{input, output};

/// Prints a script's behavior tree as Graphviz DOT.
///
/// The root, one box per branch use (with its target) and one ellipse per
/// primitive (canonical name and target); `whenever` conditions and
/// priorities label the edges.
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The script.
    pub script: PathBuf,
    /// Write to this file instead of standard output.
    #[arg(short, long, value_name = "FILE.dot")]
    pub output: Option<PathBuf>,
    /// A library declaration file (default: the built-in Pepper library).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
}

/// A condition as script text ([`Program::cond_text`]).
pub fn cond_text(program: &Program, c: &Cond) -> String {
    program.cond_text(c)
}

fn escape(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}

/// The DOT text for `program`.
pub fn dot(program: &Program, name: &str) -> String {
    let lib = &program.library;
    let target_name = |t: Option<usize>| t.and_then(|t| lib.targets.get(t)).map(|t| t.name.clone());
    let mut out = String::from("digraph behavior {\n    rankdir=LR;\n    node [fontname=\"sans-serif\"];\n    edge [fontname=\"sans-serif\", fontsize=10];\n");
    out.push_str(&format!(
        "    root [label=\"{}\", shape=doublecircle];\n",
        escape(name)
    ));
    for (i, n) in program.nodes.iter().enumerate() {
        let (label, shape) = match n.kind {
            NodeKind::Branch(b) => {
                let bname = program
                    .branches
                    .get(b)
                    .map(|b| b.name.clone())
                    .unwrap_or_default();
                let label = match target_name(n.target) {
                    Some(t) => format!("{bname}\\ntargeting {t}"),
                    None => bname,
                };
                (label, "box")
            }
            NodeKind::Motor { motor, .. } => {
                let m = lib.motors.get(motor);
                let prim = m.map(|m| m.name.clone()).unwrap_or_default();
                let res = m
                    .and_then(|m| lib.resources.get(m.resource))
                    .map(|r| r.name.clone())
                    .unwrap_or_default();
                let targeted = m.is_some_and(|m| m.targeted);
                let label = match target_name(n.target).filter(|_| targeted) {
                    Some(t) => format!("{prim} → {t}\\n({res})"),
                    None => format!("{prim}\\n({res})"),
                };
                (label, "ellipse")
            }
            NodeKind::Sensor { sensor, out: o, .. } => {
                let s = lib
                    .sensors
                    .get(sensor)
                    .map(|s| s.name.clone())
                    .unwrap_or_default();
                let t = lib
                    .targets
                    .get(o)
                    .map(|t| t.name.clone())
                    .unwrap_or_default();
                (format!("{s} → {t}"), "diamond")
            }
        };
        out.push_str(&format!(
            "    n{i} [label=\"{}\", shape={shape}];\n",
            escape(&label).replace("\\\\n", "\\n")
        ));
        let parent = n
            .parent
            .map(|p| format!("n{p}"))
            .unwrap_or_else(|| "root".to_string());
        let mut edge = Vec::new();
        if let Some(c) = &n.condition {
            edge.push(format!("whenever {}", cond_text(program, c)));
        }
        if n.static_priority() != Some(1.0) {
            for clause in &n.priority {
                match &clause.condition {
                    Some(c) => edge.push(format!(
                        "priority of {} if {}",
                        clause.value,
                        cond_text(program, c)
                    )),
                    None => edge.push(format!("priority of {}", clause.value)),
                }
            }
        }
        if edge.is_empty() {
            out.push_str(&format!("    {parent} -> n{i};\n"));
        } else {
            out.push_str(&format!(
                "    {parent} -> n{i} [label=\"{}\"];\n",
                escape(&edge.join("\n")).replace('\n', "\\n")
            ));
        }
    }
    out.push_str("}\n");
    out
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let library = input::library(args.library.as_deref())?;
    let program = input::script(&args.script, &library)?;
    let text = dot(&program, &args.script.display().to_string());
    match &args.output {
        Some(path) => output::write_atomic(path, text.as_bytes()),
        None => {
            say_raw!("{text}");
            Ok(())
        }
    }
}
