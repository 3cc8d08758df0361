//! Fused multilayer perceptron: configuration, parameter layout and initialisation.
//!
//! Layout (batch-major): inputs, outputs and activations are row-major `points × features`. Parameters of layer l
//! are consecutive in one flat buffer: weight (or weight-norm direction v) `out × in` row-major, bias `out`, and
//! with weight normalisation the gain g `out` (effective weight w = g·v/|v| row-wise, PyTorch `weight_norm(dim=0)`).
//! Checkpoint names: `layers.{l}.weight`, `layers.{l}.bias`, and with weight normalisation `layers.{l}.weight_v`,
//! `layers.{l}.bias`, `layers.{l}.weight_g`.

mod init;
mod kernels;
mod workspace;

pub use init::{MlpInit, normal};
pub use workspace::MlpWorkspace;
pub(crate) use workspace::ensure_len;

use crate::activation::Activation;
use crate::error::{NnError, Result};
use crate::param::TensorView;

/// Points per task: a multiple of every register-block height, small enough that a chunk's activations stay in L2.
pub const CHUNK_POINTS: usize = 128;

/// Shape and options of an MLP.
#[derive(Clone, Debug, PartialEq)]
pub struct MlpConfig {
    /// Width of the input.
    pub input_dim: usize,
    /// Output width of each linear layer in order; the last is the network's output width.
    pub layer_widths: Vec<usize>,
    /// Activation after every layer but the last.
    pub hidden_activation: Activation,
    /// Activation after the last layer.
    pub output_activation: Activation,
    /// Layer k (1 ≤ k < number of layers) whose input is concat(h, x)/√2 with x the network input (NeuS skip).
    pub skip_layer: Option<usize>,
    /// Weight normalisation on every layer.
    pub weight_norm: bool,
}

impl MlpConfig {
    /// The NeuS layout: `hidden_layers` hidden layers of `width`; with a skip at layer k, layer k−1 outputs
    /// `width − input_dim` so that layer k's concatenated input is `width` wide (METHOD.md §1.1).
    pub fn neus(
        input_dim: usize,
        width: usize,
        hidden_layers: usize,
        output_dim: usize,
        skip_layer: Option<usize>,
        hidden_activation: Activation,
        weight_norm: bool,
    ) -> Self {
        let mut layer_widths = vec![width; hidden_layers];
        layer_widths.push(output_dim);
        if let Some(k) = skip_layer
            && k >= 1
            && k <= hidden_layers
        {
            layer_widths[k - 1] = width.saturating_sub(input_dim);
        }
        MlpConfig {
            input_dim,
            layer_widths,
            hidden_activation,
            output_activation: Activation::None,
            skip_layer,
            weight_norm,
        }
    }
}

/// Where one linear layer lives in the parameter buffer and in a chunk's activation block.
#[derive(Clone, Debug)]
pub(crate) struct Layer {
    pub in_dim: usize,
    pub out_dim: usize,
    /// Offset of the weight (v) in the parameter buffer; bias follows, then the gain.
    pub weight: usize,
    pub bias: usize,
    pub gain: Option<usize>,
    /// Offset of this layer's `CHUNK_POINTS × out_dim` outputs in a chunk's activation block.
    pub act: usize,
    /// Offset of this layer's `in × out` weights in the workspace's effective-weight buffers.
    pub eff: usize,
    /// Input scale folded into the effective weights: 1/√2 on the skip layer, else 1.
    pub scale: f64,
    /// Width of the part of the input that comes from the previous layer (less than `in_dim` on the skip layer).
    pub hidden_in: usize,
}

/// An MLP's shape, ready to run. Parameters live outside it (a [`crate::Parameter`] or any slice).
#[derive(Clone, Debug)]
pub struct Mlp {
    config: MlpConfig,
    pub(crate) layers: Vec<Layer>,
    param_count: usize,
    /// Σ out_dim: width of a chunk's activation block per point.
    pub(crate) act_width: usize,
    /// Largest layer input or output width.
    pub(crate) max_width: usize,
}

