//! The colour heads of stage 1 (METHOD.md §1.3–1.4), evaluated on the samples that matter.
//!
//! * volume colour c_vol: [x, γ(d), g, z] → hidden ReLU layers → 3, sigmoid (the NeuS/IDR colour net), with
//!   γ(ω_r) in place of γ(d) (`volume_direction = "reflection"`) or beside it (`"both"`: [x, γ(d), γ(ω_r), g, z]);
//! * diffuse c_d: [x, γ(g), z] → hidden ReLU layers → 3, sigmoid (linear-space diffuse colour);
//! * specular c_s: [g, x, γ(ω_r), z] → hidden ReLU layers → 1, sigmoid, replicated to grey.
//!
//! g is the raw (unnormalised) SDF gradient, z the SDF feature vector, d the ray direction and ω_r the reflection
//! of −d about n̂ = g/|g|. Gradients flow back to g (so to the SDF through the finite-difference stencil) and to z.
//!
//! Optionally (`hash_levels` > 0) the heads have a hash grid of their own, and its features of x extend z in every
//! head's input: z ← [z, grid(x)]. Texture then need not pass through the SDF network, whose features are shaped
//! by the eikonal term and the finite-difference normals as well; the grid is evaluated once per sample (the SDF's
//! is evaluated on four stencil points), so it adds little to a step.

use nn::{
    Activation, FrequencyEncoding, HashGrid, HashGridWorkspace, Mlp, MlpConfig, MlpInit,
    MlpWorkspace, Parameter, RowLayout,
};
use rand::Rng;

use super::reflect::{reflect_backward, reflect_forward};
use crate::config::{ColourConfig, VolumeDirection};
use crate::error::{NeusError, Result};

/// The three heads' shapes and where their parameters are.
#[derive(Clone, Debug)]
pub struct ColourHeads {
    encoding: FrequencyEncoding,
    volume: Mlp,
    diffuse: Mlp,
    specular: Mlp,
    /// Width of the SDF's feature vector z.
    sdf_feature_dim: usize,
    /// Width of the heads' feature input: z, then the colour grid's features.
    feature_dim: usize,
    volume_direction: VolumeDirection,
    params: [usize; 3],
    grid: Option<ColourGrid>,
}

/// The heads' own hash grid of x and where its table is.
#[derive(Clone, Debug)]
struct ColourGrid {
    grid: HashGrid,
    param: usize,
}

/// Outputs for a batch of points (row-major).
#[derive(Debug, Default)]
pub struct HeadOutputs {
    /// Volume colour, `n × 3`.
    pub volume: Vec<f32>,
    /// Diffuse colour (linear), `n × 3`.
    pub diffuse: Vec<f32>,
    /// Specular intensity (grey), `n`.
    pub specular: Vec<f32>,
}

/// Buffers of one head pass, reused across steps.
#[derive(Debug, Default)]
pub struct HeadWorkspace {
    enc_d: Vec<f32>,
    enc_g: Vec<f32>,
    enc_r: Vec<f32>,
    omega: Vec<f32>,
    vol_in: Vec<f32>,
    diff_in: Vec<f32>,
    spec_in: Vec<f32>,
    d_in: Vec<f32>,
    d_enc: Vec<f32>,
    /// ∂L/∂γ(ω_r), summed over the heads that see it.
    d_enc_r: Vec<f32>,
    d_dir: Vec<f32>,
    /// [z, grid(x)] rows (with a colour grid).
    z_ext: Vec<f32>,
    /// ∂L/∂[z, grid(x)] (with a colour grid).
    d_z_ext: Vec<f32>,
    grid_ws: HashGridWorkspace<f32>,
    x: Vec<f32>,
    vol_ws: MlpWorkspace<f32>,
    diff_ws: MlpWorkspace<f32>,
    spec_ws: MlpWorkspace<f32>,
    surface: bool,
}

