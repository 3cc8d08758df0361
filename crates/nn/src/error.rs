//! Errors of the compute engine.

use std::path::PathBuf;

/// Everything that can go wrong in `nn`: bad configuration, bad checkpoint files, I/O.
#[derive(Debug, thiserror::Error)]
pub enum NnError {
    /// A network, encoding or optimiser was configured with impossible values.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// A checkpoint file is unreadable or does not match the model it is loaded into.
    #[error("checkpoint {path}: {message}")]
    Checkpoint {
        /// The checkpoint file.
        path: PathBuf,
        /// What is wrong with it.
        message: String,
    },
    /// An optimiser step met a NaN or infinite gradient value (the step has been applied, so the parameters are
    /// unusable: training must stop).
    #[error("non-finite gradient of {parameter}")]
    NonFiniteGradient {
        /// Name of the parameter whose gradient held the value.
        parameter: String,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, NnError>;
