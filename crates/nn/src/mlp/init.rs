//! Parameter initialisation: PyTorch's `nn.Linear` default and NeuS's geometric (sphere) initialisation.

use rand::{Rng, RngExt};

use super::Mlp;

/// How to initialise an MLP's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MlpInit {
    /// PyTorch `nn.Linear`: weights and biases uniform in ±1/√in.
    Default,
    /// NeuS geometric init (METHOD.md §1.1): the network starts as the SDF of a sphere of `radius`, negative
    /// inside. The first `raw_dims` input channels are the raw position; the others (an encoding) start switched
    /// off in layer 0 and in the skip layer.
    Geometric {
        /// Sphere radius (NeuS: 0.5).
        radius: f32,
        /// Raw position channels at the start of the input (3 for xyz).
        raw_dims: usize,
    },
}

/// Standard deviation of the last layer's weights under geometric init.
const GEOMETRIC_LAST_STD: f64 = 1e-4;

/// One draw of N(mean, std) by the Box–Muller transform (initialisations and jitter).
pub fn normal(rng: &mut impl Rng, mean: f64, std: f64) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    mean + std * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

impl Mlp {
    /// A fresh parameter buffer (layout in the module documentation), drawn from `rng`.
    pub fn init_params(&self, init: MlpInit, rng: &mut impl Rng) -> Vec<f32> {
        let mut params = vec![0.0f32; self.param_count()];
        let last = self.layers.len() - 1;
        for (l, layer) in self.layers.iter().enumerate() {
            let (n_in, n_out) = (layer.in_dim, layer.out_dim);
            let weights = &mut params[layer.weight..layer.weight + n_in * n_out];
            match init {
                MlpInit::Default => {
                    let bound = 1.0 / (n_in as f64).sqrt();
                    weights
                        .iter_mut()
                        .for_each(|w| *w = rng.random_range(-bound..bound) as f32);
                    for b in &mut params[layer.bias..layer.bias + n_out] {
                        *b = rng.random_range(-bound..bound) as f32;
                    }
                }
                MlpInit::Geometric { radius, raw_dims } => {
                    let encoded = self.input_dim() > raw_dims;
                    if l == last {
                        let mean = std::f64::consts::PI.sqrt() / (n_in as f64).sqrt();
                        weights
                            .iter_mut()
                            .for_each(|w| *w = normal(rng, mean, GEOMETRIC_LAST_STD) as f32);
                        params[layer.bias..layer.bias + n_out]
                            .iter_mut()
                            .for_each(|b| *b = -radius);
                    } else {
                        let std = 2.0f64.sqrt() / (n_out as f64).sqrt();
                        for (k, w) in weights.iter_mut().enumerate() {
                            let column = k % n_in;
                            let off = encoded
                                && ((l == 0 && column >= raw_dims)
                                    || (self.config().skip_layer == Some(l)
                                        && column >= layer.hidden_in + raw_dims));
                            *w = if off {
                                0.0
                            } else {
                                normal(rng, 0.0, std) as f32
                            };
                        }
                    }
                }
            }
            if let Some(g) = layer.gain {
                // PyTorch's weight_norm starts with g = |v| so the effective weight equals the drawn one.
                for o in 0..n_out {
                    let row = &params[layer.weight + o * n_in..layer.weight + (o + 1) * n_in];
                    params[g + o] =
                        row.iter().map(|v| (*v as f64).powi(2)).sum::<f64>().sqrt() as f32;
                }
            }
        }
        params
    }
}
