//! Every output the binary makes: files, standard output and standard error.
//!
//! Files are transactional. [`write_atomic`] and [`Staged::commit`] write the
//! bytes to a temporary file beside the destination at once (so a full disk
//! is seen by the step that filled it) but only *queue* the rename. `main`
//! calls [`commit_all`] once the command has succeeded; a failing command
//! calls nothing, and dropping the queue removes the temporary files. So a
//! command either replaces all of its outputs or none of them.
//!
//! Before anything is renamed, every destination is checked:
//! * it is not one of the command's inputs (compared as files: device and
//!   inode, so `./d.csv`, `d.csv` and a symbolic link to it are the same);
//! * no two outputs of one command are the same file;
//! * an existing destination is a regular file (replaced), a symbolic link
//!   (the file it points to is replaced), or a character device or FIFO
//!   (`/dev/null`, a pipe: written through, never replaced). Directories,
//!   block devices and sockets are refused.
//!
//! Standard output goes through [`print()`]: a closed pipe (`codegen trace ...
//! | head`) ends the output quietly, any other write error (a full disk)
//! is remembered and turns the exit status into 1 ([`stdout_error`]).
//! Standard error goes through [`eprint()`], which never panics.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

use crate::error::{CliError, Result};
use crate::input;

/// The directory a file goes into (`.` for a bare file name).
fn parent_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Creates `dir` and its parents.
pub fn ensure_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::io(dir, format!("cannot create directory: {e}")))
}

/// What an existing destination is, and so how it is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum DestKind {
    /// Nothing there yet, or a regular file: replaced by a rename.
    Replace,
    /// A character device or a FIFO: opened and written through.
    WriteThrough,
}

/// Where `path` really is (a symbolic link's target) and how to write it.
fn classify(path: &Path) -> Result<(PathBuf, DestKind)> {
    let resolved = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
        }
        _ => path.to_path_buf(),
    };
    let meta = match std::fs::metadata(&resolved) {
        Ok(m) => m,
        Err(_) => return Ok((resolved, DestKind::Replace)),
    };
    let ft = meta.file_type();
    if ft.is_file() {
        return Ok((resolved, DestKind::Replace));
    }
    if ft.is_dir() {
        return Err(CliError::io(path, "cannot write: a directory, not a file"));
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_char_device() || ft.is_fifo() {
            return Ok((resolved, DestKind::WriteThrough));
        }
        if ft.is_block_device() {
            return Err(CliError::io(
                path,
                "cannot write: a block device (refused: it would overwrite a disk)",
            ));
        }
    }
    Err(CliError::io(
        path,
        "cannot write: not a regular file, character device or FIFO",
    ))
}

/// A temporary file beside `path`, with the same extension (some writers,
/// like the PNG encoder, choose the format by extension).
fn temp_beside(path: &Path) -> Result<tempfile::NamedTempFile> {
    let dir = parent_of(path);
    let suffix = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    let mut builder = tempfile::Builder::new();
    builder.prefix(".codegen-").suffix(&suffix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // An ordinary file, not tempfile's private 0600 (the umask applies).
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    if !dir.is_dir() {
        return Err(CliError::io(
            path,
            format!("cannot write: no directory {}", dir.display()),
        ));
    }
    builder.tempfile_in(&dir).map_err(|e| {
        CliError::io(
            path,
            format!(
                "cannot write in {}: {}",
                dir.display(),
                std::io::Error::from(e.kind())
            ),
        )
    })
}

/// One queued output.
#[derive(Debug)]
enum Pending {
    /// A complete temporary file, renamed over `dest` on commit.
    Rename {
        tmp: tempfile::TempPath,
        dest: PathBuf,
        shown: PathBuf,
    },
    /// Bytes written through to a device or FIFO on commit.
    Through { bytes: Vec<u8>, dest: PathBuf },
}

impl Pending {
    fn dest(&self) -> &Path {
        match self {
            Pending::Rename { shown, .. } => shown,
            Pending::Through { dest, .. } => dest,
        }
    }
}

/// The outputs queued by the running command.
static QUEUE: Mutex<Vec<Pending>> = Mutex::new(Vec::new());

fn queue() -> MutexGuard<'static, Vec<Pending>> {
    QUEUE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Refuses `dest` when it is one of the command's inputs (read so far);
/// [`commit_all`] checks again against every input.
pub fn check_not_input(dest: &Path) -> Result<()> {
    if let Some(input) = input::is_input(dest) {
        return Err(CliError::input(format!(
            "{}: refusing to write: this file is an input of the command ({}); choose another output",
            dest.display(),
            input.display()
        )));
    }
    Ok(())
}

/// Refuses CSV text holding a non-finite number (`inf`, `NaN`): the last
/// guard behind every writer, so that no output ever holds one.
fn check_finite_csv(path: &Path, bytes: &[u8]) -> Result<()> {
    let text = String::from_utf8_lossy(bytes);
    for (row, line) in text.lines().enumerate() {
        for (col, cell) in line.split(',').enumerate() {
            let c = cell.trim().trim_start_matches(['-', '+']);
            if c.eq_ignore_ascii_case("inf")
                || c.eq_ignore_ascii_case("infinity")
                || c.eq_ignore_ascii_case("nan")
            {
                return Err(CliError::input(format!(
                    "{}: refusing to write a non-finite number (`{}`) at line {}, column {}: an input drove the computation out of range",
                    path.display(),
                    cell.trim(),
                    row + 1,
                    col + 1
                )));
            }
        }
    }
    Ok(())
}

/// Writes `bytes` for `path`: now into a temporary file beside it, renamed
/// over it by [`commit_all`] once the command has succeeded. CSV output
/// (by extension) holding a non-finite number is refused.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    check_not_input(path)?;
    let csv = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    if csv {
        check_finite_csv(path, bytes)?;
    }
    let (resolved, kind) = classify(path)?;
    if kind == DestKind::WriteThrough {
        queue().push(Pending::Through {
            bytes: bytes.to_vec(),
            dest: path.to_path_buf(),
        });
        return Ok(());
    }
    let mut tmp = temp_beside(&resolved)?;
    tmp.write_all(bytes)
        .and_then(|_| tmp.flush())
        .map_err(|e| CliError::io(path, format!("cannot write: {e}")))?;
    queue().push(Pending::Rename {
        tmp: tmp.into_temp_path(),
        dest: resolved,
        shown: path.to_path_buf(),
    });
    Ok(())
}

