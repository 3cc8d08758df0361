//! The material networks of stage 3 (METHOD.md §3.3): at a surface point x with reflection direction ω_r,
//! diffuse albedo a ∈ (0, 1)³, roughness r = 0.9·σ + 0.09 ∈ [0.09, 0.99] and the RGB specular albedo the shading
//! takes, in one of two parameterisations ([`MaterialParameterisation`]):
//!
//! * grey (the paper): the BRDF network's colour is a, the specular network's sigmoid the grey s, on all channels;
//! * metallic–roughness: the BRDF network's colour is the base colour b and a fifth sigmoid the metallic m, the
//!   specular network gives the dielectric reflectance s_d = 0.08·σ (`dielectric_f0_max`), and a = b(1 − m),
//!   F₀ = (1 − m)·s_d + m·b
//!   ([`metallic_forward`]), F₀ being the RGB specular albedo (the lobe with `specular_albedo_sets_f0` and F₀ = 1).
//!
//! The networks:
//! * position features P(x): γ_L(x) (the paper) or [x, hash-grid(x)] (the `fast` preset);
//! * BRDF network: P(x) → hidden LeakyReLU layers → 4 (grey) or 5 sigmoid outputs; with `latent_dim` > 0 it is
//!   the IndiSG auto-encoder, P(x) → encoder → sigmoid latent z_b → decoder → the sigmoid outputs, and the KL
//!   sparsity loss of METHOD.md §3.6 acts on z_b;
//! * specular-albedo network: P(x) ⊕ γ(ω_r) (or P(x) alone when view-independent) → hidden LeakyReLU → 1 sigmoid.
//!
//! The backward runs in two steps: [`MaterialField::chain_shading`] turns the shading's ∂L/∂a, ∂L/∂r and
//! ∂L/∂(RGB s) into gradients of the decoded outputs ([`OutputGrads`]: colour, r, m, s or s_d), where the
//! smoothness prior adds its own, and [`MaterialField::backward`] takes those through the networks. Positions and
//! directions receive no gradient (the surface is frozen).

use nn::{Activation, FrequencyEncoding, Mlp, MlpConfig, MlpInit, MlpWorkspace, Parameter, Real};
use rand::Rng;

use crate::config::{MaterialConfig, MaterialParameterisation};
use crate::encoding::{
    PositionEncoding, PositionEncodingSpec, PositionWorkspace, RAW_DIMS, TensorRefs,
};
use crate::error::{NeusError, Result};
use crate::sg::shade::MaterialGrad;

/// r = ROUGHNESS_SCALE·σ + ROUGHNESS_MIN (METHOD.md §3.3).
pub const ROUGHNESS_SCALE: f32 = 0.9;
/// See [`ROUGHNESS_SCALE`].
pub const ROUGHNESS_MIN: f32 = 0.09;
/// The default bound of s_d = bound·σ in metallic–roughness (`dielectric_f0_max`): F₀ ∈ (0, 0.08) covers the
/// dielectrics from η = 1 to η ≈ 1.79 (water 0.02, glass and most plastics 0.04, gems up to 0.08; METHOD.md §3.3),
/// so a dielectric cannot take a metal's reflectance and leave the metallic unused.
pub const DIELECTRIC_F0_MAX: f32 = 0.08;
/// The metallic every point starts at in metallic–roughness, through the BRDF network's output bias: low, since
/// most surfaces are dielectric and a metallic near 0.5 turns half the base colour into a lobe too strong for them
/// (the roughness then runs to 0.99 first, as with a grey s started too high), yet not so low that the sigmoid's
/// slope m(1 − m) leaves a metal's gradient too weak to raise it (0.09 at m = 0.1, 0.25 at most).
const INITIAL_METALLIC: f32 = 0.1;
/// Index of the roughness sigmoid among the BRDF outputs (after the colour's three).
const ROUGHNESS_OUTPUT: usize = 3;
/// Index of the metallic sigmoid among the BRDF outputs of metallic–roughness.
const METALLIC_OUTPUT: usize = 4;
/// ρ̂ is kept inside [KL_RATE_GUARD, 1 − KL_RATE_GUARD] so a saturated f32 latent cannot give log(0).
const KL_RATE_GUARD: f64 = 1e-6;

