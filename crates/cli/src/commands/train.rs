//! `factored-neus train`: reconstruct from a dataset into a run folder (stage 1 for now).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use neus::config::Config;
use neus::stage1::TrainOptions;

use crate::dataset_args::DatasetArgs;
use crate::mesh_export::{MeshCleaning, extract_mesh, write_mesh};
use crate::run_folder::RunFolder;
use crate::run_meta::{CONFIG, RunMeta, read_config};
use crate::stage1_run::{self, Stage1Run};
use crate::summary;

/// Options of `train`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub dataset: DatasetArgs,
    /// Run folder to create (or to continue with --resume).
    #[arg(long)]
    pub out: PathBuf,
    /// Stage to run: 1, 2 (continues the stage-1 run in --out) or 3 (continues the stage-2 run in --out).
    #[arg(long, default_value_t = 1)]
    pub stage: u32,
    /// Named configuration: fast (hash grid, minutes on a CPU) or paper (the original networks).
    #[arg(long, default_value = "fast")]
    pub preset: String,
    /// A TOML file whose keys override the preset's (see docs/CONFIG.md).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Optimisation steps (overrides stage1.iterations).
    #[arg(long)]
    pub iters: Option<u64>,
    /// Wall-clock budget for the optimisation in seconds; the schedule is shortened to fit.
    #[arg(long)]
    pub time_budget: Option<f64>,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Continue the run in --out from its last checkpoint.
    #[arg(long)]
    pub resume: bool,
    /// Plain NeuS colour only (no diffuse/specular surface branch), for the ablation.
    #[arg(long)]
    pub no_surface_branch: bool,
    /// Marching-cubes resolution of the exported mesh.
    #[arg(long, default_value_t = 256)]
    pub mesh_resolution: usize,
    /// Keep the hidden inner surfaces that no training view sees (they are filled by default).
    #[arg(long)]
    pub no_mesh_cleaning: bool,
    /// Also remove surface that a training view sees over background in its (slightly dilated) mask.
    #[arg(long)]
    pub clean_with_masks: bool,
}

/// Runs `train`.
pub fn run(args: Args, quiet: bool) -> Result<()> {
    if args.stage == 2 {
        return crate::stage2_run::run(&crate::stage2_run::Stage2Run {
            root: &args.out,
            dataset: &args.dataset,
            iterations: args.iters,
            resume: args.resume,
            config: args.config.as_deref(),
            time_budget: args.time_budget,
            quiet,
        });
    }
    if args.stage == 3 {
        if let Some(path) = &args.config {
            bail!(
                "--config {}: stage 3 continues the run with its own {}; edit its [stage3] section instead",
                path.display(),
                args.out.join(CONFIG).display()
            );
        }
        if args.time_budget.is_some() {
            bail!("--time-budget applies to stage 1 only; use --iters for stage 3");
        }
        return crate::stage3_run::run(&crate::stage3_run::Stage3Run {
            root: &args.out,
            dataset: &args.dataset,
            iterations: args.iters,
            resume: args.resume,
            quiet,
        });
    }
    if args.stage != 1 {
        bail!(
            "--stage {}: the stages are 1 (surface reconstruction), 2 (visibility and indirect light) and 3 (light and materials)",
            args.stage
        );
    }
    let (run, meta, config) = if args.resume {
        let run = RunFolder::open(&args.out)?;
        let meta = RunMeta::read(&run)?;
        let mut config = read_config(&run, &meta)?;
        if let Some(iters) = args.iters {
            config.stage1.iterations = iters;
        }
        let dataset = args.dataset.resolve(Some(&meta.dataset))?;
        (run, RunMeta { dataset, ..meta }, config)
    } else {
        let overrides = match &args.config {
            Some(path) => Some((
                path.display().to_string(),
                std::fs::read_to_string(path)
                    .with_context(|| format!("cannot read {}", path.display()))?,
            )),
            None => None,
        };
        let mut config = Config::from_toml(
            &args.preset,
            overrides.as_ref().map(|(p, t)| (p.as_str(), t.as_str())),
        )?;
        if let Some(iters) = args.iters {
            config.stage1.iterations = iters;
        }
        let meta = RunMeta::new(
            &args.preset,
            args.seed,
            !args.no_surface_branch,
            args.dataset.resolve(None)?,
        );
        let run = RunFolder::create(&args.out, &meta.to_json(), false)?;
        run.write_bytes(CONFIG, config.to_toml().as_bytes())?;
        (run, meta, config)
    };
    let dataset = meta.dataset.load()?;
    let use_masks = meta.dataset.use_masks(&dataset);
    if !use_masks {
        tracing::info!(
            "training without masks: a background field takes what lies outside the unit sphere"
        );
    }
    let options = Stage1Run {
        train: TrainOptions {
            seed: meta.seed,
            surface_branch: meta.surface_branch,
            use_masks,
        },
        time_budget: args.time_budget,
        resume: args.resume,
        quiet,
    };
    let outcome = stage1_run::train(&run, &dataset, &config, &options)?;
    let mesh = extract_mesh(
        &outcome.trainer.model,
        &dataset,
        args.mesh_resolution,
        MeshCleaning {
            carve: !args.no_mesh_cleaning,
            masks: args.clean_with_masks,
        },
    )?;
    write_mesh(run.root(), &mesh)?;
    summary::write_report(&run, &dataset)?;
    println!(
        "stage 1 done: {} steps in {:.0} s; mesh with {} triangles in {}",
        outcome.steps,
        outcome.seconds,
        mesh.triangles.len(),
        run.path("mesh.ply").display()
    );
    Ok(())
}
