//! `factored-neus demo`: the README's main job. Renders a built-in glossy scene with the path tracer, runs the
//! whole pipeline on it (stage 1: surface and mesh; stage 2: visibility and indirect light; stage 3: light and
//! materials), evaluates every stage against the ground truth, relights the test views under the scene's second
//! light and writes `report.html`. The default settings fit in about 12 minutes on two cores.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result};
use neus::config::Config;
use neus::stage1::TrainOptions;
use pipeline::{DatasetSpec, MaskMode, RunFolder, RunLayout, RunMeta, preset_with_overrides};
use synth::SceneDesc;

use crate::dataset_args::DatasetArgs;
use crate::evaluation::evaluate;
use crate::mesh_export::MeshArgs;
use crate::stage1_run::{self, Stage1Run};
use crate::summary;

/// Options of `demo`.
#[derive(clap::Args)]
pub struct Args {
    /// Run folder; when it exists, the first free `<out>-2`, `<out>-3`, … is used.
    #[arg(long, default_value = "runs/demo")]
    pub out: PathBuf,
    /// Built-in scene to render: glossy-sphere-blob, textured-mid, diffuse, metal.
    #[arg(long, default_value = "glossy-sphere-blob")]
    pub scene: String,
    /// Training views.
    #[arg(long, default_value_t = 40)]
    pub views: usize,
    /// Test views.
    #[arg(long, default_value_t = 6)]
    pub test_views: usize,
    /// Image size in pixels.
    #[arg(long, default_value_t = 160)]
    pub resolution: u32,
    /// Path-tracing samples per pixel.
    #[arg(long, default_value_t = 32)]
    pub spp: u32,
    /// Stages to run: `all` (surface, then light visibility, then light and materials) or `1` (surface only).
    #[arg(long, value_enum, default_value_t = DemoStages::All)]
    pub stages: DemoStages,
    /// Seconds of stage-1 optimisation.
    #[arg(long, default_value_t = 240.0)]
    pub time_budget: f64,
    /// Stage-2 optimisation steps.
    #[arg(long, default_value_t = 3000)]
    pub stage2_iters: u64,
    /// Stage-3 optimisation steps.
    #[arg(long, default_value_t = 1200)]
    pub stage3_iters: u64,
    /// A TOML file whose keys override the `fast` preset's (see docs/CONFIG.md); the stage-2 and stage-3 iteration
    /// counts come from the flags above.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Seed of the scene and of training.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    #[command(flatten)]
    pub mesh: MeshArgs,
}

/// Which stages `demo` runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum DemoStages {
    /// Stage 1 only: the surface, its mesh and its metrics.
    #[value(name = "1")]
    One,
    /// Stages 1, 2 and 3, then relighting.
    All,
}

/// Runs the demo.
pub fn run(args: Args, quiet: bool) -> Result<()> {
    let started = Instant::now();
    let config = demo_config(&args)?;
    let out = free_folder(&args.out);
    let data = out.join("data");
    let mut spec = DatasetSpec {
        data: std::path::absolute(&data)?,
        format: Some("blender".into()),
        downscale: 1,
        holdout: Vec::new(),
        masks: MaskMode::Auto,
        roi: None,
    };
    let meta = RunMeta::new("fast", args.seed, true, spec.clone());
    let run = RunFolder::create(&out, &meta.to_json(), false)?;
    let mut desc = SceneDesc::preset(&args.scene, None)?;
    desc.cameras.views = args.views;
    desc.cameras.test_views = args.test_views;
    desc.cameras.resolution = args.resolution;
    desc.render.spp = args.spp;
    desc.seed = args.seed;
    println!(
        "demo: rendering the `{}` scene ({} + {} views at {}², {} spp, test views {} spp) into {}",
        args.scene,
        args.views,
        args.test_views,
        args.resolution,
        args.spp,
        desc.render.test_spp(),
        data.display()
    );
    let synth = synth::synthesize(&desc, &data, &|line| tracing::info!("{line}"))
        .context("rendering the demo scene")?;
    println!("demo: scene rendered in {:.0} s", synth.seconds);

    run.write_bytes(RunLayout::CONFIG, config.to_toml().as_bytes())?;
    let dataset = spec.load()?;
    // The scene exists only now: record the ROI it is normalised with, as `train` does.
    spec.pin_roi(&dataset);
    RunMeta {
        dataset: spec.clone(),
        ..meta
    }
    .write(&run)?;
    let options = Stage1Run {
        train: TrainOptions {
            seed: args.seed,
            surface_branch: true,
            use_masks: spec.use_masks(&dataset),
        },
        time_budget: Some(args.time_budget),
        resume: false,
        quiet,
    };
    println!(
        "demo: stage 1 (surface reconstruction) for up to {:.0} s",
        args.time_budget
    );
    let outcome = stage1_run::train(&run, &dataset, &config, &options)?;
    let mesh = args
        .mesh
        .export(&outcome.trainer.model, &dataset, run.root())?;
    println!(
        "demo: {} steps in {:.0} s; mesh with {} triangles",
        outcome.steps,
        outcome.seconds,
        mesh.triangles.len()
    );

    // The later stages reload the stage-1 model from its checkpoint; its trainer and optimiser state can go.
    drop(outcome);
    if args.stages == DemoStages::All {
        later_stages(run.root(), quiet)?;
    }

    println!("demo: evaluating against the ground truth");
    let trained = DatasetArgs::default().open_run(run.root())?;
    let metrics = evaluate(&trained, None)?;
    run.write_json(RunLayout::METRICS, &metrics)?;
    summary::write_report(&run, &dataset)?;
    print_metrics(&metrics);
    if args.stages == DemoStages::One {
        println!(
            "demo: the report covers stage 1; `--stages all` (the default) adds lighting, materials and relighting"
        );
    }
    let seconds = started.elapsed().as_secs();
    println!("demo: done in {} min {} s", seconds / 60, seconds % 60);
    println!("report: {}", run.path(RunLayout::REPORT).display());
    Ok(())
}

