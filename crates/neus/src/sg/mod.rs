//! Spherical-Gaussian algebra and the closed-form SG shading of stage 3 (METHOD.md §3.1–§3.5).
//!
//! Every kernel is generic over [`nn::Real`] (f32 on the hot path, f64 in the gradient tests) and has its backward
//! pass next to it. Lobes are small `Copy` structs ([`Sg`]); a lobe set is a slice of them.

pub mod fit;
pub mod ggx;
pub mod hemisphere;
pub mod integral;
pub mod latlong;
pub mod light;
pub mod lobe;
#[cfg(test)]
mod monte_carlo;
pub mod product;
pub mod shade;
#[cfg(test)]
pub(crate) mod testing;
pub mod vec3;

pub use lobe::Sg;
pub use vec3::V3;

/// Errors of the SG module's user-facing entry points.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SgError {
    /// The light needs an even number of lobes, at least 4 (two copies of a Fibonacci sphere).
    #[error("the SG light needs an even number of lobes, at least 4; got {0}")]
    LobeCount(usize),
    /// A lat-long image's pixel buffer does not match its size.
    #[error("a {width}×{height} lat-long image needs {} RGB values, got {values}", width * height * 3)]
    ImageSize {
        /// Width in pixels.
        width: usize,
        /// Height in pixels.
        height: usize,
        /// Number of values supplied.
        values: usize,
    },
    /// A lat-long image holds a NaN or infinite value.
    #[error("the lat-long image has a non-finite value at pixel ({col}, {row})")]
    NonFinitePixel {
        /// Column of the pixel.
        col: usize,
        /// Row of the pixel.
        row: usize,
    },
    /// The least-squares fit was asked for an impossible lobe set.
    #[error(
        "cannot fit {lobes} lobes of sharpness {sharpness}: need at least 2 lobes and a positive finite sharpness"
    )]
    FitSetup {
        /// Requested number of lobes.
        lobes: usize,
        /// Requested sharpness.
        sharpness: f64,
    },
}
