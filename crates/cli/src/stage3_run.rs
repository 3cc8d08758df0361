//! Running stage 3 in a run folder with finished stages 1 and 2: the surface pixels of the training views, then
//! the training loop with progress, `log_stage3.jsonl` and checkpoints, and at the end the learned light as
//! `envmap.exr` (lat-long HDR) and `envmap_lobes.json`, and the object's mean material as `material.gltf`.

use std::path::Path;

use anyhow::{Context, Result, bail};
use neus::config::Config;
use neus::stage2::Stage2Transport;
use neus::stage3::export::{
    DEFAULT_ENV_HEIGHT, DEFAULT_ENV_WIDTH, write_gltf_material, write_light_exr, write_lobes_json,
};
use neus::stage3::gltf_material::object_material;
use neus::stage3::{Stage3Model, TrainOptions, Trainer};
use pipeline::{RunLayout, Schedule, Stage, Trained, check_resume, stage3_pixels::training_pixels};

use crate::dataset_args::DatasetArgs;
use crate::progress::train_with_progress;
use crate::stage2_run::{load_fields, open_stage1};

/// How to run stage 3.
pub struct Stage3Run<'a> {
    /// The run folder with stages 1 and 2.
    pub root: &'a Path,
    /// Dataset options over the recorded ones.
    pub dataset: &'a DatasetArgs,
    /// Optimisation steps (overrides stage3.iterations).
    pub iterations: Option<u64>,
    /// Continue from the stage-3 checkpoint.
    pub resume: bool,
    /// Print nothing but errors.
    pub quiet: bool,
}

/// Opens a run with stages 1 and 2 and returns it with its configuration and the stage-2 light transport;
/// refuses a run without a stage-2 checkpoint, naming it.
pub fn open_with_transport(
    root: &Path,
    dataset: &DatasetArgs,
) -> Result<(Trained, Config, Stage2Transport)> {
    let (trained, config) = open_stage1(root, dataset)?;
    let Some((_, fields)) = load_fields(&trained)? else {
        bail!(
            "{} has no stage-2 checkpoint ({}); run `train --stage 2 --out {}` first",
            root.display(),
            trained
                .run
                .path(RunLayout::checkpoint(Stage::Two))
                .display(),
            root.display()
        );
    };
    Ok((trained, config, Stage2Transport::new(fields)))
}

/// The run's trained stage-3 model, or `None` when it has no stage-3 checkpoint.
pub fn load_model(trained: &Trained, config: &Config) -> Result<Option<Stage3Model>> {
    let path = trained.run.path(RunLayout::checkpoint(Stage::Three));
    if !path.is_file() {
        return Ok(None);
    }
    let (model, _) = Stage3Model::load(&config.stage3, &path).with_context(|| {
        format!(
            "cannot load the stage-3 model of {}",
            trained.run.root().display()
        )
    })?;
    Ok(Some(model))
}

/// `train --stage 3`: trains stage 3 in the run folder, exports the light and material and prints what it did.
pub fn run(options: &Stage3Run) -> Result<()> {
    let (steps, seconds, pixels) = train(options)?;
    println!(
        "stage 3 done: {steps} steps in {seconds:.0} s on {pixels} surface pixels; light in {} and {}, material in {}",
        options.root.join(RunLayout::ENVMAP).display(),
        options.root.join(RunLayout::ENVMAP_LOBES).display(),
        options.root.join(RunLayout::MATERIAL_GLTF).display()
    );
    Ok(())
}

/// Trains stage 3 and writes the light and the material; returns (steps, seconds of optimisation, surface pixels).
pub fn train(options: &Stage3Run) -> Result<(u64, f64, usize)> {
    let (trained, mut config, transport) = open_with_transport(options.root, options.dataset)?;
    if let Some(iters) = options.iterations {
        config.stage3.iterations = iters;
    }
    let stage = &config.stage3;
    check_resume(options.root, Stage::Three, options.resume)?;
    let use_masks = trained.meta.dataset.use_masks(&trained.dataset);
    let pixels = training_pixels(&trained, use_masks, stage.shading_normal_scale)?;
    let pixel_count = pixels.len();
    tracing::info!("stage 3: {pixel_count} training pixels hit the surface");
    let train_options = TrainOptions {
        seed: trained.meta.seed,
        colour_space: trained.dataset.colour_space,
    };
    let mut trainer = Trainer::new(stage, pixels, train_options)
        .with_context(|| format!("cannot start stage 3 in {}", options.root.display()))?;
    let schedule = Schedule::new(stage.iterations, stage.log_every, stage.checkpoint_every);
    let outcome = train_with_progress(
        &mut trainer.under(&transport),
        &trained.run,
        Stage::Three,
        &schedule,
        options.resume,
        options.quiet,
    )?;
    let lights = trainer.model.lights();
    write_light_exr(
        &trained.run.path(RunLayout::ENVMAP),
        &lights,
        DEFAULT_ENV_WIDTH,
        DEFAULT_ENV_HEIGHT,
    )?;
    write_lobes_json(&trained.run.path(RunLayout::ENVMAP_LOBES), &lights)?;
    if let Some(material) = object_material(&trainer.model, trainer.pixels()) {
        write_gltf_material(&trained.run.path(RunLayout::MATERIAL_GLTF), &material)?;
    }
    Ok((outcome.steps, outcome.seconds, pixel_count))
}
