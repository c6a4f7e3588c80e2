//! `codegen btcpp`: the behavior as a BehaviorTree.CPP v4 XML document
//! (`playful::btcpp`), for Groot2 and BT.CPP applications.

use std::path::PathBuf;

use clap::Parser;

use crate::error::Result;
use crate::{input, output};

/// Exports a Playful script as a BehaviorTree.CPP v4 tree (XML).
///
/// The tree keeps Playful's semantics inside BT.CPP (reactive nodes only;
/// priorities and ties arbitrated exactly; NaN-safe conditions on the
/// blackboard's features) and declares every custom node in a
/// `<TreeNodesModel>`, so Groot2 opens it. The mapping is documented in
/// docs/btcpp.md. Exit status 1 when the script does not check.
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The script.
    pub script: PathBuf,
    /// Where to write the tree.
    #[arg(short, long, value_name = "TREE.xml")]
    pub output: PathBuf,
    /// A library declaration file (default: the built-in Pepper library).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
    /// The main tree's ID (default: the script's file stem).
    #[arg(long, value_name = "ID")]
    pub tree_id: Option<String>,
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let library = input::library(args.library.as_deref())?;
    let program = input::script(&args.script, &library)?;
    let id = args.tree_id.clone().unwrap_or_else(|| {
        args.script
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .filter(|s| !s.is_empty())
            .unwrap_or_else(|| "Behavior".into())
    });
    let xml = playful::btcpp::export(&program, &id);
    output::write_atomic(&args.output, xml.as_bytes())?;
    say!("wrote {}", args.output.display());
    Ok(())
}
