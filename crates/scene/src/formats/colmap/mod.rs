//! COLMAP sparse model, text or binary: `cameras`, `images`, `points3D` in `sparse/0/`, `sparse/` or the folder
//! itself, images in `images/`, optional masks in `masks/` (`NAME.png` or `NAME`).
//!
//! Poses are world→camera (Hamilton quaternion qw qx qy qz, translation t; centre = −Rᵀt), OpenCV axes; COLMAP
//! puts pixel centres at +½, so cx, cy shift by −½. Models: SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV.

mod binary;
mod convert;
mod text;
mod write;

use std::path::{Path, PathBuf};

use glam::DVec3;

pub use write::{write, write_model};

use super::{RawDataset, RawFrame};
use crate::camera::{Camera, Distortion, Intrinsics};
use crate::dataset::Split;
use crate::error::{Result, SceneError};

/// Text or binary model files.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encoding {
    /// `cameras.txt`, `images.txt`, `points3D.txt`.
    Text,
    /// `cameras.bin`, `images.bin`, `points3D.bin` (little-endian).
    Binary,
}

impl Encoding {
    fn extension(self) -> &'static str {
        match self {
            Self::Text => "txt",
            Self::Binary => "bin",
        }
    }
}

/// The folder holding `cameras.{bin,txt}`, if any.
pub fn model_dir(root: &Path) -> Option<PathBuf> {
    [
        root.join("sparse").join("0"),
        root.join("sparse"),
        root.to_path_buf(),
    ]
    .into_iter()
    .find(|d| d.join("cameras.bin").is_file() || d.join("cameras.txt").is_file())
}

/// A COLMAP camera before the pose is known.
struct ColmapCamera {
    intrinsics: Intrinsics,
    distortion: Option<Distortion>,
}

/// One registered image.
struct ColmapImage {
    id: i64,
    quaternion: [f64; 4],
    translation: [f64; 3],
    camera_id: i64,
    name: String,
}

/// A triangulated point of a sparse model.
#[derive(Clone, Debug, PartialEq)]
pub struct SparsePoint {
    /// Position in the model's world units.
    pub position: DVec3,
    /// Mean reprojection error in pixels, as COLMAP stores it.
    pub error: f64,
    /// Ids of the images that observe it (one per observation, so an image may repeat).
    pub track: Vec<i64>,
}

/// A registered image of a sparse model.
#[derive(Clone, Debug)]
pub struct RegisteredImage {
    /// COLMAP's image id, which point tracks refer to.
    pub id: i64,
    /// The file name relative to the image folder.
    pub name: String,
    /// Its camera (OpenCV axes and pixel centres, camera-to-world, model units).
    pub camera: Camera,
}

/// A whole sparse model as read from one folder: what `prepare` needs beyond the loader (tracks and errors).
#[derive(Clone, Debug, Default)]
pub struct SparseModel {
    /// Registered images in file order.
    pub images: Vec<RegisteredImage>,
    /// Triangulated points (empty when the model has no points file).
    pub points: Vec<SparsePoint>,
}

/// Reads the model in `dir` (text or binary, by which `cameras` file is present). A missing points file gives an
/// empty point list; the caller decides whether that matters.
pub fn read_model(dir: &Path) -> Result<SparseModel> {
    let encoding = if dir.join("cameras.bin").is_file() {
        Encoding::Binary
    } else {
        Encoding::Text
    };
    let file = |stem: &str| dir.join(format!("{stem}.{}", encoding.extension()));
    let (cameras_path, images_path, points_path) =
        (file("cameras"), file("images"), file("points3D"));
    let (cameras, images) = match encoding {
        Encoding::Text => (text::cameras(&cameras_path)?, text::images(&images_path)?),
        Encoding::Binary => (
            binary::cameras(&cameras_path)?,
            binary::images(&images_path)?,
        ),
    };
    let points = match (points_path.is_file(), encoding) {
        (false, _) => Vec::new(),
        (true, Encoding::Text) => text::points(&points_path)?,
        (true, Encoding::Binary) => binary::points(&points_path)?,
    };
    let mut model = SparseModel {
        images: Vec::with_capacity(images.len()),
        points,
    };
    for image in images {
        let camera = cameras.get(&image.camera_id).ok_or_else(|| {
            SceneError::new(
                &images_path,
                format!(
                    "image {} refers to camera {} which cameras file lacks",
                    image.name, image.camera_id
                ),
            )
        })?;
        let pose = convert::pose_from_colmap(image.quaternion, image.translation)
            .map_err(|e| SceneError::new(&images_path, format!("image {}: {e}", image.name)))?;
        model.images.push(RegisteredImage {
            id: image.id,
            name: image.name,
            camera: Camera {
                intrinsics: camera.intrinsics,
                distortion: camera.distortion,
                camera_to_world: pose,
            },
        });
    }
    Ok(model)
}

/// The `cameras` file of the model in `dir`, which errors about intrinsics name.
fn cameras_file(dir: &Path) -> PathBuf {
    let binary = dir.join("cameras.bin");
    if binary.is_file() {
        binary
    } else {
        dir.join("cameras.txt")
    }
}

/// The sparse points of the COLMAP model in `root` (see [`model_dir`]), if there is one: formats without points
/// of their own (a `transforms.json` written beside the model it came from) take their ROI from them.
pub(crate) fn sparse_points_in(root: &Path) -> Result<Vec<DVec3>> {
    match model_dir(root) {
        Some(dir) => Ok(read_model(&dir)?
            .points
            .into_iter()
            .map(|p| p.position)
            .collect()),
        None => Ok(Vec::new()),
    }
}

pub(crate) fn read(root: &Path) -> Result<RawDataset> {
    let dir = model_dir(root)
        .ok_or_else(|| SceneError::new(root, "no COLMAP model (cameras.bin or cameras.txt)"))?;
    let model = read_model(&dir)?;
    let cameras_path = cameras_file(&dir);
    let mut raw = RawDataset::default();
    if model.points.is_empty() {
        raw.warnings.push(format!(
            "{}: no points3D file or no points; no sparse points for the ROI",
            dir.display()
        ));
    }
    raw.sparse_points = model.points.iter().map(|p| p.position).collect();
    let image_dir = root.join("images");
    let mask_dir = root.join("masks");
    for image in model.images {
        let mask_path = [
            mask_dir.join(format!("{}.png", image.name)),
            mask_dir.join(&image.name),
        ]
        .into_iter()
        .find(|p| p.is_file());
        raw.frames.push(RawFrame {
            name: super::neus::stem(Path::new(&image.name)),
            split: Split::Train,
            camera: image.camera,
            image_path: image_dir.join(&image.name),
            mask_path,
            intrinsics_file: cameras_path.clone(),
        });
    }
    raw.frames.sort_by(|a, b| a.image_path.cmp(&b.image_path));
    Ok(raw)
}
