//! Progress on the terminal: indicatif bars, and the training loop of a stage with one.

use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use neus::trainer::StageTrainer;
use pipeline::{RunFolder, Schedule, Stage};

/// Trains `trainer` as `stage` with a progress bar that shows its summary line: the loop of stages 2 and 3, which
/// have no per-step work of their own.
pub(crate) fn train_with_progress<T: StageTrainer>(
    trainer: &mut T,
    run: &RunFolder,
    stage: Stage,
    schedule: &Schedule,
    resume: bool,
    quiet: bool,
) -> Result<pipeline::Outcome> {
    let bar = progress_bar(&stage.to_string(), schedule.iterations, 0, quiet);
    let outcome = pipeline::train(
        trainer,
        run,
        stage,
        schedule,
        resume,
        |_, record, progress| {
            bar.set_position(progress.step);
            bar.set_message(T::summary(record));
            Ok(())
        },
    )?;
    bar.finish_and_clear();
    Ok(outcome)
}

/// A progress bar for `what` over `total` steps starting at `position` (hidden when `quiet`).
pub(crate) fn progress_bar(what: &str, total: u64, position: u64, quiet: bool) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total).with_position(position);
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{what} {{bar:30}} {{pos}}/{{len}} {{msg}} [{{elapsed_precise}} < {{eta_precise}}]"
        ))
        .expect("the template is valid"),
    );
    bar
}
