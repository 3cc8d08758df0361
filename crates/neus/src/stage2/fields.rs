//! The two stage-2 fields (METHOD.md §2.1), built from `nn` the way the stage-1 fields are:
//!
//! * visibility V(x, ω): [enc(x), γ(ω)] → ReLU MLP → 1 → sigmoid;
//! * indirect I(x): enc(x) → ReLU MLP → 144 raw numbers, decoded into 24 SGs by `stage2::decode`.
//!
//! enc(x) is γ_L(x) (the paper: L = 10) or [x, multiresolution hash-grid features] (the `fast` preset). Both fields'
//! parameters live in one list (one Adam, one checkpoint); each field remembers the indices of its parameters.

use nn::{Activation, FrequencyEncoding, Mlp, MlpConfig, MlpInit, Parameter};
use rand::{Rng, SeedableRng};

use super::decode::{INDIRECT_RAW, initial_output_bias};
use crate::config::{Stage2Config, Stage2FieldConfig};
use crate::encoding::{EncodedMlp, EncodedMlpWorkspace, PositionEncoding, PositionEncodingSpec};
use crate::error::{NeusError, Result};

/// Buffers of one field pass, reused across steps.
#[derive(Debug, Default)]
pub struct FieldWorkspace {
    dir_enc: Vec<f32>,
    net: EncodedMlpWorkspace,
}

/// The field `name`'s position encoding, its hash table (if any) appended to `params` as `NAME.grid`.
fn position_encoding(
    config: &Stage2FieldConfig,
    name: &str,
    grid_lr: f32,
    params: &mut Vec<Parameter>,
    rng: &mut impl Rng,
) -> Result<PositionEncoding> {
    let spec = PositionEncodingSpec::new(config.encoding, config.frequency_levels, config.hash);
    PositionEncoding::new(spec, &format!("{name}.grid"), grid_lr, params, rng)
        .map_err(|e| NeusError::Config(format!("stage2.{name}: {e}")))
}

/// A ReLU MLP with `config`'s hidden layers.
fn field_mlp(
    config: &Stage2FieldConfig,
    name: &str,
    input_dim: usize,
    output_dim: usize,
    output_activation: Activation,
) -> Result<Mlp> {
    let mut widths = vec![config.hidden_width; config.hidden_layers];
    widths.push(output_dim);
    Mlp::new(MlpConfig {
        input_dim,
        layer_widths: widths,
        hidden_activation: Activation::Relu,
        output_activation,
        skip_layer: None,
        weight_norm: false,
    })
    .map_err(|e| NeusError::Config(format!("stage2.{name}: {e}")))
}

/// V(x, ω) → (0, 1).
#[derive(Clone, Debug)]
pub struct VisibilityField {
    net: EncodedMlp,
    direction: FrequencyEncoding,
}

impl VisibilityField {
    /// Builds the field and appends its parameters to `params`.
    pub fn new(
        config: &Stage2FieldConfig,
        lr: f32,
        grid_lr: f32,
        params: &mut Vec<Parameter>,
        rng: &mut impl Rng,
    ) -> Result<Self> {
        let position = position_encoding(config, "visibility", grid_lr, params, rng)?;
        let direction = FrequencyEncoding::new(3, config.direction_levels)
            .map_err(|e| NeusError::Config(format!("stage2.visibility: {e}")))?;
        let input = position.output_dim() + direction.output_dim();
        let mlp = field_mlp(config, "visibility", input, 1, Activation::Sigmoid)?;
        let weights = mlp.init_params(MlpInit::Default, rng);
        let net = EncodedMlp::new(position, mlp, weights, "visibility", lr, params);
        Ok(Self { net, direction })
    }

