//! The one error type of the crate: every failure names the file (or folder) it concerns and what is wrong.

use std::path::{Path, PathBuf};

/// A loader or writer failure, always tied to a path so the user knows which file to fix.
#[derive(Debug, thiserror::Error)]
#[error("{}: {message}", path.display())]
pub struct SceneError {
    /// The file or folder the problem is in.
    pub path: PathBuf,
    /// What is wrong, in words.
    pub message: String,
}

impl SceneError {
    /// An error about `path`.
    pub fn new(path: &Path, message: impl Into<String>) -> Self {
        Self {
            path: path.to_path_buf(),
            message: message.into(),
        }
    }
}

/// Result of every fallible function in this crate.
pub type Result<T> = std::result::Result<T, SceneError>;

/// Writes a file through `write` under a temporary name beside `path`, then renames it into place, so a crash never
/// leaves a half-written output under the final name.
pub fn write_atomically(
    path: &Path,
    write: impl FnOnce(&Path) -> std::result::Result<(), String>,
) -> Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| SceneError::new(path, "output path has no file name"))?;
    let tmp = path.with_file_name(format!(".{}.tmp", name.to_string_lossy()));
    if let Err(message) = write(&tmp) {
        // The temporary may not exist if `write` failed before creating it; nothing else to clean up.
        let _ = std::fs::remove_file(&tmp);
        return Err(SceneError::new(path, message));
    }
    std::fs::rename(&tmp, path)
        .map_err(|e| SceneError::new(path, format!("cannot rename temporary file: {e}")))
}

/// Reads a whole text file, naming it on failure.
pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| SceneError::new(path, format!("cannot read: {e}")))
}
