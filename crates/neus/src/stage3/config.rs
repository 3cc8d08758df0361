//! Stage 3's configuration (`[stage3]`: the light, the material networks and their optimisation), beside the
//! trainer it configures; docs/CONFIG.md says what each key does.

use serde::{Deserialize, Serialize};

use crate::config::{EncodingKind, HashGridSpec, require_positive};
use crate::sg::ggx::NdfAmplitude;
use crate::sg::light::LightEncoding;

/// Stage 3 (METHOD.md §3): SG environment light and material networks, their optimisation and the §5 switches.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stage3Config {
    /// Optimiser steps.
    pub iterations: u64,
    /// Surface pixels per step.
    pub batch_pixels: usize,
    /// Base learning rate of the material MLPs.
    pub learning_rate: f32,
    /// Base learning rate of the material hash table (hash encoding).
    pub grid_learning_rate: f32,
    /// Base learning rate of the raw light parameters.
    pub light_learning_rate: f32,
    /// How the raw light stores each lobe's sharpness and amplitude: the reference's absolute values, or their
    /// logarithms, which let a lobe sharpen into a sun of a degree or two. Absent from run folders made before
    /// the key existed, which trained with the absolute values.
    #[serde(default)]
    pub light_encoding: LightEncoding,
    /// Linear warm-up steps of the learning-rate schedule.
    pub warmup_iterations: u64,
    /// Learning-rate factor reached at the last step by the cosine decay.
    pub final_lr_factor: f64,
    /// Number of light lobes M (even, ≥ 4; METHOD.md §3.2 uses 128).
    pub light_lobes: usize,
    /// Cone samples per light lobe for the direct-light visibility (METHOD.md §3.5 uses 32).
    pub cone_samples: usize,
    /// The specular albedo s is part of the model (false: the paper's ablation without it, s ≡ 1).
    pub specular_albedo: bool,
    /// Multiply the direct specular lobe by s too (the released code), not only the indirect one (METHOD.md §5.1).
    pub sai_on_direct: bool,
    /// Fresnel reflectance at normal incidence of the specular lobe, white (the paper fixes it at 0.02; s scales
    /// the lobe below it, so a larger F₀ lets shinier materials, metals and glazes, be represented).
    pub fresnel_f0: f64,
    /// s sets the Fresnel reflectance at normal incidence, F₀·s inside Schlick's formula, instead of scaling the
    /// whole lobe (the paper: false); with F₀ = 1, s is then the reflectance at normal incidence and the lobe
    /// still rises to full reflectance at grazing angles. Absent from run folders made before the key existed,
    /// which trained with false.
    #[serde(default)]
    pub specular_albedo_sets_f0: bool,
    /// The NDF lobe's amplitude: the released code's 2/(π r⁴) or the textbook 1/(π r⁴) of the real, normalised
    /// GGX that glTF, Blender and Mitsuba use (METHOD.md §5.4). Absent from run folders made before the key
    /// existed, which trained with the code's.
    #[serde(default)]
    pub ndf_amplitude: NdfAmplitude,
    /// s depends on x only instead of (x, ω_r) (METHOD.md §5.1).
    pub view_independent_specular_albedo: bool,
    /// Weight of the KL sparsity loss on the BRDF latent (used only with `material.latent_dim` > 0).
    pub kl_weight: f64,
    /// Target activation ρ of the KL sparsity loss.
    pub kl_target: f64,
    /// Weight of the prior that keeps the light's total energy grey across the channels
    /// (`stage3::light_prior`; 0 turns it off, as in the paper). Absent from run folders made before the key
    /// existed, which trained without it.
    #[serde(default)]
    pub light_neutral_weight: f64,
    /// Weight of the material smoothness loss (`stage3::smoothness`; 0 turns it off, as in the paper).
    pub smoothness_weight: f64,
    /// Standard deviation σ of the jitter of that loss, in normalised units (the ROI radius is 1).
    pub smoothness_offset: f64,
    /// Finite-difference step of the surface normals stage 3 shades with, as a multiple of stage 1's normal
    /// step (1: the stage-1 normals; larger values average the SDF over a wider stencil, smoothing the finest
    /// hash levels' noise, which otherwise reads as rough, speckled materials).
    pub shading_normal_scale: f32,
    /// Steps between checkpoints.
    pub checkpoint_every: u64,
    /// Steps between log records.
    pub log_every: u64,
    /// The material networks.
    pub material: MaterialConfig,
}

