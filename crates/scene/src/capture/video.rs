//! Frames from a video: ffmpeg writes every N-th frame as a JPEG, then the frames blurred relative to their
//! neighbours ([`crate::capture::sharpness::blurred`]) are dropped.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use rayon::prelude::*;

use super::sharpness;
use crate::error::{Result, SceneError};

/// ffmpeg's JPEG quality scale (2 = best practical): frames feed SIFT and training, so keep them close to the
/// decoded video.
const JPEG_QUALITY: &str = "2";

/// A frame left out, and why.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct DroppedFrame {
    /// The frame's file name.
    pub name: String,
    /// Its sharpness (variance of the Laplacian).
    pub sharpness: f64,
    /// The median sharpness of its neighbourhood.
    pub neighbourhood_median: f64,
}

/// Writes every `every`-th frame of `video` into `out` (which must exist) as `frame_00001.jpg`, …, with ffmpeg at
/// `program`, its output appended to `log`; returns the file names in order.
pub fn extract_frames(
    program: &Path,
    video: &Path,
    every: u32,
    out: &Path,
    log: &Path,
) -> Result<Vec<String>> {
    let log_file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)
        .map_err(|e| SceneError::new(log, format!("cannot open the log: {e}")))?;
    let status = Command::new(program)
        .args(["-hide_banner", "-nostdin", "-i"])
        .arg(video)
        .args([
            "-vf",
            &format!("select=not(mod(n\\,{}))", every.max(1)),
            "-fps_mode",
            "vfr",
            "-q:v",
            JPEG_QUALITY,
        ])
        .arg(out.join("frame_%05d.jpg"))
        .stdin(Stdio::null())
        .stdout(
            log_file
                .try_clone()
                .map_err(|e| SceneError::new(log, e.to_string()))?,
        )
        .stderr(log_file)
        .status()
        .map_err(|e| {
            let why = if e.kind() == std::io::ErrorKind::NotFound {
                "not found; install ffmpeg (Debian: apt-get install ffmpeg) or pass --ffmpeg PATH"
                    .to_string()
            } else {
                e.to_string()
            };
            SceneError::new(program, format!("cannot run ffmpeg: {why}"))
        })?;
    if !status.success() {
        return Err(SceneError::new(
            video,
            format!(
                "ffmpeg could not read frames from this video ({status}); its output is in {}",
                log.display()
            ),
        ));
    }
    let mut names: Vec<String> = std::fs::read_dir(out)
        .map_err(|e| SceneError::new(out, format!("cannot list: {e}")))?
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("frame_") && n.ends_with(".jpg"))
        .collect();
    names.sort();
    if names.is_empty() {
        return Err(SceneError::new(
            video,
            format!(
                "ffmpeg found no frames in this video; its output is in {}",
                log.display()
            ),
        ));
    }
    Ok(names)
}

/// Removes the frames of `names` (files in `dir`) that are blurred relative to their neighbours; returns the kept
/// names and what was dropped.
pub fn drop_blurred(dir: &Path, names: Vec<String>) -> Result<(Vec<String>, Vec<DroppedFrame>)> {
    let scores: Vec<f64> = names
        .par_iter()
        .map(|n| sharpness::file_sharpness(&dir.join(n)))
        .collect::<Result<_>>()?;
    let blurred = sharpness::blurred(&scores);
    let mut dropped = Vec::with_capacity(blurred.len());
    for &i in &blurred {
        let path: PathBuf = dir.join(&names[i]);
        std::fs::remove_file(&path)
            .map_err(|e| SceneError::new(&path, format!("cannot remove: {e}")))?;
        dropped.push(DroppedFrame {
            name: names[i].clone(),
            sharpness: scores[i],
            neighbourhood_median: sharpness::neighbourhood_median(&scores, i),
        });
    }
    let kept = names
        .into_iter()
        .enumerate()
        .filter(|(i, _)| !blurred.contains(i))
        .map(|(_, n)| n)
        .collect();
    Ok((kept, dropped))
}
