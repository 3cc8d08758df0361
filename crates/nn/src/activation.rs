//! Element-wise activations. Backward needs only each activation's output, so the MLP keeps post-activation values
//! and nothing else (half the workspace of keeping pre-activations too).

use crate::error::{NnError, Result};
use crate::real::Real;

/// An element-wise nonlinearity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Activation {
    /// Identity.
    None,
    /// max(x, 0).
    Relu,
    /// x for x > 0, slope·x otherwise; slope must be ≥ 0 so the derivative follows from the output's sign.
    LeakyRelu {
        /// Slope on the negative side.
        slope: f32,
    },
    /// softplus(βx)/β = ln(1 + e^{βx})/β (NeuS uses β = 100).
    Softplus {
        /// Sharpness β > 0.
        beta: f32,
    },
    /// 1/(1 + e^{−x}).
    Sigmoid,
}

impl Activation {
    /// Checks the parameters.
    pub fn validate(self) -> Result<()> {
        match self {
            Activation::LeakyRelu { slope } if !(slope >= 0.0 && slope.is_finite()) => {
                Err(NnError::Config(format!(
                    "LeakyReLU slope must be finite and >= 0, got {slope}"
                )))
            }
            Activation::Softplus { beta } if !(beta > 0.0 && beta.is_finite()) => Err(
                NnError::Config(format!("Softplus beta must be finite and > 0, got {beta}")),
            ),
            _ => Ok(()),
        }
    }

    /// Replaces each value x by f(x); `FUSED` as in [`Real::mul_add_opt`].
    #[inline(always)]
    pub fn forward_in_place<T: Real, const FUSED: bool>(self, values: &mut [T]) {
        match self {
            Activation::None => {}
            Activation::Relu => values.iter_mut().for_each(|v| *v = v.max(T::ZERO)),
            Activation::LeakyRelu { slope } => {
                let s = T::from_f64(slope as f64);
                values
                    .iter_mut()
                    .for_each(|v| *v = if *v > T::ZERO { *v } else { *v * s });
            }
            Activation::Softplus { beta } => {
                let b = T::from_f64(beta as f64);
                let inv_b = T::ONE / b;
                values
                    .iter_mut()
                    .for_each(|v| *v = (*v * b).softplus::<FUSED>() * inv_b);
            }
            Activation::Sigmoid => values
                .iter_mut()
                .for_each(|v| *v = T::ONE / (T::ONE + (-*v).exp())),
        }
    }

    /// Multiplies each upstream gradient by f'(x), computed from the output y = f(x).
    #[inline(always)]
    pub fn backward_in_place<T: Real>(self, outputs: &[T], grads: &mut [T]) {
        debug_assert_eq!(outputs.len(), grads.len());
        match self {
            Activation::None => {}
            Activation::Relu => {
                for (g, &y) in grads.iter_mut().zip(outputs) {
                    *g = if y > T::ZERO { *g } else { T::ZERO };
                }
            }
            Activation::LeakyRelu { slope } => {
                let s = T::from_f64(slope as f64);
                for (g, &y) in grads.iter_mut().zip(outputs) {
                    *g = if y > T::ZERO { *g } else { *g * s };
                }
            }
            Activation::Softplus { beta } => {
                // f'(x) = σ(βx) = 1 − e^{−βy}.
                let b = T::from_f64(beta as f64);
                for (g, &y) in grads.iter_mut().zip(outputs) {
                    *g *= T::ONE - (-(y * b)).exp();
                }
            }
            Activation::Sigmoid => {
                for (g, &y) in grads.iter_mut().zip(outputs) {
                    *g *= y * (T::ONE - y);
                }
            }
        }
    }
}
