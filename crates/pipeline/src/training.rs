//! The one training loop of the three stages: resume from the stage's checkpoint, step, fit a time budget, log,
//! checkpoint, and hand every step to the caller (progress display, validation renders).
//!
//! A NaN stops training with the step number: the stage trainers' `step` fails with
//! [`neus::error::NeusError::NonFinite`] and the loop returns that error before logging or saving the step, so the
//! last checkpoint stays the last good state.

use std::time::Instant;

use anyhow::{Context, Result};
use neus::trainer::StageTrainer;

use crate::layout::{RunLayout, Stage};
use crate::run_folder::RunFolder;

/// Steps timed before a time budget fixes the number of steps.
const BUDGET_PROBE_STEPS: u64 = 20;
/// Steps between re-estimates of the step count a time budget allows, after the first.
const BUDGET_REESTIMATE_EVERY: u64 = 250;

/// How long a stage trains and how often it writes, from its configuration.
#[derive(Clone, Debug)]
pub struct Schedule {
    /// Steps of the whole schedule (the configuration's `iterations`).
    pub iterations: u64,
    /// Steps between log records (the last step is always logged).
    pub log_every: u64,
    /// Steps between checkpoints (the last step always writes one).
    pub checkpoint_every: u64,
    /// Wall-clock seconds the optimisation may take: the schedule is shortened to fit (stage 1's `--time-budget`).
    pub time_budget: Option<f64>,
}

impl Schedule {
    /// `iterations` steps, logging every `log_every` and checkpointing every `checkpoint_every`, with no time
    /// budget.
    pub fn new(iterations: u64, log_every: u64, checkpoint_every: u64) -> Self {
        Self {
            iterations,
            log_every,
            checkpoint_every,
            time_budget: None,
        }
    }
}

/// Where the loop stands after a step, for the caller's progress display.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    /// Steps completed.
    pub step: u64,
    /// The step the loop stops at (shortened by a time budget).
    pub total: u64,
    /// Wall-clock seconds since this invocation's first step.
    pub elapsed: f64,
    /// Rays per second over this invocation, for a stage that reports [`StageTrainer::rays_per_step`].
    pub rays_per_s: Option<f64>,
}

/// What an invocation of the loop did.
#[derive(Clone, Copy, Debug)]
pub struct Outcome {
    /// Steps taken in this invocation.
    pub steps: u64,
    /// Wall-clock seconds of optimisation in this invocation.
    pub seconds: f64,
}

/// Trains `trainer` as `stage` inside `run` to the end of `schedule`.
///
/// With `resume` the trainer first restores the stage's checkpoint (the caller has checked that there is one);
/// the log is cut back to the step training continues from, so a killed run's steps after its last checkpoint
/// are logged once. `on_step` sees every step after it is logged and checkpointed; an error from it stops the
/// loop.
pub fn train<T: StageTrainer>(
    trainer: &mut T,
    run: &RunFolder,
    stage: Stage,
    schedule: &Schedule,
    resume: bool,
    mut on_step: impl FnMut(&T, &T::Record, &Progress) -> Result<()>,
) -> Result<Outcome> {
    let checkpoint = run.path(RunLayout::checkpoint(stage));
    if let Some(dir) = checkpoint.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    if resume {
        trainer
            .load(&checkpoint)
            .with_context(|| format!("cannot resume from {}", checkpoint.display()))?;
        tracing::info!("resuming {stage} from step {}", trainer.step_count());
    }
    let mut log = run.log(RunLayout::log(stage), trainer.step_count())?;
    let start_step = trainer.step_count();
    let mut total = schedule.iterations;
    let started = Instant::now();
    while trainer.step_count() < total {
        let record = trainer.step()?;
        let step = trainer.step_count();
        let done = step - start_step;
        if let Some(budget) = schedule.time_budget
            && (done == BUDGET_PROBE_STEPS
                || (done > BUDGET_PROBE_STEPS && done.is_multiple_of(BUDGET_REESTIMATE_EVERY)))
        {
            // Re-estimated as the run goes: steps get dearer as hash levels switch on, and validation renders
            // and checkpoints take their share, so the first estimate alone overshoots.
            let elapsed = started.elapsed().as_secs_f64();
            let per_step = elapsed / done as f64;
            let affordable = step + ((budget - elapsed).max(0.0) / per_step) as u64;
            let fitted = affordable.clamp(step, schedule.iterations);
            if fitted != total {
                if done == BUDGET_PROBE_STEPS {
                    tracing::info!(
                        "time budget {budget:.0} s: {fitted} steps at {:.1} ms per step",
                        per_step * 1e3
                    );
                }
                total = fitted;
                trainer.set_total_steps(total);
            }
        }
        let elapsed = started.elapsed().as_secs_f64();
        let rays_per_s = trainer
            .rays_per_step()
            .map(|rays| (done * rays as u64) as f64 / elapsed.max(1e-9));
        if step.is_multiple_of(schedule.log_every) || step == total {
            log.append(&log_record(&record, stage, elapsed, rays_per_s)?)?;
        }
        if step.is_multiple_of(schedule.checkpoint_every) {
            trainer.save(&checkpoint)?;
        }
        let progress = Progress {
            step,
            total,
            elapsed,
            rays_per_s,
        };
        on_step(trainer, &record, &progress)?;
    }
    trainer.save(&checkpoint)?;
    Ok(Outcome {
        steps: trainer.step_count() - start_step,
        seconds: started.elapsed().as_secs_f64(),
    })
}