/// Several files produced by one writer call (e.g. a figure's SVG and PNG),
/// written to temporary paths and queued together by [`Staged::commit`]
/// (renamed by [`commit_all`]). Dropping it without committing removes the
/// temporary files.
#[derive(Debug, Default)]
pub struct Staged {
    files: Vec<(tempfile::TempPath, PathBuf, PathBuf)>,
}

impl Staged {
    /// No files yet.
    pub fn new() -> Staged {
        Staged::default()
    }

    /// Reserves a temporary path for `dest` (same directory and extension)
    /// and returns it, for a writer that takes a path.
    pub fn path_for(&mut self, dest: &Path) -> Result<PathBuf> {
        check_not_input(dest)?;
        let (resolved, kind) = classify(dest)?;
        if kind == DestKind::WriteThrough {
            return Err(CliError::io(
                dest,
                "cannot write a figure to a device or FIFO; give a file name",
            ));
        }
        let tmp = temp_beside(&resolved)?.into_temp_path();
        let p = tmp.to_path_buf();
        self.files.push((tmp, resolved, dest.to_path_buf()));
        Ok(p)
    }

    /// A temporary path that is thrown away (for a writer that always
    /// produces a second file nobody asked for).
    pub fn scratch(
        &mut self,
        like: &Path,
        extension: &str,
    ) -> Result<(PathBuf, tempfile::TempPath)> {
        let tmp = temp_beside(&like.with_extension(extension))?.into_temp_path();
        Ok((tmp.to_path_buf(), tmp))
    }

    /// Queues every staged file for [`commit_all`].
    pub fn commit(self) -> Result<()> {
        let mut q = queue();
        for (tmp, dest, shown) in self.files {
            q.push(Pending::Rename { tmp, dest, shown });
        }
        Ok(())
    }
}

/// An identity for a destination that may not exist yet: its device and
/// inode when it exists, else its canonical directory plus its name.
fn dest_identity(path: &Path) -> Option<input::FileId> {
    if let Some(id) = input::file_id(path) {
        return Some(id);
    }
    let dir = std::fs::canonicalize(parent_of(path)).ok()?;
    Some(input::FileId::Path(dir.join(path.file_name()?)))
}

/// Checks the queued outputs (none is an input, no two are the same file)
/// and commits them: every rename, then every write-through. Called by
/// `main` once the command has succeeded.
pub fn commit_all() -> Result<()> {
    let pending = std::mem::take(&mut *queue());
    let mut seen: std::collections::HashMap<input::FileId, PathBuf> = Default::default();
    for p in &pending {
        check_not_input(p.dest())?;
        let id = match p {
            Pending::Rename { dest, .. } => dest_identity(dest),
            Pending::Through { dest, .. } => dest_identity(dest),
        };
        if let Some(id) = id {
            if let Some(first) = seen.get(&id) {
                if !matches!(p, Pending::Through { .. }) {
                    return Err(CliError::input(format!(
                        "{}: refusing to write: the command also writes this file as {}; give each output its own file",
                        p.dest().display(),
                        first.display()
                    )));
                }
            }
            seen.entry(id).or_insert_with(|| p.dest().to_path_buf());
        }
    }
    let mut throughs = Vec::new();
    for p in pending {
        match p {
            Pending::Rename { tmp, dest, shown } => {
                tmp.persist(&dest)
                    .map_err(|e| CliError::io(&shown, format!("cannot write: {}", e.error)))?;
            }
            Pending::Through { bytes, dest } => throughs.push((bytes, dest)),
        }
    }
    for (bytes, dest) in throughs {
        let mut f = std::fs::OpenOptions::new()
            .write(true)
            .open(&dest)
            .map_err(|e| CliError::io(&dest, format!("cannot write: {e}")))?;
        f.write_all(&bytes)
            .and_then(|_| f.flush())
            .map_err(|e| CliError::io(&dest, format!("cannot write: {e}")))?;
    }
    Ok(())
}

