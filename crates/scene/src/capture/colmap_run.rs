//! Drives the COLMAP command-line program: SIFT features with one shared camera, matching, the incremental
//! mapper, then the largest of the models it wrote. Everything COLMAP prints goes to one log file, which every
//! error names; progress is parsed from the same lines as they arrive.

use std::ffi::OsString;
use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex};

use crate::error::{Result, SceneError};
use crate::formats::colmap::{SparseModel, read_model};

/// SIFT runs on images scaled to this longest side: the poses need no more, and on two CPU cores full-size
/// 12-megapixel photos would take most of the time budget in feature extraction alone.
pub const SIFT_MAX_IMAGE_SIZE: u32 = 1024;
/// The camera model COLMAP fits: OPENCV (k1, k2, p1, p2), the richest one every loader of the project reads.
const CAMERA_MODEL: &str = "OPENCV";
/// Lines of the log quoted in an error.
const LOG_TAIL_LINES: usize = 5;

/// How image pairs are chosen for matching.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Matcher {
    /// Every pair: robust, quadratic in the image count (fine up to a few hundred photos).
    Exhaustive,
    /// Each image with its neighbours in name order: for video frames.
    Sequential,
}

/// Reads a step's progress (done, total) from one line of COLMAP's output, if the line reports it.
type ProgressParser = fn(&str) -> Option<(u64, u64)>;

/// One step's progress as COLMAP reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StepProgress {
    /// The COLMAP command running (`feature_extractor`, `exhaustive_matcher`, …).
    pub step: &'static str,
    /// Units done and the total (images, or matching blocks).
    pub done: u64,
    /// See `done`.
    pub total: u64,
}

/// The COLMAP program and the log it writes to.
pub struct Colmap {
    program: PathBuf,
    log: PathBuf,
}

impl Colmap {
    /// COLMAP at `program` (a path or a name looked up in PATH), logging to `log` (created or appended).
    pub fn new(program: &Path, log: &Path) -> Self {
        Self {
            program: program.to_path_buf(),
            log: log.to_path_buf(),
        }
    }

    /// Runs features, matching and the mapper on the images `names` (relative to `images`) with the database and
    /// models under `work`; returns the model that registered the most images, its folder, and how many models
    /// the mapper made.
    pub fn reconstruct(
        &self,
        images: &Path,
        names: &[String],
        work: &Path,
        matcher: Matcher,
        progress: &(dyn Fn(StepProgress) + Sync),
    ) -> Result<(SparseModel, PathBuf, usize)> {
        let database = work.join("database.db");
        let list = work.join("image_list.txt");
        std::fs::write(&list, names.join("\n") + "\n")
            .map_err(|e| SceneError::new(&list, format!("cannot write: {e}")))?;
        let n = names.len() as u64;
        let os = |s: &str| OsString::from(s);
        let path = |p: &Path| p.as_os_str().to_os_string();
        self.run(
            "feature_extractor",
            &[
                os("--database_path"),
                path(&database),
                os("--image_path"),
                path(images),
                os("--image_list_path"),
                path(&list),
                os("--ImageReader.single_camera"),
                os("1"),
                os("--ImageReader.camera_model"),
                os(CAMERA_MODEL),
                os("--SiftExtraction.use_gpu"),
                os("0"),
                os("--SiftExtraction.max_image_size"),
                os(&SIFT_MAX_IMAGE_SIZE.to_string()),
            ],
            &|line| bracket_count(line, "Processed file [").map(|(d, _)| (d, n)),
            progress,
        )?;
        let (step, parse): (&'static str, ProgressParser) = match matcher {
            Matcher::Exhaustive => ("exhaustive_matcher", |line| {
                // "Matching block [i/B, j/B]": blocks in row-major order.
                let (i, b) = bracket_count(line, "Matching block [")?;
                let rest = &line[line.find(", ")? + 2..];
                let (j, _) = fraction(rest)?;
                Some(((i - 1) * b + j, b * b))
            }),
            Matcher::Sequential => ("sequential_matcher", |line| {
                bracket_count(line, "Matching image [")
            }),
        };
        self.run(
            step,
            &[
                os("--database_path"),
                path(&database),
                os("--SiftMatching.use_gpu"),
                os("0"),
            ],
            &parse,
            progress,
        )?;
        let sparse = work.join("sparse");
        std::fs::create_dir_all(&sparse)
            .map_err(|e| SceneError::new(&sparse, format!("cannot create folder: {e}")))?;
        let mapped = self.run(
            "mapper",
            &[
                os("--database_path"),
                path(&database),
                os("--image_path"),
                path(images),
                os("--output_path"),
                path(&sparse),
            ],
            &|line| {
                // "Registering image #ID (K)": K images registered in the current model.
                let k = line.split("Registering image #").nth(1)?;
                let k: u64 = k
                    .split('(')
                    .nth(1)?
                    .split(')')
                    .next()?
                    .trim()
                    .parse()
                    .ok()?;
                Some((k.min(n), n))
            },
            progress,
        );
        // The mapper exits non-zero when it found no initial pair; that case has its own, clearer message.
        match (mapped, self.largest_model(&sparse)) {
            (Ok(()), found) => found,
            (Err(failed), Ok(_)) => Err(failed),
            (Err(_), Err(no_model)) => Err(no_model),
        }
    }

