//! The one error type of the metrics.

/// What is wrong with the data handed to a metric.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum EvalError {
    /// Two inputs that must match in length do not.
    #[error("{what}: expected {expected} values, got {got}")]
    Length {
        /// Which input.
        what: &'static str,
        /// Length required.
        expected: usize,
        /// Length given.
        got: usize,
    },
    /// Nothing to average over: an empty input or a mask with no pixel set.
    #[error("{0}: nothing to measure (empty input or empty mask)")]
    Empty(&'static str),
    /// A point or value that must be finite is not.
    #[error("{what}: element {index} is not finite")]
    NotFinite {
        /// Which input.
        what: &'static str,
        /// Index of the first bad element.
        index: usize,
    },
    /// The image is smaller than the metric's window.
    #[error("{what}: needs at least {min}×{min} pixels, got {width}×{height}")]
    TooSmall {
        /// Which metric.
        what: &'static str,
        /// Minimum side length.
        min: usize,
        /// Image width.
        width: usize,
        /// Image height.
        height: usize,
    },
    /// The data admit no answer, e.g. a scale fit to an all-zero channel.
    #[error("{0}")]
    Degenerate(&'static str),
    /// A parameter is out of its range.
    #[error("{what} must be {rule}, got {value}")]
    BadParameter {
        /// Which parameter.
        what: &'static str,
        /// The rule it breaks.
        rule: &'static str,
        /// The value given.
        value: f64,
    },
}

/// Fails with [`EvalError::Length`] unless `got == expected`.
pub(crate) fn check_length(
    what: &'static str,
    expected: usize,
    got: usize,
) -> Result<(), EvalError> {
    if expected == got {
        Ok(())
    } else {
        Err(EvalError::Length {
            what,
            expected,
            got,
        })
    }
}
