//! Turntables of `render --orbit N` and `relight --orbit N`: the run's dataset with its frames replaced by N
//! cameras on a circle around the object, so that every renderer that draws dataset frames draws them unchanged,
//! and the rendered frames as one animated GIF.
//!
//! The circle: about the normalised frame's up axis (z) through the region of interest's centre,
//! [`ORBIT_ELEVATION`] above its equator, at the mean distance of the dataset's cameras from that centre; the
//! cameras have the first camera of the split's intrinsics (without lens distortion).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame as GifFrame};
use pipeline::Trained;
use scene::camera::{Camera, orbit_poses};
use scene::dataset::{Frame, Split};

/// Elevation of the turntable's cameras above the equator, degrees (eval's turntable uses it too).
pub const ORBIT_ELEVATION: f64 = 25.0;
/// The animated turntable, beside its frames.
pub const ORBIT_GIF: &str = "orbit.gif";
/// How long each frame of the GIF shows, in milliseconds (a 36-view turntable turns in about 3 s).
const GIF_FRAME_MS: u32 = 80;
/// The most views a turntable takes (a typo must not start hours of rendering).
pub const MAX_ORBIT_VIEWS: usize = 720;

/// The name of turntable frame `i`.
pub fn frame_name(i: usize) -> String {
    format!("orbit_{i:03}")
}

/// Replaces the frames of `trained`'s dataset by `views` turntable cameras (module docs) with the intrinsics of
/// the split's first camera; returns their indices.
pub fn orbit_frames(trained: &mut Trained, split: Split, views: usize) -> Result<Vec<usize>> {
    if !(1..=MAX_ORBIT_VIEWS).contains(&views) {
        bail!("--orbit {views}: the turntable takes 1 to {MAX_ORBIT_VIEWS} views");
    }
    let dataset = &trained.dataset;
    let Some(&first) = dataset.indices(split).first() else {
        bail!(
            "{} has no {} frames to take the turntable's intrinsics from",
            dataset.root.display(),
            split.name()
        );
    };
    let intrinsics = dataset.frames[first].camera.intrinsics;
    let radius = (0..dataset.frames.len())
        .map(|i| dataset.normalized_camera(i).centre().length())
        .sum::<f64>()
        / dataset.frames.len() as f64;
    let frames: Vec<Frame> = orbit_poses(radius, ORBIT_ELEVATION.to_radians(), views)
        .into_iter()
        .enumerate()
        .map(|(i, camera_to_world)| {
            let normalised = Camera {
                intrinsics,
                distortion: None,
                camera_to_world,
            };
            let name = frame_name(i);
            Frame {
                image_path: PathBuf::from(format!("{name}.png")),
                name,
                split,
                camera: dataset.normalization.to_world_camera(&normalised),
                image: None,
                mask: None,
            }
        })
        .collect();
    trained.dataset.frames = frames;
    Ok((0..views).collect())
}

/// Writes the PNGs `dir/<name>.png` of the turntable's `frames` (those [`orbit_frames`] made), in order, as the
/// looping GIF `dir/orbit.gif` (through a temporary file).
pub fn write_orbit_gif(dir: &Path, frames: &[Frame]) -> Result<PathBuf> {
    let path = dir.join(ORBIT_GIF);
    scene::error::write_atomically(&path, |tmp| {
        let file = std::fs::File::create(tmp).map_err(|e| e.to_string())?;
        let mut encoder = GifEncoder::new_with_speed(std::io::BufWriter::new(file), 10);
        encoder
            .set_repeat(Repeat::Infinite)
            .map_err(|e| e.to_string())?;
        for frame in frames {
            let png = dir.join(format!("{}.png", frame.name));
            let frame = image::open(&png)
                .map_err(|e| format!("cannot read {}: {e}", png.display()))?
                .to_rgba8();
            encoder
                .encode_frame(GifFrame::from_parts(
                    frame,
                    0,
                    0,
                    Delay::from_numer_denom_ms(GIF_FRAME_MS, 1),
                ))
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    })
    .with_context(|| format!("cannot write the turntable {}", path.display()))?;
    Ok(path)
}
