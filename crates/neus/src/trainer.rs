//! What the three stage trainers share: parameters with their Adam state (step count, schedule, checkpoint), and
//! the step that the one training loop (the `pipeline` crate) drives.
//!
//! A checkpoint is the parameters and the optimiser together (`nn::checkpoint`), so a resumed run takes the same
//! steps, bit for bit, as one that was never stopped.

use std::path::Path;

use nn::{Adam, Parameter};
use serde::Serialize;

use crate::error::{NeusError, Result};

/// A stage's parameters and their optimiser: the state a checkpoint holds.
pub trait Optimised {
    /// The parameters, in checkpoint order.
    fn params(&self) -> &[Parameter];
    /// Their optimiser.
    fn adam(&self) -> &Adam;
    /// Both, mutable at once (a checkpoint restores both).
    fn state_mut(&mut self) -> (&mut [Parameter], &mut Adam);
    /// Called after a checkpoint replaced the state: anything derived from the old parameters must go.
    fn restored(&mut self) {}

    /// Steps completed.
    fn step_count(&self) -> u64 {
        self.adam().step
    }

    /// Changes the step at which the cosine schedule ends (a time budget shortens the run).
    fn set_total_steps(&mut self, total: u64) {
        let (_, adam) = self.state_mut();
        adam.schedule.total_steps = total.max(adam.schedule.warmup_steps + 1);
    }

    /// Writes the parameters and optimiser state to `path` (safetensors, tensors in a fixed order).
    fn save(&self, path: &Path) -> Result<()> {
        nn::checkpoint::save(path, self.params(), self.adam())
            .map_err(|e| checkpoint_error(path, e))
    }

    /// Restores the parameters and optimiser state from `path`.
    fn load(&mut self, path: &Path) -> Result<()> {
        let (params, adam) = self.state_mut();
        nn::checkpoint::load(path, params, adam).map_err(|e| checkpoint_error(path, e))?;
        self.restored();
        Ok(())
    }
}

/// One stage's optimisation as the training loop sees it: a step that reports a record, on top of the
/// checkpointed state.
pub trait StageTrainer: Optimised {
    /// What a step reports: one line of the stage's log.
    type Record: Serialize;

    /// Runs one optimisation step; fails, naming the step, when a loss or a gradient is not finite.
    fn step(&mut self) -> Result<Self::Record>;

    /// The few figures of `record` a progress line shows.
    fn summary(record: &Self::Record) -> String;

    /// Rays (or points, or pixels) one step trains on, when a throughput figure means something for the stage.
    fn rays_per_step(&self) -> Option<usize> {
        None
    }
}

/// A checkpoint error that names the file.
pub(crate) fn checkpoint_error(path: &Path, e: nn::NnError) -> NeusError {
    NeusError::Checkpoint {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}
