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
/// Index of the roughness sigmoid among the BRDF outputs (after the albedo's three).
const ROUGHNESS_OUTPUT: usize = 3;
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

/// Buffers of one material pass, reused across steps; generic over the scalar so the gradient test runs in f64.
#[derive(Debug, Default)]
pub struct MaterialWorkspace<T = f32> {
    points: Vec<T>,
    grid_out: Vec<T>,
    position: Vec<T>,
    direction: Vec<T>,
    specular_in: Vec<T>,
    latent: Vec<T>,
    brdf_out: Vec<T>,
    specular_out: Vec<T>,
    /// Decoded albedo (points × 3) and roughness of the last forward; s is `specular_out`.
    albedo: Vec<T>,
    roughness: Vec<T>,
    d_brdf_out: Vec<T>,
    d_latent: Vec<T>,
    d_position: Vec<T>,
    d_specular_in: Vec<T>,
    d_grid: Vec<T>,
    brdf_ws: MlpWorkspace<T>,
    decoder_ws: MlpWorkspace<T>,
    specular_ws: MlpWorkspace<T>,
    grid_ws: HashGridWorkspace<T>,
}

/// One parameter's values, gradient and touched-row flags in scalar type T (an [`nn::param::ParamSplit`] for f32).
struct TensorRefs<'a, T> {
    data: &'a [T],
    grad: &'a mut [T],
    touched: Option<&'a mut [u8]>,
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
                let grid = HashGrid::new(HashGridConfig::from_resolutions(
                    config.hash_levels,
                    config.hash_features,
                    config.hash_log2_table,
                    config.hash_base_resolution,
                    config.hash_finest_resolution,
                    GRID_BOUND,
                ))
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
        if let Some(r) = config.initial_roughness {
            let (net, param) = match (&decoder, decoder_param) {
                (Some(d), Some(p)) => (d, p),
                _ => (&brdf, brdf_param),
            };
            let sigmoid = (r - ROUGHNESS_MIN) / ROUGHNESS_SCALE;
            params[param].data[net.output_bias_offset() + ROUGHNESS_OUTPUT] = logit(sigmoid);
        }
        if let Some(s) = config.initial_specular_albedo {
            params[specular_param].data[specular.output_bias_offset()] = logit(s);
        }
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
        let data: Vec<&[f32]> = params.iter().map(|p| p.data.as_slice()).collect();
        self.forward_generic(
            &data,
            points.as_flattened(),
            reflect_dirs.as_flattened(),
            ws,
        );
        out.albedo.clear();
        out.albedo
            .extend(ws.albedo.chunks_exact(3).map(|a| [a[0], a[1], a[2]]));
        out.roughness.clone_from(&ws.roughness);
        out.specular_albedo.clone_from(&ws.specular_out);
    }

    /// [`Self::forward`] on flat `n × 3` positions and directions, with the parameter values `data` (indexed as
    /// the parameter list); the decoded materials stay in `ws`.
    fn forward_generic<T: Real>(
        &self,
        data: &[&[T]],
        points: &[T],
        reflect_dirs: &[T],
        ws: &mut MaterialWorkspace<T>,
    ) {
        let n = points.len() / 3;
        let position_dim = self.brdf.input_dim();
        ws.points.clear();
        ws.points.extend_from_slice(points);
        ws.position.resize(n * position_dim, T::ZERO);
        match &self.position {
            PositionEncoding::Hash(grid) => {
                let width = grid.output_dim();
                ws.grid_out.resize(n * width, T::ZERO);
                let table = data[self.grid_param.expect("hash encoding has a table")];
                grid.forward(table, &ws.points, &mut ws.grid_out, &mut ws.grid_ws);
                for ((row, p), g) in ws
                    .position
                    .chunks_exact_mut(position_dim)
                    .zip(points.chunks_exact(3))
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
            ws.direction.resize(n * e, T::ZERO);
            enc.forward(reflect_dirs, &mut ws.direction);
            let width = position_dim + e;
            ws.specular_in.resize(n * width, T::ZERO);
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
        ws.brdf_out.resize(n * BRDF_OUTPUTS, T::ZERO);
        match &self.decoder {
            Some(decoder) => {
                ws.latent.resize(n * decoder.input_dim(), T::ZERO);
                self.brdf.forward(
                    data[self.brdf_param],
                    &ws.position,
                    &mut ws.latent,
                    &mut ws.brdf_ws,
                );
                let decoder_param = self.decoder_param.expect("decoder has parameters");
                decoder.forward(
                    data[decoder_param],
                    &ws.latent,
                    &mut ws.brdf_out,
                    &mut ws.decoder_ws,
                );
            }
            None => self.brdf.forward(
                data[self.brdf_param],
                &ws.position,
                &mut ws.brdf_out,
                &mut ws.brdf_ws,
            ),
        }
        ws.specular_out.resize(n, T::ZERO);
        let specular_in = if self.direction.is_some() {
            &ws.specular_in
        } else {
            &ws.position
        };
        self.specular.forward(
            data[self.specular_param],
            specular_in,
            &mut ws.specular_out,
            &mut ws.specular_ws,
        );
        ws.albedo.clear();
        ws.roughness.clear();
        let (scale, min) = (
            T::from_f64(f64::from(ROUGHNESS_SCALE)),
            T::from_f64(f64::from(ROUGHNESS_MIN)),
        );
        for row in ws.brdf_out.chunks_exact(BRDF_OUTPUTS) {
            ws.albedo.extend_from_slice(&row[..3]);
            ws.roughness.push(scale * row[ROUGHNESS_OUTPUT] + min);
        }
    }

    /// The KL sparsity loss of the last forward's latent (0 without the auto-encoder, METHOD.md §3.6).
    pub fn kl_loss<T: Real>(&self, rho: f64, ws: &MaterialWorkspace<T>) -> f64 {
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
        let mut tensors: Vec<TensorRefs<'_, f32>> = params
            .iter_mut()
            .map(|p| {
                let split = p.split();
                TensorRefs {
                    data: split.data,
                    grad: split.grad,
                    touched: split.touched,
                }
            })
            .collect();
        self.backward_generic(
            &mut tensors,
            d_albedo.as_flattened(),
            d_roughness,
            d_specular,
            kl_weight,
            rho,
            ws,
        );
    }

    /// [`Self::backward`] with flat `n × 3` albedo gradients, on parameter tensors of scalar type T.
    #[allow(clippy::too_many_arguments)]
    fn backward_generic<T: Real>(
        &self,
        tensors: &mut [TensorRefs<'_, T>],
        d_albedo: &[T],
        d_roughness: &[T],
        d_specular: &[T],
        kl_weight: f64,
        rho: f64,
        ws: &mut MaterialWorkspace<T>,
    ) {
        let n = d_roughness.len();
        let position_dim = self.brdf.input_dim();
        let hash = matches!(self.position, PositionEncoding::Hash(_));
        let scale = T::from_f64(f64::from(ROUGHNESS_SCALE));
        ws.d_brdf_out.clear();
        for (a, &r) in d_albedo.chunks_exact(3).zip(d_roughness) {
            ws.d_brdf_out
                .extend_from_slice(&[a[0], a[1], a[2], scale * r]);
        }
        ws.d_position
            .resize(if hash { n * position_dim } else { 0 }, T::ZERO);
        let d_position = hash.then_some(ws.d_position.as_mut_slice());
        match &self.decoder {
            Some(decoder) => {
                let dim = decoder.input_dim();
                ws.d_latent.resize(n * dim, T::ZERO);
                let t = &mut tensors[self.decoder_param.expect("decoder has parameters")];
                decoder.backward(
                    t.data,
                    &ws.latent,
                    &ws.d_brdf_out,
                    t.grad,
                    Some(&mut ws.d_latent),
                    &mut ws.decoder_ws,
                );
                if kl_weight > 0.0 {
                    kl_sparsity_backward(&ws.latent, dim, rho, kl_weight, &mut ws.d_latent);
                }
                let t = &mut tensors[self.brdf_param];
                self.brdf.backward(
                    t.data,
                    &ws.position,
                    &ws.d_latent,
                    t.grad,
                    d_position,
                    &mut ws.brdf_ws,
                );
            }
            None => {
                let t = &mut tensors[self.brdf_param];
                self.brdf.backward(
                    t.data,
                    &ws.position,
                    &ws.d_brdf_out,
                    t.grad,
                    d_position,
                    &mut ws.brdf_ws,
                );
            }
        }
        let (specular_in, specular_width) = match &self.direction {
            Some(enc) => (&ws.specular_in, position_dim + enc.output_dim()),
            None => (&ws.position, position_dim),
        };
        ws.d_specular_in
            .resize(if hash { n * specular_width } else { 0 }, T::ZERO);
        {
            let t = &mut tensors[self.specular_param];
            self.specular.backward(
                t.data,
                specular_in,
                d_specular,
                t.grad,
                hash.then_some(ws.d_specular_in.as_mut_slice()),
                &mut ws.specular_ws,
            );
        }
        if let PositionEncoding::Hash(grid) = &self.position {
            let width = grid.output_dim();
            ws.d_grid.clear();
            // The grid features feed both networks: their input gradients add.
            for (a, b) in ws
                .d_position
                .chunks_exact(position_dim)
                .zip(ws.d_specular_in.chunks_exact(specular_width))
            {
                ws.d_grid.extend(
                    a[RAW_DIMS..]
                        .iter()
                        .zip(&b[RAW_DIMS..RAW_DIMS + width])
                        .map(|(x, y)| *x + *y),
                );
            }
            let t = &mut tensors[self.grid_param.expect("hash encoding has a table")];
            grid.backward(
                t.data,
                &ws.points,
                &ws.d_grid,
                t.grad,
                t.touched.as_deref_mut(),
                None,
                &mut ws.grid_ws,
            );
        }
    }
}

/// The sigmoid's inverse: the pre-activation at which σ = `p`.
fn logit(p: f32) -> f32 {
    (p / (1.0 - p)).ln()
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
        material.brdf_hidden_width = 8;
        material.specular_hidden_width = 8;
        material.decoder_hidden_width = material.decoder_hidden_width.min(8);
        material.latent_dim = material.latent_dim.min(6);
        material.hash_log2_table = material.hash_log2_table.min(10);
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

    /// Σ w·output over the decoded materials plus 0.3·KL, in f64.
    fn weighted_loss(field: &MaterialField, data: &[&[f64]], points: &[f64], dirs: &[f64]) -> f64 {
        let mut ws = MaterialWorkspace::<f64>::default();
        field.forward_generic(data, points, dirs, &mut ws);
        let (wa, wr, wsp) = weights(points.len() / 3);
        0.3 * field.kl_loss(0.05, &ws)
            + ws.albedo.iter().zip(&wa).map(|(a, w)| a * w).sum::<f64>()
            + ws.roughness
                .iter()
                .zip(&wr)
                .map(|(a, w)| a * w)
                .sum::<f64>()
            + ws.specular_out
                .iter()
                .zip(&wsp)
                .map(|(a, w)| a * w)
                .sum::<f64>()
    }

    fn weights(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        (
            (0..3 * n).map(|i| 0.7 - 0.3 * (i % 5) as f64).collect(),
            (0..n).map(|i| 0.5 - 0.8 * (i % 3) as f64).collect(),
            (0..n).map(|i| 0.9 - 0.6 * (i % 4) as f64).collect(),
        )
    }

    #[test]
    fn backward_matches_finite_differences_in_f64() {
        let points = [0.1, -0.3, 0.5, -0.6, 0.2, 0.1, 0.3, 0.3, -0.7];
        let dirs = [0.0, 0.0, 1.0, 0.6, 0.0, 0.8, 0.0, -0.8, 0.6];
        for (preset, view_independent) in [("fast", false), ("fast", true), ("paper", false)] {
            let (field, params) = field(preset, view_independent);
            let data64: Vec<Vec<f64>> = params
                .iter()
                .map(|p| p.data.iter().map(|&v| f64::from(v)).collect())
                .collect();
            let mut grads: Vec<Vec<f64>> = data64.iter().map(|d| vec![0.0; d.len()]).collect();
            let data: Vec<&[f64]> = data64.iter().map(Vec::as_slice).collect();
            let mut ws = MaterialWorkspace::<f64>::default();
            field.forward_generic(&data, &points, &dirs, &mut ws);
            assert!(
                ws.roughness.iter().all(|r| (0.09..=0.99).contains(r)),
                "{preset}"
            );
            let (wa, wr, wsp) = weights(3);
            {
                let mut tensors: Vec<TensorRefs<'_, f64>> = data64
                    .iter()
                    .zip(grads.iter_mut())
                    .map(|(d, g)| TensorRefs {
                        data: d,
                        grad: g,
                        touched: None,
                    })
                    .collect();
                field.backward_generic(&mut tensors, &wa, &wr, &wsp, 0.3, 0.05, &mut ws);
            }
            for (p, grad) in grads.iter().enumerate() {
                // Check the largest few entries and some others: all of a hash table would be slow.
                let mut order: Vec<usize> = (0..grad.len()).collect();
                order.sort_by(|&a, &b| grad[b].abs().total_cmp(&grad[a].abs()));
                let picked: Vec<usize> = order[..4.min(order.len())]
                    .iter()
                    .copied()
                    .chain([grad.len() / 3, grad.len() - 1])
                    .collect();
                for &idx in &picked {
                    let h = 1e-6 * data64[p][idx].abs().max(1.0);
                    let eval = |delta: f64| {
                        let mut moved = data64.clone();
                        moved[p][idx] += delta;
                        let refs: Vec<&[f64]> = moved.iter().map(Vec::as_slice).collect();
                        weighted_loss(&field, &refs, &points, &dirs)
                    };
                    let numeric = (eval(h) - eval(-h)) / (2.0 * h);
                    assert_grad_close(
                        &[grad[idx]],
                        &[numeric],
                        1e-6,
                        &format!("{preset} {}[{idx}]", params[p].name),
                    );
                }
            }
        }
    }

    #[test]
    fn f32_forward_matches_the_generic_pass_and_stays_in_range() {
        let (field, params) = field("fast", false);
        let points = [[0.1f32, -0.3, 0.5], [-0.6, 0.2, 0.1]];
        let dirs = [[0.0f32, 0.0, 1.0], [0.6, 0.0, 0.8]];
        let mut out = MaterialSamples::default();
        let mut ws = MaterialWorkspace::default();
        field.forward(&params, &points, &dirs, &mut out, &mut ws);
        assert!(out.roughness.iter().all(|r| (0.09..=0.99).contains(r)));
        assert!(
            out.albedo
                .iter()
                .flatten()
                .chain(&out.specular_albedo)
                .all(|v| (0.0..1.0).contains(v))
        );
        for (i, r) in out.roughness.iter().enumerate() {
            assert!((r - (0.9 * ws.brdf_out[4 * i + 3] + 0.09)).abs() < 1e-7);
            assert_eq!(
                out.albedo[i],
                [
                    ws.brdf_out[4 * i],
                    ws.brdf_out[4 * i + 1],
                    ws.brdf_out[4 * i + 2]
                ]
            );
        }
    }

    #[test]
    fn initial_roughness_and_specular_albedo_set_where_the_outputs_start() {
        let points: Vec<[f32; 3]> = (0..200)
            .map(|i| {
                let t = i as f32 * 0.37;
                [0.8 * t.sin(), 0.8 * (1.3 * t).cos(), 0.6 * (0.7 * t).sin()]
            })
            .collect();
        let dirs = vec![[0.0f32, 0.0, 1.0]; points.len()];
        let median = |v: &[f32]| {
            let mut v = v.to_vec();
            v.sort_by(f32::total_cmp);
            v[v.len() / 2]
        };
        for preset in ["fast", "paper"] {
            let mut material = Config::preset(preset).unwrap().stage3.material;
            let start = |material: &MaterialConfig| {
                let mut params = Vec::new();
                let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
                let field =
                    MaterialField::new(material, false, 1e-3, 1e-2, &mut params, &mut rng).unwrap();
                let (mut out, mut ws) = (MaterialSamples::default(), MaterialWorkspace::default());
                field.forward(&params, &points, &dirs, &mut out, &mut ws);
                (median(&out.roughness), median(&out.specular_albedo))
            };
            material.initial_roughness = None;
            material.initial_specular_albedo = None;
            let (r_drawn, s_drawn) = start(&material);
            material.initial_roughness = Some(0.3);
            material.initial_specular_albedo = Some(0.1);
            let (r, s) = start(&material);
            assert!((r - 0.3).abs() < 0.1, "{preset}: roughness starts at {r}");
            assert!(
                (s - 0.1).abs() < 0.05,
                "{preset}: specular albedo starts at {s}"
            );
            assert!(
                r_drawn > 0.4 && s_drawn > 0.3,
                "{preset}: drawn {r_drawn}, {s_drawn}"
            );
        }
    }
}