/// The material networks' shapes and where their parameters are.
#[derive(Clone, Debug)]
pub struct MaterialField {
    parameterisation: MaterialParameterisation,
    /// s_d = dielectric_f0_max·σ (metallic–roughness).
    dielectric_f0_max: f32,
    position: PositionEncoding,
    direction: Option<FrequencyEncoding>,
    brdf: Mlp,
    decoder: Option<Mlp>,
    specular: Mlp,
    brdf_param: usize,
    decoder_param: Option<usize>,
    specular_param: usize,
}

/// The materials of a batch of points: what the shading takes (a, r, the RGB specular albedo) and the decoded
/// network outputs they come from (colour, metallic, specular) for the smoothness prior and the export.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MaterialSamples {
    /// Diffuse albedo a.
    pub albedo: Vec<[f32; 3]>,
    /// Roughness r ∈ [0.09, 0.99].
    pub roughness: Vec<f32>,
    /// The RGB specular albedo of the shading: the grey s on every channel, or in metallic–roughness the
    /// reflectance at normal incidence F₀ = (1 − m)·s_d + m·b.
    pub specular_albedo: Vec<[f32; 3]>,
    /// The BRDF network's colour: the base colour b, which in grey is a itself.
    pub base_color: Vec<[f32; 3]>,
    /// Metallic m (metallic–roughness; empty in grey, which has none).
    pub metallic: Vec<f32>,
    /// The specular network's decoded output: the grey s, or the dielectric reflectance s_d ∈ (0, 0.08).
    pub specular: Vec<f32>,
}

impl MaterialSamples {
    /// Appends `other`'s points after this batch's.
    pub fn append(&mut self, other: &Self) {
        self.albedo.extend_from_slice(&other.albedo);
        self.roughness.extend_from_slice(&other.roughness);
        self.specular_albedo
            .extend_from_slice(&other.specular_albedo);
        self.base_color.extend_from_slice(&other.base_color);
        self.metallic.extend_from_slice(&other.metallic);
        self.specular.extend_from_slice(&other.specular);
    }
}

/// ∂L/∂ of the decoded network outputs of a batch, what [`MaterialField::backward`] takes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OutputGrads<T = f32> {
    /// ∂L/∂ of the BRDF network's colour (a in grey, b in metallic–roughness).
    pub colour: Vec<[T; 3]>,
    /// ∂L/∂r.
    pub roughness: Vec<T>,
    /// ∂L/∂m (metallic–roughness; empty in grey).
    pub metallic: Vec<T>,
    /// ∂L/∂ of the specular network's decoded output (s, or s_d).
    pub specular: Vec<T>,
}

impl<T: Real> OutputGrads<T> {
    /// Adds `other` (the same points) into these gradients.
    pub fn add(&mut self, other: &Self) {
        for (d, g) in self.colour.iter_mut().zip(&other.colour) {
            *d = [0, 1, 2].map(|c| d[c] + g[c]);
        }
        for (d, g) in [
            (&mut self.roughness, &other.roughness),
            (&mut self.metallic, &other.metallic),
            (&mut self.specular, &other.specular),
        ] {
            d.iter_mut().zip(g).for_each(|(d, g)| *d += *g);
        }
    }

    fn clear(&mut self) {
        self.colour.clear();
        self.roughness.clear();
        self.metallic.clear();
        self.specular.clear();
    }
}

/// The metallic–roughness mapping of one point (METHOD.md §3.3): from base colour b, metallic m and dielectric
/// reflectance s_d, the diffuse albedo a = b(1 − m) and the reflectance at normal incidence F₀ = (1 − m)·s_d + m·b,
/// per channel; returns (a, F₀).
#[inline]
pub fn metallic_forward<T: Real>(base: [T; 3], metallic: T, dielectric_f0: T) -> ([T; 3], [T; 3]) {
    let dielectric = T::ONE - metallic;
    (
        base.map(|b| b * dielectric),
        base.map(|b| dielectric * dielectric_f0 + metallic * b),
    )
}