    /// The model with the most registered images among `sparse/N`, its folder and the number of models.
    fn largest_model(&self, sparse: &Path) -> Result<(SparseModel, PathBuf, usize)> {
        let mut best: Option<(SparseModel, PathBuf)> = None;
        let mut count = 0;
        let entries = std::fs::read_dir(sparse)
            .map_err(|e| SceneError::new(sparse, format!("cannot list: {e}")))?;
        let mut dirs: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.join("cameras.bin").is_file() || p.join("cameras.txt").is_file())
            .collect();
        dirs.sort();
        for dir in dirs {
            count += 1;
            let model = read_model(&dir)?;
            if best
                .as_ref()
                .is_none_or(|(b, _)| model.images.len() > b.images.len())
            {
                best = Some((model, dir));
            }
        }
        let (model, dir) = best.ok_or_else(|| {
            SceneError::new(
                &self.log,
                format!(
                    "COLMAP's mapper made no model: no pair of images matched well enough to start one \
                     (too little texture or overlap?); the last lines of this log: {}",
                    self.log_tail()
                ),
            )
        })?;
        Ok((model, dir, count))
    }

    /// Runs one COLMAP command, appending its output to the log and reporting progress parsed from its lines.
    fn run(
        &self,
        step: &'static str,
        args: &[OsString],
        parse: &(dyn Fn(&str) -> Option<(u64, u64)> + Sync),
        progress: &(dyn Fn(StepProgress) + Sync),
    ) -> Result<()> {
        let log = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&self.log)
            .map_err(|e| SceneError::new(&self.log, format!("cannot open the log: {e}")))?;
        let log = Arc::new(Mutex::new(log));
        let mut line = format!("$ {} {step}", self.program.display());
        for a in args {
            line += &format!(" {}", a.to_string_lossy());
        }
        let _ = writeln!(log.lock().expect("log lock"), "{line}");
        let mut child = Command::new(&self.program)
            .arg(step)
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| {
                let why = if e.kind() == std::io::ErrorKind::NotFound {
                    "not found; install COLMAP (Debian: apt-get install colmap) or pass --colmap PATH".to_string()
                } else {
                    e.to_string()
                };
                SceneError::new(&self.program, format!("cannot run COLMAP: {why}"))
            })?;
        let stdout = child.stdout.take().expect("piped");
        let stderr = child.stderr.take().expect("piped");
        std::thread::scope(|scope| {
            let pump = |stream: Box<dyn Read + Send>| {
                let log = Arc::clone(&log);
                move || {
                    for line in BufReader::new(stream)
                        .lines()
                        .map_while(std::io::Result::ok)
                    {
                        let _ = writeln!(log.lock().expect("log lock"), "{line}");
                        if let Some((done, total)) = parse(&line) {
                            progress(StepProgress { step, done, total });
                        }
                    }
                }
            };
            scope.spawn(pump(Box::new(stdout)));
            scope.spawn(pump(Box::new(stderr)));
        });
        let status = child
            .wait()
            .map_err(|e| SceneError::new(&self.program, format!("COLMAP {step}: {e}")))?;
        if !status.success() {
            return Err(SceneError::new(
                &self.log,
                format!(
                    "COLMAP {step} failed ({status}); the last lines of this log: {}",
                    self.log_tail()
                ),
            ));
        }
        Ok(())
    }

    /// The last lines of the log, joined for an error message.
    fn log_tail(&self) -> String {
        let text = std::fs::read_to_string(&self.log).unwrap_or_default();
        let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
        lines[lines.len().saturating_sub(LOG_TAIL_LINES)..].join(" | ")
    }
}

/// `(a, b)` from a line holding `prefix` followed by `a/b`.
fn bracket_count(line: &str, prefix: &str) -> Option<(u64, u64)> {
    fraction(&line[line.find(prefix)? + prefix.len()..])
}

/// `(a, b)` from text starting `a/b`.
fn fraction(text: &str) -> Option<(u64, u64)> {
    let (a, rest) = text.split_once('/')?;
    let b: String = rest.chars().take_while(char::is_ascii_digit).collect();
    Some((a.trim().parse().ok()?, b.parse().ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progress_is_read_from_colmap_lines() {
        assert_eq!(
            bracket_count("Processed file [12/50]", "Processed file ["),
            Some((12, 50))
        );
        assert_eq!(
            bracket_count("Matching block [2/3, 1/3] in 0.5s", "Matching block ["),
            Some((2, 3))
        );
        assert_eq!(bracket_count("Elapsed time: 0.1", "Processed file ["), None);
    }
}
