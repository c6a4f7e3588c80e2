//! Reading the inputs every subcommand shares: libraries, scripts,
//! demonstrations and visitors. Each failure becomes one [`CliError`] that
//! names the file and, where known, the line/row and column.
//!
//! Every input file is read through [`read_bytes`], which
//! * refuses character and block devices, sockets and directories (they may
//!   never end: `check /dev/zero`); a FIFO (`<(...)`) is read, bounded;
//! * refuses files larger than the limit ([`DEFAULT_MAX_INPUT_BYTES`],
//!   raised with `--max-input-bytes`), before reading them, and stops a
//!   FIFO at the limit;
//! * records the file's identity, so that [`crate::output`] refuses to
//!   write over any input of the command.

use std::collections::HashMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use lrpd_core::demo::{self, Demonstration, LoadOptions, MarkerMap, Recording};
use playful::{Library, Program, Source};
use stand_sim::{Behavior, ScriptedVisitor, VisitorMotion};
use stand_sim::{Track, TrackVisitor, WorldConfig};

use crate::error::{CliError, Result};

/// The default largest input file, bytes (256 MiB: an hour of 100 Hz
/// demonstration is about 50 MB of CSV).
pub const DEFAULT_MAX_INPUT_BYTES: u64 = 256 << 20;

static MAX_INPUT_BYTES: AtomicU64 = AtomicU64::new(DEFAULT_MAX_INPUT_BYTES);

/// Sets the largest input file, bytes (`--max-input-bytes`).
pub fn set_max_input_bytes(limit: u64) {
    MAX_INPUT_BYTES.store(limit, Ordering::Relaxed);
}

/// The largest input file, bytes.
pub fn max_input_bytes() -> u64 {
    MAX_INPUT_BYTES.load(Ordering::Relaxed)
}

/// A file's identity, to tell whether two paths are the same file.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum FileId {
    /// Device and inode (Unix).
    Inode(u64, u64),
    /// A canonical path (elsewhere, or for a file that does not exist yet).
    Path(PathBuf),
}

/// The identity of an existing file (following symbolic links).
pub fn file_id(path: &Path) -> Option<FileId> {
    let meta = std::fs::metadata(path).ok()?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        let _ = &meta;
        Some(FileId::Inode(meta.dev(), meta.ino()))
    }
    #[cfg(not(unix))]
    {
        let _ = meta;
        std::fs::canonicalize(path).ok().map(FileId::Path)
    }
}

/// The inputs the running command has read, by identity (a hash map, so
/// that a directory of many demonstrations costs linear time).
static INPUTS: Mutex<Option<HashMap<FileId, PathBuf>>> = Mutex::new(None);

/// Records `path` as an input of the running command.
pub fn register_input(path: &Path) {
    let Some(id) = file_id(path) else {
        return;
    };
    let mut inputs = INPUTS.lock().unwrap_or_else(|e| e.into_inner());
    inputs
        .get_or_insert_with(HashMap::new)
        .entry(id)
        .or_insert_with(|| path.to_path_buf());
}

/// The input that `path` is (as a file, not by name), if any. Device files
/// (`/dev/null`) never count.
pub fn is_input(path: &Path) -> Option<PathBuf> {
    let meta = std::fs::metadata(path).ok()?;
    if !meta.is_file() {
        return None;
    }
    let id = file_id(path)?;
    let inputs = INPUTS.lock().unwrap_or_else(|e| e.into_inner());
    inputs.as_ref()?.get(&id).cloned()
}

/// Checks an input file before reading it (see the module documentation):
/// its metadata and whether it is a FIFO. Records it as an input.
fn check_input(path: &Path) -> Result<(std::fs::Metadata, bool)> {
    let limit = max_input_bytes();
    let meta =
        std::fs::metadata(path).map_err(|e| CliError::io(path, format!("cannot read: {e}")))?;
    let ft = meta.file_type();
    let fifo = {
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt;
            ft.is_fifo()
        }
        #[cfg(not(unix))]
        {
            false
        }
    };
    if ft.is_dir() {
        return Err(CliError::io(path, "cannot read: a directory, not a file"));
    }
    if !ft.is_file() && !fifo {
        return Err(CliError::io(
            path,
            "cannot read: not a regular file (devices and sockets are refused: they may never end)",
        ));
    }
    if ft.is_file() && meta.len() > limit {
        return Err(too_big(path, limit));
    }
    register_input(path);
    Ok((meta, fifo))
}

fn too_big(path: &Path, limit: u64) -> CliError {
    CliError::io(
        path,
        format!(
            "cannot read: larger than the input limit of {limit} bytes (raise it with --max-input-bytes)"
        ),
    )
}

/// Reads an input file, bounded by [`max_input_bytes`] (see the module
/// documentation), and records it as an input.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>> {
    let limit = max_input_bytes();
    let (meta, _) = check_input(path)?;
    let ft = meta.file_type();
    let too_big = || too_big(path, limit);
    let file =
        std::fs::File::open(path).map_err(|e| CliError::io(path, format!("cannot read: {e}")))?;
    let mut bytes = Vec::with_capacity(if ft.is_file() { meta.len() as usize } else { 0 });
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| CliError::io(path, format!("cannot read: {e}")))?;
    if bytes.len() as u64 > limit {
        return Err(too_big());
    }
    Ok(bytes)
}

