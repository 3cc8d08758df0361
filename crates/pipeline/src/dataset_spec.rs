//! The dataset a run trains on, as `run.json` records it: folder, format, downscale, held-out frames, mask use and
//! region of interest, so that `render`, `eval` and `--resume` load the same views normalised the same way.

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use glam::DVec3;
use scene::dataset::{Dataset, LoadOptions};
use scene::formats::DatasetFormat;
use scene::roi::Sphere;
use serde::{Deserialize, Serialize};

/// Whether to train with masks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MaskMode {
    /// Use masks when every frame has one.
    Auto,
    /// Require masks.
    On,
    /// Ignore masks.
    Off,
}

/// The resolved dataset options, as stored in `run.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DatasetSpec {
    /// Dataset folder (absolute).
    pub data: PathBuf,
    /// Format override.
    pub format: Option<String>,
    /// Downscale factor.
    pub downscale: u32,
    /// Held-out frame indices.
    pub holdout: Vec<usize>,
    /// Mask use.
    pub masks: MaskMode,
    /// ROI override.
    pub roi: Option<[f64; 4]>,
}

/// A sphere as `run.json` stores it, [cx, cy, cz, r].
pub fn roi_values(Sphere { center, radius }: Sphere) -> [f64; 4] {
    [center.x, center.y, center.z, radius]
}

impl DatasetSpec {
    /// Records the region of interest `dataset` was normalised with, so that later commands on the run normalise
    /// the scene the same way whatever their mask options (with masks the ROI is the masks' visual hull, without
    /// them the dataset's own sphere: an `eval --masks on` of a run trained without masks would otherwise put the
    /// model in another frame).
    pub fn pin_roi(&mut self, dataset: &Dataset) {
        self.roi = Some(roi_values(dataset.roi()));
    }

    /// Loads the dataset.
    pub fn load(&self) -> Result<Dataset> {
        let format = match &self.format {
            Some(name) => Some(
                name.parse::<DatasetFormat>()
                    .map_err(|e| anyhow::anyhow!("--data-format: {e}"))?,
            ),
            None => None,
        };
        if let Some([_, _, _, r]) = self.roi
            && (r.is_nan() || r <= 0.0)
        {
            bail!("--roi radius must be positive, got {r}");
        }
        let options = LoadOptions {
            format,
            downscale: self.downscale,
            holdout: self.holdout.clone(),
            roi: self.roi.map(|[x, y, z, r]| Sphere {
                center: DVec3::new(x, y, z),
                radius: r,
            }),
            masks: self.masks != MaskMode::Off,
            ..LoadOptions::default()
        };
        check_memory(&self.data, &options)?;
        let dataset = Dataset::load(&self.data, &options)?;
        for warning in &dataset.warnings {
            tracing::warn!("{warning}");
        }
        if self.masks == MaskMode::On && !dataset.has_masks() {
            bail!(
                "--masks on, but {} has frames without a mask",
                self.data.display()
            );
        }
        Ok(dataset)
    }

    /// Whether training uses masks for this dataset.
    pub fn use_masks(&self, dataset: &Dataset) -> bool {
        match self.masks {
            MaskMode::Off => false,
            MaskMode::On | MaskMode::Auto => dataset.has_masks(),
        }
    }
}

/// Refuses a load whose decoded pixels would not fit in the memory available now, naming the figure and the
/// `--downscale` that fits, instead of letting the kernel kill the run part-way.
fn check_memory(data: &Path, options: &LoadOptions) -> Result<()> {
    let Some(available) = crate::machine::available_memory_bytes() else {
        return Ok(());
    };
    let sizes_only = LoadOptions {
        pixels: false,
        masks: false,
        downscale: 1,
        ..options.clone()
    };
    let sizes: Vec<(u32, u32)> = Dataset::load(data, &sizes_only)?
        .frames
        .iter()
        .map(|f| (f.camera.intrinsics.width, f.camera.intrinsics.height))
        .collect();
    let need = scene::dataset::pixel_bytes(&sizes, options.downscale, options.masks);
    if need <= available {
        return Ok(());
    }
    let fits = (options.downscale..=64)
        .find(|&k| scene::dataset::pixel_bytes(&sizes, k, options.masks) <= available);
    let advice = match fits {
        Some(k) => format!("pass --downscale {k} (or larger) to fit"),
        None => "no --downscale up to 64 fits".into(),
    };
    bail!(
        "{}: its {} images at --downscale {} need {} in memory (12 bytes a pixel, 4 more with masks) but {} is \
         available; {advice}",
        data.display(),
        sizes.len(),
        options.downscale,
        crate::machine::gigabytes(need),
        crate::machine::gigabytes(available)
    )
}
