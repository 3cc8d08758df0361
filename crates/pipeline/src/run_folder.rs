//! The run folder: one self-describing directory per run (resolved config, log, checkpoints, outputs, report).
//!
//! Every file is written under a temporary name in the same directory and renamed into place, so a killed process
//! never leaves a half-written file under a final name.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use crate::layout::{RunLayout, Stage};

/// The marker file that identifies a directory as a factored-neus run.
const MARKER: &str = RunLayout::MARKER;

/// A run folder on disk.
pub struct RunFolder {
    root: PathBuf,
}

impl RunFolder {
    /// Creates `root` as a new run, or reopens it when it already is one and `reuse` is set.
    ///
    /// Refuses a non-empty directory that is not a run, so a typo never scatters files into a user's folder, and an
    /// existing run unless `reuse` (resume, or a later stage) is asked for.
    pub fn create(root: &Path, description: &serde_json::Value, reuse: bool) -> Result<Self> {
        let marker = root.join(MARKER);
        if marker.exists() {
            if !reuse {
                bail!(
                    "{} already holds a run; pass --resume to continue it or choose another --out",
                    root.display()
                );
            }
            return Ok(Self {
                root: root.to_path_buf(),
            });
        }
        if root.exists() {
            let mut entries =
                fs::read_dir(root).with_context(|| format!("cannot read {}", root.display()))?;
            if entries.next().is_some() {
                bail!(
                    "{} exists, is not empty and is not a factored-neus run folder",
                    root.display()
                );
            }
        }
        fs::create_dir_all(root)
            .with_context(|| format!("cannot create run folder {}", root.display()))?;
        let folder = Self {
            root: root.to_path_buf(),
        };
        folder.write_json(MARKER, description)?;
        Ok(folder)
    }

    /// Opens an existing run folder (for `render`, `eval`, later stages).
    pub fn open(root: &Path) -> Result<Self> {
        if !root.join(MARKER).is_file() {
            bail!(
                "{} is not a factored-neus run folder (no {MARKER})",
                root.display()
            );
        }
        Ok(Self {
            root: root.to_path_buf(),
        })
    }

    /// The folder's path.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// A path inside the folder.
    pub fn path(&self, relative: &str) -> PathBuf {
        self.root.join(relative)
    }

    /// Writes `bytes` to `relative` atomically, creating parent directories.
    pub fn write_bytes(&self, relative: &str, bytes: &[u8]) -> Result<()> {
        write_atomic(&self.path(relative), bytes)
    }

    /// Writes `value` as pretty JSON to `relative` atomically.
    pub fn write_json(&self, relative: &str, value: &serde_json::Value) -> Result<()> {
        let mut text = serde_json::to_string_pretty(value)?;
        text.push('\n');
        self.write_bytes(relative, text.as_bytes())
    }