/// Reads a text file (UTF-8; a byte-order mark is dropped), bounded like
/// [`read_bytes`].
pub fn read_text(path: &Path) -> Result<String> {
    let bytes = read_bytes(path)?;
    match String::from_utf8(bytes) {
        Ok(mut s) => {
            if s.starts_with('\u{feff}') {
                s.drain(..'\u{feff}'.len_utf8());
            }
            Ok(s)
        }
        Err(e) => {
            let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
            let line = 1 + valid.iter().filter(|&&b| b == b'\n').count();
            let col = 1 + valid
                .iter()
                .rev()
                .take_while(|&&b| b != b'\n')
                .filter(|&&b| (b & 0xC0) != 0x80)
                .count();
            Err(CliError::input(format!(
                "{}:{line}:{col}: error: invalid UTF-8 (byte {})",
                path.display(),
                valid.len()
            )))
        }
    }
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

/// Reads and checks the script in `path`; also its canonical print (the
/// checked program keeps no copy of the script).
pub fn script_printed(path: &Path, library: &Library) -> Result<(Program, String)> {
    let text = read_text(path)?;
    let (script, program) = playful::compile_script(&path.display().to_string(), &text, library)
        .map_err(|e| CliError::input(e.trim_end().to_string()))?;
    Ok((program, playful::print(&script)))
}

/// Reads and checks the script in `path`.
pub fn script(path: &Path, library: &Library) -> Result<Program> {
    let text = read_text(path)?;
    compile(&path.display().to_string(), &text, library)
}

/// Loads a demonstration (CSV, JSON or C3D by extension) and checks that it
/// is plausible for the stand scenario ([`demo::check_plausible`]), with
/// the marker map `markers` for a C3D file (`--markers`; the built-in map
/// when `None`). The C3D reader's warnings (analog data, force platforms)
/// go to standard error; a map given for a CSV or JSON file is ignored,
/// with a warning.
///
/// A regular CSV or JSON file is streamed straight into the frames
/// ([`demo::read_fast`]); anything the streaming reader does not decide
/// (an error, an unusual layout, a FIFO) is read whole by the full reader,
/// which gives the same result and the located error.
pub fn demonstration_with(path: &Path, markers: Option<&MarkerMap>) -> Result<Demonstration> {
    let d = demonstration_unchecked_with(path, markers)?;
    plausible(path, &d)?;
    Ok(d)
}

/// [`demonstration_with`] without the plausibility check: the caller runs
/// [`plausible`] itself (`codegen learn` runs it beside the learner) and
/// reports its error before anything else.
pub fn demonstration_unchecked_with(
    path: &Path,
    markers: Option<&MarkerMap>,
) -> Result<Demonstration> {
    let format = demo::Format::from_path(path).map_err(|e| CliError::input(e.to_string()))?;
    if format == demo::Format::C3d {
        let rec = recording(path)?;
        let default = MarkerMap::default();
        return rec
            .demonstration(markers.unwrap_or(&default), demo::DEFAULT_MAX_GAP)
            .map_err(|e| CliError::input(e.with_path(path).to_string()))
            .map(|mut d| {
                d.source = path.display().to_string();
                d
            });
    }
    if markers.is_some() {
        note!(
            "{}: warning: --markers is ignored: it maps the markers of .c3d recordings, and this file is already a demonstration",
            path.display()
        );
    }
    let d = match stream_demonstration(path, format)? {
        Some(d) => d,
        None => {
            let bytes = read_bytes(path)?;
            demo::load_bytes(path, format, &bytes, &LoadOptions::default())
                .map_err(|e| CliError::input(e.to_string()))?
        }
    };
    Ok(d)
}

/// Checks that the demonstration read from `path` is plausible for the
/// stand scenario ([`demo::check_plausible`]).
pub fn plausible(path: &Path, d: &Demonstration) -> Result<()> {
    demo::check_plausible(d).map_err(|e| CliError::input(e.with_path(path).to_string()))
}

/// Reads a C3D recording, printing its reader warnings to standard error.
pub fn recording(path: &Path) -> Result<Recording> {
    let bytes = read_bytes(path)?;
    let rec =
        demo::read_recording(&bytes).map_err(|e| CliError::input(e.with_path(path).to_string()))?;
    for w in &rec.warnings {
        note!("{}: warning: {w}", path.display());
    }
    Ok(rec)
}

/// Reads a marker map (JSON, see `docs/marker-maps.md`).
pub fn marker_map(path: &Path) -> Result<MarkerMap> {
    let text = read_text(path)?;
    MarkerMap::from_json(&text).map_err(|e| CliError::input(e.with_path(path).to_string()))
}

/// The marker map of `--markers`, if given.
pub fn marker_map_opt(path: Option<&Path>) -> Result<Option<MarkerMap>> {
    path.map(marker_map).transpose()
}

/// The demonstration in the regular file `path` through the streaming
/// reader, or `None` when the full reader must read it.
fn stream_demonstration(path: &Path, format: demo::Format) -> Result<Option<Demonstration>> {
    if format == demo::Format::C3d {
        return Ok(None);
    }
    let (meta, fifo) = check_input(path)?;
    if fifo {
        return Ok(None);
    }
    let Ok(file) = std::fs::File::open(path) else {
        return Ok(None);
    };
    let limit = max_input_bytes();
    let mut counted = demo::Counted::new(file.take(limit.saturating_add(1)));
    match demo::read_fast(
        &mut counted,
        format,
        Some(meta.len()),
        &LoadOptions::default(),
    ) {
        Ok(Some(mut d)) if counted.bytes <= limit => {
            if d.source.is_empty() {
                d.source = path.display().to_string();
            }
            Ok(Some(d))
        }
        _ => Ok(None),
    }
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
    let text = read_text(path)?;
    let track = Track::from_csv_str(&path.display().to_string(), &text)
        .map_err(|e| CliError::input(e.to_string()))?;
    Ok(TrackVisitor::auto(&track, world))
}

/// clap value parser for `--visitor`.
pub fn parse_visitor(s: &str) -> std::result::Result<VisitorSpec, String> {
    VisitorSpec::parse(s)
}