    /// V at `n` points `x` and directions `omega` (both `n × 3`) into `out` (`n`).
    pub fn forward(
        &self,
        params: &[Parameter],
        x: &[f32],
        omega: &[f32],
        out: &mut [f32],
        ws: &mut FieldWorkspace,
    ) {
        let n = x.len() / 3;
        let (p, e) = (
            self.net.position().output_dim(),
            self.direction.output_dim(),
        );
        let width = p + e;
        self.net.encode(params, x, width, &mut ws.net);
        ws.dir_enc.resize(n * e, 0.0);
        self.direction.forward(omega, &mut ws.dir_enc);
        for (row, d) in ws
            .net
            .rows_mut()
            .chunks_exact_mut(width)
            .zip(ws.dir_enc.chunks_exact(e))
        {
            row[p..].copy_from_slice(d);
        }
        self.net.forward_rows(params, out, &mut ws.net);
    }

    /// V at every kept pair of `n` points `x` (`n × 3`) and `m` directions `omega` (`m × 3`): for
    /// `keep[i·m + j]`, `out[i·m + j]` = V(x_i, ω_j); the other entries are left as they are. Same values as
    /// [`Self::forward`] on the gathered pairs (to rounding), but enc(x) and its share of the first layer are
    /// computed once per point, and γ(ω) and its share once per direction, instead of once per pair
    /// ([`Mlp::forward_pairs`]; stage 3 asks for hundreds of directions per point).
    pub fn forward_fan(
        &self,
        params: &[Parameter],
        x: &[f32],
        omega: &[f32],
        keep: &[bool],
        out: &mut [f32],
        ws: &mut FieldWorkspace,
    ) {
        let (n, m) = (x.len() / 3, omega.len() / 3);
        debug_assert_eq!(keep.len(), n * m);
        debug_assert_eq!(out.len(), n * m);
        let (p, e) = (
            self.net.position().output_dim(),
            self.direction.output_dim(),
        );
        self.net.encode(params, x, p, &mut ws.net);
        ws.dir_enc.resize(m * e, 0.0);
        self.direction.forward(omega, &mut ws.dir_enc);
        self.net
            .forward_pairs(params, &ws.dir_enc, p, keep, out, &mut ws.net);
    }

    /// Accumulates parameter gradients for ∂L/∂V = `d_out` through the last [`Self::forward`] on the same `x`.
    pub fn backward(
        &self,
        params: &mut [Parameter],
        x: &[f32],
        d_out: &[f32],
        ws: &mut FieldWorkspace,
    ) {
        self.net.backward(params, x, d_out, &mut ws.net);
    }
}

/// I(x) → 144 raw lobe numbers.
#[derive(Clone, Debug)]
pub struct IndirectField {
    net: EncodedMlp,
}

impl IndirectField {
    /// Builds the field and appends its parameters to `params`.
    pub fn new(
        config: &Stage2FieldConfig,
        lr: f32,
        grid_lr: f32,
        params: &mut Vec<Parameter>,
        rng: &mut impl Rng,
    ) -> Result<Self> {
        let position = position_encoding(config, "indirect", grid_lr, params, rng)?;
        let mlp = field_mlp(
            config,
            "indirect",
            position.output_dim(),
            INDIRECT_RAW,
            Activation::None,
        )?;
        let mut weights = mlp.init_params(MlpInit::Default, rng);
        let last_bias = mlp
            .tensor_views()
            .into_iter()
            .rfind(|v| v.name.ends_with(".bias"))
            .expect("an MLP has a bias per layer");
        weights[last_bias.offset..last_bias.offset + INDIRECT_RAW]
            .copy_from_slice(&initial_output_bias());
        let net = EncodedMlp::new(position, mlp, weights, "indirect", lr, params);
        Ok(Self { net })
    }

    /// The raw outputs at `n` points `x` (`n × 3`) into `out` (`n × 144`).
    pub fn forward(
        &self,
        params: &[Parameter],
        x: &[f32],
        out: &mut [f32],
        ws: &mut FieldWorkspace,
    ) {
        self.net.forward(params, x, out, &mut ws.net);
    }

