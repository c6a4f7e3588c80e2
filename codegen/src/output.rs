//! Atomic outputs: every file is written to a temporary file in the same
//! directory and renamed over the destination only once it is complete, so
//! a failing step leaves no half-written file and never touches an earlier
//! output.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{CliError, Result};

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

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut tmp = temp_beside(path)?;
    tmp.write_all(bytes)
        .and_then(|_| tmp.flush())
        .map_err(|e| CliError::io(path, e))?;
    tmp.persist(path).map_err(|e| CliError::io(path, e.error))?;
    Ok(())
}

/// Several files produced by one writer call (e.g. a figure's SVG and PNG),
/// written to temporary paths and renamed together by [`Staged::commit`].
/// Dropping it without committing removes the temporary files.
#[derive(Debug, Default)]
pub struct Staged {
    files: Vec<(tempfile::TempPath, PathBuf)>,
}

impl Staged {
    /// No files yet.
    pub fn new() -> Staged {
        Staged::default()
    }

    /// Reserves a temporary path for `dest` (same directory and extension)
    /// and returns it, for a writer that takes a path.
    pub fn path_for(&mut self, dest: &Path) -> Result<PathBuf> {
        let tmp = temp_beside(dest)?.into_temp_path();
        let p = tmp.to_path_buf();
        self.files.push((tmp, dest.to_path_buf()));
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

    /// Renames every staged file over its destination.
    pub fn commit(self) -> Result<()> {
        for (tmp, dest) in self.files {
            tmp.persist(&dest)
                .map_err(|e| CliError::io(&dest, e.error))?;
        }
        Ok(())
    }
}

/// Writes `text` to standard output. A closed pipe (`codegen trace ... |
/// head`) ends the output quietly instead of panicking like `print!`.
pub fn print(text: &str) {
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes()).and_then(|_| out.flush());
}
