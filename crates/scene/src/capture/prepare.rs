//! `prepare`'s whole chain: input (a folder of photos or a video) → COLMAP → upright frame → dataset. The dataset
//! is written under a hidden temporary sibling name and renamed at the end, so a failure leaves no half-written
//! folder; COLMAP's and ffmpeg's output goes to `DATA.prepare.log` beside it while running (kept there on
//! failure, the path every error names) and ends up as `DATA/colmap.log`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use glam::DVec3;
use serde::Serialize;

use super::colmap_run::{Colmap, Matcher, SIFT_MAX_IMAGE_SIZE, StepProgress};
use super::output::{OutputImage, write_dataset};
use super::upright::{self, UpSource};
use super::video::{self, DroppedFrame};
use crate::error::{Result, SceneError};

/// Image files taken from an input folder.
pub const IMAGE_EXTENSIONS: [&str; 3] = ["jpg", "jpeg", "png"];
/// A model with fewer registered images than this has no usable poses.
pub const MIN_REGISTERED: usize = 3;
/// The summary file in the dataset.
pub const SUMMARY_FILE: &str = "prepare.json";

/// What `prepare` does.
#[derive(Clone, Debug)]
pub struct PrepareOptions {
    /// A folder of photos or a video file.
    pub input: PathBuf,
    /// The dataset folder to write (must not exist).
    pub out: PathBuf,
    /// Longest side of the written images, pixels.
    pub max_size: u32,
    /// How COLMAP pairs images.
    pub matcher: Matcher,
    /// The COLMAP program.
    pub colmap: PathBuf,
    /// The ffmpeg program (videos only).
    pub ffmpeg: PathBuf,
    /// Keep every N-th frame of a video.
    pub every: u32,
    /// Up direction in COLMAP's frame instead of the cameras' agreed up.
    pub up: Option<DVec3>,
}

/// Progress of the chain, for a progress bar.
#[derive(Clone, Copy, Debug)]
pub enum Event {
    /// ffmpeg is taking frames from the video.
    ExtractingFrames,
    /// Frames are scored for sharpness.
    ScoringSharpness,
    /// A COLMAP step reported progress.
    Colmap(StepProgress),
    /// The dataset is being written.
    Writing,
}

/// What `prepare` did, written to `prepare.json` and printed.
#[derive(Clone, Debug, Serialize)]
pub struct PrepareSummary {
    /// The input folder or video.
    pub input: PathBuf,
    /// The dataset written.
    pub out: PathBuf,
    /// Images found in the folder (or frames taken from the video, after dropping blurred ones).
    pub images_found: usize,
    /// Images with a pose in the largest model.
    pub images_registered: usize,
    /// Images the largest model left out.
    pub unregistered: Vec<String>,
    /// Video frames dropped as blurred.
    pub dropped_blurred: Vec<DroppedFrame>,
    /// Video frames ffmpeg wrote before the blur filter (0 for a folder).
    pub video_frames: usize,
    /// Models the mapper made (the largest is kept).
    pub models: usize,
    /// Mean reprojection error over all observations, pixels of the images COLMAP read.
    pub mean_reprojection_error_px: f64,
    /// Mean number of images observing a point.
    pub mean_track_length: f64,
    /// Points in the model.
    pub points: usize,
    /// Points kept as the region the cameras look at (written with the poses; they set the unit sphere).
    pub region_points: usize,
    /// The up direction in COLMAP's frame.
    pub up: [f64; 3],
    /// Where it came from.
    pub up_source: UpSource,
    /// dataset = M · colmap, 4 × 4 row-major: the similarity applied to every pose and point.
    pub colmap_to_dataset: [[f64; 4]; 4],
    /// Its inverse, to bring results back into COLMAP's frame.
    pub dataset_to_colmap: [[f64; 4]; 4],
    /// Width and height of the written images.
    pub image_size: [u32; 2],
    /// How images were paired.
    pub matcher: Matcher,
    /// Longest side SIFT ran at.
    pub sift_max_image_size: u32,
}

/// Runs the chain (see the module docs).
pub fn prepare(
    options: &PrepareOptions,
    progress: &(dyn Fn(Event) + Sync),
) -> Result<PrepareSummary> {
    let out = &options.out;
    if out.exists() {
        return Err(SceneError::new(
            out,
            "already exists; prepare writes a new dataset folder",
        ));
    }
    let name = out
        .file_name()
        .ok_or_else(|| SceneError::new(out, "has no folder name"))?
        .to_string_lossy()
        .into_owned();
    let tmp = out.with_file_name(format!(".{name}.partial-{}", std::process::id()));
    let log = out.with_file_name(format!("{name}.prepare.log"));
    for stale in [&tmp, &log] {
        if stale.is_dir() {
            let _ = std::fs::remove_dir_all(stale);
        } else if stale.exists() {
            let _ = std::fs::remove_file(stale);
        }
    }
    crate::formats::create_dir(&tmp)?;
    let result = run(options, &tmp, &log, progress);
    match result {
        Ok(summary) => {
            let _ = std::fs::remove_dir_all(tmp.join("frames"));
            std::fs::rename(&log, tmp.join("colmap.log")).map_err(|e| {
                SceneError::new(&log, format!("cannot move the log into the dataset: {e}"))
            })?;
            std::fs::rename(&tmp, out).map_err(|e| {
                SceneError::new(
                    out,
                    format!("cannot rename {} into place: {e}", tmp.display()),
                )
            })?;
            Ok(summary)
        }
        Err(e) => {
            let _ = std::fs::remove_dir_all(&tmp);
            // A log no program wrote to says nothing; one they did is what the error points at.
            if std::fs::metadata(&log).is_ok_and(|m| m.len() == 0) {
                let _ = std::fs::remove_file(&log);
            }
            Err(e)
        }
    }
}