/// Backward of [`metallic_forward`]: (∂L/∂b, ∂L/∂m, ∂L/∂s_d) from ∂L/∂a and ∂L/∂F₀.
#[inline]
pub fn metallic_backward<T: Real>(
    base: [T; 3],
    metallic: T,
    dielectric_f0: T,
    d_albedo: [T; 3],
    d_f0: [T; 3],
) -> ([T; 3], T, T) {
    let dielectric = T::ONE - metallic;
    let d_base = [0, 1, 2].map(|c| dielectric * d_albedo[c] + metallic * d_f0[c]);
    let (mut d_metallic, mut d_f0_sum) = (T::ZERO, T::ZERO);
    for c in 0..3 {
        d_metallic += (base[c] - dielectric_f0) * d_f0[c] - base[c] * d_albedo[c];
        d_f0_sum += d_f0[c];
    }
    (d_base, d_metallic, dielectric * d_f0_sum)
}

/// Buffers of one material pass, reused across steps; generic over the scalar so the gradient test runs in f64.
#[derive(Debug, Default)]
pub struct MaterialWorkspace<T = f32> {
    points: Vec<T>,
    position: Vec<T>,
    direction: Vec<T>,
    specular_in: Vec<T>,
    latent: Vec<T>,
    brdf_out: Vec<T>,
    specular_out: Vec<T>,
    /// The last forward's decoded outputs (colour points × 3, roughness, metallic, s or s_d) and what the shading
    /// takes from them (albedo and RGB specular albedo, points × 3).
    colour: Vec<T>,
    roughness: Vec<T>,
    metallic: Vec<T>,
    specular: Vec<T>,
    albedo: Vec<T>,
    specular_albedo: Vec<T>,
    d_brdf_out: Vec<T>,
    d_specular_out: Vec<T>,
    d_latent: Vec<T>,
    d_position: Vec<T>,
    d_specular_in: Vec<T>,
    brdf_ws: MlpWorkspace<T>,
    decoder_ws: MlpWorkspace<T>,
    specular_ws: MlpWorkspace<T>,
    position_ws: PositionWorkspace<T>,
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
        let spec = PositionEncodingSpec::new(config.encoding, config.frequency_levels, config.hash);
        let position =
            PositionEncoding::new(spec, "material.grid", grid_lr, params, rng).map_err(nn_err)?;
        let position_dim = position.output_dim();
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
        let outputs = brdf_outputs(config.parameterisation);
        let brdf = mlp(
            position_dim,
            config.brdf_hidden_width,
            config.brdf_hidden_layers,
            if config.latent_dim > 0 {
                config.latent_dim
            } else {
                outputs
            },
        )?;
        let decoder = (config.latent_dim > 0)
            .then(|| {
                mlp(
                    config.latent_dim,
                    config.decoder_hidden_width,
                    config.decoder_hidden_layers,
                    outputs,
                )
            })
            .transpose()?;
        let specular = mlp(
            position_dim + direction.map_or(0, |d| d.output_dim()),
            config.specular_hidden_width,
            config.specular_hidden_layers,
            1,
        )?;
        let mut push = |name: &str, net: &Mlp| {
            let weights = net.init_params(MlpInit::Default, rng);
            params.push(Parameter::dense(name, weights, net.tensor_views(), mlp_lr));
            params.len() - 1
        };
        let brdf_param = push("material.brdf", &brdf);
        let decoder_param = decoder.as_ref().map(|d| push("material.decoder", d));
        let specular_param = push("material.specular", &specular);
        let (output_net, output_param) = match (&decoder, decoder_param) {
            (Some(d), Some(p)) => (d, p),
            _ => (&brdf, brdf_param),
        };
        let output_bias = output_net.output_bias_offset();
        if let Some(r) = config.initial_roughness {
            let sigmoid = (r - ROUGHNESS_MIN) / ROUGHNESS_SCALE;
            params[output_param].data[output_bias + ROUGHNESS_OUTPUT] = logit(sigmoid);
        }
        let specular_scale = match config.parameterisation {
            MaterialParameterisation::Grey => 1.0,
            MaterialParameterisation::MetallicRoughness => {
                params[output_param].data[output_bias + METALLIC_OUTPUT] = logit(INITIAL_METALLIC);
                config.dielectric_f0_max
            }
        };
        if let Some(s) = config.initial_specular_albedo {
            params[specular_param].data[specular.output_bias_offset()] = logit(s / specular_scale);
        }
        Ok(Self {
            parameterisation: config.parameterisation,
            dielectric_f0_max: config.dielectric_f0_max,
            position,
            direction,
            brdf,
            decoder,
            specular,
            brdf_param,
            decoder_param,
            specular_param,
        })
    }

    /// How the outputs are decoded.
    pub fn parameterisation(&self) -> MaterialParameterisation {
        self.parameterisation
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
        let rgb = |out: &mut Vec<[f32; 3]>, v: &[f32]| {
            out.clear();
            out.extend(v.chunks_exact(3).map(|a| [a[0], a[1], a[2]]));
        };
        rgb(&mut out.albedo, &ws.albedo);
        out.roughness.clone_from(&ws.roughness);
        rgb(&mut out.specular_albedo, &ws.specular_albedo);
        rgb(&mut out.base_color, &ws.colour);
        out.metallic.clone_from(&ws.metallic);
        out.specular.clone_from(&ws.specular);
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
        let table = self.position.table().map_or(&[][..], |t| data[t]);
        self.position.forward_into_rows(
            table,
            &ws.points,
            &mut ws.position,
            position_dim,
            &mut ws.position_ws,
        );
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
        let outputs = brdf_outputs(self.parameterisation);
        ws.brdf_out.resize(n * outputs, T::ZERO);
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
        for buffer in [
            &mut ws.colour,
            &mut ws.roughness,
            &mut ws.metallic,
            &mut ws.specular,
            &mut ws.albedo,
            &mut ws.specular_albedo,
        ] {
            buffer.clear();
        }
        let (scale, min) = (
            T::from_f64(f64::from(ROUGHNESS_SCALE)),
            T::from_f64(f64::from(ROUGHNESS_MIN)),
        );
        let f0_max = T::from_f64(f64::from(self.dielectric_f0_max));
        for (row, &sigmoid) in ws.brdf_out.chunks_exact(outputs).zip(&ws.specular_out) {
            let colour = [row[0], row[1], row[2]];
            ws.colour.extend_from_slice(&colour);
            ws.roughness.push(scale * row[ROUGHNESS_OUTPUT] + min);
            match self.parameterisation {
                MaterialParameterisation::Grey => {
                    ws.specular.push(sigmoid);
                    ws.albedo.extend_from_slice(&colour);
                    ws.specular_albedo.extend_from_slice(&[sigmoid; 3]);
                }
                MaterialParameterisation::MetallicRoughness => {
                    let (metallic, dielectric_f0) = (row[METALLIC_OUTPUT], f0_max * sigmoid);
                    let (albedo, f0) = metallic_forward(colour, metallic, dielectric_f0);
                    ws.metallic.push(metallic);
                    ws.specular.push(dielectric_f0);
                    ws.albedo.extend_from_slice(&albedo);
                    ws.specular_albedo.extend_from_slice(&f0);
                }
            }
        }
    }

    /// Writes into `out` the gradients of the last forward's decoded outputs, given the shading's material
    /// adjoints `shading` (∂L/∂a, ∂L/∂r and ∂L/∂ of the RGB specular albedo) of the same points; the chain rule
    /// through [`metallic_forward`], or in grey the sum over the channels s is copied to.
    pub fn chain_shading<T: Real>(
        &self,
        ws: &MaterialWorkspace<T>,
        shading: &[MaterialGrad<T>],
        out: &mut OutputGrads<T>,
    ) {
        out.clear();
        for (i, g) in shading.iter().enumerate() {
            out.roughness.push(g.roughness);
            let (d_albedo, d_f0) = (g.albedo.to_array(), g.specular_albedo.to_array());
            match self.parameterisation {
                MaterialParameterisation::Grey => {
                    out.colour.push(d_albedo);
                    out.specular.push(d_f0[0] + d_f0[1] + d_f0[2]);
                }
                MaterialParameterisation::MetallicRoughness => {
                    let base = [0, 1, 2].map(|c| ws.colour[3 * i + c]);
                    let (d_base, d_metallic, d_dielectric) =
                        metallic_backward(base, ws.metallic[i], ws.specular[i], d_albedo, d_f0);
                    out.colour.push(d_base);
                    out.metallic.push(d_metallic);
                    out.specular.push(d_dielectric);
                }
            }
        }
    }

    /// The KL sparsity loss of the last forward's latent (0 without the auto-encoder, METHOD.md §3.6).
    pub fn kl_loss<T: Real>(&self, rho: f64, ws: &MaterialWorkspace<T>) -> f64 {
        match self.latent_dim() {
            0 => 0.0,
            dim => kl_sparsity_loss(&ws.latent, dim, rho),
        }
    }

    /// Back-propagates the gradients `grads` of the last [`Self::forward`]'s decoded outputs (plus `kl_weight` ×
    /// the KL sparsity loss with target `rho` when there is a latent), accumulating the parameter gradients.
    pub fn backward(
        &self,
        params: &mut [Parameter],
        grads: &OutputGrads,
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
        self.backward_generic(&mut tensors, grads, kl_weight, rho, ws);
    }

    /// [`Self::backward`] on parameter tensors of scalar type T.
    fn backward_generic<T: Real>(
        &self,
        tensors: &mut [TensorRefs<'_, T>],
        grads: &OutputGrads<T>,
        kl_weight: f64,
        rho: f64,
        ws: &mut MaterialWorkspace<T>,
    ) {
        let n = grads.roughness.len();
        let position_dim = self.brdf.input_dim();
        let hash = self.position.has_parameters();
        let scale = T::from_f64(f64::from(ROUGHNESS_SCALE));
        ws.d_brdf_out.clear();
        for (i, (a, &r)) in grads.colour.iter().zip(&grads.roughness).enumerate() {
            ws.d_brdf_out
                .extend_from_slice(&[a[0], a[1], a[2], scale * r]);
            if self.parameterisation == MaterialParameterisation::MetallicRoughness {
                ws.d_brdf_out.push(grads.metallic[i]);
            }
        }
        // s_d = 0.08·σ; the grey s is the sigmoid itself.
        let d_specular = match self.parameterisation {
            MaterialParameterisation::Grey => &grads.specular,
            MaterialParameterisation::MetallicRoughness => {
                let f0_max = T::from_f64(f64::from(self.dielectric_f0_max));
                ws.d_specular_out.clear();
                ws.d_specular_out
                    .extend(grads.specular.iter().map(|&d| f0_max * d));
                &ws.d_specular_out
            }
        };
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
        if let Some(table) = self.position.table() {
            // The grid features feed both networks: their input gradients add.
            for (a, b) in ws
                .d_position
                .chunks_exact_mut(position_dim)
                .zip(ws.d_specular_in.chunks_exact(specular_width))
            {
                for (x, y) in a[RAW_DIMS..].iter_mut().zip(&b[RAW_DIMS..position_dim]) {
                    *x += *y;
                }
            }
            self.position.backward_from_rows(
                &mut tensors[table],
                &ws.points,
                &ws.d_position,
                position_dim,
                &mut ws.position_ws,
            );
        }
    }
}

