//! `codegen`: the command-line compiler from a human demonstration to a
//! Playful script and a Rust module.
//!
//! With no subcommand it runs the whole pipeline on a built-in
//! demonstration (see [`cmd::main_job`]); each step is also a subcommand
//! (see `codegen --help`).
//!
//! Exit status: 0 on success, 1 for bad input (every message names the
//! file and the line/row and column where it applies), 2 for bad usage.
//! Every output is written atomically: a failing step leaves no
//! half-written file and does not touch earlier outputs.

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
/// With no subcommand: learns a script from the built-in demonstration of
/// demonstrator 1, prints it with a summary, and writes the script, the
/// generated Rust module, plots and metrics into `lrpd-out/` (or --out).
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
}

fn main() -> ExitCode {
    std::panic::set_hook(Box::new(|info| {
        eprintln!("error: internal error: {info}");
    }));
    let cli = Cli::parse();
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
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if e.message.contains(": error: ") || e.message.starts_with("error") {
                eprintln!("{}", e.message);
            } else {
                eprintln!("error: {}", e.message);
            }
            ExitCode::from(e.code.clamp(1, 255) as u8)
        }
    }
}