/// Throws the queued outputs away (their temporary files are removed).
pub fn discard_all() {
    queue().clear();
}

/// The state of standard output.
#[derive(Debug, Default)]
struct StdoutState {
    /// The reader went away (a closed pipe): further output is dropped.
    closed: bool,
    /// The first write error other than a closed pipe.
    error: Option<String>,
}

static STDOUT: Mutex<StdoutState> = Mutex::new(StdoutState {
    closed: false,
    error: None,
});

/// Writes `text` to standard output. A closed pipe (`codegen trace ... |
/// head`) ends the output quietly; any other error is remembered for
/// [`stdout_error`] and further output is dropped.
pub fn print(text: &str) {
    let mut state = STDOUT.lock().unwrap_or_else(|e| e.into_inner());
    if state.closed {
        return;
    }
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        state.closed = true;
        if e.kind() != std::io::ErrorKind::BrokenPipe {
            state.error = Some(e.to_string());
        }
    }
}

/// The first error writing standard output (other than a closed pipe), if
/// any: the command then fails with status 1.
pub fn stdout_error() -> Option<String> {
    let state = STDOUT.lock().unwrap_or_else(|e| e.into_inner());
    state.error.clone()
}

/// Writes `text` to standard error, ignoring errors (a closed or full
/// standard error must not abort the process).
pub fn eprint(text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = err.write_all(text.as_bytes()).and_then(|_| err.flush());
}

/// The file format of a written demonstration, from its extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DemoFormat {
    /// `.csv`: the mocap CSV, empty cells for dropouts.
    Csv,
    /// `.json`: the JSON demonstration, `null` for dropouts.
    Json,
    /// `.c3d`: a motion-capture recording through a marker map
    /// (`demonstrate` only; see [`lrpd_core::demo::write_c3d`]).
    C3d,
}

/// The format `path` asks for; any other extension is refused (usage). A
/// device or FIFO without an extension gets CSV.
pub fn demo_format(path: &Path) -> Result<DemoFormat> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "csv" => Ok(DemoFormat::Csv),
        "json" => Ok(DemoFormat::Json),
        "c3d" => Ok(DemoFormat::C3d),
        // A device or FIFO (`/dev/null`, `/dev/stdout`) gets CSV.
        "" if matches!(classify(path), Ok((_, DestKind::WriteThrough))) => Ok(DemoFormat::Csv),
        _ => Err(CliError::usage(format!(
            "-o {}: a demonstration is written as .csv or .json (the extension picks the format), not `.{ext}`",
            path.display()
        ))),
    }
}

/// A mocap table (with its dropouts) as the bytes of a demonstration file
/// in `format`. Non-finite values are refused.
pub fn demonstration_bytes(
    path: &Path,
    format: DemoFormat,
    mocap: &stand_sim::MocapTable,
) -> Result<Vec<u8>> {
    for (i, row) in mocap.rows.iter().enumerate() {
        for (c, v) in row.iter().enumerate() {
            if let Some(v) = v.filter(|v| !v.is_finite()) {
                return Err(CliError::input(format!(
                    "{}: refusing to write the non-finite value {v} in frame {i}, column '{}': an input drove the simulation out of range",
                    path.display(),
                    lrpd_core::demo::COLUMNS[c]
                )));
            }
        }
    }
    match format {
        DemoFormat::C3d => Err(CliError::usage(format!(
            "-o {}: this command writes a demonstration as .csv or .json (only `demonstrate --markers` writes .c3d)",
            path.display()
        ))),
        DemoFormat::Csv => Ok(mocap.to_csv_string().into_bytes()),
        DemoFormat::Json => {
            use serde_json::{json, Value};
            let num = |v: Option<f64>| v.map_or(Value::Null, |v| json!(v));
            let pair = |a: Option<f64>, b: Option<f64>| json!([num(a), num(b)]);
            let mut out = format!(
                "{{\"schema\":\"{}\",\"version\":{},\"source\":{},\"frames\":[\n",
                lrpd_core::demo::SCHEMA_NAME,
                lrpd_core::demo::SCHEMA_VERSION,
                json!(mocap.source)
            );
            for (i, r) in mocap.rows.iter().enumerate() {
                let frame = json!({
                    "t": num(r[0]),
                    "body": pair(r[1], r[2]),
                    "body_yaw": num(r[3]),
                    "head_yaw": num(r[4]),
                    "hand": json!([num(r[5]), num(r[6]), num(r[7])]),
                    "visitor": pair(r[8], r[9]),
                    "stand": pair(r[10], r[11]),
                });
                out.push_str(&frame.to_string());
                out.push_str(if i + 1 < mocap.rows.len() {
                    ",\n"
                } else {
                    "\n"
                });
            }
            out.push_str("]}\n");
            Ok(out.into_bytes())
        }
    }
}
