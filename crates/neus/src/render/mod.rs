//! NeuS ray rendering for stage 1 as batch-shaped kernels over flat per-ray and per-sample buffers.
//!
//! The kernels know nothing of networks: the caller evaluates the fields and passes SDF values, gradients and colours.
//! Layout: per-ray values have one entry per ray; per-sample values have `n` consecutive entries per ray; 3-vectors are
//! `[R; 3]`. Every backward accumulates (`+=`) into its gradient buffers, which the caller zeroes. Differentiable
//! kernels are generic over [`nn::Real`] (`f32` in training, `f64` in the gradient tests).

pub mod alpha;
pub mod background;
pub mod composite;
pub mod loss;
pub mod math;
pub mod sphere;
pub mod srgb;
pub mod surface;
pub mod upsample;
