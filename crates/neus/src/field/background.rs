//! The background field of scenes trained without masks: NeRF++'s inverted-sphere model (METHOD.md §1.5) with a
//! hash grid in place of its 8 × 256 MLP, so that it costs a fraction of the SDF's work per ray.
//!
//! Samples: `samples` per ray beyond the NeuS far bound (t_mid + 1, where |x| ≥ 1), spaced uniformly in inverse
//! distance exactly as the reference's outside samples ([`crate::render::sphere::outside_samples`]). A point p
//! is encoded by its inversion q = p/|p|², which maps everything outside the unit sphere into the unit ball (the
//! 3-D counterpart of NeRF++'s (p/|p|, 1/|p|)): MLP input [q, hash(q), γ(d)] → (σ_raw, rgb_raw);
//! σ = softplus(σ_raw), colour = sigmoid(rgb_raw), α = 1 − exp(−σ·δ) over the sample's section. The last sample's
//! section reaches infinity (α = 1), so every ray ends on the background and its colour is never black by default.
//!
//! Composition with the object (the "womask" merge of METHOD.md §1.7): the inner samples all lie inside the unit
//! sphere and every outside sample beyond them, so compositing the concatenated list equals
//! C = C_in + T_in·C_bg with T_in = 1 − opacity_in; the trainer applies that formula and its gradient
//! (∂C/∂opacity_in = −C_bg, ∂C/∂C_bg = T_in), which keeps the object's tracer unchanged.

use nn::{
    Activation, FrequencyEncoding, HashGrid, HashGridWorkspace, Mlp, MlpConfig, MlpInit,
    MlpWorkspace, Parameter, Real,
};
use rand::Rng;

use crate::config::BackgroundConfig;
use crate::error::{NeusError, Result};
use crate::render::background::{background_alpha_backward, background_alpha_forward};
use crate::render::composite::{composite_backward, composite_forward};
use crate::render::math::sigmoid;
use crate::render::sphere::{near_far_unit_sphere, outside_samples};

/// Width of the raw MLP output: σ and RGB.
const RAW_WIDTH: usize = 4;
/// The reference's N_s, which sets the 1/N_s offset of the outside samples (METHOD.md §1.6 step 4).
const UNIFORM_SAMPLES: usize = 64;
/// δ of the last sample: its section reaches infinity, so its α is 1.
const LAST_SECTION: f32 = 1e10;

/// The background field's shape and where its parameters are.
#[derive(Clone, Debug)]
pub struct BackgroundField {
    grid: HashGrid,
    direction: FrequencyEncoding,
    mlp: Mlp,
    samples: usize,
    grid_param: usize,
    mlp_param: usize,
}

/// Buffers of one background pass, reused across steps.
#[derive(Debug, Default)]
pub struct BackgroundWorkspace {
    near: Vec<f32>,
    far: Vec<f32>,
    t: Vec<f32>,
    delta: Vec<f32>,
    inverted: Vec<f32>,
    grid_out: Vec<f32>,
    enc_d: Vec<f32>,
    mlp_in: Vec<f32>,
    raw: Vec<f32>,
    sigma_raw: Vec<f32>,
    alpha: Vec<f32>,
    colour: Vec<[f32; 3]>,
    trans: Vec<f32>,
    weights: Vec<f32>,
    opacity: Vec<f32>,
    d_alpha: Vec<f32>,
    d_sample_colour: Vec<[f32; 3]>,
    d_sigma_raw: Vec<f32>,
    d_raw: Vec<f32>,
    d_mlp_in: Vec<f32>,
    d_grid: Vec<f32>,
    mlp: MlpWorkspace<f32>,
    grid_ws: HashGridWorkspace<f32>,
}

