//! `codegen check`: parses and checks a script against a library.

use std::path::PathBuf;

use clap::Parser;

use crate::error::Result;
use crate::input;

/// Checks a Playful script.
///
/// Exit status 0 when it is valid; otherwise prints every error as
/// `FILE:LINE:COL: error: ...` with the source line and a caret, and exits
/// with status 1.
#[derive(Debug, Parser)]
#[command(after_help = crate::error::EXIT_HELP)]
pub struct Args {
    /// The script.
    pub script: PathBuf,
    /// A library declaration file (default: the built-in Pepper library).
    #[arg(long, value_name = "FILE")]
    pub library: Option<PathBuf>,
}

/// Runs the subcommand.
pub fn run(args: &Args) -> Result<()> {
    let library = input::library(args.library.as_deref())?;
    input::script(&args.script, &library)?;
    say!("{}: ok", args.script.display());
    Ok(())
}
