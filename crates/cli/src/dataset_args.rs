//! The dataset options every command shares (`--data`, `--format`, `--downscale`, `--holdout`, `--masks`, …),
//! recorded in the run folder so `render` and `eval` reuse them unless told otherwise.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use glam::DVec3;
use scene::dataset::{Dataset, LoadOptions};
use scene::formats::DatasetFormat;
use scene::roi::Sphere;
use serde::{Deserialize, Serialize};

/// Whether to train with masks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum MaskMode {
    /// Use masks when every frame has one.
    Auto,
    /// Require masks.
    On,
    /// Ignore masks.
    Off,
}

/// Command-line dataset options.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct DatasetArgs {
    /// Dataset folder (NeuS/IDR, NeRF-synthetic, instant-ngp/nerfstudio or COLMAP layout).
    #[arg(long)]
    pub data: Option<PathBuf>,
    /// Read the folder as this format instead of detecting it: neus, blender, ngp, colmap.
    #[arg(long = "data-format")]
    pub format: Option<String>,
    /// Box-filter images down by this integer factor.
    #[arg(long)]
    pub downscale: Option<u32>,
    /// Frame indices (load order) held out of training as test views, e.g. 8,13,16.
    #[arg(long, value_delimiter = ',')]
    pub holdout: Option<Vec<usize>>,
    /// Masks: auto (use them when present), on (require them), off.
    #[arg(long, value_enum)]
    pub masks: Option<MaskMode>,
    /// Region of interest in world units, cx,cy,cz,r (overrides the automatic estimate).
    #[arg(long, value_parser = parse_roi, allow_hyphen_values = true)]
    pub roi: Option<Sphere>,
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

/// Parses `cx,cy,cz,r` (the `--roi` of every command that loads a dataset).
pub fn parse_roi(text: &str) -> std::result::Result<Sphere, String> {
    let values: Vec<f64> = text
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| format!("`{v}` is not a number"))
        })
        .collect::<std::result::Result<_, _>>()?;
    match values[..] {
        [x, y, z, r] if values.iter().all(|v| v.is_finite()) && r > 0.0 => Ok(Sphere {
            center: DVec3::new(x, y, z),
            radius: r,
        }),
        _ => Err("expected cx,cy,cz,r with a positive radius".into()),
    }
}

/// A sphere as `run.json` stores it, [cx, cy, cz, r].
fn roi_values(Sphere { center, radius }: Sphere) -> [f64; 4] {
    [center.x, center.y, center.z, radius]
}

impl DatasetArgs {
    /// Resolves the options over `base` (a run's recorded spec), or from scratch when there is none.
    pub fn resolve(&self, base: Option<&DatasetSpec>) -> Result<DatasetSpec> {
        let data = match (&self.data, base) {
            (Some(d), _) => {
                std::path::absolute(d).with_context(|| format!("cannot resolve {}", d.display()))?
            }
            (None, Some(b)) => b.data.clone(),
            (None, None) => bail!("--data DATASET_FOLDER is required"),
        };
        let roi = match self.roi {
            Some(sphere) => Some(roi_values(sphere)),
            None => base.and_then(|b| b.roi),
        };
        Ok(DatasetSpec {
            data,
            format: self
                .format
                .clone()
                .or_else(|| base.and_then(|b| b.format.clone())),
            downscale: self.downscale.or(base.map(|b| b.downscale)).unwrap_or(1),
            holdout: self
                .holdout
                .clone()
                .or_else(|| base.map(|b| b.holdout.clone()))
                .unwrap_or_default(),
            masks: self
                .masks
                .or(base.map(|b| b.masks))
                .unwrap_or(MaskMode::Auto),
            roi,
        })
    }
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
fn check_memory(data: &std::path::Path, options: &LoadOptions) -> Result<()> {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roi_argument_parses_four_numbers_with_a_positive_radius() {
        let s = parse_roi("1, -2.5,3,0.5").unwrap();
        assert_eq!((s.center, s.radius), (DVec3::new(1.0, -2.5, 3.0), 0.5));
        assert!(parse_roi("1,2,3").is_err());
        assert!(parse_roi("1,2,3,-1").is_err());
        assert!(parse_roi("1,2,x,1").unwrap_err().contains("`x`"));
    }
}