impl ColourHeads {
    /// Builds the heads for SDF features of width `sdf_feature_dim` and appends their parameters to `params` (the
    /// colour grid's table, if any, last, at rate `grid_lr`).
    pub fn new(
        config: &ColourConfig,
        sdf_feature_dim: usize,
        weight_norm_volume: bool,
        lr: f32,
        grid_lr: f32,
        params: &mut Vec<Parameter>,
        rng: &mut impl Rng,
    ) -> Result<Self> {
        let nn_err = |e: nn::NnError| NeusError::Config(format!("stage1.colour: {e}"));
        let encoding = FrequencyEncoding::new(3, config.direction_levels).map_err(nn_err)?;
        let grid = (config.hash.levels > 0)
            .then(|| config.hash.build())
            .transpose()
            .map_err(nn_err)?;
        let feature_dim = sdf_feature_dim + grid.as_ref().map_or(0, HashGrid::output_dim);
        let e = encoding.output_dim();
        let make = |input: usize, output: usize, weight_norm: bool| {
            let mut widths = vec![config.hidden_width; config.hidden_layers];
            widths.push(output);
            Mlp::new(MlpConfig {
                input_dim: input,
                layer_widths: widths,
                hidden_activation: Activation::Relu,
                output_activation: Activation::Sigmoid,
                skip_layer: None,
                weight_norm,
            })
            .map_err(nn_err)
        };
        let volume = make(
            3 + config.volume_direction.encodings() * e + 3 + feature_dim,
            3,
            weight_norm_volume,
        )?;
        let diffuse = make(3 + e + feature_dim, 3, false)?;
        let specular = make(3 + 3 + e + feature_dim, 1, false)?;
        let mut indices = [0; 3];
        for (slot, (name, mlp)) in [
            ("colour.volume", &volume),
            ("colour.diffuse", &diffuse),
            ("colour.specular", &specular),
        ]
        .into_iter()
        .enumerate()
        {
            let weights = mlp.init_params(MlpInit::Default, rng);
            params.push(Parameter::dense(name, weights, mlp.tensor_views(), lr));
            indices[slot] = params.len() - 1;
        }
        let grid = grid.map(|grid| {
            params.push(Parameter::sparse_rows(
                "colour.grid",
                grid.init_table(rng),
                grid.tensor_views(),
                grid_lr,
                config.hash.features,
            ));
            ColourGrid {
                grid,
                param: params.len() - 1,
            }
        });
        Ok(Self {
            encoding,
            volume,
            diffuse,
            specular,
            sdf_feature_dim,
            feature_dim,
            volume_direction: config.volume_direction,
            params: indices,
            grid,
        })
    }

    /// Where the colour grid's features sit in the [z, grid(x)] rows.
    fn grid_columns(&self) -> RowLayout {
        RowLayout {
            stride: self.feature_dim,
            offset: self.sdf_feature_dim,
        }
    }

    /// Evaluates the heads at `n` points with positions `x`, ray directions `d`, SDF gradients `g` (all `n × 3`)
    /// and SDF features `z` (`n × sdf_feature_dim`). With `surface` false only the volume colour is computed.
    #[allow(clippy::too_many_arguments)]
    pub fn forward(
        &self,
        params: &[Parameter],
        x: &[f32],
        d: &[f32],
        g: &[f32],
        z: &[f32],
        surface: bool,
        out: &mut HeadOutputs,
        ws: &mut HeadWorkspace,
    ) {
        let Some(colour_grid) = &self.grid else {
            self.forward_rows(params, x, d, g, z, surface, out, ws);
            return;
        };
        let (f, fe) = (self.sdf_feature_dim, self.feature_dim);
        let mut z_ext = std::mem::take(&mut ws.z_ext);
        z_ext.resize(x.len() / 3 * fe, 0.0);
        colour_grid.grid.forward_into_rows(
            &params[colour_grid.param].data,
            x,
            &mut z_ext,
            self.grid_columns(),
            &mut ws.grid_ws,
        );
        for (row, zi) in z_ext.chunks_exact_mut(fe).zip(z.chunks_exact(f)) {
            row[..f].copy_from_slice(zi);
        }
        // The grid's backward needs the positions again.
        ws.x.clear();
        ws.x.extend_from_slice(x);
        self.forward_rows(params, x, d, g, &z_ext, surface, out, ws);
        ws.z_ext = z_ext;
    }