/// How the material networks' outputs become the diffuse albedo and the RGB specular albedo of the shading
/// (METHOD.md §3.3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MaterialParameterisation {
    /// The paper's: the BRDF network's colour is the diffuse albedo a, the specular network's sigmoid the grey s.
    #[default]
    Grey,
    /// Base colour b, metallic m and the dielectric reflectance s_d: a = b(1 − m), F₀ = (1 − m)·s_d + m·b, so a
    /// metal's colour can go into its specular reflectance.
    MetallicRoughness,
}

/// The material networks of stage 3 (METHOD.md §3.3): a position encoding, the BRDF network giving diffuse albedo
/// and roughness (optionally through a sigmoid latent, the IndiSG auto-encoder) and the specular-albedo network.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialConfig {
    /// What the outputs mean: the paper's grey specular albedo, or metallic–roughness with a coloured F₀. Absent
    /// from run folders made before the key existed, which trained the grey model.
    #[serde(default)]
    pub parameterisation: MaterialParameterisation,
    /// The largest dielectric reflectance at normal incidence of metallic–roughness, s_d = this·σ, in (0, 1], in
    /// the lobe's own units: `fast`'s 0.04 under the code's lobe, which reflects twice a normalised GGX, is the
    /// physical 0.08 that covers the dielectrics up to η ≈ 1.79 (METHOD.md §3.3); 1 lets a dielectric take any
    /// grey F₀, such as the synthetic scenes' coated colours with F₀ = 0.3. Absent: 0.08.
    #[serde(default = "default_dielectric_f0_max")]
    pub dielectric_f0_max: f32,
    /// Encoding of the position.
    pub encoding: EncodingKind,
    /// Frequencies L of γ_L(x) (frequency encoding).
    pub frequency_levels: usize,
    /// The hash grid of x (hash encoding).
    pub hash: HashGridSpec,
    /// Width of the hidden layers of the BRDF network (the encoder when `latent_dim` > 0).
    pub brdf_hidden_width: usize,
    /// Number of its hidden layers.
    pub brdf_hidden_layers: usize,
    /// Width of the sigmoid latent of the auto-encoder (0: the BRDF network outputs the 4 values directly).
    pub latent_dim: usize,
    /// Width of the decoder's hidden layers.
    pub decoder_hidden_width: usize,
    /// Number of the decoder's hidden layers.
    pub decoder_hidden_layers: usize,
    /// Width of the hidden layers of the specular-albedo network.
    pub specular_hidden_width: usize,
    /// Number of its hidden layers.
    pub specular_hidden_layers: usize,
    /// Frequencies of γ(ω_r), the reflection-direction encoding of the specular-albedo network.
    pub direction_levels: usize,
    /// Negative slope of the LeakyReLU hidden activations.
    pub leaky_slope: f32,
    /// Roughness every point starts at, in (0.09, 0.99), set through the output bias of the BRDF network (or of
    /// its decoder); absent: the bias is drawn like the others, so r starts near 0.54.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_roughness: Option<f32>,
    /// The specular network's output every point starts at, set through its output bias: the grey s, in (0, 1),
    /// or in metallic–roughness the dielectric reflectance s_d, in (0, `dielectric_f0_max`); absent: the bias is
    /// drawn like the others, so the sigmoid starts near 0.5.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_specular_albedo: Option<f32>,
}

/// The serde default of [`MaterialConfig::dielectric_f0_max`].
fn default_dielectric_f0_max() -> f32 {
    crate::stage3::material::DIELECTRIC_F0_MAX
}

