//! Reopening a trained run: its dataset (with the recorded options unless overridden) and its stage-1 model.

use std::path::Path;

use anyhow::{Context, Result, bail};
use neus::occupancy::OccupancyGrid;
use neus::stage1::Stage1Model;
use scene::dataset::Dataset;
use scene::image::ColourSpace;

use crate::dataset_spec::DatasetSpec;
use crate::layout::{RunLayout, Stage};
use crate::run_folder::RunFolder;
use crate::run_meta::{RunMeta, read_config};

/// A finished (or checkpointed) stage-1 run, ready to render.
pub struct Trained {
    /// The run folder.
    pub run: RunFolder,
    /// How it was made.
    pub meta: RunMeta,
    /// Its dataset.
    pub dataset: Dataset,
    /// The stage-1 model at its last checkpoint.
    pub model: Stage1Model,
    /// The empty-space grid rebuilt from the model.
    pub grid: Option<OccupancyGrid>,
}

impl Trained {
    /// The space of the stage-1 volume colour's values (what stage 2 marches): linear light with
    /// `stage1.colour.linear_volume`, else the dataset's.
    pub fn volume_space(&self) -> ColourSpace {
        self.model
            .config
            .colour
            .volume_space(self.dataset.colour_space)
    }

    /// Opens `root`, loading the dataset that `resolve` makes of the recorded options (the command line's
    /// overrides over them).
    pub fn open(
        root: &Path,
        resolve: impl FnOnce(&DatasetSpec) -> Result<DatasetSpec>,
    ) -> Result<Self> {
        let run = RunFolder::open(root)?;
        let meta = RunMeta::read(&run)?;
        let config = read_config(&run, &meta)?;
        let checkpoint = run.path(RunLayout::checkpoint(Stage::One));
        if !checkpoint.is_file() {
            bail!(
                "{} has no stage-1 checkpoint ({}); train it first",
                root.display(),
                checkpoint.display()
            );
        }
        let (model, _) = Stage1Model::load(&config.stage1, &checkpoint)
            .with_context(|| format!("cannot load the stage-1 model of {}", root.display()))?;
        let spec = resolve(&meta.dataset)?;
        let dataset = spec.load()?;
        let grid = model.occupancy_grid();
        Ok(Self {
            run,
            meta: RunMeta {
                dataset: spec,
                ..meta
            },
            dataset,
            model,
            grid,
        })
    }
}
