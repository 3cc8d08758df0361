//! `factored-neus bench stage1`: throughput of whole stage-1 training steps.
//!
//! A small glossy scene is path-traced into a temporary folder (or `--data` is used), the trainer is warmed up
//! (early steps evaluate more samples per ray, before inv_s has grown), then whole steps — sampling, forward,
//! losses, backward, Adam — are timed. Reported: rays/s, samples/s (every sample on the rays, the rate a dense
//! sampler would have to reach), evaluated samples/s (those that got the network) and ms per step.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result};
use neus::config::Config;
use neus::stage1::{TrainOptions, Trainer};
use pipeline::{DatasetSpec, MaskMode};
use serde::Serialize;

use crate::choices::PresetChoice;

/// Options of `bench stage1`.
#[derive(clap::Args)]
pub struct Args {
    /// A dataset to train on (default: a 24-view 128² render of the glossy-sphere-blob scene).
    #[arg(long)]
    data: Option<PathBuf>,
    /// Configuration preset.
    #[arg(long, value_enum, default_value = "fast")]
    preset: PresetChoice,
    /// Untimed steps first.
    #[arg(long, default_value_t = 300)]
    warmup: u64,
    /// Timed steps.
    #[arg(long, default_value_t = 100)]
    steps: u64,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Stage1Rates {
    cpu: String,
    threads: usize,
    preset: String,
    batch_rays: usize,
    ms_per_step: f64,
    rays_per_s: f64,
    samples_per_s: f64,
    evaluated_samples_per_s: f64,
    evaluated_per_ray: f64,
}

/// Runs the benchmark.
pub fn run(args: Args) -> Result<()> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()
        .context("building the thread pool")?;
    pool.install(|| run_in_pool(&args))
}

fn run_in_pool(args: &Args) -> Result<()> {
    let scratch = tempfile::tempdir().context("creating a temporary folder")?;
    let data = match &args.data {
        Some(d) => d.clone(),
        None => {
            let mut desc = synth::SceneDesc::preset("glossy-sphere-blob", None)?;
            desc.cameras.views = 24;
            desc.cameras.test_views = 1;
            desc.cameras.resolution = 128;
            desc.render.spp = 8;
            let out = scratch.path().join("scene");
            synth::synthesize(&desc, &out, &|_| {})?;
            out
        }
    };
    let spec = DatasetSpec {
        data: std::path::absolute(&data)?,
        format: None,
        downscale: 1,
        holdout: Vec::new(),
        masks: MaskMode::Auto,
        roi: None,
    };
    let dataset = spec.load()?;
    let config = Config::preset(args.preset.name())?;
    let stage = &config.stage1;
    let options = TrainOptions {
        seed: 0,
        surface_branch: true,
        use_masks: spec.use_masks(&dataset),
    };
    let mut trainer = Trainer::new(stage, &dataset, options)?;
    for _ in 0..args.warmup {
        trainer.step()?;
    }
    let mut evaluated = 0.0;
    let started = Instant::now();
    for _ in 0..args.steps {
        evaluated += trainer.step()?.active_per_ray;
    }
    let seconds = started.elapsed().as_secs_f64();
    let steps = args.steps.max(1) as f64;
    let rays_per_s = steps * stage.batch_rays as f64 / seconds;
    let per_ray = stage.sampler.coarse_samples
        + stage.sampler.upsample_steps as usize * stage.sampler.samples_per_step;
    let evaluated_per_ray = evaluated / steps;
    let rates = Stage1Rates {
        cpu: pipeline::machine::cpu_name(),
        threads: rayon::current_num_threads(),
        preset: args.preset.name().into(),
        batch_rays: stage.batch_rays,
        ms_per_step: 1e3 * seconds / steps,
        rays_per_s,
        samples_per_s: rays_per_s * per_ray as f64,
        evaluated_samples_per_s: rays_per_s * evaluated_per_ray,
        evaluated_per_ray,
    };
    if args.json {
        println!("{}", serde_json::to_string(&rates)?);
    } else {
        println!(
            "stage 1 ({}, {} threads, {}): {:.1} ms/step, {:.0} rays/s, {:.2} M samples/s on the rays, {:.2} M evaluated samples/s ({:.1} per ray)",
            rates.preset,
            rates.threads,
            rates.cpu,
            rates.ms_per_step,
            rates.rays_per_s,
            rates.samples_per_s / 1e6,
            rates.evaluated_samples_per_s / 1e6,
            rates.evaluated_per_ray
        );
    }
    Ok(())
}
