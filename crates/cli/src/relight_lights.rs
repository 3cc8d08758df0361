//! The lights of relit views: the relighting map a dataset names, and any lat-long HDR fitted to SG lobes.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use neus::sg::Sg;
use neus::sg::fit::FitOptions;
use neus::stage3::relight::fit_environment;
use scene::envmap::EnvMap;

/// The dataset file that names the relighting map of its relit test views (written by `synth`).
pub const RELIGHT_TRANSFORMS: &str = "transforms_test_relight.json";

/// The relighting map named by `<dataset>/transforms_test_relight.json` (relative to the dataset folder), if any.
pub fn dataset_relight_map(dataset_root: &Path) -> Result<Option<PathBuf>> {
    let path = dataset_root.join(RELIGHT_TRANSFORMS);
    if !path.is_file() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("cannot read {}", path.display()))?;
    let json: serde_json::Value = serde_json::from_str(&text)
        .with_context(|| format!("{}: not valid JSON", path.display()))?;
    Ok(json
        .get("envmap")
        .and_then(|v| v.as_str())
        .map(|name| dataset_root.join(name)))
}

/// Reads a lat-long map and fits `lobes` SG lobes to it turned by `rotate` degrees; errors name the file.
pub fn load_lights(path: &Path, rotate: f32, lobes: usize) -> Result<Vec<Sg<f32>>> {
    let map = EnvMap::load(path)?;
    if map.width != 2 * map.height {
        bail!(
            "{}: not a lat-long environment map: it is {}×{}, but the width must be twice the height",
            path.display(),
            map.width,
            map.height
        );
    }
    fit_environment(&map, rotate, &FitOptions::with_lobes(lobes))
        .with_context(|| format!("cannot fit light lobes to {}", path.display()))
}