/// The `fast` preset with the `--config` overrides and the demo's iteration counts.
fn demo_config(args: &Args) -> Result<Config> {
    let mut config = preset_with_overrides("fast", args.config.as_deref())?;
    config.stage2.iterations = args.stage2_iters;
    config.stage3.iterations = args.stage3_iters;
    Ok(config)
}

/// Stages 2 and 3 in the finished stage-1 run at `root`, with the iteration counts of its `config.toml`.
fn later_stages(root: &Path, quiet: bool) -> Result<()> {
    let dataset = DatasetArgs::default();
    println!("demo: stage 2 (light visibility and indirect light)");
    let (steps, seconds, targets) = crate::stage2_run::train(&crate::stage2_run::Stage2Run {
        root,
        dataset: &dataset,
        iterations: None,
        resume: false,
        config: None,
        time_budget: None,
        quiet,
    })?;
    println!("demo: stage 2: targets in {targets:.0} s, {steps} steps in {seconds:.0} s");
    println!("demo: stage 3 (environment light and materials)");
    let (steps, seconds, pixels) = crate::stage3_run::train(&crate::stage3_run::Stage3Run {
        root,
        dataset: &dataset,
        iterations: None,
        resume: false,
        quiet,
    })?;
    println!("demo: stage 3: {steps} steps in {seconds:.0} s on {pixels} surface pixels");
    Ok(())
}

/// The closing lines: the key metrics of every stage the run has.
fn print_metrics(metrics: &serde_json::Value) {
    let get = |path: &[&str]| path.iter().fold(metrics, |v, k| &v[*k]).as_f64();
    let show = |value: Option<f64>, digits: usize| match value {
        Some(v) => format!("{v:.digits$}"),
        None => "n/a".into(),
    };
    println!(
        "demo: stage 1: test PSNR {} dB (masked {} dB), Chamfer {} of the object's radius, silhouette IoU ≥ {}",
        show(get(&["mean_psnr"]), 2),
        show(get(&["mean_masked_psnr"]), 2),
        show(get(&["chamfer", "fraction_of_gt_radius", "chamfer"]), 4),
        show(get(&["silhouette_iou", "min"]), 3)
    );
    if let Some(mae) = get(&["visibility", "mae_learned"]) {
        println!(
            "demo: stage 2: visibility MAE {mae:.4} against ray casts of the true mesh (marched targets {})",
            show(get(&["visibility", "mae_marched_targets"]), 4)
        );
    }
    let m = |key: &[&str]| get(&[&["materials"], key].concat());
    if let Some(albedo) = m(&["albedo", "psnr_least_squares"]) {
        println!(
            "demo: stage 3: albedo PSNR {albedo:.2} dB after a per-channel scale ({} dB unaligned), roughness MSE {}",
            show(m(&["albedo", "psnr_unaligned"]), 2),
            show(m(&["roughness_mse"]), 4)
        );
        println!(
            "demo: relit test PSNR {} dB ({} dB with the aligned albedo, {} dB with the light's scale removed)",
            show(m(&["relit", "mean_psnr"]), 2),
            show(m(&["relit", "mean_psnr_albedo_aligned"]), 2),
            show(m(&["relit", "mean_psnr_light_aligned"]), 2)
        );
    }
}

/// `out`, or the first `out-N` that does not exist yet.
fn free_folder(out: &Path) -> PathBuf {
    if !out.exists() {
        return out.to_path_buf();
    }
    (2..)
        .map(|n| PathBuf::from(format!("{}-{n}", out.display())))
        .find(|p| !p.exists())
        .expect("some name is free")
}