    /// Accumulates parameter gradients for ∂L/∂raw = `d_out` through the last [`Self::forward`] on the same `x`.
    pub fn backward(
        &self,
        params: &mut [Parameter],
        x: &[f32],
        d_out: &[f32],
        ws: &mut FieldWorkspace,
    ) {
        self.net.backward(params, x, d_out, &mut ws.net);
    }
}

/// Everything stage 2 trains, with one parameter list (checkpoint and optimiser order).
#[derive(Clone, Debug)]
pub struct Stage2Fields {
    /// V(x, ω).
    pub visibility: VisibilityField,
    /// I(x).
    pub indirect: IndirectField,
    /// All trainable values.
    pub params: Vec<Parameter>,
}

impl Stage2Fields {
    /// Freshly initialised fields (deterministic for `seed`).
    pub fn new(config: &Stage2Config, seed: u64) -> Result<Self> {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
        let mut params = Vec::new();
        let grid_lr = config.grid_learning_rate;
        let visibility = VisibilityField::new(
            &config.visibility,
            config.learning_rate,
            grid_lr,
            &mut params,
            &mut rng,
        )?;
        let indirect = IndirectField::new(
            &config.indirect,
            config.indirect_learning_rate,
            grid_lr,
            &mut params,
            &mut rng,
        )?;
        Ok(Self {
            visibility,
            indirect,
            params,
        })
    }

