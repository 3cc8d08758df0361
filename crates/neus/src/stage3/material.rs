//! The material networks of stage 3 (METHOD.md §3.3): at a surface point x with reflection direction ω_r,
//! diffuse albedo a ∈ (0, 1)³, roughness r = 0.9·σ + 0.09 ∈ [0.09, 0.99] and the grey specular albedo s ∈ (0, 1).
//!
//! * position features P(x): γ_L(x) (the paper) or [x, hash-grid(x)] (the `fast` preset);
//! * BRDF network: P(x) → hidden LeakyReLU layers → 4 sigmoid outputs (a, σ_r); with `latent_dim` > 0 it is the
//!   IndiSG auto-encoder, P(x) → encoder → sigmoid latent z_b → decoder → 4 sigmoid, and the KL sparsity loss of
//!   METHOD.md §3.6 acts on z_b;
//! * specular-albedo network: P(x) ⊕ γ(ω_r) (or P(x) alone when view-independent) → hidden LeakyReLU → 1 sigmoid.
//!
//! Positions and directions receive no gradient (the surface is frozen).

use nn::{
    Activation, FrequencyEncoding, HashGrid, HashGridConfig, HashGridWorkspace, Mlp, MlpConfig,
    MlpInit, MlpWorkspace, Parameter, Real,
};
use rand::Rng;

use crate::config::{MaterialConfig, SdfEncodingKind};
use crate::error::{NeusError, Result};

/// r = ROUGHNESS_SCALE·σ + ROUGHNESS_MIN (METHOD.md §3.3).
pub const ROUGHNESS_SCALE: f32 = 0.9;
/// See [`ROUGHNESS_SCALE`].
pub const ROUGHNESS_MIN: f32 = 0.09;
/// Outputs of the BRDF network: albedo (3) and the roughness sigmoid (1).
const BRDF_OUTPUTS: usize = 4;
/// The hash grid covers [−GRID_BOUND, GRID_BOUND]³, the unit sphere's bounding cube.
const GRID_BOUND: f32 = 1.0;
/// Raw position channels in front of the hash features.
const RAW_DIMS: usize = 3;
/// ρ̂ is kept inside [KL_RATE_GUARD, 1 − KL_RATE_GUARD] so a saturated f32 latent cannot give log(0).
const KL_RATE_GUARD: f64 = 1e-6;

#[derive(Clone, Debug)]
enum PositionEncoding {
    Hash(HashGrid),
    Frequency(FrequencyEncoding),
}

/// The material networks' shapes and where their parameters are.
#[derive(Clone, Debug)]
pub struct MaterialField {
    position: PositionEncoding,
    direction: Option<FrequencyEncoding>,
    brdf: Mlp,
    decoder: Option<Mlp>,
    specular: Mlp,
    grid_param: Option<usize>,
    brdf_param: usize,
    decoder_param: Option<usize>,
    specular_param: usize,
}

/// The materials of a batch of points.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MaterialSamples {
    /// Diffuse albedo a.
    pub albedo: Vec<[f32; 3]>,
    /// Roughness r ∈ [0.09, 0.99].
    pub roughness: Vec<f32>,
    /// Grey specular albedo s.
    pub specular_albedo: Vec<f32>,
}

/// Buffers of one material pass, reused across steps.
#[derive(Debug, Default)]
pub struct MaterialWorkspace {
    points: Vec<f32>,
    grid_out: Vec<f32>,
    position: Vec<f32>,
    direction: Vec<f32>,
    specular_in: Vec<f32>,
    latent: Vec<f32>,
    brdf_out: Vec<f32>,
    specular_out: Vec<f32>,
    d_brdf_out: Vec<f32>,
    d_latent: Vec<f32>,
    d_specular_out: Vec<f32>,
    d_position: Vec<f32>,
    d_specular_in: Vec<f32>,
    d_grid: Vec<f32>,
    brdf_ws: MlpWorkspace<f32>,
    decoder_ws: MlpWorkspace<f32>,
    specular_ws: MlpWorkspace<f32>,
    grid_ws: HashGridWorkspace<f32>,
}

