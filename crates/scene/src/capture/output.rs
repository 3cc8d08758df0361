//! Writes a prepared dataset: the registered images (resized to a longest side, 8-bit as they came), the poses as
//! `transforms.json` (instant-ngp/nerfstudio) and as a COLMAP text model in `sparse/0`, both in the upright frame,
//! with the region's sparse points so that either loader finds the region of interest at the unit sphere.

use std::path::Path;

use glam::DVec3;
use image::ImageEncoder;
use rayon::prelude::*;

use crate::camera::Camera;
use crate::error::{Result, SceneError};
use crate::formats::colmap::{Encoding, write_model};
use crate::formats::{create_dir, transforms::frame_json, write_json};

/// JPEG quality of resized photos: visually lossless, a fraction of PNG's size.
const JPEG_QUALITY: u8 = 95;

/// One image to write: its source file and its camera in the dataset frame at the source's size.
pub struct OutputImage<'a> {
    /// The photo or video frame as COLMAP saw it.
    pub source: &'a Path,
    /// The file name in `images/`.
    pub name: &'a str,
    /// Its camera (dataset frame, source resolution).
    pub camera: Camera,
}

/// The size an image of `width` × `height` gets with its longest side at most `max_size` (aspect kept, rounded).
pub fn fitted_size(width: u32, height: u32, max_size: u32) -> (u32, u32) {
    let longest = width.max(height);
    if longest <= max_size {
        return (width, height);
    }
    let s = f64::from(max_size) / f64::from(longest);
    let fit = |v: u32| ((f64::from(v) * s).round() as u32).max(1);
    (fit(width), fit(height))
}

/// Writes `images` into `dir/images` (resized to `max_size`, copied byte for byte when already small enough),
/// then `dir/transforms.json` and `dir/sparse/0` with `points` (dataset frame). Returns the written size.
pub fn write_dataset(
    dir: &Path,
    images: &[OutputImage<'_>],
    points: &[DVec3],
    max_size: u32,
) -> Result<(u32, u32)> {
    let image_dir = dir.join("images");
    create_dir(&image_dir)?;
    let cameras: Vec<Camera> = images
        .par_iter()
        .map(|image| write_image(image, &image_dir.join(image.name), max_size))
        .collect::<Result<_>>()?;
    let names: Vec<String> = images.iter().map(|i| i.name.to_string()).collect();
    let frames: Vec<serde_json::Value> = cameras
        .iter()
        .zip(&names)
        .map(|(camera, name)| frame_json(camera, &format!("images/{name}"), None))
        .collect();
    write_json(
        &dir.join(crate::formats::ngp::FILE),
        &serde_json::json!({ "frames": frames }),
    )?;
    write_model(
        &dir.join("sparse").join("0"),
        &cameras,
        &names,
        points,
        Encoding::Text,
    )?;
    let k = cameras[0].intrinsics;
    Ok((k.width, k.height))
}

/// Writes one image and returns its camera at the written size.
fn write_image(image: &OutputImage<'_>, path: &Path, max_size: u32) -> Result<Camera> {
    let k = image.camera.intrinsics;
    let (w, h) = fitted_size(k.width, k.height, max_size);
    if (w, h) == (k.width, k.height) {
        std::fs::copy(image.source, path).map_err(|e| {
            SceneError::new(path, format!("cannot copy {}: {e}", image.source.display()))
        })?;
        return Ok(image.camera);
    }
    let decoded = image::open(image.source)
        .map_err(|e| SceneError::new(image.source, format!("cannot read image: {e}")))?;
    // Resampled in 8-bit sRGB, as photo tools do; the loader's own --downscale filters in linear light.
    let resized = decoded
        .resize_exact(w, h, image::imageops::FilterType::Lanczos3)
        .to_rgb8();
    let jpeg = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("jpg") || e.eq_ignore_ascii_case("jpeg"));
    crate::error::write_atomically(path, |tmp| {
        let file = std::fs::File::create(tmp).map_err(|e| e.to_string())?;
        let writer = std::io::BufWriter::new(file);
        if jpeg {
            image::codecs::jpeg::JpegEncoder::new_with_quality(writer, JPEG_QUALITY).write_image(
                resized.as_raw(),
                w,
                h,
                image::ExtendedColorType::Rgb8,
            )
        } else {
            image::codecs::png::PngEncoder::new(writer).write_image(
                resized.as_raw(),
                w,
                h,
                image::ExtendedColorType::Rgb8,
            )
        }
        .map_err(|e| e.to_string())
    })?;
    Ok(Camera {
        intrinsics: k.resized(w, h),
        ..image.camera
    })
}

#[cfg(test)]
mod tests {
    use super::fitted_size;

    #[test]
    fn the_longest_side_is_fitted_and_small_images_are_kept() {
        assert_eq!(fitted_size(1080, 1920, 1600), (900, 1600));
        assert_eq!(fitted_size(4000, 3000, 1000), (1000, 750));
        assert_eq!(fitted_size(640, 480, 1600), (640, 480));
    }
}
