//! `codegen`: the command-line compiler from a human demonstration to a
//! Playful script and a Rust module.
//!
//! With no subcommand it runs the whole pipeline on a built-in
//! demonstration (see [`cmd::main_job`]); each step is also a subcommand
//! (see `codegen --help`).
//!
//! Exit status: 0 on success, 1 for bad input (every message names the
//! file and the line/row and column where it applies), 2 for bad usage.
//! A command's output files are committed together once it has succeeded
//! (see [`output`]): a failing command leaves every earlier file as it was,
//! and no output ever replaces an input. A write error (on a file, standard
//! output or standard error) never panics; on a file or standard output it
//! makes the status 1.

#![warn(missing_docs)]

/// `println!` through [`output::print`] (no panic on a closed pipe).
macro_rules! say {
    () => {
        $crate::output::print("\n")
    };
    ($($t:tt)*) => {
        $crate::output::print(&format!("{}\n", format_args!($($t)*)))
    };
}

/// `print!` through [`output::print`].
macro_rules! say_raw {
    ($($t:tt)*) => {
        $crate::output::print(&format!($($t)*))
    };
}

/// `eprintln!` through [`output::eprint`] (no panic on a closed or full
/// standard error).
macro_rules! note {
    ($($t:tt)*) => {
        $crate::output::eprint(&format!("{}\n", format_args!($($t)*)))
    };
}

mod cmd;
mod error;
mod input;
mod output;
mod progress;
mod score;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// From one human demonstration to robot behavior code.
///
/// With no subcommand: learns a script from the built-in demonstrations of
/// demonstrator 1 (one realistic simulated person, three visitors, pooled),
/// prints it with a summary of what was detected and what could not be told
/// apart, and writes the script, the generated Rust module, plots and
/// metrics into `lrpd-out/` (or --out).
#[derive(Debug, Parser)]
#[command(
    name = "codegen",
    args_conflicts_with_subcommands = true,
    version,
    after_help = error::EXIT_HELP
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    main: cmd::main_job::Args,
}

/// Takes `--max-input-bytes BYTES` (or `=BYTES`) out of the arguments,
/// wherever it stands before a `--`, so that every subcommand accepts it
/// without declaring it. Returns the other arguments and the limit.
fn take_max_input(
    args: impl Iterator<Item = std::ffi::OsString>,
) -> std::result::Result<(Vec<std::ffi::OsString>, Option<u64>), String> {
    const FLAG: &str = "--max-input-bytes";
    let mut rest = Vec::new();
    let mut limit = None;
    let mut args = args.peekable();
    while let Some(a) = args.next() {
        let text = a.to_string_lossy();
        if text == "--" {
            rest.push(a);
            rest.extend(args);
            break;
        }
        let value = if text == FLAG {
            match args.next() {
                Some(v) => v.to_string_lossy().into_owned(),
                None => return Err(format!("{FLAG} needs a value (e.g. {FLAG} 1G)")),
            }
        } else if let Some(v) = text.strip_prefix("--max-input-bytes=") {
            v.to_string()
        } else {
            rest.push(a);
            continue;
        };
        limit = Some(parse_bytes(&value).map_err(|e| format!("invalid value for {FLAG}: {e}"))?);
    }
    Ok((rest, limit))
}

/// clap value parser for `--max-input-bytes`: a number with an optional
/// K, M or G suffix.
fn parse_bytes(s: &str) -> std::result::Result<u64, String> {
    let t = s.trim();
    let (digits, scale) = match t.chars().last().map(|c| c.to_ascii_uppercase()) {
        Some('K') => (&t[..t.len() - 1], 1u64 << 10),
        Some('M') => (&t[..t.len() - 1], 1 << 20),
        Some('G') => (&t[..t.len() - 1], 1 << 30),
        _ => (t, 1),
    };
    digits
        .trim()
        .parse::<u64>()
        .ok()
        .and_then(|n| n.checked_mul(scale))
        .ok_or_else(|| format!("`{s}` is not a byte count (e.g. 1000000, 512K, 256M, 2G)"))
}

#[derive(Debug, Subcommand)]
enum Command {
    Learn(cmd::learn::Args),
    Check(cmd::check::Args),
    Rust(cmd::rust::Args),
    Demonstrate(cmd::demonstrate::Args),
    Simulate(cmd::simulate::Args),
    Score(cmd::score::Args),
    Plot(cmd::plot::Args),
    Dot(cmd::dot::Args),
    Trace(cmd::trace::Args),
    Btcpp(cmd::btcpp::Args),
    Replay(cmd::replay::Args),
    Markers(cmd::markers::Args),
    Convert(cmd::convert::Args),
}

fn main() -> ExitCode {
    std::panic::set_hook(Box::new(|info| {
        output::eprint(&format!("error: internal error: {info}\n"));
    }));
    let (args, limit) = match take_max_input(std::env::args_os()) {
        Ok(x) => x,
        Err(e) => {
            note!("error: {e}");
            return ExitCode::from(error::EXIT_USAGE as u8);
        }
    };
    input::set_max_input_bytes(limit.unwrap_or(input::DEFAULT_MAX_INPUT_BYTES));
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version go to standard output (status 0), usage
            // errors to standard error (status 2); a failed write is status 1.
            let printed = e.print();
            let code = e.exit_code();
            return match printed {
                Err(_) if code == 0 => ExitCode::from(1),
                _ => ExitCode::from(code.clamp(0, 255) as u8),
            };
        }
    };
    let result = match cli.command {
        None => cmd::main_job::run(&cli.main),
        Some(Command::Learn(a)) => cmd::learn::run(&a),
        Some(Command::Check(a)) => cmd::check::run(&a),
        Some(Command::Rust(a)) => cmd::rust::run(&a),
        Some(Command::Demonstrate(a)) => cmd::demonstrate::run(&a),
        Some(Command::Simulate(a)) => cmd::simulate::run(&a),
        Some(Command::Score(a)) => cmd::score::run(&a),
        Some(Command::Plot(a)) => cmd::plot::run(&a),
        Some(Command::Dot(a)) => cmd::dot::run(&a),
        Some(Command::Trace(a)) => cmd::trace::run(&a),
        Some(Command::Btcpp(a)) => cmd::btcpp::run(&a),
        Some(Command::Replay(a)) => cmd::replay::run(&a),
        Some(Command::Markers(a)) => cmd::markers::run(&a),
        Some(Command::Convert(a)) => cmd::convert::run(&a),
    };
    let result = result.and_then(|()| match output::stdout_error() {
        Some(e) => Err(error::CliError::input(format!(
            "cannot write standard output: {e}"
        ))),
        None => output::commit_all(),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            output::discard_all();
            if e.message.contains(": error: ") || e.message.starts_with("error") {
                note!("{}", e.message);
            } else {
                note!("error: {}", e.message);
            }
            ExitCode::from(e.code.clamp(1, 255) as u8)
        }
    }
}