impl MaterialField {
    /// Builds the networks and appends their freshly initialised parameters to `params`: the MLPs learn at
    /// `mlp_lr`, the hash table at `grid_lr`. With `view_independent` the specular albedo sees x only.
    pub fn new(
        config: &MaterialConfig,
        view_independent: bool,
        mlp_lr: f32,
        grid_lr: f32,
        params: &mut Vec<Parameter>,
        rng: &mut impl Rng,
    ) -> Result<Self> {
        let nn_err = |e: nn::NnError| NeusError::Config(format!("stage3.material: {e}"));
        let (position, position_dim) = match config.encoding {
            SdfEncodingKind::Hash => {
                let growth = if config.hash_levels > 1 {
                    (f64::from(config.hash_finest_resolution)
                        / f64::from(config.hash_base_resolution))
                    .powf(1.0 / (config.hash_levels - 1) as f64)
                } else {
                    1.0
                };
                let grid = HashGrid::new(HashGridConfig {
                    levels: config.hash_levels,
                    features_per_level: config.hash_features,
                    log2_table_size: config.hash_log2_table,
                    base_resolution: config.hash_base_resolution,
                    growth_factor: growth,
                    bound: GRID_BOUND,
                })
                .map_err(nn_err)?;
                let dim = RAW_DIMS + grid.output_dim();
                (PositionEncoding::Hash(grid), dim)
            }
            SdfEncodingKind::Frequency => {
                let enc = FrequencyEncoding::new(3, config.frequency_levels).map_err(nn_err)?;
                let dim = enc.output_dim();
                (PositionEncoding::Frequency(enc), dim)
            }
        };
        let direction = if view_independent {
            None
        } else {
            Some(FrequencyEncoding::new(3, config.direction_levels).map_err(nn_err)?)
        };
        let hidden = Activation::LeakyRelu {
            slope: config.leaky_slope,
        };
        let mlp = |input: usize, width: usize, layers: usize, output: usize| {
            let mut layer_widths = vec![width; layers];
            layer_widths.push(output);
            Mlp::new(MlpConfig {
                input_dim: input,
                layer_widths,
                hidden_activation: hidden,
                output_activation: Activation::Sigmoid,
                skip_layer: None,
                weight_norm: false,
            })
            .map_err(nn_err)
        };
        let brdf_outputs = if config.latent_dim > 0 {
            config.latent_dim
        } else {
            BRDF_OUTPUTS
        };
        let brdf = mlp(
            position_dim,
            config.brdf_hidden_width,
            config.brdf_hidden_layers,
            brdf_outputs,
        )?;
        let decoder = (config.latent_dim > 0)
            .then(|| {
                mlp(
                    config.latent_dim,
                    config.decoder_hidden_width,
                    config.decoder_hidden_layers,
                    BRDF_OUTPUTS,
                )
            })
            .transpose()?;
        let specular = mlp(
            position_dim + direction.map_or(0, |d| d.output_dim()),
            config.specular_hidden_width,
            config.specular_hidden_layers,
            1,
        )?;
        let grid_param = match &position {
            PositionEncoding::Hash(grid) => {
                params.push(Parameter::sparse_rows(
                    "material.grid",
                    grid.init_table(rng),
                    grid.tensor_views(),
                    grid_lr,
                    config.hash_features,
                ));
                Some(params.len() - 1)
            }
            PositionEncoding::Frequency(_) => None,
        };
        let mut push = |name: &str, net: &Mlp| {
            let weights = net.init_params(MlpInit::Default, rng);
            params.push(Parameter::dense(name, weights, net.tensor_views(), mlp_lr));
            params.len() - 1
        };
        let brdf_param = push("material.brdf", &brdf);
        let decoder_param = decoder.as_ref().map(|d| push("material.decoder", d));
        let specular_param = push("material.specular", &specular);
        Ok(Self {
            position,
            direction,
            brdf,
            decoder,
            specular,
            grid_param,
            brdf_param,
            decoder_param,
            specular_param,
        })
    }

    /// Width of the BRDF latent (0 without the auto-encoder).
    pub fn latent_dim(&self) -> usize {
        self.decoder.as_ref().map_or(0, Mlp::input_dim)
    }