impl BackgroundField {
    /// Builds the field and appends its freshly initialised parameters (`background.grid`, `background.mlp`).
    pub fn new(
        config: &BackgroundConfig,
        mlp_lr: f32,
        grid_lr: f32,
        params: &mut Vec<Parameter>,
        rng: &mut impl Rng,
    ) -> Result<Self> {
        let nn_err = |e: nn::NnError| NeusError::Config(format!("stage1.background: {e}"));
        if config.samples < 2 {
            return Err(NeusError::Config(format!(
                "stage1.background.samples must be at least 2, got {}",
                config.samples
            )));
        }
        let grid = config.hash.build().map_err(nn_err)?;
        let direction = FrequencyEncoding::new(3, config.direction_levels).map_err(nn_err)?;
        let mut widths = vec![config.hidden_width; config.hidden_layers];
        widths.push(RAW_WIDTH);
        let mlp = Mlp::new(MlpConfig {
            input_dim: 3 + grid.output_dim() + direction.output_dim(),
            layer_widths: widths,
            hidden_activation: Activation::Relu,
            output_activation: Activation::None,
            skip_layer: None,
            weight_norm: false,
        })
        .map_err(nn_err)?;
        params.push(Parameter::sparse_rows(
            "background.grid",
            grid.init_table(rng),
            grid.tensor_views(),
            grid_lr,
            config.hash.features,
        ));
        let grid_param = params.len() - 1;
        params.push(Parameter::dense(
            "background.mlp",
            mlp.init_params(MlpInit::Default, rng),
            mlp.tensor_views(),
            mlp_lr,
        ));
        Ok(Self {
            grid,
            direction,
            mlp,
            samples: config.samples,
            grid_param,
            mlp_param: params.len() - 1,
        })
    }

    /// Samples per ray.
    pub fn samples(&self) -> usize {
        self.samples
    }