impl Stage3Config {
    /// Checks the stage-3 keys, naming the first that is out of range.
    pub(crate) fn validate(&self) -> std::result::Result<(), String> {
        let m = &self.material;
        let positive = [
            ("stage3.iterations", self.iterations as f64),
            ("stage3.batch_pixels", self.batch_pixels as f64),
            ("stage3.cone_samples", self.cone_samples as f64),
            ("stage3.checkpoint_every", self.checkpoint_every as f64),
            ("stage3.log_every", self.log_every as f64),
            ("stage3.learning_rate", f64::from(self.learning_rate)),
            (
                "stage3.grid_learning_rate",
                f64::from(self.grid_learning_rate),
            ),
            (
                "stage3.light_learning_rate",
                f64::from(self.light_learning_rate),
            ),
            (
                "stage3.shading_normal_scale",
                f64::from(self.shading_normal_scale),
            ),
            (
                "stage3.material.brdf_hidden_width",
                m.brdf_hidden_width as f64,
            ),
            (
                "stage3.material.specular_hidden_width",
                m.specular_hidden_width as f64,
            ),
        ];
        require_positive(&positive)?;
        if self.light_lobes < 4 || self.light_lobes % 2 == 1 {
            return Err(format!(
                "stage3.light_lobes must be even and at least 4, got {}",
                self.light_lobes
            ));
        }
        if !(self.kl_target > 0.0 && self.kl_target < 1.0) {
            return Err("stage3.kl_target must lie in (0, 1)".into());
        }
        if self.kl_weight.is_nan() || self.kl_weight < 0.0 {
            return Err("stage3.kl_weight must be non-negative".into());
        }
        if !(self.fresnel_f0 > 0.0 && self.fresnel_f0 <= 1.0) {
            return Err(format!(
                "stage3.fresnel_f0 must lie in (0, 1], got {}",
                self.fresnel_f0
            ));
        }
        if !(self.light_neutral_weight.is_finite() && self.light_neutral_weight >= 0.0) {
            return Err("stage3.light_neutral_weight must be a non-negative number".into());
        }
        if self.smoothness_weight.is_nan() || self.smoothness_weight < 0.0 {
            return Err("stage3.smoothness_weight must be non-negative".into());
        }
        if self.smoothness_weight > 0.0
            && (self.smoothness_offset.is_nan() || self.smoothness_offset <= 0.0)
        {
            return Err(
                "stage3.smoothness_offset must be positive when the smoothness loss is on".into(),
            );
        }
        if m.latent_dim > 0 && m.decoder_hidden_width == 0 {
            return Err(
                "stage3.material.decoder_hidden_width must be positive with a latent".into(),
            );
        }
        if m.encoding == EncodingKind::Hash {
            m.hash.validate("stage3.material.hash", false)?;
        }
        if m.leaky_slope.is_nan() || m.leaky_slope < 0.0 {
            return Err("stage3.material.leaky_slope must be non-negative".into());
        }
        if let Some(r) = m.initial_roughness
            && !(r > 0.09 && r < 0.99)
        {
            return Err(format!(
                "stage3.material.initial_roughness must lie in (0.09, 0.99), got {r}"
            ));
        }
        let specular_max = match m.parameterisation {
            MaterialParameterisation::Grey => 1.0,
            MaterialParameterisation::MetallicRoughness => {
                if !(self.specular_albedo && self.specular_albedo_sets_f0 && self.fresnel_f0 == 1.0)
                {
                    // F₀ = (1 − m)s_d + m·b is the reflectance at normal incidence only in that lobe.
                    return Err("stage3.material.parameterisation = \"metallic_roughness\" needs \
                                stage3.specular_albedo = true, stage3.specular_albedo_sets_f0 = true and \
                                stage3.fresnel_f0 = 1"
                        .into());
                }
                if !(m.dielectric_f0_max > 0.0 && m.dielectric_f0_max <= 1.0) {
                    return Err(format!(
                        "stage3.material.dielectric_f0_max must lie in (0, 1], got {}",
                        m.dielectric_f0_max
                    ));
                }
                m.dielectric_f0_max
            }
        };
        if let Some(s) = m.initial_specular_albedo
            && !(s > 0.0 && s < specular_max)
        {
            return Err(format!(
                "stage3.material.initial_specular_albedo must lie in (0, {specular_max}), got {s}"
            ));
        }
        Ok(())
    }
}