    /// Evaluates the materials at `points` with reflection directions `reflect_dirs` (ignored when s is
    /// view-independent) into `out`, keeping what [`Self::backward`] needs in `ws`.
    pub fn forward(
        &self,
        params: &[Parameter],
        points: &[[f32; 3]],
        reflect_dirs: &[[f32; 3]],
        out: &mut MaterialSamples,
        ws: &mut MaterialWorkspace,
    ) {
        let n = points.len();
        let position_dim = self.brdf.input_dim();
        ws.points.clear();
        ws.points.extend(points.iter().flatten());
        ws.position.resize(n * position_dim, 0.0);
        match &self.position {
            PositionEncoding::Hash(grid) => {
                let width = grid.output_dim();
                ws.grid_out.resize(n * width, 0.0);
                let table = &params[self.grid_param.expect("hash encoding has a table")].data;
                grid.forward(table, &ws.points, &mut ws.grid_out, &mut ws.grid_ws);
                for ((row, p), g) in ws
                    .position
                    .chunks_exact_mut(position_dim)
                    .zip(points)
                    .zip(ws.grid_out.chunks_exact(width))
                {
                    row[..RAW_DIMS].copy_from_slice(p);
                    row[RAW_DIMS..].copy_from_slice(g);
                }
            }
            PositionEncoding::Frequency(enc) => enc.forward(&ws.points, &mut ws.position),
        }
        if let Some(enc) = &self.direction {
            let e = enc.output_dim();
            let flat: &[f32] = reflect_dirs.as_flattened();
            ws.direction.resize(n * e, 0.0);
            enc.forward(flat, &mut ws.direction);
            let width = position_dim + e;
            ws.specular_in.resize(n * width, 0.0);
            for ((row, p), d) in ws
                .specular_in
                .chunks_exact_mut(width)
                .zip(ws.position.chunks_exact(position_dim))
                .zip(ws.direction.chunks_exact(e))
            {
                row[..position_dim].copy_from_slice(p);
                row[position_dim..].copy_from_slice(d);
            }
        }
        ws.brdf_out.resize(n * BRDF_OUTPUTS, 0.0);
        match &self.decoder {
            Some(decoder) => {
                ws.latent.resize(n * decoder.input_dim(), 0.0);
                self.brdf.forward(
                    &params[self.brdf_param].data,
                    &ws.position,
                    &mut ws.latent,
                    &mut ws.brdf_ws,
                );
                let decoder_param = self.decoder_param.expect("decoder has parameters");
                decoder.forward(
                    &params[decoder_param].data,
                    &ws.latent,
                    &mut ws.brdf_out,
                    &mut ws.decoder_ws,
                );
            }
            None => self.brdf.forward(
                &params[self.brdf_param].data,
                &ws.position,
                &mut ws.brdf_out,
                &mut ws.brdf_ws,
            ),
        }
        ws.specular_out.resize(n, 0.0);
        let specular_in = if self.direction.is_some() {
            &ws.specular_in
        } else {
            &ws.position
        };
        self.specular.forward(
            &params[self.specular_param].data,
            specular_in,
            &mut ws.specular_out,
            &mut ws.specular_ws,
        );
        out.albedo.clear();
        out.roughness.clear();
        for row in ws.brdf_out.chunks_exact(BRDF_OUTPUTS) {
            out.albedo.push([row[0], row[1], row[2]]);
            out.roughness.push(ROUGHNESS_SCALE * row[3] + ROUGHNESS_MIN);
        }
        out.specular_albedo.clone_from(&ws.specular_out);
    }

    /// The KL sparsity loss of the last forward's latent (0 without the auto-encoder, METHOD.md §3.6).
    pub fn kl_loss(&self, rho: f64, ws: &MaterialWorkspace) -> f64 {
        match self.latent_dim() {
            0 => 0.0,
            dim => kl_sparsity_loss(&ws.latent, dim, rho),
        }
    }

