//! The error type every subcommand returns, and the exit statuses.
//!
//! | status | meaning |
//! |---|---|
//! | 0 | success |
//! | 1 | bad input (a script, library, demonstration, track or report that does not read or check) or a failed output |
//! | 2 | bad usage (unknown option, missing argument, ...: clap's default) |

use std::fmt;
use std::path::Path;

/// The exit-status paragraph of every `--help`.
pub const EXIT_HELP: &str = "Exit status: 0 on success, 1 for bad input (scripts, libraries, \
demonstrations, tracks, reports: the message names the file and line/row and column) or a failed \
output, 2 for bad usage. A command's outputs are committed together once it has succeeded (a failing command \
leaves every earlier file as it was), and never over one of its inputs. Input files larger than 256 MiB are \
refused; --max-input-bytes BYTES (suffixes K, M, G; anywhere on the command line) raises the limit.";

/// Exit status for bad input or a failed step.
pub const EXIT_INPUT: i32 = 1;
/// Exit status for bad usage (what clap uses).
pub const EXIT_USAGE: i32 = 2;

/// A failed command: one message (which already names the file, line or
/// row and column where that is known) and an exit status.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CliError {
    /// The message, possibly several lines (rendered diagnostics).
    pub message: String,
    /// The exit status.
    pub code: i32,
}

impl CliError {
    /// A bad-input error (exit status 1).
    pub fn input(message: impl Into<String>) -> CliError {
        CliError {
            message: message.into(),
            code: EXIT_INPUT,
        }
    }

    /// A bad-usage error (exit status 2) for usage problems clap cannot see
    /// (e.g. a malformed `--sweep`).
    pub fn usage(message: impl Into<String>) -> CliError {
        CliError {
            message: message.into(),
            code: EXIT_USAGE,
        }
    }

    /// An I/O error on `path`.
    pub fn io(path: &Path, e: impl fmt::Display) -> CliError {
        CliError::input(format!("{}: {e}", path.display()))
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for CliError {}

/// The result of a subcommand.
pub type Result<T> = std::result::Result<T, CliError>;
