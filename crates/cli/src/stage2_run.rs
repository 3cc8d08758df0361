//! Running stage 2 in a stage-1 run folder: the target pool from the frozen stage-1 model, then the training loop
//! with progress, `log_stage2.jsonl` and checkpoints.

use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use neus::config::Config;
use neus::stage1::rays::TrainingRays;
use neus::stage2::{Stage2Fields, Stage2Trainer, build_pool};
use neus::surface::ModelProbe;
use pipeline::{RunLayout, Schedule, Stage, Trained, check_resume, read_config};

use crate::dataset_args::DatasetArgs;
use crate::progress::{progress_bar, train_with_progress};

/// How to run stage 2.
pub struct Stage2Run<'a> {
    /// The stage-1 run folder to continue.
    pub root: &'a Path,
    /// Dataset options over the recorded ones.
    pub dataset: &'a DatasetArgs,
    /// Optimisation steps (overrides stage2.iterations).
    pub iterations: Option<u64>,
    /// Continue from the stage-2 checkpoint.
    pub resume: bool,
    /// A `--config` file given on the command line (refused: stage 2 uses the run's `config.toml`).
    pub config: Option<&'a Path>,
    /// A `--time-budget` given on the command line (refused: stage 2 runs its iteration count).
    pub time_budget: Option<f64>,
    /// Print nothing but errors.
    pub quiet: bool,
}

/// The run's configuration and trained stage-2 fields, or `None` when it has no stage-2 checkpoint.
pub fn load_fields(trained: &Trained) -> Result<Option<(Config, Stage2Fields)>> {
    let path = trained.run.path(RunLayout::checkpoint(Stage::Two));
    if !path.is_file() {
        return Ok(None);
    }
    let config = read_config(&trained.run, &trained.meta)?;
    let (fields, _) = Stage2Fields::load(&config.stage2, &path).with_context(|| {
        format!(
            "cannot load the stage-2 fields of {}",
            trained.run.root().display()
        )
    })?;
    Ok(Some((config, fields)))
}

/// Opens the stage-1 run, refusing one made by another version of the program (its stage-1 model would not be
/// the one this version's stage 2 expects), and returns it with its configuration.
pub fn open_stage1(root: &Path, dataset: &DatasetArgs) -> Result<(Trained, Config)> {
    let trained = dataset.open_run(root)?;
    let version = env!("CARGO_PKG_VERSION");
    if trained.meta.version != version {
        bail!(
            "{}: stage 1 was trained by factored-neus {}, this is {version}; retrain stage 1 with this version",
            root.display(),
            trained.meta.version
        );
    }
    let config = read_config(&trained.run, &trained.meta)?;
    Ok((trained, config))
}

/// `train --stage 2`: trains stage 2 in the run folder and prints what it did.
pub fn run(options: &Stage2Run) -> Result<()> {
    if let Some(path) = options.config {
        bail!(
            "--config {}: stage 2 continues the run with its own {}; edit its [stage2] section instead",
            path.display(),
            options.root.join(RunLayout::CONFIG).display()
        );
    }
    if options.time_budget.is_some() {
        bail!("--time-budget applies to stage 1 only; use --iters for stage 2");
    }
    let (steps, seconds, targets) = train(options)?;
    println!(
        "stage 2 done: {steps} steps in {seconds:.0} s after {targets:.0} s of targets; checkpoint in {}",
        options
            .root
            .join(RunLayout::checkpoint(Stage::Two))
            .display()
    );
    Ok(())
}

/// Trains stage 2; returns (steps, seconds of optimisation, seconds spent building targets).
pub fn train(options: &Stage2Run) -> Result<(u64, f64, f64)> {
    let (trained, mut config) = open_stage1(options.root, options.dataset)?;
    if let Some(iters) = options.iterations {
        config.stage2.iterations = iters;
    }
    let stage = &config.stage2;
    check_resume(options.root, Stage::Two, options.resume)?;
    let rays = TrainingRays::new(&trained.dataset, false)?;
    let inv_s = trained.model.inv_s().value;
    let targets_started = Instant::now();
    let bar = progress_bar("targets", stage.pool_rays as u64, 0, options.quiet);
    let pool = build_pool(
        &mut ModelProbe::new(&trained.model),
        trained.grid.as_ref(),
        &rays,
        stage,
        inv_s,
        trained.volume_space(),
        trained.meta.seed,
        |done, _| bar.set_position(done as u64),
    );
    bar.finish_and_clear();
    let targets_seconds = targets_started.elapsed().as_secs_f64();
    tracing::info!(
        "stage 2: {} surface points from {} camera rays in {targets_seconds:.1} s",
        pool.len(),
        stage.pool_rays
    );
    let mut trainer = Stage2Trainer::new(stage, pool, trained.meta.seed)?;
    let schedule = Schedule::new(stage.iterations, stage.log_every, stage.checkpoint_every);
    let outcome = train_with_progress(
        &mut trainer,
        &trained.run,
        Stage::Two,
        &schedule,
        options.resume,
        options.quiet,
    )?;
    Ok((outcome.steps, outcome.seconds, targets_seconds))
}
