//! The material networks of stage 3 (METHOD.md §3.3): at a surface point x with reflection direction ω_r,
//! diffuse albedo a ∈ (0, 1)³, roughness r = 0.9·σ + 0.09 ∈ [0.09, 0.99] and the RGB specular albedo the shading
//! takes, in one of two parameterisations ([`MaterialParameterisation`]):
//!
//! * grey (the paper): the BRDF network's colour is a, the specular network's sigmoid the grey s, on all channels;
//! * metallic–roughness: the BRDF network's colour is the base colour b and a fifth sigmoid the metallic m, the
//!   specular network gives the dielectric reflectance s_d = `dielectric_f0_max`·σ (0.04 in `fast`: a physical
//!   0.08 under the code's lobe), and a = b(1 − m), F₀ = (1 − m)·s_d + m·b ([`metallic_forward`]), F₀ being the
//!   RGB specular albedo (the lobe with `specular_albedo_sets_f0` and F₀ = 1).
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

mod kl;
mod metallic;

pub use kl::{kl_sparsity_backward, kl_sparsity_loss};
pub use metallic::{metallic_backward, metallic_forward};

/// r = ROUGHNESS_SCALE·σ + ROUGHNESS_MIN (METHOD.md §3.3).
pub const ROUGHNESS_SCALE: f32 = 0.9;
/// See [`ROUGHNESS_SCALE`].
pub const ROUGHNESS_MIN: f32 = 0.09;
/// The bound of s_d = bound·σ in metallic–roughness (`dielectric_f0_max`) of run folders made before the key
/// existed: F₀ ∈ (0, 0.08) covers the dielectrics from η = 1 to η ≈ 1.79 (water 0.02, glass and most plastics 0.04,
/// gems up to 0.08; METHOD.md §3.3), so a dielectric cannot take a metal's reflectance and leave the metallic
/// unused. The `fast` preset states it in the code lobe's units, 0.04 (its reflectance counts twice).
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
    /// The specular network's decoded output: the grey s, or the dielectric reflectance s_d ∈ (0,
    /// `dielectric_f0_max`).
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

#[cfg(test)]
mod tests;
