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

/// A checkpoint error that names the file once: an `nn` checkpoint error already carries the same path, so only
/// its message is kept.
pub(crate) fn checkpoint_error(path: &Path, e: nn::NnError) -> NeusError {
    let message = match e {
        nn::NnError::Checkpoint { message, .. } => message,
        other => other.to_string(),
    };
    NeusError::Checkpoint {
        path: path.to_path_buf(),
        message,
    }
}

/// One term of a stage's loss: its name in errors, its weight in the total and its value before the weight.
#[derive(Clone, Copy, Debug)]
pub struct LossTerm {
    /// What an error calls it ("the eikonal loss").
    pub name: &'static str,
    /// Its weight in the total.
    pub weight: f64,
    /// Its value, before the weight.
    pub value: f64,
}

impl LossTerm {
    /// A term named `name` with `weight` and `value`.
    pub fn new(name: &'static str, weight: f64, value: f64) -> Self {
        Self {
            name,
            weight,
            value,
        }
    }
}

/// Σ weight·value of `terms`, summed in their order; fails at `step`, naming the first term whose value is not
/// finite (whatever its weight: a NaN anywhere means the step's inputs are broken).
pub fn weighted_total(terms: &[LossTerm], step: u64) -> Result<f64> {
    if let Some(bad) = terms.iter().find(|t| !t.value.is_finite()) {
        return Err(NeusError::NonFinite {
            step,
            what: bad.name.into(),
        });
    }
    Ok(terms.iter().map(|t| t.weight * t.value).sum())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_checkpoint_error_names_its_file_once() {
        let path = Path::new("run/checkpoints/stage3.safetensors");
        let inner = nn::NnError::Checkpoint {
            path: path.to_path_buf(),
            message: "tensor light.lobes is missing".into(),
        };
        assert_eq!(
            checkpoint_error(path, inner).to_string(),
            "checkpoint run/checkpoints/stage3.safetensors: tensor light.lobes is missing"
        );
    }

    #[test]
    fn the_total_weighs_every_term_and_a_nan_names_its_term_and_step() {
        let terms = [
            LossTerm::new("the colour loss", 1.0, 0.5),
            LossTerm::new("the eikonal loss", 0.1, 2.0),
            LossTerm::new("the mask loss", 0.0, 7.0),
        ];
        assert_eq!(weighted_total(&terms, 3).unwrap(), 0.5 + 0.1 * 2.0);
        let broken = [terms[0], LossTerm::new("the mask loss", 0.0, f64::NAN)];
        assert_eq!(
            weighted_total(&broken, 41).unwrap_err().to_string(),
            "training diverged at step 41: the mask loss is not finite"
        );
    }
}
