//! Running stage 1 inside a run folder: the training loop with progress, `log.jsonl`, checkpoints, time budget and
//! validation renders, then the mesh.

use std::time::Instant;

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use neus::config::Config;
use neus::stage1::{StepRecord, TrainOptions, Trainer};
use scene::dataset::{Dataset, Split};

use crate::images::{self, render_view};
use crate::run_folder::RunFolder;

/// Where stage 1 keeps its checkpoint inside the run folder.
pub const CHECKPOINT: &str = "checkpoints/stage1.safetensors";
/// The training log inside the run folder.
pub const LOG: &str = "log.jsonl";
/// Steps between re-estimates of the step count a time budget allows, after the first.
const BUDGET_REESTIMATE_EVERY: u64 = 250;
/// Steps timed before a time budget fixes the number of steps.
const BUDGET_PROBE_STEPS: u64 = 20;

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
    let checkpoint = run.path(CHECKPOINT);
    if let Some(dir) = checkpoint.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    if options.resume {
        trainer
            .load(&checkpoint)
            .with_context(|| format!("cannot resume from {}", checkpoint.display()))?;
        tracing::info!("resuming stage 1 from step {}", trainer.step_count());
    }
    let mut log = run.log(LOG, trainer.step_count())?;
    let mut total = stage.iterations;
    let start_step = trainer.step_count();
    let bar = progress_bar(total, start_step, options.quiet);
    let started = Instant::now();
    let validation = dataset
        .indices(Split::Test)
        .first()
        .copied()
        .or_else(|| dataset.indices(Split::Train).first().copied());
    while trainer.step_count() < total {
        let record = trainer.step()?;
        let done = record.step - start_step;
        if let Some(budget) = options.time_budget
            && (done == BUDGET_PROBE_STEPS
                || (done > BUDGET_PROBE_STEPS && done.is_multiple_of(BUDGET_REESTIMATE_EVERY)))
        {
            // Re-estimated as the run goes: steps get dearer as hash levels switch on, and validation renders
            // and checkpoints take their share, so the first estimate alone overshoots.
            let elapsed = started.elapsed().as_secs_f64();
            let per_step = elapsed / done as f64;
            let affordable = start_step + done + ((budget - elapsed).max(0.0) / per_step) as u64;
            let fitted = affordable.clamp(record.step, stage.iterations);
            if fitted != total {
                if done == BUDGET_PROBE_STEPS {
                    tracing::info!(
                        "time budget {budget:.0} s: {fitted} steps at {:.1} ms per step",
                        per_step * 1e3
                    );
                }
                total = fitted;
                trainer.set_total_steps(total);
                bar.set_length(total);
            }
        }
        let elapsed = started.elapsed().as_secs_f64();
        let rays_per_s = (done * stage.batch_rays as u64) as f64 / elapsed.max(1e-9);
        bar.set_position(record.step);
        bar.set_message(format!(
            "loss {:.4}  psnr {:.2}  {:.0} rays/s  inv_s {:.0}",
            record.loss, record.psnr, rays_per_s, record.inv_s
        ));
        if record.step % stage.log_every == 0 || record.step == total {
            log.append(&log_record(&record, elapsed, rays_per_s))?;
        }
        if record.step % stage.checkpoint_every == 0 {
            trainer.save(&checkpoint)?;
        }
        if stage.validate_every > 0
            && record.step % stage.validate_every == 0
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
                &format!("validation/step_{:06}.png", record.step),
                &view,
                dataset,
            )?;
        }
    }
    trainer.save(&checkpoint)?;
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    let steps = trainer.step_count() - start_step;
    if !options.quiet {
        tracing::info!("stage 1: {steps} steps in {seconds:.0} s");
    }
    Ok(Stage1Outcome {
        trainer,
        seconds,
        steps,
    })
}

fn progress_bar(total: u64, position: u64, quiet: bool) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total).with_position(position);
    bar.set_style(
        ProgressStyle::with_template(
            "stage 1 {bar:30} {pos}/{len} {msg} [{elapsed_precise} < {eta_precise}]",
        )
        .expect("the template is valid"),
    );
    bar
}

fn log_record(record: &StepRecord, elapsed: f64, rays_per_s: f64) -> serde_json::Value {
    let mut value = serde_json::to_value(record).expect("a step record serialises");
    value["stage"] = 1.into();
    value["elapsed_s"] = elapsed.into();
    value["rays_per_s"] = rays_per_s.into();
    value
}