    /// Back-propagates ∂L/∂a, ∂L/∂r and ∂L/∂s of the last [`Self::forward`] (plus `kl_weight` × the KL sparsity
    /// loss with target `rho` when there is a latent), accumulating the parameter gradients.
    #[allow(clippy::too_many_arguments)]
    pub fn backward(
        &self,
        params: &mut [Parameter],
        d_albedo: &[[f32; 3]],
        d_roughness: &[f32],
        d_specular: &[f32],
        kl_weight: f64,
        rho: f64,
        ws: &mut MaterialWorkspace,
    ) {
        let n = d_roughness.len();
        let position_dim = self.brdf.input_dim();
        let hash = matches!(self.position, PositionEncoding::Hash(_));
        ws.d_brdf_out.clear();
        for (a, &r) in d_albedo.iter().zip(d_roughness) {
            ws.d_brdf_out
                .extend_from_slice(&[a[0], a[1], a[2], ROUGHNESS_SCALE * r]);
        }
        ws.d_position
            .resize(if hash { n * position_dim } else { 0 }, 0.0);
        let d_position = hash.then_some(ws.d_position.as_mut_slice());
        match &self.decoder {
            Some(decoder) => {
                let dim = decoder.input_dim();
                ws.d_latent.resize(n * dim, 0.0);
                {
                    let p = params[self.decoder_param.expect("decoder has parameters")].split();
                    decoder.backward(
                        p.data,
                        &ws.latent,
                        &ws.d_brdf_out,
                        p.grad,
                        Some(&mut ws.d_latent),
                        &mut ws.decoder_ws,
                    );
                }
                if kl_weight > 0.0 {
                    kl_sparsity_backward(&ws.latent, dim, rho, kl_weight, &mut ws.d_latent);
                }
                let p = params[self.brdf_param].split();
                self.brdf.backward(
                    p.data,
                    &ws.position,
                    &ws.d_latent,
                    p.grad,
                    d_position,
                    &mut ws.brdf_ws,
                );
            }
            None => {
                let p = params[self.brdf_param].split();
                self.brdf.backward(
                    p.data,
                    &ws.position,
                    &ws.d_brdf_out,
                    p.grad,
                    d_position,
                    &mut ws.brdf_ws,
                );
            }
        }
        ws.d_specular_out.clear();
        ws.d_specular_out.extend_from_slice(d_specular);
        let (specular_in, specular_width) = match &self.direction {
            Some(enc) => (&ws.specular_in, position_dim + enc.output_dim()),
            None => (&ws.position, position_dim),
        };
        ws.d_specular_in
            .resize(if hash { n * specular_width } else { 0 }, 0.0);
        {
            let p = params[self.specular_param].split();
            self.specular.backward(
                p.data,
                specular_in,
                &ws.d_specular_out,
                p.grad,
                hash.then_some(ws.d_specular_in.as_mut_slice()),
                &mut ws.specular_ws,
            );
        }
        if let PositionEncoding::Hash(grid) = &self.position {
            let width = grid.output_dim();
            ws.d_grid.clear();
            for (a, b) in ws
                .d_position
                .chunks_exact(position_dim)
                .zip(ws.d_specular_in.chunks_exact(specular_width))
            {
                ws.d_grid.extend(
                    a[RAW_DIMS..]
                        .iter()
                        .zip(&b[RAW_DIMS..RAW_DIMS + width])
                        .map(|(x, y)| x + y),
                );
            }
            let table = params[self.grid_param.expect("hash encoding has a table")].split();
            grid.backward(
                table.data,
                &ws.points,
                &ws.d_grid,
                table.grad,
                table.touched,
                None,
                &mut ws.grid_ws,
            );
        }
    }
}

/// ρ̂_d = batch mean of latent channel d, guarded away from 0 and 1.
fn mean_rates<T: Real>(latent: &[T], dim: usize) -> Vec<f64> {
    let n = (latent.len() / dim).max(1) as f64;
    let mut rates = vec![0.0; dim];
    for row in latent.chunks_exact(dim) {
        for (r, v) in rates.iter_mut().zip(row) {
            *r += v.to_f64();
        }
    }
    rates
        .iter()
        .map(|r| (r / n).clamp(KL_RATE_GUARD, 1.0 - KL_RATE_GUARD))
        .collect()
}

/// KL = mean_d [ρ log(ρ/ρ̂_d) + (1 − ρ) log((1 − ρ)/(1 − ρ̂_d))] with ρ̂ the batch mean of the sigmoid latent
/// (`latent`: points × `dim`, METHOD.md §3.6).
pub fn kl_sparsity_loss<T: Real>(latent: &[T], dim: usize, rho: f64) -> f64 {
    let rates = mean_rates(latent, dim);
    rates
        .iter()
        .map(|&q| rho * (rho / q).ln() + (1.0 - rho) * ((1.0 - rho) / (1.0 - q)).ln())
        .sum::<f64>()
        / dim as f64
}