    /// The background colour of each ray (`out`, one per ray), keeping what backward needs in `ws`. `jitter`
    /// gives `samples` values in [0, 1) per ray (training) or is `None` (rendering).
    pub fn forward(
        &self,
        params: &[Parameter],
        origins: &[[f32; 3]],
        dirs: &[[f32; 3]],
        jitter: Option<&[f32]>,
        out: &mut [[f32; 3]],
        ws: &mut BackgroundWorkspace,
    ) {
        let (rays, n) = (origins.len(), self.samples);
        let total = rays * n;
        ws.near.resize(rays, 0.0);
        ws.far.resize(rays, 0.0);
        near_far_unit_sphere(origins, dirs, &mut ws.near, &mut ws.far);
        ws.t.resize(total, 0.0);
        outside_samples(n, UNIFORM_SAMPLES, &ws.far, jitter, &mut ws.t);
        ws.delta.resize(total, 0.0);
        ws.inverted.resize(total * 3, 0.0);
        for ray in 0..rays {
            let (o, d) = (origins[ray], dirs[ray]);
            for k in 0..n {
                let i = ray * n + k;
                let t = ws.t[i];
                ws.delta[i] = if k + 1 < n {
                    ws.t[i + 1] - t
                } else {
                    LAST_SECTION
                };
                let p = [0, 1, 2].map(|c| o[c] + t * d[c]);
                let r2 = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).max(1.0);
                for (q, pc) in ws.inverted[3 * i..3 * i + 3].iter_mut().zip(p) {
                    *q = pc / r2;
                }
            }
        }
        let width = self.grid.output_dim();
        ws.grid_out.resize(total * width, 0.0);
        self.grid.forward(
            &params[self.grid_param].data,
            &ws.inverted,
            &mut ws.grid_out,
            &mut ws.grid_ws,
        );
        let e = self.direction.output_dim();
        ws.enc_d.resize(rays * e, 0.0);
        self.direction.forward(dirs.as_flattened(), &mut ws.enc_d);
        let input_dim = self.mlp.input_dim();
        ws.mlp_in.resize(total * input_dim, 0.0);
        for (i, row) in ws.mlp_in.chunks_exact_mut(input_dim).enumerate() {
            let ray = i / n;
            row[..3].copy_from_slice(&ws.inverted[3 * i..3 * i + 3]);
            row[3..3 + width].copy_from_slice(&ws.grid_out[i * width..(i + 1) * width]);
            row[3 + width..].copy_from_slice(&ws.enc_d[ray * e..(ray + 1) * e]);
        }
        ws.raw.resize(total * RAW_WIDTH, 0.0);
        self.mlp.forward(
            &params[self.mlp_param].data,
            &ws.mlp_in,
            &mut ws.raw,
            &mut ws.mlp,
        );
        ws.sigma_raw.resize(total, 0.0);
        ws.alpha.resize(total, 0.0);
        ws.colour.resize(total, [0.0; 3]);
        ws.trans.resize(total, 0.0);
        ws.weights.resize(total, 0.0);
        ws.opacity.resize(rays, 0.0);
        decode_samples(
            n,
            &ws.raw,
            &ws.delta,
            &mut ws.sigma_raw,
            &mut ws.alpha,
            &mut ws.colour,
        );
        composite_forward(
            n,
            &ws.alpha,
            &ws.colour,
            &mut ws.trans,
            &mut ws.weights,
            out,
            &mut ws.opacity,
        );
    }

    /// Back-propagates dL/d(background colour) per ray through the last [`Self::forward`], accumulating the
    /// field's parameter gradients.
    pub fn backward(
        &self,
        params: &mut [Parameter],
        d_colour: &[[f32; 3]],
        ws: &mut BackgroundWorkspace,
    ) {
        let n = self.samples;
        let total = d_colour.len() * n;
        ws.d_alpha.clear();
        ws.d_alpha.resize(total, 0.0);
        ws.d_sample_colour.clear();
        ws.d_sample_colour.resize(total, [0.0; 3]);
        let zero_opacity = vec![0.0; d_colour.len()];
        composite_backward(
            n,
            &ws.alpha,
            &ws.colour,
            &ws.trans,
            d_colour,
            &zero_opacity,
            &mut ws.d_alpha,
            &mut ws.d_sample_colour,
        );
        ws.d_sigma_raw.clear();
        ws.d_sigma_raw.resize(total, 0.0);
        ws.d_raw.resize(total * RAW_WIDTH, 0.0);
        decode_samples_backward(
            n,
            &ws.sigma_raw,
            &ws.delta,
            &ws.colour,
            &ws.d_alpha,
            &ws.d_sample_colour,
            &mut ws.d_sigma_raw,
            &mut ws.d_raw,
        );
        let input_dim = self.mlp.input_dim();
        ws.d_mlp_in.resize(total * input_dim, 0.0);
        {
            let mlp = params[self.mlp_param].split();
            self.mlp.backward(
                mlp.data,
                &ws.mlp_in,
                &ws.d_raw,
                mlp.grad,
                Some(&mut ws.d_mlp_in),
                &mut ws.mlp,
            );
        }
        let width = self.grid.output_dim();
        ws.d_grid.resize(total * width, 0.0);
        for (d, row) in ws
            .d_grid
            .chunks_exact_mut(width)
            .zip(ws.d_mlp_in.chunks_exact(input_dim))
        {
            d.copy_from_slice(&row[3..3 + width]);
        }
        let table = params[self.grid_param].split();
        self.grid.backward(
            table.data,
            &ws.inverted,
            &ws.d_grid,
            table.grad,
            table.touched,
            None,
            &mut ws.grid_ws,
        );
    }
}

/// Raw MLP outputs (σ_raw, rgb_raw per sample) to alpha and colour: α = 1 − exp(−softplus(σ_raw)·δ), colour =
/// sigmoid(rgb_raw). Keeps σ_raw for backward.
fn decode_samples<R: Real>(
    n: usize,
    raw: &[R],
    delta: &[R],
    sigma_raw: &mut [R],
    alpha: &mut [R],
    colour: &mut [[R; 3]],
) {
    debug_assert!(n > 0);
    for (i, row) in raw.chunks_exact(RAW_WIDTH).enumerate() {
        sigma_raw[i] = row[0];
        colour[i] = [sigmoid(row[1]), sigmoid(row[2]), sigmoid(row[3])];
    }
    background_alpha_forward(sigma_raw, delta, alpha);
}