/// A step's record as a log line: the trainer's fields, the stage, the seconds since this invocation started
/// and, where the stage has one, its throughput.
fn log_record<R: serde::Serialize>(
    record: &R,
    stage: Stage,
    elapsed: f64,
    rays_per_s: Option<f64>,
) -> Result<serde_json::Value> {
    let mut value = serde_json::to_value(record).context("a step record does not serialise")?;
    value["stage"] = stage.number().into();
    value["elapsed_s"] = elapsed.into();
    if let Some(rate) = rays_per_s {
        value["rays_per_s"] = rate.into();
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use neus::error::NeusError;
    use neus::trainer::Optimised;
    use nn::{Adam, AdamConfig, LrSchedule, Parameter, TensorView};

    use super::*;

    /// Fits x to 3 by gradient steps on (x − 3)²; `poison_at` makes that step's loss NaN.
    struct Toy {
        params: Vec<Parameter>,
        adam: Adam,
        poison_at: Option<u64>,
    }

    #[derive(serde::Serialize)]
    struct ToyRecord {
        step: u64,
        loss: f64,
    }

    impl Toy {
        fn new(iterations: u64) -> Self {
            let view = TensorView {
                name: "x".into(),
                shape: vec![1],
                offset: 0,
            };
            let params = vec![Parameter::dense("toy", vec![0.0], vec![view], 0.1)];
            let schedule = LrSchedule {
                warmup_steps: 0,
                total_steps: iterations,
                alpha: 0.1,
            };
            let adam = Adam::new(AdamConfig::default(), schedule, &params);
            Self {
                params,
                adam,
                poison_at: None,
            }
        }
    }

    impl Optimised for Toy {
        fn params(&self) -> &[Parameter] {
            &self.params
        }
        fn adam(&self) -> &Adam {
            &self.adam
        }
        fn state_mut(&mut self) -> (&mut [Parameter], &mut Adam) {
            (&mut self.params, &mut self.adam)
        }
    }

    impl StageTrainer for Toy {
        type Record = ToyRecord;

        fn step(&mut self) -> neus::error::Result<ToyRecord> {
            let step = self.adam.step;
            let x = self.params[0].data[0];
            let loss = if self.poison_at == Some(step) {
                f64::NAN
            } else {
                f64::from((x - 3.0) * (x - 3.0))
            };
            if !loss.is_finite() {
                return Err(NeusError::NonFinite {
                    step,
                    what: "the toy loss".into(),
                });
            }
            self.params[0].grad[0] = 2.0 * (x - 3.0);
            self.adam
                .step(&mut self.params)
                .map_err(|e| NeusError::Config(e.to_string()))?;
            Ok(ToyRecord {
                step: self.adam.step,
                loss,
            })
        }

        fn summary(record: &ToyRecord) -> String {
            format!("loss {:.3}", record.loss)
        }

        fn rays_per_step(&self) -> Option<usize> {
            Some(10)
        }
    }

    fn schedule(iterations: u64) -> Schedule {
        Schedule {
            iterations,
            log_every: 5,
            checkpoint_every: 10,
            time_budget: None,
        }
    }

    fn logged_steps(run: &RunFolder, stage: Stage) -> Vec<u64> {
        std::fs::read_to_string(run.path(RunLayout::log(stage)))
            .unwrap()
            .lines()
            .map(|l| {
                serde_json::from_str::<serde_json::Value>(l).unwrap()["step"]
                    .as_u64()
                    .unwrap()
            })
            .collect()
    }

    #[test]
    fn a_run_killed_after_a_checkpoint_resumes_to_the_uninterrupted_result() {
        let dir = tempfile::tempdir().unwrap();
        let straight =
            RunFolder::create(&dir.path().join("a"), &serde_json::json!({}), false).unwrap();
        let mut toy = Toy::new(30);
        let mut seen = Vec::new();
        let outcome = train(
            &mut toy,
            &straight,
            Stage::Two,
            &schedule(30),
            false,
            |_, r, p| {
                seen.push((r.step, p.step, p.total));
                assert!(p.rays_per_s.is_some_and(|r| r > 0.0));
                Ok(())
            },
        )
        .unwrap();
        assert_eq!(outcome.steps, 30);
        assert_eq!(seen.len(), 30);
        assert!(seen.iter().all(|&(r, p, t)| r == p && t == 30));
        assert_eq!(logged_steps(&straight, Stage::Two), [5, 10, 15, 20, 25, 30]);
        let line = std::fs::read_to_string(straight.path(RunLayout::log(Stage::Two))).unwrap();
        let first: serde_json::Value = serde_json::from_str(line.lines().next().unwrap()).unwrap();
        assert_eq!(first["stage"], 2);
        assert!(first["elapsed_s"].as_f64().is_some() && first["rays_per_s"].as_f64().is_some());

        // The killed run: 23 steps, so its checkpoint is step 20 and its log runs to 20 (15 and 20 after 10).
        let killed =
            RunFolder::create(&dir.path().join("b"), &serde_json::json!({}), false).unwrap();
        let mut toy = Toy::new(30);
        let stop = train(
            &mut toy,
            &killed,
            Stage::Two,
            &schedule(30),
            false,
            |_, r, _| {
                if r.step == 23 {
                    anyhow::bail!("killed");
                }
                Ok(())
            },
        );
        assert!(stop.unwrap_err().to_string().contains("killed"));
        // The kill came after step 23 was logged nowhere (not a log step) and after the step-20 checkpoint.
        let mut resumed = Toy::new(30);
        let outcome = train(
            &mut resumed,
            &killed,
            Stage::Two,
            &schedule(30),
            true,
            |_, _, _| Ok(()),
        )
        .unwrap();
        assert_eq!(outcome.steps, 10);
        assert_eq!(logged_steps(&killed, Stage::Two), [5, 10, 15, 20, 25, 30]);
        let bytes =
            |run: &RunFolder| std::fs::read(run.path(RunLayout::checkpoint(Stage::Two))).unwrap();
        assert_eq!(bytes(&straight), bytes(&killed));
    }

    #[test]
    fn a_nan_stops_the_loop_naming_the_step_and_keeps_the_last_checkpoint() {
        let dir = tempfile::tempdir().unwrap();
        let run = RunFolder::create(&dir.path().join("r"), &serde_json::json!({}), false).unwrap();
        let mut toy = Toy::new(30);
        toy.poison_at = Some(12);
        let err = train(
            &mut toy,
            &run,
            Stage::One,
            &schedule(30),
            false,
            |_, _, _| Ok(()),
        )
        .unwrap_err();
        assert_eq!(
            err.to_string(),
            "training diverged at step 12: the toy loss is not finite"
        );
        assert_eq!(logged_steps(&run, Stage::One), [5, 10]);
        let mut restored = Toy::new(30);
        restored
            .load(&run.path(RunLayout::checkpoint(Stage::One)))
            .unwrap();
        assert_eq!(restored.step_count(), 10);
    }

    #[test]
    fn a_time_budget_shortens_the_schedule_and_the_last_step_is_logged() {
        let dir = tempfile::tempdir().unwrap();
        let run = RunFolder::create(&dir.path().join("r"), &serde_json::json!({}), false).unwrap();
        let mut toy = Toy::new(1_000_000);
        let budget = Schedule {
            time_budget: Some(0.05),
            ..schedule(1_000_000)
        };
        let mut last_total = 0;
        let outcome = train(&mut toy, &run, Stage::One, &budget, false, |_, _, p| {
            // A slow step, so that 0.05 s holds a few hundred of them at most.
            std::thread::sleep(std::time::Duration::from_micros(200));
            last_total = p.total;
            Ok(())
        })
        .unwrap();
        assert!(outcome.steps < 1000, "{} steps", outcome.steps);
        assert_eq!(outcome.steps, last_total);
        assert_eq!(toy.adam.schedule.total_steps, last_total.max(1));
        assert_eq!(logged_steps(&run, Stage::One).last(), Some(&last_total));
    }
}