/// Backward of [`kl_sparsity_loss`] times `scale`, added into `d_latent` (points × `dim`).
pub fn kl_sparsity_backward<T: Real>(
    latent: &[T],
    dim: usize,
    rho: f64,
    scale: f64,
    d_latent: &mut [T],
) {
    let n = (latent.len() / dim).max(1) as f64;
    let d_rates: Vec<T> = mean_rates(latent, dim)
        .iter()
        .map(|&q| T::from_f64(scale * (-rho / q + (1.0 - rho) / (1.0 - q)) / (dim as f64 * n)))
        .collect();
    for row in d_latent.chunks_exact_mut(dim) {
        for (d, g) in row.iter_mut().zip(&d_rates) {
            *d += *g;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::sg::testing::{assert_grad_close, central_diff};
    use rand::SeedableRng;

    #[test]
    fn kl_backward_matches_finite_differences() {
        let latent: Vec<f64> = (0..4 * 3)
            .map(|i| 0.05 + 0.07 * ((i * 5) % 11) as f64)
            .collect();
        let mut analytic = vec![0.0; latent.len()];
        kl_sparsity_backward(&latent, 3, 0.05, 0.7, &mut analytic);
        let numeric = central_diff(&latent, |z| 0.7 * kl_sparsity_loss(z, 3, 0.05));
        assert_grad_close(&analytic, &numeric, 1e-7, "kl");
        assert!(kl_sparsity_loss(&[0.05f64; 6], 3, 0.05).abs() < 1e-12);
    }

    fn field(preset: &str, view_independent: bool) -> (MaterialField, Vec<Parameter>) {
        let config = Config::preset(preset).unwrap();
        let mut material = config.stage3.material.clone();
        // Small networks keep the finite-difference test fast; the code paths are those of the preset.
        material.brdf_hidden_width = 16;
        material.specular_hidden_width = 16;
        material.decoder_hidden_width = material.decoder_hidden_width.min(16);
        let mut params = Vec::new();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
        let field = MaterialField::new(
            &material,
            view_independent,
            1e-3,
            1e-2,
            &mut params,
            &mut rng,
        )
        .unwrap();
        if let Some(g) = field.grid_param {
            for (i, v) in params[g].data.iter_mut().enumerate() {
                *v = ((i * 7919) % 1000) as f32 * 2e-4 - 0.1;
            }
        }
        (field, params)
    }

    #[test]
    fn outputs_are_in_range_and_backward_matches_finite_differences() {
        let points = [[0.1f32, -0.3, 0.5], [-0.6, 0.2, 0.1], [0.3, 0.3, -0.7]];
        let dirs = [[0.0f32, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, -0.8, 0.6]];
        let wa = [[0.7f32, -0.4, 0.2], [0.1, 0.5, -0.9], [0.3, 0.3, 0.3]];
        let wr = [0.5f32, -1.2, 0.8];
        let ws_ = [0.9f32, 0.4, -0.6];
        for (preset, view_independent) in [("fast", false), ("fast", true), ("paper", false)] {
            let (field, mut params) = field(preset, view_independent);
            let loss = |params: &[Parameter]| {
                let mut out = MaterialSamples::default();
                let mut ws = MaterialWorkspace::default();
                field.forward(params, &points, &dirs, &mut out, &mut ws);
                let mut l = 0.3 * field.kl_loss(0.05, &ws);
                for i in 0..3 {
                    l += (0..3)
                        .map(|c| f64::from(out.albedo[i][c] * wa[i][c]))
                        .sum::<f64>()
                        + f64::from(out.roughness[i] * wr[i])
                        + f64::from(out.specular_albedo[i] * ws_[i]);
                }
                l
            };
            let mut ws = MaterialWorkspace::default();
            let mut out = MaterialSamples::default();
            field.forward(&params, &points, &dirs, &mut out, &mut ws);
            assert!(
                out.roughness.iter().all(|r| (0.09..=0.99).contains(r)),
                "{preset}"
            );
            assert!(
                out.albedo
                    .iter()
                    .flatten()
                    .chain(&out.specular_albedo)
                    .all(|v| (0.0..1.0).contains(v))
            );
            field.backward(&mut params, &wa, &wr, &ws_, 0.3, 0.05, &mut ws);
            for p in 0..params.len() {
                let grad = params[p].grad.clone();
                let biggest = (0..grad.len())
                    .max_by(|&a, &b| grad[a].abs().total_cmp(&grad[b].abs()))
                    .unwrap();
                for idx in [biggest, grad.len() / 2, grad.len() - 1] {
                    let h = 1e-2f32;
                    let mut plus = params.clone();
                    plus[p].data[idx] += h;
                    let mut minus = params.clone();
                    minus[p].data[idx] -= h;
                    let numeric = (loss(&plus) - loss(&minus)) / (2.0 * f64::from(h));
                    let analytic = f64::from(grad[idx]);
                    assert!(
                        (numeric - analytic).abs() < 2e-2 * (1.0 + analytic.abs()),
                        "{preset} {}[{idx}]: analytic {analytic} numeric {numeric}",
                        params[p].name
                    );
                }
            }
        }
    }
}