    /// Opens `relative` (usually `log.jsonl`) for appending one JSON object per line, first cutting it back to
    /// the records of steps up to `step`, the step training continues from: a resumed run logs again the steps
    /// its killed predecessor logged after the last checkpoint, and a start from step 0 keeps nothing of an
    /// earlier start. Lines that are not a record with a step (one torn by a kill mid-write) go too.
    pub fn log(&self, relative: &str, step: u64) -> Result<JsonLog> {
        let path = self.path(relative);
        match fs::read_to_string(&path) {
            Ok(text) => {
                let kept: String = text
                    .lines()
                    .filter(|line| record_step(line).is_some_and(|s| s <= step))
                    .flat_map(|line| [line, "\n"])
                    .collect();
                if kept != text {
                    write_atomic(&path, kept.as_bytes())?;
                }
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
        }
        let file = fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .with_context(|| format!("cannot open {} for appending", path.display()))?;
        Ok(JsonLog { path, file })
    }
}

/// The `step` of a log line, when it is a JSON record that has one.
fn record_step(line: &str) -> Option<u64> {
    serde_json::from_str::<serde_json::Value>(line).ok()?["step"].as_u64()
}

/// Checks `--resume` against the checkpoint of `stage` in the run folder `root`: continuing needs one, and a
/// fresh start must not train over one.
pub fn check_resume(root: &Path, stage: Stage, resume: bool) -> Result<()> {
    let path = root.join(RunLayout::checkpoint(stage));
    let stage = stage.number();
    match (resume, path.exists()) {
        (false, true) => bail!(
            "{} already has a stage-{stage} checkpoint ({}); pass --resume to continue it",
            root.display(),
            path.display()
        ),
        (true, false) => bail!(
            "{} has no stage-{stage} checkpoint ({}) to resume from; drop --resume to start stage {stage} afresh",
            root.display(),
            path.display()
        ),
        _ => Ok(()),
    }
}

/// An append-only JSON-lines log; each record is flushed as it is written so a killed run keeps its history.
pub struct JsonLog {
    path: PathBuf,
    file: fs::File,
}

impl JsonLog {
    /// Appends one record.
    pub fn append(&mut self, record: &serde_json::Value) -> Result<()> {
        let mut line = serde_json::to_string(record)?;
        line.push('\n');
        self.file
            .write_all(line.as_bytes())
            .and_then(|()| self.file.flush())
            .with_context(|| format!("cannot append to {}", self.path.display()))
    }
}

/// Writes `bytes` to `path` via a temporary sibling and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    fs::create_dir_all(parent).with_context(|| format!("cannot create {}", parent.display()))?;
    let name = path
        .file_name()
        .with_context(|| format!("{} has no file name", path.display()))?;
    let temporary = parent.join(format!(".{}.tmp", name.to_string_lossy()));
    fs::write(&temporary, bytes)
        .with_context(|| format!("cannot write {}", temporary.display()))?;
    fs::rename(&temporary, path).with_context(|| {
        format!(
            "cannot rename {} to {}",
            temporary.display(),
            path.display()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_a_foreign_non_empty_folder_and_an_existing_run_without_reuse() {
        let dir = tempfile::tempdir().unwrap();
        fs::write(dir.path().join("notes.txt"), "mine").unwrap();
        let err = RunFolder::create(dir.path(), &serde_json::json!({}), false)
            .err()
            .unwrap();
        assert!(
            err.to_string()
                .contains("is not a factored-neus run folder"),
            "{err}"
        );

        let run = dir.path().join("run");
        RunFolder::create(&run, &serde_json::json!({"command": "train"}), false).unwrap();
        let err = RunFolder::create(&run, &serde_json::json!({}), false)
            .err()
            .unwrap();
        assert!(err.to_string().contains("--resume"), "{err}");
        assert!(RunFolder::create(&run, &serde_json::json!({}), true).is_ok());
        assert!(RunFolder::open(&run).is_ok());
        assert!(RunFolder::open(dir.path()).is_err());
    }

    #[test]
    fn log_appends_lines_and_atomic_writes_leave_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let run = RunFolder::create(&dir.path().join("r"), &serde_json::json!({}), false).unwrap();
        let mut log = run.log("log.jsonl", 0).unwrap();
        log.append(&serde_json::json!({"step": 1, "loss": 0.5}))
            .unwrap();
        log.append(&serde_json::json!({"step": 2, "loss": 0.25}))
            .unwrap();
        let text = fs::read_to_string(run.path("log.jsonl")).unwrap();
        let steps: Vec<i64> = text
            .lines()
            .map(|l| {
                serde_json::from_str::<serde_json::Value>(l).unwrap()["step"]
                    .as_i64()
                    .unwrap()
            })
            .collect();
        assert_eq!(steps, vec![1, 2]);
        run.write_bytes("sub/out.txt", b"hello").unwrap();
        assert_eq!(fs::read(run.path("sub/out.txt")).unwrap(), b"hello");
        let leftovers: Vec<_> = fs::read_dir(run.path("sub"))
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(leftovers.len(), 1, "{leftovers:?}");
    }

    #[test]
    fn reopening_a_log_cuts_it_back_to_the_step_training_continues_from() {
        let dir = tempfile::tempdir().unwrap();
        let run = RunFolder::create(&dir.path().join("r"), &serde_json::json!({}), false).unwrap();
        let mut text: String = (1..=6)
            .map(|step| format!("{}\n", serde_json::json!({"step": step, "loss": 0.5})))
            .collect();
        // A kill in the middle of an append leaves a torn last line.
        text.push_str("{\"step\": 7, \"lo");
        fs::write(run.path("log.jsonl"), &text).unwrap();
        let steps = || -> Vec<u64> {
            fs::read_to_string(run.path("log.jsonl"))
                .unwrap()
                .lines()
                .map(|l| record_step(l).unwrap())
                .collect()
        };
        let mut log = run.log("log.jsonl", 4).unwrap();
        assert_eq!(steps(), [1, 2, 3, 4]);
        log.append(&serde_json::json!({"step": 5})).unwrap();
        assert_eq!(steps(), [1, 2, 3, 4, 5]);
        let leftovers: Vec<_> = fs::read_dir(run.root())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(leftovers.len(), 2, "{leftovers:?}");
        run.log("log.jsonl", 0).unwrap();
        assert_eq!(steps(), Vec::<u64>::new());
    }

    #[test]
    fn resume_needs_a_checkpoint_and_a_fresh_start_refuses_one() {
        let dir = tempfile::tempdir().unwrap();
        let err = check_resume(dir.path(), Stage::Two, true)
            .unwrap_err()
            .to_string();
        assert_eq!(
            err,
            format!(
                "{0} has no stage-2 checkpoint ({0}/checkpoints/stage2.safetensors) to resume from; drop --resume \
                 to start stage 2 afresh",
                dir.path().display()
            )
        );
        assert!(check_resume(dir.path(), Stage::Two, false).is_ok());
        fs::create_dir(dir.path().join("checkpoints")).unwrap();
        fs::write(dir.path().join("checkpoints/stage2.safetensors"), b"").unwrap();
        assert!(check_resume(dir.path(), Stage::Two, true).is_ok());
        let err = check_resume(dir.path(), Stage::Two, false)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("already has a stage-2 checkpoint") && err.contains("pass --resume"),
            "{err}"
        );
    }
}
