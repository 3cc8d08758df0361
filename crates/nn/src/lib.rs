//! Differentiable CPU compute engine: encodings, fused MLPs, activations, Adam and parameter storage.
//!
//! It knows nothing of rays or light. Every op has a `forward` that keeps what its `backward` needs in a
//! caller-owned workspace; backward adds parameter gradients into a caller-owned buffer, so several passes (e.g.
//! a finite-difference stencil) accumulate before one optimiser step. Kernels are generic over [`Real`] (f32 for
//! training, f64 for gradient tests), run on fixed chunks with rayon, and pick AVX-512, AVX2+FMA or the baseline
//! instruction set at run time.

pub mod activation;
pub mod adam;
pub mod checkpoint;
pub mod error;
pub mod frequency;
pub mod gemm;
pub mod hash_grid;
pub mod isa;
pub mod mlp;
mod parallel;
pub mod param;
pub mod real;

pub use activation::Activation;
pub use adam::{Adam, AdamConfig, LrSchedule};
pub use error::{NnError, Result};
pub use frequency::FrequencyEncoding;
pub use hash_grid::{HashGrid, HashGridConfig, HashGridWorkspace, RowLayout};
pub use mlp::{Mlp, MlpConfig, MlpInit, MlpWorkspace, normal};
pub use param::{Parameter, TensorView, TouchedRows};
pub use real::Real;
