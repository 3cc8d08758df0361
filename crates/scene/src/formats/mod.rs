//! Dataset formats: detection, one reader (and writer) per format, and what they share.
//!
//! Each reader turns its files into [`RawFrame`]s (camera in the input's WORLD units, OpenCV axes and pixel centres,
//! image and mask paths); [`crate::dataset::Dataset::load`] then decodes pixels, applies options and picks the ROI.

pub mod blender;
pub mod colmap;
pub mod neus;
pub mod ngp;
pub(crate) mod transforms;

use std::path::{Path, PathBuf};

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::camera::Camera;
use crate::dataset::{Dataset, Split};
use crate::error::{Result, SceneError};
use crate::normalization::Normalization;

/// The dataset layouts the loader understands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DatasetFormat {
    /// NeuS/IDR: `image/`, `mask/`, `cameras_sphere.npz` or `cameras.npz`.
    Neus,
    /// NeRF-synthetic: `transforms_{train,val,test}.json`, RGBA PNGs.
    Blender,
    /// instant-ngp / nerfstudio: one `transforms.json`.
    Ngp,
    /// COLMAP sparse model (text or binary) plus `images/`.
    Colmap,
}

impl DatasetFormat {
    /// Every format, in detection order: NeRF-synthetic first because it is the one layout that carries an explicit
    /// train/test split (a `synth` folder holds three layouts of the same views).
    pub const ALL: [Self; 4] = [Self::Blender, Self::Neus, Self::Ngp, Self::Colmap];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Self::Neus => "neus",
            Self::Blender => "blender",
            Self::Ngp => "ngp",
            Self::Colmap => "colmap",
        }
    }

    /// True when `root` holds this format's marker files.
    pub fn is_present_in(self, root: &Path) -> bool {
        match self {
            Self::Neus => neus::camera_file(root).is_some(),
            Self::Blender => root.join("transforms_train.json").is_file(),
            Self::Ngp => root.join("transforms.json").is_file(),
            Self::Colmap => colmap::model_dir(root).is_some(),
        }
    }
}

impl std::str::FromStr for DatasetFormat {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|f| f.name() == s.to_ascii_lowercase())
            .ok_or_else(|| format!("unknown format `{s}` (expected neus, blender, ngp or colmap)"))
    }
}

impl std::fmt::Display for DatasetFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Picks the format from a folder's content (first match in [`DatasetFormat::ALL`] order).
pub fn detect(root: &Path) -> Result<DatasetFormat> {
    DatasetFormat::ALL.into_iter().find(|f| f.is_present_in(root)).ok_or_else(|| {
        SceneError::new(
            root,
            "no dataset found: expected cameras_sphere.npz/cameras.npz (neus), transforms_train.json (blender), \
             transforms.json (ngp) or a COLMAP model (sparse/0/cameras.bin|txt)",
        )
    })
}

/// One frame as a reader found it, before pixels are decoded.
#[derive(Clone, Debug)]
pub(crate) struct RawFrame {
    pub name: String,
    pub split: Split,
    /// Camera in world units; width/height are 0 when the format leaves them to the image.
    pub camera: Camera,
    pub image_path: PathBuf,
    pub mask_path: Option<PathBuf>,
    /// The file the camera's intrinsics were read from, which errors about them name.
    pub intrinsics_file: PathBuf,
}

/// What a reader returns.
#[derive(Debug, Default)]
pub(crate) struct RawDataset {
    pub frames: Vec<RawFrame>,
    /// The format's own normalisation (NeuS `scale_mat`), if it has one.
    pub scale_mat: Option<Normalization>,
    /// Sparse reconstruction points in world units (COLMAP).
    pub sparse_points: Vec<DVec3>,
    pub warnings: Vec<String>,
}

/// Reads `root` in `format`; `strict` turns missing images into an error.
pub(crate) fn read(root: &Path, format: DatasetFormat, strict: bool) -> Result<RawDataset> {
    let mut raw = match format {
        DatasetFormat::Neus => neus::read(root)?,
        DatasetFormat::Blender => blender::read(root)?,
        DatasetFormat::Ngp => ngp::read(root)?,
        DatasetFormat::Colmap => colmap::read(root)?,
    };
    let listed = raw.frames.len();
    let (present, missing): (Vec<RawFrame>, Vec<RawFrame>) =
        raw.frames.into_iter().partition(|f| f.image_path.is_file());
    if !missing.is_empty() {
        let names: Vec<String> = missing
            .iter()
            .map(|f| {
                f.image_path
                    .strip_prefix(root)
                    .unwrap_or(&f.image_path)
                    .display()
                    .to_string()
            })
            .collect();
        let message = format!(
            "{} of {listed} listed frames have no image file: {}",
            missing.len(),
            names.join(", ")
        );
        if strict || present.is_empty() {
            return Err(SceneError::new(root, message));
        }
        raw.warnings.push(message);
    }
    if present.is_empty() {
        return Err(SceneError::new(root, "the dataset has no frames"));
    }
    raw.frames = present;
    Ok(raw)
}

/// Writes `dataset` (pixels required) into `dir` in `format`; used to convert between formats and by tests.
pub fn write(dataset: &Dataset, dir: &Path, format: DatasetFormat) -> Result<()> {
    create_dir(dir)?;
    match format {
        DatasetFormat::Neus => neus::write(dataset, dir),
        DatasetFormat::Blender => blender::write(dataset, dir),
        DatasetFormat::Ngp => ngp::write(dataset, dir),
        DatasetFormat::Colmap => colmap::write(dataset, dir, colmap::Encoding::Text),
    }
}

/// Creates a sub-folder for writing, naming it on failure.
pub(crate) fn create_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir)
        .map_err(|e| SceneError::new(dir, format!("cannot create folder: {e}")))
}

/// Writes a frame's image as PNG (sRGB sources) or EXR (linear ones) and returns the file name used.
pub(crate) fn write_frame_image(
    dataset: &Dataset,
    index: usize,
    dir: &Path,
    stem: &str,
    with_alpha: bool,
) -> Result<String> {
    let frame = &dataset.frames[index];
    let image = frame.image.as_ref().ok_or_else(|| {
        SceneError::new(
            &frame.image_path,
            "cannot write a dataset loaded without pixels",
        )
    })?;
    match dataset.colour_space {
        crate::image::ColourSpace::Srgb => {
            let name = format!("{stem}.png");
            match frame.mask.as_ref().filter(|_| with_alpha) {
                // PNG alpha is straight: undo the compositing on black the loader applies to it.
                Some(alpha) => crate::image::write_png(
                    &dir.join(&name),
                    &image.uncomposited(alpha),
                    Some(alpha),
                )?,
                None => crate::image::write_png(&dir.join(&name), image, None)?,
            }
            Ok(name)
        }
        crate::image::ColourSpace::Linear => {
            let name = format!("{stem}.exr");
            crate::image::write_exr(&dir.join(&name), image)?;
            Ok(name)
        }
    }
}

/// Reads a JSON file into `T`, naming the file and the serde path on failure.
pub(crate) fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T> {
    let text = crate::error::read_text(path)?;
    serde_json::from_str(&text)
        .map_err(|e| SceneError::new(path, format!("not the expected JSON: {e}")))
}

/// Writes JSON atomically.
pub(crate) fn write_json(path: &Path, value: &serde_json::Value) -> Result<()> {
    let text =
        serde_json::to_string_pretty(value).map_err(|e| SceneError::new(path, e.to_string()))?;
    crate::error::write_atomically(path, |tmp| {
        std::fs::write(tmp, text).map_err(|e| e.to_string())
    })
}