fn run(
    options: &PrepareOptions,
    tmp: &Path,
    log: &Path,
    progress: &(dyn Fn(Event) + Sync),
) -> Result<PrepareSummary> {
    let input = &options.input;
    let (image_dir, names, dropped, video_frames) = if input.is_file() {
        let frames = tmp.join("frames");
        crate::formats::create_dir(&frames)?;
        progress(Event::ExtractingFrames);
        let all = video::extract_frames(&options.ffmpeg, input, options.every, &frames, log)?;
        progress(Event::ScoringSharpness);
        let count = all.len();
        let (kept, dropped) = video::drop_blurred(&frames, all)?;
        (frames, kept, dropped, count)
    } else if input.is_dir() {
        (input.clone(), list_images(input)?, Vec::new(), 0)
    } else {
        return Err(SceneError::new(
            input,
            "does not exist (expected a folder of photos or a video file)",
        ));
    };
    check_one_size(&image_dir, &names)?;
    let colmap_dir = tmp.join("colmap");
    crate::formats::create_dir(&colmap_dir)?;
    let colmap = Colmap::new(&options.colmap, log);
    let (model, _, models) =
        colmap.reconstruct(&image_dir, &names, &colmap_dir, options.matcher, &|p| {
            progress(Event::Colmap(p))
        })?;
    if model.images.len() < MIN_REGISTERED {
        return Err(SceneError::new(
            log,
            format!(
                "COLMAP registered {} of {} images (at least {MIN_REGISTERED} are needed): they share too \
                 little texture or overlap; see this log",
                model.images.len(),
                names.len()
            ),
        ));
    }
    let cameras: Vec<_> = model.images.iter().map(|i| i.camera).collect();
    let region = upright::region_points(&model);
    let (similarity, up, up_source) =
        upright::estimate(&cameras, &region, options.up).map_err(|e| SceneError::new(input, e))?;
    progress(Event::Writing);
    let mut registered: Vec<_> = model.images.iter().collect();
    registered.sort_by(|a, b| a.name.cmp(&b.name));
    let sources: Vec<PathBuf> = registered.iter().map(|i| image_dir.join(&i.name)).collect();
    let images: Vec<OutputImage<'_>> = registered
        .iter()
        .zip(&sources)
        .map(|(i, source)| OutputImage {
            source,
            name: &i.name,
            camera: similarity.camera(&i.camera),
        })
        .collect();
    let points: Vec<DVec3> = region.iter().map(|p| similarity.point(*p)).collect();
    let size = write_dataset(tmp, &images, &points, options.max_size)?;
    let observations: usize = model.points.iter().map(|p| p.track.len()).sum();
    let error_sum: f64 = model
        .points
        .iter()
        .map(|p| p.error * p.track.len() as f64)
        .sum();
    let unregistered = names
        .iter()
        .filter(|n| !registered.iter().any(|r| &r.name == *n))
        .cloned()
        .collect();
    let matrix = similarity.matrix();
    let summary = PrepareSummary {
        input: input.clone(),
        out: options.out.clone(),
        images_found: names.len(),
        images_registered: registered.len(),
        unregistered,
        dropped_blurred: dropped,
        video_frames,
        models,
        mean_reprojection_error_px: error_sum / observations.max(1) as f64,
        mean_track_length: observations as f64 / model.points.len().max(1) as f64,
        points: model.points.len(),
        region_points: points.len(),
        up: up.to_array(),
        up_source,
        colmap_to_dataset: matrix.transpose().to_cols_array_2d(),
        dataset_to_colmap: matrix.inverse().transpose().to_cols_array_2d(),
        image_size: [size.0, size.1],
        matcher: options.matcher,
        sift_max_image_size: SIFT_MAX_IMAGE_SIZE,
    };
    let json = serde_json::to_value(&summary).map_err(|e| SceneError::new(tmp, e.to_string()))?;
    crate::formats::write_json(&tmp.join(SUMMARY_FILE), &json)?;
    Ok(summary)
}

/// The image files directly in `dir`, sorted by name.
fn list_images(dir: &Path) -> Result<Vec<String>> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map_err(|e| SceneError::new(dir, format!("cannot list: {e}")))?
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_file())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| {
            Path::new(n)
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| IMAGE_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
        })
        .collect();
    names.sort();
    if names.is_empty() {
        return Err(SceneError::new(
            dir,
            format!(
                "no images in this folder (looked for .{})",
                IMAGE_EXTENSIONS.join(", .")
            ),
        ));
    }
    Ok(names)
}

/// Refuses images of more than one size: COLMAP is asked for one shared camera, which photos from different
/// cameras (or zoom settings) do not have.
fn check_one_size(dir: &Path, names: &[String]) -> Result<()> {
    let mut sizes: BTreeMap<(u32, u32), Vec<&str>> = BTreeMap::new();
    for n in names {
        let size = crate::image::image_size(&dir.join(n))?;
        sizes.entry(size).or_default().push(n);
    }
    if sizes.len() > 1 {
        let list: Vec<String> = sizes
            .iter()
            .map(|((w, h), files)| format!("{w}×{h}: {} (e.g. {})", files.len(), files[0]))
            .collect();
        return Err(SceneError::new(
            dir,
            format!(
                "the images have {} different sizes ({}); prepare assumes one camera for all of them: put each \
                 camera's photos in a folder of its own",
                sizes.len(),
                list.join("; ")
            ),
        ));
    }
    Ok(())
}