    /// Back-propagates output gradients through the last [`Self::forward`], accumulating parameter gradients (the
    /// colour grid's included) and adding ∂L/∂g into `d_g` (`n × 3`) and ∂L/∂z into `d_z` (`n × sdf_feature_dim`).
    #[allow(clippy::too_many_arguments)]
    pub fn backward(
        &self,
        params: &mut [Parameter],
        d: &[f32],
        g: &[f32],
        d_volume: &[f32],
        d_diffuse: &[f32],
        d_specular: &[f32],
        d_g: &mut [f32],
        d_z: &mut [f32],
        ws: &mut HeadWorkspace,
    ) {
        let Some(colour_grid) = &self.grid else {
            self.backward_rows(params, d, g, d_volume, d_diffuse, d_specular, d_g, d_z, ws);
            return;
        };
        let (f, fe) = (self.sdf_feature_dim, self.feature_dim);
        let mut d_z_ext = std::mem::take(&mut ws.d_z_ext);
        d_z_ext.clear();
        d_z_ext.resize(d.len() / 3 * fe, 0.0);
        self.backward_rows(
            params,
            d,
            g,
            d_volume,
            d_diffuse,
            d_specular,
            d_g,
            &mut d_z_ext,
            ws,
        );
        for (dz, row) in d_z.chunks_exact_mut(f).zip(d_z_ext.chunks_exact(fe)) {
            add(dz, &row[..f]);
        }
        let table = params[colour_grid.param].split();
        colour_grid.grid.backward_from_rows(
            table.data,
            &ws.x,
            &d_z_ext,
            self.grid_columns(),
            table.grad,
            table.touched,
            None,
            &mut ws.grid_ws,
        );
        ws.d_z_ext = d_z_ext;
    }

    /// Where c_vol's row [x, γ(d)?, γ(ω_r)?, g, z] holds γ(d) and γ(ω_r) (`None`: not fed), and the width of
    /// the direction part: forward and backward read the layout from here.
    fn volume_direction_columns(&self) -> (Option<usize>, Option<usize>, usize) {
        let e = self.encoding.output_dim();
        let (view, reflection) = self.volume_direction.uses();
        let view_at = view.then_some(3);
        let reflection_at = reflection.then_some(if view { 3 + e } else { 3 });
        (
            view_at,
            reflection_at,
            self.volume_direction.encodings() * e,
        )
    }

    /// [`Self::forward`] with the heads' feature rows `z` (`n × feature_dim`) already assembled.
    #[allow(clippy::too_many_arguments)]
    fn forward_rows(
        &self,
        params: &[Parameter],
        x: &[f32],
        d: &[f32],
        g: &[f32],
        z: &[f32],
        surface: bool,
        out: &mut HeadOutputs,
        ws: &mut HeadWorkspace,
    ) {
        let n = x.len() / 3;
        let (e, f) = (self.encoding.output_dim(), self.feature_dim);
        ws.surface = surface;
        let (view_at, reflection_at, k) = self.volume_direction_columns();
        if reflection_at.is_some() || surface {
            ws.omega.resize(n * 3, 0.0);
            for i in 0..n {
                let r = reflect_forward(triple(d, i), triple(g, i));
                ws.omega[3 * i..3 * i + 3].copy_from_slice(&r);
            }
            ws.enc_r.resize(n * e, 0.0);
            self.encoding.forward(&ws.omega, &mut ws.enc_r);
        }
        if view_at.is_some() {
            ws.enc_d.resize(n * e, 0.0);
            self.encoding.forward(d, &mut ws.enc_d);
        }
        let width = 6 + k + f;
        ws.vol_in.resize(n * width, 0.0);
        for i in 0..n {
            let row = &mut ws.vol_in[i * width..(i + 1) * width];
            row[..3].copy_from_slice(&x[3 * i..3 * i + 3]);
            if let Some(at) = view_at {
                row[at..at + e].copy_from_slice(&ws.enc_d[i * e..(i + 1) * e]);
            }
            if let Some(at) = reflection_at {
                row[at..at + e].copy_from_slice(&ws.enc_r[i * e..(i + 1) * e]);
            }
            row[3 + k..6 + k].copy_from_slice(&g[3 * i..3 * i + 3]);
            row[6 + k..].copy_from_slice(&z[i * f..(i + 1) * f]);
        }
        out.volume.resize(n * 3, 0.0);
        self.volume.forward(
            &params[self.params[0]].data,
            &ws.vol_in,
            &mut out.volume,
            &mut ws.vol_ws,
        );
        if !surface {
            return;
        }
        ws.enc_g.resize(n * e, 0.0);
        self.encoding.forward(g, &mut ws.enc_g);
        ws.diff_in.resize(n * (3 + e + f), 0.0);
        ws.spec_in.resize(n * (6 + e + f), 0.0);
        for i in 0..n {
            let row = &mut ws.diff_in[i * (3 + e + f)..(i + 1) * (3 + e + f)];
            row[..3].copy_from_slice(&x[3 * i..3 * i + 3]);
            row[3..3 + e].copy_from_slice(&ws.enc_g[i * e..(i + 1) * e]);
            row[3 + e..].copy_from_slice(&z[i * f..(i + 1) * f]);
            let row = &mut ws.spec_in[i * (6 + e + f)..(i + 1) * (6 + e + f)];
            row[..3].copy_from_slice(&g[3 * i..3 * i + 3]);
            row[3..6].copy_from_slice(&x[3 * i..3 * i + 3]);
            row[6..6 + e].copy_from_slice(&ws.enc_r[i * e..(i + 1) * e]);
            row[6 + e..].copy_from_slice(&z[i * f..(i + 1) * f]);
        }
        out.diffuse.resize(n * 3, 0.0);
        out.specular.resize(n, 0.0);
        self.diffuse.forward(
            &params[self.params[1]].data,
            &ws.diff_in,
            &mut out.diffuse,
            &mut ws.diff_ws,
        );
        self.specular.forward(
            &params[self.params[2]].data,
            &ws.spec_in,
            &mut out.specular,
            &mut ws.spec_ws,
        );
    }