    /// Reads trained fields from a checkpoint written by `Stage2Trainer::save`; returns them with their step count.
    pub fn load(config: &Stage2Config, path: &std::path::Path) -> Result<(Self, u64)> {
        let mut fields = Self::new(config, 0)?;
        let mut adam = nn::Adam::new(
            nn::AdamConfig::default(),
            nn::LrSchedule::constant(),
            &fields.params,
        );
        nn::checkpoint::load(path, &mut fields.params, &mut adam)
            .map_err(|e| crate::trainer::checkpoint_error(path, e))?;
        Ok((fields, adam.step))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    /// Σ_i w_i·out_i in f64, the scalar whose parameter gradient the tests compare.
    fn weighted(out: &[f32], w: &[f32]) -> f64 {
        out.iter().zip(w).map(|(a, b)| *a as f64 * *b as f64).sum()
    }

    /// Central differences of `loss` with respect to a spread of entries of every parameter, against `grads`.
    fn check_params(
        fields: &Stage2Fields,
        grads: &[Parameter],
        loss: impl Fn(&[Parameter]) -> f64,
        what: &str,
    ) {
        let h = 1e-2f32;
        let mut checked = 0;
        for (pi, p) in fields.params.iter().enumerate() {
            let nonzero: Vec<usize> = (0..p.data.len())
                .filter(|&i| grads[pi].grad[i] != 0.0)
                .collect();
            for &i in nonzero.iter().step_by((nonzero.len() / 12).max(1)) {
                let mut plus = fields.params.clone();
                plus[pi].data[i] += h;
                let mut minus = fields.params.clone();
                minus[pi].data[i] -= h;
                let numeric = (loss(&plus) - loss(&minus)) / (2.0 * h as f64);
                let analytic = grads[pi].grad[i] as f64;
                assert!(
                    (numeric - analytic).abs() < 2e-2 * (1.0 + numeric.abs()),
                    "{what}: {}[{i}] analytic {analytic} vs numeric {numeric}",
                    p.name
                );
                checked += 1;
            }
        }
        assert!(checked > 10, "{what}: only {checked} entries checked");
    }

    fn inputs(n: usize) -> (Vec<f32>, Vec<f32>) {
        let x: Vec<f32> = (0..3 * n)
            .map(|i| ((i * 7 % 13) as f32 / 13.0 - 0.5) * 1.2)
            .collect();
        let omega: Vec<f32> = (0..n)
            .flat_map(|i| {
                let a = i as f32 * 0.7;
                [a.cos() * 0.6, a.sin() * 0.6, 0.8]
            })
            .collect();
        (x, omega)
    }

    #[test]
    fn a_fan_query_gives_the_values_of_the_gathered_pairs() {
        for preset in ["fast", "paper"] {
            let mut config = Config::preset(preset).unwrap().stage2;
            config.visibility.hash.log2_table = 10;
            let fields = Stage2Fields::new(&config, 3).unwrap();
            let (n, m) = (4, 7);
            let (x, _) = inputs(n);
            let (_, omega) = inputs(m);
            let keep: Vec<bool> = (0..n * m).map(|k| k % 3 != 1).collect();
            let mut fan = vec![-1.0; n * m];
            let mut ws = FieldWorkspace::default();
            fields
                .visibility
                .forward_fan(&fields.params, &x, &omega, &keep, &mut fan, &mut ws);
            let (mut px, mut pd) = (Vec::new(), Vec::new());
            for k in (0..n * m).filter(|&k| keep[k]) {
                px.extend_from_slice(&x[3 * (k / m)..3 * (k / m) + 3]);
                pd.extend_from_slice(&omega[3 * (k % m)..3 * (k % m) + 3]);
            }
            let mut pairs = vec![0.0; px.len() / 3];
            fields
                .visibility
                .forward(&fields.params, &px, &pd, &mut pairs, &mut ws);
            let mut pairs = pairs.into_iter();
            for k in 0..n * m {
                if keep[k] {
                    let v = pairs.next().unwrap();
                    assert!(
                        (fan[k] - v).abs() < 1e-6,
                        "{preset} pair {k}: {} vs {v}",
                        fan[k]
                    );
                } else {
                    assert_eq!(fan[k], -1.0, "{preset}: dropped pair {k} was written");
                }
            }
        }
    }

    #[test]
    fn both_presets_build_fields_of_the_documented_widths_whose_gradients_check() {
        for preset in ["fast", "paper"] {
            let mut config = Config::preset(preset).unwrap().stage2;
            // Small widths keep the f32 central differences well conditioned and the test quick.
            for f in [&mut config.visibility, &mut config.indirect] {
                f.hidden_width = 16;
                f.hidden_layers = 2;
                f.hash.log2_table = 10;
            }
            let fields = Stage2Fields::new(&config, 4).unwrap();
            let n = 5;
            let (x, omega) = inputs(n);
            let w_vis: Vec<f32> = (0..n).map(|i| 1.0 - 0.4 * i as f32).collect();
            let w_ind: Vec<f32> = (0..n * INDIRECT_RAW)
                .map(|i| ((i * 11 % 17) as f32 / 17.0 - 0.5) * 0.3)
                .collect();
            let loss = |params: &[Parameter]| {
                let mut ws = FieldWorkspace::default();
                let (mut v, mut r) = (vec![0.0; n], vec![0.0; n * INDIRECT_RAW]);
                fields
                    .visibility
                    .forward(params, &x, &omega, &mut v, &mut ws);
                fields.indirect.forward(params, &x, &mut r, &mut ws);
                weighted(&v, &w_vis) + weighted(&r, &w_ind)
            };
            let mut grads = fields.params.clone();
            let mut ws = FieldWorkspace::default();
            let mut v = vec![0.0; n];
            fields
                .visibility
                .forward(&grads, &x, &omega, &mut v, &mut ws);
            assert!(v.iter().all(|&v| v > 0.0 && v < 1.0), "{v:?}");
            fields.visibility.backward(&mut grads, &x, &w_vis, &mut ws);
            let mut r = vec![0.0; n * INDIRECT_RAW];
            fields.indirect.forward(&grads, &x, &mut r, &mut ws);
            fields.indirect.backward(&mut grads, &x, &w_ind, &mut ws);
            check_params(&fields, &grads, loss, preset);
        }
    }
}
