//! Running stage 3 in a run folder with finished stages 1 and 2: the surface pixels of the training views, then
//! the training loop with progress, `log_stage3.jsonl` and checkpoints, and at the end the learned light as
//! `envmap.exr` (lat-long HDR) and `envmap_lobes.json`, and the object's mean material as `material.gltf`.

use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use neus::config::Config;
use neus::stage2::Stage2Transport;
use neus::stage3::export::{
    DEFAULT_ENV_HEIGHT, DEFAULT_ENV_WIDTH, write_gltf_material, write_light_exr, write_lobes_json,
};
use neus::stage3::gltf_material::object_material;
use neus::stage3::{Stage3Model, StepRecord, TrainOptions, Trainer};

use crate::dataset_args::DatasetArgs;
use crate::run_folder::check_resume;
use crate::stage2_run::{load_fields, open_stage1, progress_bar};
use crate::stage3_pixels::training_pixels;
use crate::trained::Trained;

/// Where stage 3 keeps its checkpoint inside the run folder.
pub const CHECKPOINT: &str = "checkpoints/stage3.safetensors";
/// The stage-3 training log inside the run folder.
pub const LOG: &str = "log_stage3.jsonl";
/// The learned environment light as a lat-long HDR image.
pub const ENVMAP: &str = "envmap.exr";
/// The learned light lobes.
pub const ENVMAP_LOBES: &str = "envmap_lobes.json";
/// The object's mean material over the training pixels, a glTF 2.0 document with that one material.
pub const MATERIAL_GLTF: &str = "material.gltf";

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
            trained.run.path(crate::stage2_run::CHECKPOINT).display(),
            root.display()
        );
    };
    Ok((trained, config, Stage2Transport::new(fields)))
}

/// The run's trained stage-3 model, or `None` when it has no stage-3 checkpoint.
pub fn load_model(trained: &Trained, config: &Config) -> Result<Option<Stage3Model>> {
    let path = trained.run.path(CHECKPOINT);
    if !path.is_file() {
        return Ok(None);
    }
    let (model, _) = Stage3Model::load(&config.stage3, &path)
        .with_context(|| format!("cannot load the stage-3 model of {}", path.display()))?;
    Ok(Some(model))
}

/// `train --stage 3`: trains stage 3 in the run folder, exports the light and material and prints what it did.
pub fn run(options: &Stage3Run) -> Result<()> {
    let (steps, seconds, pixels) = train(options)?;
    println!(
        "stage 3 done: {steps} steps in {seconds:.0} s on {pixels} surface pixels; light in {} and {}, material in {}",
        options.root.join(ENVMAP).display(),
        options.root.join(ENVMAP_LOBES).display(),
        options.root.join(MATERIAL_GLTF).display()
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
    let checkpoint = trained.run.path(CHECKPOINT);
    check_resume(options.root, CHECKPOINT, 3, options.resume)?;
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
    if options.resume {
        trainer
            .load(&checkpoint)
            .with_context(|| format!("cannot resume from {}", checkpoint.display()))?;
        tracing::info!("resuming stage 3 from step {}", trainer.step_count());
    }
    if let Some(dir) = checkpoint.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let mut log = trained.run.log(LOG, trainer.step_count())?;
    let start_step = trainer.step_count();
    let bar = progress_bar("stage 3", stage.iterations, start_step, options.quiet);
    let started = Instant::now();
    while trainer.step_count() < stage.iterations {
        let record = trainer.step(&transport)?;
        let elapsed = started.elapsed().as_secs_f64();
        bar.set_position(record.step);
        bar.set_message(format!(
            "loss {:.4}  rgb {:.4}  vis {:.3}",
            record.loss, record.loss_rgb, record.mean_visibility
        ));
        if record.step % stage.log_every == 0 || record.step == stage.iterations {
            log.append(&log_record(&record, elapsed))?;
        }
        if record.step % stage.checkpoint_every == 0 {
            trainer.save(&checkpoint)?;
        }
    }
    trainer.save(&checkpoint)?;
    bar.finish_and_clear();
    let lights = trainer.model.lights();
    write_light_exr(
        &trained.run.path(ENVMAP),
        &lights,
        DEFAULT_ENV_WIDTH,
        DEFAULT_ENV_HEIGHT,
    )?;
    write_lobes_json(&trained.run.path(ENVMAP_LOBES), &lights)?;
    if let Some(material) = object_material(&trainer.model, trainer.pixels()) {
        write_gltf_material(&trained.run.path(MATERIAL_GLTF), &material)?;
    }
    Ok((
        trainer.step_count() - start_step,
        started.elapsed().as_secs_f64(),
        pixel_count,
    ))
}

fn log_record(record: &StepRecord, elapsed: f64) -> serde_json::Value {
    let mut value = serde_json::to_value(record).expect("a step record serialises");
    value["stage"] = 3.into();
    value["elapsed_s"] = elapsed.into();
    value
}