    /// [`Self::backward`] into the gradient of the assembled feature rows, `d_z` (`n × feature_dim`).
    #[allow(clippy::too_many_arguments)]
    fn backward_rows(
        &self,
        params: &mut [Parameter],
        d: &[f32],
        g: &[f32],
        d_volume: &[f32],
        d_diffuse: &[f32],
        d_specular: &[f32],
        d_g: &mut [f32],
        d_z: &mut [f32],
        ws: &mut HeadWorkspace,
    ) {
        let n = d.len() / 3;
        let (e, f) = (self.encoding.output_dim(), self.feature_dim);
        let (_, reflection_at, k) = self.volume_direction_columns();
        let width = 6 + k + f;
        ws.d_in.resize(n * width, 0.0);
        {
            let p = params[self.params[0]].split();
            self.volume.backward(
                p.data,
                &ws.vol_in,
                d_volume,
                p.grad,
                Some(&mut ws.d_in[..n * width]),
                &mut ws.vol_ws,
            );
        }
        ws.d_enc_r.clear();
        ws.d_enc_r.resize(n * e, 0.0);
        for i in 0..n {
            let row = &ws.d_in[i * width..(i + 1) * width];
            add(&mut d_g[3 * i..3 * i + 3], &row[3 + k..6 + k]);
            add(&mut d_z[i * f..(i + 1) * f], &row[6 + k..]);
            if let Some(at) = reflection_at {
                add(&mut ws.d_enc_r[i * e..(i + 1) * e], &row[at..at + e]);
            }
        }
        if ws.surface {
            self.surface_backward(params, d_diffuse, d_specular, d_g, d_z, ws);
        }
        if reflection_at.is_some() || ws.surface {
            ws.d_dir.resize(n * 3, 0.0);
            self.encoding
                .backward(&ws.enc_r, &ws.d_enc_r, &mut ws.d_dir);
            for i in 0..n {
                let dg = reflect_backward(triple(d, i), triple(g, i), triple(&ws.d_dir, i));
                add(&mut d_g[3 * i..3 * i + 3], &dg);
            }
        }
    }