/// Backward of [`decode_samples`]: dL/dα and dL/dcolour per sample to dL/d(raw outputs) (written, not added).
#[allow(clippy::too_many_arguments)]
fn decode_samples_backward<R: Real>(
    n: usize,
    sigma_raw: &[R],
    delta: &[R],
    colour: &[[R; 3]],
    d_alpha: &[R],
    d_colour: &[[R; 3]],
    d_sigma_raw: &mut [R],
    d_raw: &mut [R],
) {
    debug_assert!(n > 0);
    background_alpha_backward(sigma_raw, delta, d_alpha, d_sigma_raw);
    for (i, row) in d_raw.chunks_exact_mut(RAW_WIDTH).enumerate() {
        row[0] = d_sigma_raw[i];
        for c in 0..3 {
            let s = colour[i][c];
            row[1 + c] = d_colour[i][c] * s * (R::ONE - s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::math::testing::{Uniform, assert_close, central_difference};

    const N: usize = 6;

    /// L = g·C_bg of one ray as a function of the raw outputs.
    fn loss(raw: &[f64], delta: &[f64], g: [f64; 3]) -> f64 {
        let (mut s, mut a, mut c) = (vec![0.0; N], vec![0.0; N], vec![[0.0; 3]; N]);
        decode_samples(N, raw, delta, &mut s, &mut a, &mut c);
        let (mut t, mut w, mut out, mut op) = (vec![0.0; N], vec![0.0; N], [[0.0; 3]], [0.0]);
        composite_forward(N, &a, &c, &mut t, &mut w, &mut out, &mut op);
        (0..3).map(|i| g[i] * out[0][i]).sum()
    }

    #[test]
    fn decoding_and_compositing_backward_match_finite_differences() {
        let mut u = Uniform::new(5);
        let raw: Vec<f64> = (0..N * RAW_WIDTH).map(|_| u.next(-2.0, 2.0)).collect();
        let mut delta: Vec<f64> = (0..N).map(|_| u.next(0.05, 3.0)).collect();
        delta[N - 1] = f64::from(LAST_SECTION);
        let g = [0.4, -0.9, 0.6];
        let (mut s, mut a, mut c) = (vec![0.0; N], vec![0.0; N], vec![[0.0; 3]; N]);
        decode_samples(N, &raw, &delta, &mut s, &mut a, &mut c);
        assert!((a[N - 1] - 1.0).abs() < 1e-12, "the last section is opaque");
        let (mut t, mut w, mut out, mut op) = (vec![0.0; N], vec![0.0; N], [[0.0; 3]], [0.0]);
        composite_forward(N, &a, &c, &mut t, &mut w, &mut out, &mut op);
        assert!(
            (op[0] - 1.0).abs() < 1e-6,
            "every ray ends on the background"
        );
        let (mut da, mut dc) = (vec![0.0; N], vec![[0.0; 3]; N]);
        composite_backward(N, &a, &c, &t, &[g], &[0.0], &mut da, &mut dc);
        let (mut ds, mut d_raw) = (vec![0.0; N], vec![0.0; N * RAW_WIDTH]);
        decode_samples_backward(N, &s, &delta, &c, &da, &dc, &mut ds, &mut d_raw);
        for i in 0..raw.len() {
            let numeric = central_difference(
                |x| {
                    let mut r = raw.clone();
                    r[i] = x;
                    loss(&r, &delta, g)
                },
                raw[i],
                1e-6,
            );
            assert_close(d_raw[i], numeric, 1e-6, &format!("d(raw[{i}])"));
        }
    }
}
