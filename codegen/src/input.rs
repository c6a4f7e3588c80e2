//! Reading the inputs every subcommand shares: libraries, scripts,
//! demonstrations and visitors. Each failure becomes one [`CliError`] that
//! names the file and, where known, the line/row and column.

use std::path::{Path, PathBuf};

use lrpd_core::demo::{self, Demonstration, LoadOptions};
use playful::{Library, Program, Source};
use stand_sim::visitor::{Behavior, ScriptedVisitor, VisitorMotion};
use stand_sim::{Track, TrackVisitor, WorldConfig};

use crate::error::{CliError, Result};

/// Reads a text file.
pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| CliError::io(path, format!("cannot read: {e}")))
}

/// The Pepper library, or the library declared in `file`.
pub fn library(file: Option<&Path>) -> Result<Library> {
    match file {
        None => Ok(Library::pepper()),
        Some(path) => {
            let text = read_text(path)?;
            let source = Source::new(path.display().to_string(), text);
            Library::parse_source(&source).map_err(|e| CliError::input(e.trim_end().to_string()))
        }
    }
}

/// Checks script `text` (named `name` in messages) against `library`.
pub fn compile(name: &str, text: &str, library: &Library) -> Result<Program> {
    playful::compile_str(name, text, library).map_err(|e| CliError::input(e.trim_end().to_string()))
}

/// Reads and checks the script in `path`.
pub fn script(path: &Path, library: &Library) -> Result<Program> {
    let text = read_text(path)?;
    compile(&path.display().to_string(), &text, library)
}

/// Loads a demonstration (CSV, JSON or C3D by extension).
pub fn demonstration(path: &Path) -> Result<Demonstration> {
    demo::load(path, &LoadOptions::default()).map_err(|e| CliError::input(e.to_string()))
}

/// The visitor of a scenario: one of the paper's three behaviors, or a
/// recorded `t,x,y` track.
#[derive(Debug, Clone, PartialEq)]
pub enum VisitorSpec {
    /// A scripted behavior.
    Scripted(Behavior),
    /// A recorded track CSV.
    Track(PathBuf),
}

impl VisitorSpec {
    /// Parses `approach`, `pass-by`, `return` or a path to a `.csv` track.
    pub fn parse(s: &str) -> std::result::Result<VisitorSpec, String> {
        match s {
            "approach" => Ok(VisitorSpec::Scripted(Behavior::Approach)),
            "pass-by" | "pass_by" | "passby" => Ok(VisitorSpec::Scripted(Behavior::PassBy)),
            "return" => Ok(VisitorSpec::Scripted(Behavior::Return)),
            _ if s.to_ascii_lowercase().ends_with(".csv") => {
                Ok(VisitorSpec::Track(PathBuf::from(s)))
            }
            _ => Err(format!(
                "`{s}` is neither `approach`, `pass-by`, `return` nor a track file ending in `.csv`"
            )),
        }
    }

    /// A short name for messages and file names.
    pub fn name(&self) -> String {
        match self {
            VisitorSpec::Scripted(b) => behavior_name(*b).to_string(),
            VisitorSpec::Track(p) => p
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "track".to_string()),
        }
    }

    /// A nominal-speed visitor for robot runs (seeded), and how long the
    /// run should last by default.
    pub fn robot_visitor(
        &self,
        world: &WorldConfig,
        seed: u64,
    ) -> Result<(Box<dyn VisitorMotion>, f64)> {
        match self {
            VisitorSpec::Scripted(b) => {
                let v = ScriptedVisitor::sampled(*b, world, seed)
                    .map_err(|e| CliError::input(e.to_string()))?;
                Ok((Box::new(v), DEFAULT_ROBOT_SECONDS))
            }
            VisitorSpec::Track(path) => {
                let v = track_visitor(path, world)?;
                let end = v.end_time();
                Ok((Box::new(v), end.clamp(1.0, 600.0)))
            }
        }
    }
}

/// How long a robot run against a scripted visitor lasts by default, s.
pub const DEFAULT_ROBOT_SECONDS: f64 = 40.0;

/// The command-line name of a behavior.
pub fn behavior_name(b: Behavior) -> &'static str {
    match b {
        Behavior::Approach => "approach",
        Behavior::PassBy => "pass-by",
        Behavior::Return => "return",
    }
}

/// A recorded track replayed as a visitor (placed automatically).
pub fn track_visitor(path: &Path, world: &WorldConfig) -> Result<TrackVisitor> {
    let track = Track::from_csv_path(path).map_err(|e| CliError::input(e.to_string()))?;
    Ok(TrackVisitor::auto(&track, world))
}

/// clap value parser for `--visitor`.
pub fn parse_visitor(s: &str) -> std::result::Result<VisitorSpec, String> {
    VisitorSpec::parse(s)
}