    /// The diffuse and specular heads' part of [`Self::backward`]; the specular head's ∂L/∂γ(ω_r) is added to
    /// `ws.d_enc_r`.
    fn surface_backward(
        &self,
        params: &mut [Parameter],
        d_diffuse: &[f32],
        d_specular: &[f32],
        d_g: &mut [f32],
        d_z: &mut [f32],
        ws: &mut HeadWorkspace,
    ) {
        let n = d_specular.len();
        let (e, f) = (self.encoding.output_dim(), self.feature_dim);
        // Diffuse: [x, γ(g), z].
        let width = 3 + e + f;
        ws.d_in.resize(n * width.max(6 + e + f), 0.0);
        {
            let p = params[self.params[1]].split();
            self.diffuse.backward(
                p.data,
                &ws.diff_in,
                d_diffuse,
                p.grad,
                Some(&mut ws.d_in[..n * width]),
                &mut ws.diff_ws,
            );
        }
        ws.d_enc.resize(n * e, 0.0);
        ws.d_dir.resize(n * 3, 0.0);
        for i in 0..n {
            let row = &ws.d_in[i * width..(i + 1) * width];
            ws.d_enc[i * e..(i + 1) * e].copy_from_slice(&row[3..3 + e]);
            add(&mut d_z[i * f..(i + 1) * f], &row[3 + e..]);
        }
        self.encoding.backward(&ws.enc_g, &ws.d_enc, &mut ws.d_dir);
        add(d_g, &ws.d_dir);
        // Specular: [g, x, γ(ω_r), z].
        let width = 6 + e + f;
        {
            let p = params[self.params[2]].split();
            self.specular.backward(
                p.data,
                &ws.spec_in,
                d_specular,
                p.grad,
                Some(&mut ws.d_in[..n * width]),
                &mut ws.spec_ws,
            );
        }
        for i in 0..n {
            let row = &ws.d_in[i * width..(i + 1) * width];
            add(&mut d_g[3 * i..3 * i + 3], &row[..3]);
            add(&mut ws.d_enc_r[i * e..(i + 1) * e], &row[6..6 + e]);
            add(&mut d_z[i * f..(i + 1) * f], &row[6 + e..]);
        }
    }
}

#[inline]
fn triple(v: &[f32], i: usize) -> [f32; 3] {
    [v[3 * i], v[3 * i + 1], v[3 * i + 2]]
}