impl Mlp {
    /// Checks the configuration and lays out parameters and activations.
    pub fn new(config: MlpConfig) -> Result<Self> {
        let n_layers = config.layer_widths.len();
        if config.input_dim == 0 || n_layers == 0 || config.layer_widths.contains(&0) {
            return Err(NnError::Config(format!(
                "MLP needs a non-zero input width and at least one layer of non-zero width, got input {} and layers {:?}",
                config.input_dim, config.layer_widths
            )));
        }
        if let Some(k) = config.skip_layer
            && (k == 0 || k >= n_layers)
        {
            return Err(NnError::Config(format!(
                "skip layer {k} must be in 1..{n_layers}"
            )));
        }
        config.hidden_activation.validate()?;
        config.output_activation.validate()?;
        let mut layers = Vec::with_capacity(n_layers);
        let (mut offset, mut act, mut eff) = (0, 0, 0);
        let mut max_width = config.input_dim;
        let mut prev = config.input_dim;
        for (l, &out_dim) in config.layer_widths.iter().enumerate() {
            let skip = config.skip_layer == Some(l);
            let in_dim = if skip { prev + config.input_dim } else { prev };
            let weight = offset;
            let bias = weight + out_dim * in_dim;
            offset = bias + out_dim;
            let gain = config.weight_norm.then(|| {
                offset += out_dim;
                bias + out_dim
            });
            let scale = if skip {
                std::f64::consts::FRAC_1_SQRT_2
            } else {
                1.0
            };
            layers.push(Layer {
                in_dim,
                out_dim,
                weight,
                bias,
                gain,
                act,
                eff,
                scale,
                hidden_in: prev,
            });
            act += CHUNK_POINTS * out_dim;
            eff += in_dim * out_dim;
            max_width = max_width.max(in_dim).max(out_dim);
            prev = out_dim;
        }
        Ok(Mlp {
            config,
            layers,
            param_count: offset,
            act_width: act / CHUNK_POINTS,
            max_width,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &MlpConfig {
        &self.config
    }

    /// Input width.
    pub fn input_dim(&self) -> usize {
        self.config.input_dim
    }

    /// Output width.
    pub fn output_dim(&self) -> usize {
        self.layers.last().map_or(0, |l| l.out_dim)
    }

    /// Offset in the parameter buffer of the last layer's bias (`output_dim` values): an initialisation can set it
    /// so an output starts at a chosen value.
    pub fn output_bias_offset(&self) -> usize {
        self.layers.last().map_or(0, |l| l.bias)
    }

    /// Number of f32 values in the parameter buffer.
    pub fn param_count(&self) -> usize {
        self.param_count
    }

    /// Multiply-adds per point of one forward pass (a forward+backward with input gradient is 3× this).
    pub fn macs_per_point(&self) -> usize {
        self.layers.iter().map(|l| l.in_dim * l.out_dim).sum()
    }

    /// The named sub-tensors of the parameter buffer (checkpoint names, see the module documentation).
    pub fn tensor_views(&self) -> Vec<TensorView> {
        let mut views = Vec::new();
        for (l, layer) in self.layers.iter().enumerate() {
            let weight_name = if layer.gain.is_some() {
                "weight_v"
            } else {
                "weight"
            };
            views.push(TensorView {
                name: format!("layers.{l}.{weight_name}"),
                shape: vec![layer.out_dim, layer.in_dim],
                offset: layer.weight,
            });
            views.push(TensorView {
                name: format!("layers.{l}.bias"),
                shape: vec![layer.out_dim],
                offset: layer.bias,
            });
            if let Some(g) = layer.gain {
                views.push(TensorView {
                    name: format!("layers.{l}.weight_g"),
                    shape: vec![layer.out_dim],
                    offset: g,
                });
            }
        }
        views
    }
}