/// Sigmoid outputs of the BRDF network (or of its decoder): colour (3) and roughness, plus metallic.
fn brdf_outputs(parameterisation: MaterialParameterisation) -> usize {
    match parameterisation {
        MaterialParameterisation::Grey => 4,
        MaterialParameterisation::MetallicRoughness => 5,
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
    use crate::sg::shade::SurfacePoint;
    use crate::sg::testing::{assert_grad_close, central_diff};
    use crate::sg::{Sg, V3};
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

    fn field(
        preset: &str,
        parameterisation: MaterialParameterisation,
        view_independent: bool,
    ) -> (MaterialField, Vec<Parameter>) {
        let config = Config::preset(preset).unwrap();
        let mut material = config.stage3.material.clone();
        material.parameterisation = parameterisation;
        // not the default 0.08, so that a forgotten factor shows
        material.dielectric_f0_max = 0.3;
        material.initial_specular_albedo = None;
        // Small networks keep the finite-difference test fast; the code paths are those of the preset.
        material.brdf_hidden_width = 8;
        material.specular_hidden_width = 8;
        material.decoder_hidden_width = material.decoder_hidden_width.min(8);
        material.latent_dim = material.latent_dim.min(6);
        material.hash.log2_table = material.hash.log2_table.min(10);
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
        if let Some(g) = field.position.table() {
            for (i, v) in params[g].data.iter_mut().enumerate() {
                *v = ((i * 7919) % 1000) as f32 * 2e-4 - 0.1;
            }
        }
        (field, params)
    }

    /// Weights on a, r and the RGB specular albedo of each of `n` points, as shading adjoints.
    fn weights(n: usize) -> Vec<MaterialGrad<f64>> {
        (0..n)
            .map(|i| {
                let w = |k: usize| 0.7 - 0.3 * ((3 * i + k) % 5) as f64;
                MaterialGrad {
                    albedo: V3::new(w(0), w(1), w(2)),
                    roughness: 0.5 - 0.8 * (i % 3) as f64,
                    specular_albedo: V3::new(0.9 - 0.6 * (i % 4) as f64, w(4), -w(3)),
                }
            })
            .collect()
    }

    /// Σ w·(what the shading takes: a, r, RGB specular albedo) plus 0.3·KL, in f64.
    fn weighted_loss(field: &MaterialField, data: &[&[f64]], points: &[f64], dirs: &[f64]) -> f64 {
        let mut ws = MaterialWorkspace::<f64>::default();
        field.forward_generic(data, points, dirs, &mut ws);
        let dot = |v: &[f64], w: &[f64]| v.iter().zip(w).map(|(a, b)| a * b).sum::<f64>();
        let w = weights(points.len() / 3);
        let flat = |f: fn(&MaterialGrad<f64>) -> V3<f64>| -> Vec<f64> {
            w.iter().flat_map(|g| f(g).to_array()).collect()
        };
        let wr: Vec<f64> = w.iter().map(|g| g.roughness).collect();
        0.3 * field.kl_loss(0.05, &ws)
            + dot(&ws.albedo, &flat(|g| g.albedo))
            + dot(&ws.roughness, &wr)
            + dot(&ws.specular_albedo, &flat(|g| g.specular_albedo))
    }

    #[test]
    fn backward_matches_finite_differences_in_f64() {
        use MaterialParameterisation::{Grey, MetallicRoughness};
        let points = [0.1, -0.3, 0.5, -0.6, 0.2, 0.1, 0.3, 0.3, -0.7];
        let dirs = [0.0, 0.0, 1.0, 0.6, 0.0, 0.8, 0.0, -0.8, 0.6];
        for (preset, parameterisation, view_independent) in [
            ("fast", Grey, false),
            ("fast", Grey, true),
            ("paper", Grey, false),
            ("fast", MetallicRoughness, false),
            ("fast", MetallicRoughness, true),
            ("paper", MetallicRoughness, false),
        ] {
            let what = format!("{preset} {parameterisation:?}");
            let (field, params) = field(preset, parameterisation, view_independent);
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
                "{what}"
            );
            let mut output_grads = OutputGrads::default();
            field.chain_shading(&ws, &weights(3), &mut output_grads);
            assert_eq!(
                output_grads.metallic.len(),
                if parameterisation == Grey { 0 } else { 3 }
            );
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
                field.backward_generic(&mut tensors, &output_grads, 0.3, 0.05, &mut ws);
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
                        &format!("{what} {}[{idx}]", params[p].name),
                    );
                }
            }
        }
    }

    #[test]
    fn metallic_backward_matches_finite_differences_in_f64() {
        // (b, m, s_d) and the weights on (a, F₀); a metal, a dielectric and a mixture.
        let w = [0.7, -0.4, 0.9, 0.3, 1.1, -0.6];
        for x in [
            [0.9, 0.6, 0.2, 0.95, 0.04],
            [0.3, 0.5, 0.7, 0.05, 0.07],
            [0.5, 0.1, 0.4, 0.5, 0.01],
        ] {
            let loss = |x: &[f64]| {
                let (a, f0) = metallic_forward([x[0], x[1], x[2]], x[3], x[4]);
                (0..3).map(|c| w[c] * a[c] + w[3 + c] * f0[c]).sum::<f64>()
            };
            let (d_b, d_m, d_s) = metallic_backward(
                [x[0], x[1], x[2]],
                x[3],
                x[4],
                [w[0], w[1], w[2]],
                [w[3], w[4], w[5]],
            );
            let analytic = [d_b[0], d_b[1], d_b[2], d_m, d_s];
            assert_grad_close(&analytic, &central_diff(&x, loss), 1e-8, "metallic");
            let (a, f0) = metallic_forward([x[0], x[1], x[2]], x[3], x[4]);
            for c in 0..3 {
                assert!((a[c] - x[c] * (1.0 - x[3])).abs() < 1e-15);
                assert!((f0[c] - (x[4] + x[3] * (x[c] - x[4]))).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn shading_through_the_metallic_mapping_matches_finite_differences_in_f64() {
        use crate::sg::light::{decode_lobes, init_light_raw};
        use crate::sg::vec3::normalize;
        use crate::stage3::shading::{ShadingModel, render_point, render_point_backward};
        // The lobe of metallic–roughness: F₀ = 1 with the specular albedo setting it.
        let model = ShadingModel {
            lobe: crate::sg::ggx::LobeModel {
                fresnel_f0: 1.0,
                specular_albedo_sets_f0: true,
                ..crate::sg::ggx::LobeModel::default()
            },
            ..ShadingModel::default()
        };
        let raw: Vec<f64> = init_light_raw(8, 21, crate::sg::light::LightEncoding::Absolute)
            .expect("valid count")
            .iter()
            .enumerate()
            .map(|(i, &v)| f64::from(v) * if i % 7 >= 4 { 0.2 } else { 1.0 })
            .collect();
        let lights = decode_lobes(&raw, crate::sg::light::LightEncoding::Absolute);
        let visibility = [1.0, 0.7, 0.4, 0.0, 1.0, 0.9, 0.2, 0.5];
        let indirect = [Sg::new(
            normalize(V3::new(0.2, 0.3, 0.9)),
            6.0,
            V3::new(0.05, 0.08, 0.04),
        )];
        let w = V3::new(0.8, -0.5, 0.6);
        // (b, r, m, s_d)
        let point = |x: &[f64]| {
            let (albedo, f0) = metallic_forward([x[0], x[1], x[2]], x[4], x[5]);
            SurfacePoint {
                normal: normalize(V3::new(0.1, -0.2, 0.95)),
                view: normalize(V3::new(-0.3, 0.2, 0.9)),
                albedo: V3::from_array(albedo),
                roughness: x[3],
                specular_albedo: V3::from_array(f0),
            }
        };
        let render =
            |x: &[f64]| render_point(&point(x), &lights, &visibility, &indirect, &[1.0], model);
        for x in [
            [0.9, 0.7, 0.3, 0.3, 0.9, 0.04],
            [0.4, 0.5, 0.6, 0.5, 0.2, 0.06],
        ] {
            let out = render(&x);
            assert!(
                out.linear.to_array().iter().all(|&c| c > 0.0 && c < 1.0),
                "clamped: {out:?}"
            );
            let g = render_point_backward(
                &point(&x),
                &lights,
                &visibility,
                &indirect,
                &[1.0],
                model,
                &out,
                w,
                &mut vec![Sg::ZERO; lights.len()],
                &mut [Sg::ZERO; 1],
            );
            let (d_b, d_m, d_s) = metallic_backward(
                [x[0], x[1], x[2]],
                x[4],
                x[5],
                g.albedo.to_array(),
                g.specular_albedo.to_array(),
            );
            let analytic = [d_b[0], d_b[1], d_b[2], g.roughness, d_m, d_s];
            let numeric = central_diff(&x, |x| render(x).linear.dot(w));
            assert_grad_close(&analytic, &numeric, 1e-6, "shading d/(b, r, m, s_d)");
        }
    }

    #[test]
    fn f32_forward_matches_the_generic_pass_and_stays_in_range() {
        let points = [[0.1f32, -0.3, 0.5], [-0.6, 0.2, 0.1]];
        let dirs = [[0.0f32, 0.0, 1.0], [0.6, 0.0, 0.8]];
        for parameterisation in [
            MaterialParameterisation::Grey,
            MaterialParameterisation::MetallicRoughness,
        ] {
            let (field, params) = field("fast", parameterisation, false);
            let mut out = MaterialSamples::default();
            let mut ws = MaterialWorkspace::default();
            field.forward(&params, &points, &dirs, &mut out, &mut ws);
            assert!(out.roughness.iter().all(|r| (0.09..=0.99).contains(r)));
            assert!(
                out.albedo
                    .iter()
                    .chain(&out.specular_albedo)
                    .chain(&out.base_color)
                    .flatten()
                    .chain(&out.specular)
                    .chain(&out.metallic)
                    .all(|v| (0.0..1.0).contains(v))
            );
            let k = brdf_outputs(parameterisation);
            for (i, r) in out.roughness.iter().enumerate() {
                let row = &ws.brdf_out[k * i..k * (i + 1)];
                assert!((r - (0.9 * row[3] + 0.09)).abs() < 1e-7);
                assert_eq!(out.base_color[i], [row[0], row[1], row[2]]);
                let s = ws.specular_out[i];
                match parameterisation {
                    MaterialParameterisation::Grey => {
                        assert_eq!(out.albedo[i], out.base_color[i]);
                        assert_eq!((out.specular[i], out.specular_albedo[i]), (s, [s; 3]));
                        assert!(out.metallic.is_empty());
                    }
                    MaterialParameterisation::MetallicRoughness => {
                        let (m, s_d) = (row[4], field.dielectric_f0_max * s);
                        assert_eq!((out.metallic[i], out.specular[i]), (m, s_d));
                        for (c, &b) in row[..3].iter().enumerate() {
                            assert!((out.albedo[i][c] - b * (1.0 - m)).abs() < 1e-7);
                            let f0 = (1.0 - m) * s_d + m * b;
                            assert!((out.specular_albedo[i][c] - f0).abs() < 1e-7);
                        }
                    }
                }
            }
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
        for (preset, parameterisation) in [
            ("fast", MaterialParameterisation::Grey),
            ("paper", MaterialParameterisation::Grey),
            ("fast", MaterialParameterisation::MetallicRoughness),
            ("paper", MaterialParameterisation::MetallicRoughness),
        ] {
            let what = format!("{preset} {parameterisation:?}");
            let mut material = Config::preset(preset).unwrap().stage3.material;
            material.parameterisation = parameterisation;
            // the specular output's range: s ∈ (0, 1), s_d ∈ (0, 0.08)
            let range = match parameterisation {
                MaterialParameterisation::Grey => 1.0,
                MaterialParameterisation::MetallicRoughness => material.dielectric_f0_max,
            };
            let start = |material: &MaterialConfig| {
                let mut params = Vec::new();
                let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
                let field =
                    MaterialField::new(material, false, 1e-3, 1e-2, &mut params, &mut rng).unwrap();
                let (mut out, mut ws) = (MaterialSamples::default(), MaterialWorkspace::default());
                field.forward(&params, &points, &dirs, &mut out, &mut ws);
                (
                    median(&out.roughness),
                    median(&out.specular) / range,
                    out.metallic,
                )
            };
            material.initial_roughness = None;
            material.initial_specular_albedo = None;
            let (r_drawn, s_drawn, metallic) = start(&material);
            material.initial_roughness = Some(0.3);
            material.initial_specular_albedo = Some(0.1 * range);
            let (r, s, _) = start(&material);
            assert!((r - 0.3).abs() < 0.1, "{what}: roughness starts at {r}");
            assert!(
                (s - 0.1).abs() < 0.05,
                "{what}: specular output starts at {s} of its range"
            );
            assert!(
                r_drawn > 0.4 && s_drawn > 0.3,
                "{what}: drawn {r_drawn}, {s_drawn}"
            );
            if parameterisation == MaterialParameterisation::MetallicRoughness {
                let m = median(&metallic);
                assert!((m - INITIAL_METALLIC).abs() < 0.05, "{what}: metallic {m}");
            }
        }
    }
}