#[inline]
fn add(into: &mut [f32], from: &[f32]) {
    for (a, b) in into.iter_mut().zip(from) {
        *a += b;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use rand::SeedableRng;

    #[test]
    fn gradients_to_g_and_z_match_finite_differences() {
        check_gradients(VolumeDirection::View, true);
    }

    #[test]
    fn with_the_reflection_direction_in_the_volume_colour_gradients_match_finite_differences() {
        check_gradients(VolumeDirection::Reflection, true);
        check_gradients(VolumeDirection::Reflection, false);
    }

    #[test]
    fn with_both_directions_in_the_volume_colour_gradients_match_finite_differences() {
        check_gradients(VolumeDirection::Both, true);
        check_gradients(VolumeDirection::Both, false);
    }

    #[test]
    fn with_a_colour_grid_gradients_to_g_z_and_its_table_match_finite_differences() {
        check_gradients_with(VolumeDirection::View, true, 3);
        check_gradients_with(VolumeDirection::View, false, 3);
    }

    fn check_gradients(volume_direction: VolumeDirection, surface: bool) {
        check_gradients_with(volume_direction, surface, 0);
    }

    fn check_gradients_with(volume_direction: VolumeDirection, surface: bool, grid_levels: usize) {
        let mut config = Config::preset("fast").unwrap().stage1.colour;
        config.volume_direction = volume_direction;
        // A small grid with hashed levels: 2^6 rows per level < 17³ vertices.
        (config.hash.levels, config.hash.log2_table) = (grid_levels, 6);
        (config.hash.base_resolution, config.hash.finest_resolution) = (4, 16);
        let mut params = Vec::new();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(3);
        let heads = ColourHeads::new(&config, 4, false, 1e-3, 1e-2, &mut params, &mut rng).unwrap();
        if let Some(colour_grid) = &heads.grid {
            // Away from the tiny initial values, so the grid's features matter to the heads.
            let table = &mut params[colour_grid.param].data;
            for (i, v) in table.iter_mut().enumerate() {
                *v = 0.5 * ((i * 37 % 11) as f32 / 11.0 - 0.5);
            }
        }
        let n = 3;
        let x: Vec<f32> = (0..3 * n).map(|i| 0.1 * i as f32 - 0.3).collect();
        let d: Vec<f32> = [0.0f32, 0.0, -1.0, 0.6, 0.0, -0.8, 0.0, 0.6, 0.8].to_vec();
        let g: Vec<f32> = (0..3 * n)
            .map(|i| 0.3 + 0.17 * ((i * 5) % 7) as f32)
            .collect();
        let z: Vec<f32> = (0..4 * n).map(|i| 0.05 * i as f32 - 0.2).collect();
        let wv: Vec<f32> = (0..3 * n).map(|i| 1.0 - 0.3 * (i % 4) as f32).collect();
        let wd: Vec<f32> = (0..3 * n).map(|i| 0.5 - 0.2 * (i % 3) as f32).collect();
        let ws_: Vec<f32> = (0..n).map(|i| 0.8 - 0.5 * i as f32).collect();
        let loss_with = |params: &[Parameter], g: &[f32], z: &[f32]| {
            let mut out = HeadOutputs::default();
            heads.forward(
                params,
                &x,
                &d,
                g,
                z,
                surface,
                &mut out,
                &mut HeadWorkspace::default(),
            );
            let dot = |a: &[f32], b: &[f32]| {
                a.iter()
                    .zip(b)
                    .map(|(p, q)| *p as f64 * *q as f64)
                    .sum::<f64>()
            };
            let surface_terms = if surface {
                dot(&out.diffuse, &wd) + dot(&out.specular, &ws_)
            } else {
                0.0
            };
            dot(&out.volume, &wv) + surface_terms
        };
        let loss = |g: &[f32], z: &[f32]| loss_with(&params, g, z);
        let mut ws = HeadWorkspace::default();
        let mut out = HeadOutputs::default();
        heads.forward(&params, &x, &d, &g, &z, surface, &mut out, &mut ws);
        let (mut d_g, mut d_z) = (vec![0.0; 3 * n], vec![0.0; 4 * n]);
        let mut grads = params.clone();
        heads.backward(
            &mut grads, &d, &g, &wv, &wd, &ws_, &mut d_g, &mut d_z, &mut ws,
        );
        let h = 1e-3f32;
        for i in 0..3 * n {
            let (mut plus, mut minus) = (g.clone(), g.clone());
            plus[i] += h;
            minus[i] -= h;
            let numeric = (loss(&plus, &z) - loss(&minus, &z)) / (2.0 * h as f64);
            assert!(
                (numeric - d_g[i] as f64).abs() < 5e-3 * (1.0 + numeric.abs()),
                "g[{i}]: {numeric} vs {}",
                d_g[i]
            );
        }
        for i in 0..4 * n {
            let (mut plus, mut minus) = (z.clone(), z.clone());
            plus[i] += h;
            minus[i] -= h;
            let numeric = (loss(&g, &plus) - loss(&g, &minus)) / (2.0 * h as f64);
            assert!(
                (numeric - d_z[i] as f64).abs() < 5e-3 * (1.0 + numeric.abs()),
                "z[{i}]: {numeric} vs {}",
                d_z[i]
            );
        }
        let Some(colour_grid) = &heads.grid else {
            return;
        };
        let table_grad = &grads[colour_grid.param].grad;
        let touched: Vec<usize> = (0..table_grad.len())
            .filter(|&i| table_grad[i] != 0.0)
            .collect();
        assert!(
            touched.len() >= 8 * grid_levels,
            "the grid receives gradient at every level: {} entries",
            touched.len()
        );
        let original = params.clone();
        for &i in touched.iter().step_by(5) {
            let mut shifted = |s: f32| {
                params[colour_grid.param].data[i] = original[colour_grid.param].data[i] + s;
                let value = loss_with(&params, &g, &z);
                params[colour_grid.param].data[i] = original[colour_grid.param].data[i];
                value
            };
            let numeric = (shifted(h) - shifted(-h)) / (2.0 * h as f64);
            assert!(
                (numeric - table_grad[i] as f64).abs() < 5e-3 * (1.0 + numeric.abs()),
                "table[{i}]: {numeric} vs {}",
                table_grad[i]
            );
        }
    }
}
