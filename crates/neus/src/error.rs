//! Errors of the reconstruction stages.

use std::path::PathBuf;

/// What can go wrong in configuration, training and checkpoint I/O.
#[derive(Debug, thiserror::Error)]
pub enum NeusError {
    /// A configuration is malformed or inconsistent.
    #[error("configuration: {0}")]
    Config(String),
    /// The dataset cannot be trained on as given.
    #[error("dataset: {0}")]
    Dataset(String),
    /// A loss or gradient became NaN or infinite.
    #[error("training diverged at step {step}: {what} is not finite")]
    NonFinite {
        /// The step (0-based) whose loss was not finite.
        step: u64,
        /// Which quantity.
        what: String,
    },
    /// A checkpoint could not be written or read.
    #[error("checkpoint {path}: {message}")]
    Checkpoint {
        /// The checkpoint file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// An output file could not be written.
    #[error("{path}: {message}")]
    Output {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

impl NeusError {
    /// The error of an optimiser step at `step`: a non-finite gradient becomes [`NeusError::NonFinite`] naming
    /// the parameter, anything else a configuration error.
    pub(crate) fn from_optimiser_step(step: u64, error: nn::NnError) -> Self {
        match error {
            nn::NnError::NonFiniteGradient { parameter } => NeusError::NonFinite {
                step,
                what: format!("the gradient of {parameter}"),
            },
            other => NeusError::Config(other.to_string()),
        }
    }
}

/// Result with [`NeusError`].
pub type Result<T> = std::result::Result<T, NeusError>;
