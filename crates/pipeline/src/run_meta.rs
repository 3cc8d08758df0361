//! What a run folder records about how it was made (`run.json`) and its resolved configuration (`config.toml`),
//! so later commands (`render`, `eval`, `--resume`) reproduce the same dataset and model.

use std::path::Path;

use anyhow::{Context, Result};
use neus::config::Config;
use serde::{Deserialize, Serialize};

use crate::dataset_spec::DatasetSpec;
use crate::layout::RunLayout;
use crate::run_folder::RunFolder;

/// Contents of `run.json`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RunMeta {
    /// Always "factored-neus".
    pub tool: String,
    /// Version of the program that created the run.
    pub version: String,
    /// Preset the configuration started from.
    pub preset: String,
    /// Seed of every random choice.
    pub seed: u64,
    /// Whether stage 1 used the surface branch.
    pub surface_branch: bool,
    /// The dataset and its options.
    pub dataset: DatasetSpec,
}

impl RunMeta {
    /// A description of a new run.
    pub fn new(preset: &str, seed: u64, surface_branch: bool, dataset: DatasetSpec) -> Self {
        Self {
            tool: "factored-neus".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            preset: preset.into(),
            seed,
            surface_branch,
            dataset,
        }
    }

    /// Reads `run.json` of `run`.
    pub fn read(run: &RunFolder) -> Result<Self> {
        let path = run.path(RunLayout::MARKER);
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        serde_json::from_str(&text)
            .with_context(|| format!("{} is not a factored-neus run description", path.display()))
    }

    /// Replaces `run.json` of `run` with this description (atomically).
    pub fn write(&self, run: &RunFolder) -> Result<()> {
        run.write_json(RunLayout::MARKER, &self.to_json())
    }

    /// As JSON, for [`RunFolder::create`].
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::to_value(self).expect("run metadata serialises")
    }
}

/// Reads the run's resolved configuration.
pub fn read_config(run: &RunFolder, meta: &RunMeta) -> Result<Config> {
    let path = run.path(RunLayout::CONFIG);
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("cannot read {}", path.display()))?;
    Ok(Config::from_toml(
        &meta.preset,
        Some((&path.display().to_string(), &text)),
    )?)
}

/// The named preset with the keys of the TOML file `overrides` (a `--config` option) over it.
pub fn preset_with_overrides(preset: &str, overrides: Option<&Path>) -> Result<Config> {
    let text = match overrides {
        Some(path) => Some((
            path.display().to_string(),
            std::fs::read_to_string(path)
                .with_context(|| format!("cannot read {}", path.display()))?,
        )),
        None => None,
    };
    Ok(Config::from_toml(
        preset,
        text.as_ref().map(|(p, t)| (p.as_str(), t.as_str())),
    )?)
}
