//! Running stage 1 inside a run folder: the training loop (`pipeline::train`) with a progress bar and validation
//! renders.

use anyhow::Result;
use neus::config::Config;
use neus::stage1::{TrainOptions, Trainer};
use neus::trainer::{Optimised, StageTrainer};
use pipeline::{RunFolder, RunLayout, Schedule, Stage};
use scene::dataset::{Dataset, Split};

use crate::images::{self, render_view};
use crate::progress::progress_bar;

/// How to run stage 1.
#[derive(Clone, Debug)]
pub struct Stage1Run {
    /// Model and optimiser options that are not in the configuration.
    pub train: TrainOptions,
    /// Wall-clock budget in seconds for the optimisation (the schedule is shortened to fit).
    pub time_budget: Option<f64>,
    /// Continue from the run's checkpoint (which the caller has checked is there).
    pub resume: bool,
    /// Print nothing but errors.
    pub quiet: bool,
}

/// What a finished stage 1 reports.
pub struct Stage1Outcome {
    /// The trained run (model, optimiser, grid).
    pub trainer: Trainer,
    /// Wall-clock seconds of optimisation in this invocation.
    pub seconds: f64,
    /// Steps taken in this invocation.
    pub steps: u64,
}

/// Trains stage 1 on `dataset` into `run`.
pub fn train(
    run: &RunFolder,
    dataset: &Dataset,
    config: &Config,
    options: &Stage1Run,
) -> Result<Stage1Outcome> {
    let stage = &config.stage1;
    let mut trainer = Trainer::new(stage, dataset, options.train.clone())?;
    let schedule = Schedule {
        time_budget: options.time_budget,
        ..Schedule::new(stage.iterations, stage.log_every, stage.checkpoint_every)
    };
    let bar = progress_bar(
        "stage 1",
        stage.iterations,
        trainer.step_count(),
        options.quiet,
    );
    let validation = dataset
        .indices(Split::Test)
        .first()
        .copied()
        .or_else(|| dataset.indices(Split::Train).first().copied());
    let outcome = pipeline::train(
        &mut trainer,
        run,
        Stage::One,
        &schedule,
        options.resume,
        |trainer, record, progress| {
            bar.set_length(progress.total);
            bar.set_position(progress.step);
            bar.set_message(format!(
                "{}  {:.0} rays/s",
                Trainer::summary(record),
                progress.rays_per_s.unwrap_or(0.0)
            ));
            if stage.validate_every > 0
                && progress.step % stage.validate_every == 0
                && let Some(index) = validation
            {
                let view = render_view(
                    &trainer.model,
                    trainer.grid.as_ref(),
                    dataset,
                    index,
                    options.train.surface_branch,
                    images::VALIDATION_WIDTH,
                );
                images::write_colour(
                    run,
                    &RunLayout::validation_image(progress.step),
                    &view,
                    dataset,
                )?;
            }
            Ok(())
        },
    )?;
    bar.finish_and_clear();
    if !options.quiet {
        tracing::info!(
            "stage 1: {} steps in {:.0} s",
            outcome.steps,
            outcome.seconds
        );
    }
    Ok(Stage1Outcome {
        trainer,
        seconds: outcome.seconds,
        steps: outcome.steps,
    })
}
