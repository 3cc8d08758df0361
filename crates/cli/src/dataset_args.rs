//! The dataset options every command shares (`--data`, `--format`, `--downscale`, `--holdout`, `--masks`, …),
//! recorded in the run folder so `render` and `eval` reuse them unless told otherwise.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use glam::DVec3;
use pipeline::{DatasetSpec, MaskMode, Trained, roi_values};
use scene::roi::Sphere;

use crate::choices::MaskChoice;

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
    pub masks: Option<MaskChoice>,
    /// Region of interest in world units, cx,cy,cz,r (overrides the automatic estimate).
    #[arg(long, value_parser = parse_roi, allow_hyphen_values = true)]
    pub roi: Option<Sphere>,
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

impl DatasetArgs {
    /// Opens the trained run `root` with these options over the dataset options it recorded.
    pub fn open_run(&self, root: &Path) -> Result<Trained> {
        Trained::open(root, |recorded| self.resolve(Some(recorded)))
    }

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
                .map(MaskMode::from)
                .or(base.map(|b| b.masks))
                .unwrap_or(MaskMode::Auto),
            roi,
        })
    }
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
