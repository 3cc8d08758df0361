//! Run configuration: TOML with named presets (`fast`, the default, and `paper`).
//!
//! A user file overrides any subset of a preset's keys; the merged document must name only known keys
//! (unknown keys are errors, so a typo never silently falls back to a default). docs/CONFIG.md documents each key.

use serde::{Deserialize, Serialize};

use crate::error::{NeusError, Result};
use crate::sg::light::LightEncoding;

/// The built-in presets, by name.
pub const PRESETS: [(&str, &str); 2] = [
    ("fast", include_str!("../presets/fast.toml")),
    ("paper", include_str!("../presets/paper.toml")),
];

/// The whole configuration of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Stage 1: surface reconstruction.
    pub stage1: Stage1Config,
    /// Stage 2: light visibility and indirect illumination.
    pub stage2: Stage2Config,
    /// Stage 3: environment light and materials.
    pub stage3: Stage3Config,
}

/// Stage 1 (METHOD.md §1): optimisation and loss weights.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stage1Config {
    /// Optimiser steps.
    pub iterations: u64,
    /// Camera rays per step.
    pub batch_rays: usize,
    /// Base learning rate of the MLPs.
    pub learning_rate: f32,
    /// Base learning rate of the hash-grid table.
    pub grid_learning_rate: f32,
    /// Base learning rate of the NeuS variance.
    pub variance_learning_rate: f32,
    /// Upper bound on inv_s in units of the finest active hash level: inv_s ≤ cap / (cell edge), i.e. the
    /// logistic density is kept at least 1/cap of a cell wide (0: no bound beyond METHOD.md's clip; ignored by
    /// the frequency encoding).
    pub variance_cap_cells: f32,
    /// Linear warm-up steps of the learning-rate schedule.
    pub warmup_iterations: u64,
    /// Learning-rate factor reached at the last step by the cosine decay.
    pub final_lr_factor: f64,
    /// Step at which cos annealing reaches 1 (0: no annealing).
    pub anneal_end: u64,
    /// Weight of the surface-branch loss (which has λ_surf = 0.1 inside it, METHOD.md §1.9).
    pub surface_weight: f64,
    /// Weight of the eikonal loss.
    pub eikonal_weight: f64,
    /// Weight of the mask BCE loss (used only when training with masks).
    pub mask_weight: f64,
    /// With masks, what a partly covered pixel sees behind the object: off, nothing (NeuS: the pixel is Σ wᵢcᵢ,
    /// over black); on, one learned colour b for the whole capture, C = Σ wᵢcᵢ + (1 − O)·b, for captures whose
    /// backdrop shows through the silhouette pixels the masks keep (DTU's white table). Renders of such a run are
    /// over b. Ignored without masks, where the background field plays this part.
    pub learned_backdrop: bool,
    /// Initial value of the variance parameter v (inv_s = exp(10 v)).
    pub variance_init: f32,
    /// Extra uniform points in the unit sphere per step that get the eikonal loss (keeps unseen space regular).
    pub eikonal_random_points: usize,
    /// Weight of the boundary loss: the region of interest contains the object, so the SDF must be positive on
    /// its boundary sphere (0: off). Used only when training with masks: without them the scene (a table, a
    /// backdrop) crosses that sphere, and the loss makes the object swell into an opaque shell.
    pub boundary_weight: f64,
    /// Uniform points on the unit sphere per step that get the boundary loss.
    pub boundary_points: usize,
    /// Weight of the normal-consistency loss between each ray's surface sample and a point
    /// `normal_consistency_offset` away (0: off; not in the paper).
    pub normal_consistency_weight: f64,
    /// Distance (normalised space) between the two points of a normal-consistency pair.
    pub normal_consistency_offset: f32,
    /// Steps between checkpoints.
    pub checkpoint_every: u64,
    /// Steps between log records.
    pub log_every: u64,
    /// Steps between validation renders of one held-out view (0: none).
    pub validate_every: u64,
    /// The SDF field.
    pub sdf: SdfConfig,
    /// The colour heads.
    pub colour: ColourConfig,
    /// Ray sampling.
    pub sampler: SamplerConfig,
    /// The background field, used when training without masks.
    pub background: BackgroundConfig,
}

/// Which encoding of the position feeds a field's MLP (the SDF, the stage-2 fields, the material network).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EncodingKind {
    /// [x, multiresolution hash-grid features of x] (the `fast` preset; the SDF's levels switch on progressively).
    Hash,
    /// NeRF positional encoding γ_L(x) (the paper).
    Frequency,
}

/// A multiresolution hash grid over the unit sphere's bounding cube, the `hash` table of every field that has one
/// (METHOD.md §1.1): `levels` levels of `features` features, growing geometrically from `base_resolution` to
/// `finest_resolution` cells per edge, each level's table at most 2^`log2_table` rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HashGridSpec {
    /// Number of levels (0 only where a field may go without a grid).
    pub levels: usize,
    /// Features per level.
    pub features: usize,
    /// log2 of the largest table size per level.
    pub log2_table: u32,
    /// Resolution of the coarsest level.
    pub base_resolution: u32,
    /// Resolution of the finest level (sets the growth factor).
    pub finest_resolution: u32,
}

impl HashGridSpec {
    /// Half-width of the cube the grid covers: every field lives in the unit sphere of the normalised scene (the
    /// background field in its inverted coordinates, also inside it).
    pub const BOUND: f32 = 1.0;

    /// The grid's configuration for `nn::HashGrid`.
    pub fn grid_config(&self) -> nn::HashGridConfig {
        nn::HashGridConfig::from_resolutions(
            self.levels,
            self.features,
            self.log2_table,
            self.base_resolution,
            self.finest_resolution,
            Self::BOUND,
        )
    }

    /// The grid itself.
    pub fn build(&self) -> nn::Result<nn::HashGrid> {
        nn::HashGrid::new(self.grid_config())
    }

    /// Checks the spec found at `key` (such as `stage1.sdf.hash`); `levels = 0` passes only when `optional`.
    fn validate(&self, key: &str, optional: bool) -> std::result::Result<(), String> {
        if self.levels == 0 {
            return if optional {
                Ok(())
            } else {
                Err(format!("{key}.levels must be positive"))
            };
        }
        if self.features == 0 {
            return Err(format!("{key}.features must be positive"));
        }
        if !(1..=28).contains(&self.log2_table) {
            return Err(format!(
                "{key}.log2_table must be in 1..=28, got {}",
                self.log2_table
            ));
        }
        if self.base_resolution == 0 {
            return Err(format!("{key}.base_resolution must be positive"));
        }
        if self.finest_resolution < self.base_resolution {
            return Err(format!(
                "{key}.finest_resolution {} is below base_resolution {}",
                self.finest_resolution, self.base_resolution
            ));
        }
        Ok(())
    }
}

/// The sections whose hash grid run folders made before [`HashGridSpec`] spell as five flat `hash_*` keys.
const FLAT_HASH_SECTIONS: [(&str, &str); 6] = [
    ("stage1", "sdf"),
    ("stage1", "colour"),
    ("stage1", "background"),
    ("stage2", "visibility"),
    ("stage2", "indirect"),
    ("stage3", "material"),
];

/// Moves the flat keys `hash_levels`, `hash_features`, `hash_log2_table`, `hash_base_resolution` and
/// `hash_finest_resolution` of the sections that have a grid into their `hash` table, so that the config files
/// of earlier run folders and users still read.
fn upgrade_flat_hash_keys(document: &mut toml::Table) {
    for (stage, section) in FLAT_HASH_SECTIONS {
        let Some(toml::Value::Table(table)) = document
            .get_mut(stage)
            .and_then(|v| v.as_table_mut())
            .and_then(|t| t.get_mut(section))
        else {
            continue;
        };
        for key in [
            "levels",
            "features",
            "log2_table",
            "base_resolution",
            "finest_resolution",
        ] {
            if let Some(value) = table.remove(&format!("hash_{key}")) {
                let hash = table
                    .entry("hash")
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()));
                if let Some(hash) = hash.as_table_mut() {
                    hash.insert(key.to_owned(), value);
                }
            }
        }
    }
}

/// The SDF network (METHOD.md §1.1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SdfConfig {
    /// Encoding of the position.
    pub encoding: EncodingKind,
    /// Frequencies L of γ_L(x) (frequency encoding).
    pub frequency_levels: usize,
    /// The hash grid of x (hash encoding).
    pub hash: HashGridSpec,
    /// Levels active at step 0.
    pub hash_start_levels: usize,
    /// Steps between activating one more level (0: all active from the start).
    pub hash_level_every: u64,
    /// Width of the hidden layers.
    pub hidden_width: usize,
    /// Number of hidden layers.
    pub hidden_layers: usize,
    /// Layer whose input is concat(h, encoding)/√2 (0: no skip).
    pub skip_layer: usize,
    /// Weight normalisation on every layer.
    pub weight_norm: bool,
    /// Width of the feature vector z output beside the SDF value.
    pub feature_dim: usize,
    /// Radius of the sphere the geometric initialisation starts from.
    pub init_radius: f32,
    /// Finite-difference step of the normals, in cells of the finest active hash level (hash encoding).
    pub normal_step_cells: f32,
    /// Finite-difference step of the normals in normalised units (frequency encoding).
    pub normal_step: f32,
}

/// The colour heads (METHOD.md §1.3–1.4): volume colour, diffuse and specular.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ColourConfig {
    /// Width of the hidden layers.
    pub hidden_width: usize,
    /// Number of hidden layers.
    pub hidden_layers: usize,
    /// Frequencies of the direction encodings γ(d), γ(∇f), γ(ω_r).
    pub direction_levels: usize,
    /// The direction the volume colour sees: the ray's (NeuS) or its reflection about the normal.
    pub volume_direction: VolumeDirection,
    /// The volume colour is linear light, composited in linear light and put through the sRGB curve per pixel
    /// (sRGB data), as a camera integrates a pixel; off, sRGB values are composited (NeuS). Decides only where a
    /// ray is partly opaque: at a silhouette half covered, compositing sRGB values needs ~0.73 opacity for the
    /// recorded colour, so the fitted surface grows outward.
    pub linear_volume: bool,
    /// The colour heads' own hash grid of x, whose features join z in every head's input (`levels = 0`: none,
    /// the paper and NeuS: the colour sees the position only through x and the SDF's features).
    pub hash: HashGridSpec,
}

impl ColourConfig {
    /// The space of the volume colour head's values for data in `data` space.
    pub fn volume_space(&self, data: scene::image::ColourSpace) -> scene::image::ColourSpace {
        if self.linear_volume {
            scene::image::ColourSpace::Linear
        } else {
            data
        }
    }
}

/// The direction input of the volume colour c_vol.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum VolumeDirection {
    /// γ(d), the ray direction (NeuS, METHOD.md §1.3).
    #[default]
    View,
    /// γ(ω_r), the reflection of −d about n̂: highlights become a function of one direction (Ref-NeRF's
    /// parameterisation), and its gradient reaches the SDF through n̂.
    Reflection,
    /// Both γ(d) and γ(ω_r): the reflection's parameterisation where the normals are good, with the ray direction
    /// still there while they are not (early on, and on real captures whose view-dependence is not all mirror-like).
    Both,
}

impl VolumeDirection {
    /// Whether c_vol sees γ(d) and whether it sees γ(ω_r).
    pub fn uses(self) -> (bool, bool) {
        match self {
            Self::View => (true, false),
            Self::Reflection => (false, true),
            Self::Both => (true, true),
        }
    }

    /// How many direction encodings c_vol's input holds.
    pub fn encodings(self) -> usize {
        let (view, reflection) = self.uses();
        usize::from(view) + usize::from(reflection)
    }
}

/// The background field of scenes trained without masks (METHOD.md §1.5, with a hash grid in place of NeRF++'s
/// MLP; see `field::background`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BackgroundConfig {
    /// Samples per ray beyond the unit sphere (uniform in inverse distance).
    pub samples: usize,
    /// The hash grid over the inverted points.
    pub hash: HashGridSpec,
    /// Width of the hidden layers.
    pub hidden_width: usize,
    /// Number of hidden layers.
    pub hidden_layers: usize,
    /// Frequencies of the view-direction encoding.
    pub direction_levels: usize,
    /// Learning rate of the NeuS variance in runs with a background field (in place of
    /// `stage1.variance_learning_rate`): without masks the density must not sharpen before the background field
    /// has taken the background, or the object swells into an opaque shell.
    pub variance_learning_rate: f32,
    /// Factor on `stage1.learning_rate` and `stage1.grid_learning_rate` for every network (SDF, colour heads,
    /// background) in runs with a background field: at the full rates the background field learns a painted
    /// backdrop before the SDF has found the object, the object's surface dissolves and the background takes the
    /// whole image. Absent from run folders made before the key existed, which trained with 1.
    #[serde(default = "unit_factor")]
    pub learning_rate_scale: f32,
}

fn unit_factor() -> f32 {
    1.0
}

/// Ray sampling (METHOD.md §1.6 plus the occupancy grid).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SamplerConfig {
    /// Uniform samples over the unit-sphere chord.
    pub coarse_samples: usize,
    /// NeuS up-sampling steps.
    pub upsample_steps: u32,
    /// New samples per up-sampling step.
    pub samples_per_step: usize,
    /// Cells per axis of the occupancy grid (0: no grid, every coarse sample is evaluated).
    pub occupancy_resolution: usize,
    /// Steps between occupancy-grid updates.
    pub occupancy_update_every: u64,
    /// Extra band around the surface kept occupied, in units of the NeuS width 1/inv_s.
    pub occupancy_band: f32,
    /// Samples whose estimated weight is below this get no network evaluation (0: evaluate all).
    pub weight_threshold: f32,
}

/// How stage 2 marches secondary rays through the frozen SDF (METHOD.md §2.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MarchKind {
    /// 512 uniform samples, one NeuS up-sampling step to 32 samples, NeuS weights on those (the paper).
    Paper,
    /// Occupancy grid + sphere tracing to the first crossing, NeuS weights in a window around it.
    Fast,
}

/// The colour space stage 2 fits the indirect SGs in (METHOD.md §5 item 2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IndirectSpace {
    /// The stage-1 volume colour as it is (sRGB values for sRGB data): parity with the reference code.
    Stage1Output,
    /// Converted to linear RGB with γ⁻¹ when stage 1 fitted sRGB values, so stage 3 adds linear light to linear light.
    Linear,
}

/// Stage 2 (METHOD.md §2): the secondary-ray targets, the two fields and their optimisation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stage2Config {
    /// Optimiser steps.
    pub iterations: u64,
    /// Surface points per step (each with its secondary directions).
    pub batch_points: usize,
    /// Camera rays drawn once to build the pool of (point, direction) targets.
    pub pool_rays: usize,
    /// Base learning rate of the visibility MLP.
    pub learning_rate: f32,
    /// Base learning rate of the indirect MLP.
    pub indirect_learning_rate: f32,
    /// Base learning rate of the hash-grid tables.
    pub grid_learning_rate: f32,
    /// Linear warm-up steps of the learning-rate schedule.
    pub warmup_iterations: u64,
    /// Learning-rate factor reached at the last step by the cosine decay.
    pub final_lr_factor: f64,
    /// Steps between checkpoints.
    pub checkpoint_every: u64,
    /// Steps between log records.
    pub log_every: u64,
    /// Colour space of the indirect target.
    pub indirect_space: IndirectSpace,
    /// Secondary-ray march.
    pub march: Stage2MarchConfig,
    /// Visibility field V(x, ω).
    pub visibility: Stage2FieldConfig,
    /// Indirect-illumination field I(x) → 24 SGs.
    pub indirect: Stage2FieldConfig,
}

/// The secondary-ray march (METHOD.md §2.2; the `fast` rule is in `stage2::march`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stage2MarchConfig {
    /// `paper` or `fast`.
    pub kind: MarchKind,
    /// Length of a secondary ray in normalised units (METHOD.md: 1).
    pub length: f32,
    /// The march starts this many NeuS widths 1/inv_s off the surface along the normal.
    pub start_offset_widths: f32,
    /// Paper: uniform coarse samples.
    pub coarse_samples: usize,
    /// Paper: importance samples of the single up-sampling step.
    pub importance_samples: usize,
    /// Paper: length of the last section.
    pub last_section: f32,
    /// Fast: half-width of the window around the crossing, in NeuS widths 1/inv_s.
    pub window_widths: f32,
    /// Fast: samples in the window.
    pub window_samples: usize,
}

/// One stage-2 field: encoding of x, then an MLP of ReLU hidden layers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stage2FieldConfig {
    /// Encoding of the position.
    pub encoding: EncodingKind,
    /// Frequencies L of γ_L(x) (frequency encoding).
    pub frequency_levels: usize,
    /// The hash grid of x (hash encoding).
    pub hash: HashGridSpec,
    /// Frequencies of γ(ω) (visibility only; ignored by the indirect field).
    pub direction_levels: usize,
    /// Width of the hidden layers.
    pub hidden_width: usize,
    /// Number of hidden layers.
    pub hidden_layers: usize,
}

impl Config {
    /// The named preset.
    pub fn preset(name: &str) -> Result<Self> {
        Self::from_toml(name, None)
    }

    /// The named preset with `overrides` (the text of a user's TOML file, named `source` in errors) merged over it.
    pub fn from_toml(preset: &str, overrides: Option<(&str, &str)>) -> Result<Self> {
        let base_text = PRESETS
            .iter()
            .find(|(n, _)| *n == preset)
            .map(|(_, t)| *t)
            .ok_or_else(|| {
                let names: Vec<&str> = PRESETS.iter().map(|(n, _)| *n).collect();
                NeusError::Config(format!(
                    "unknown preset `{preset}` (known: {})",
                    names.join(", ")
                ))
            })?;
        let mut base: toml::Table = toml::from_str(base_text)
            .map_err(|e| NeusError::Config(format!("built-in preset {preset}: {e}")))?;
        if let Some((source, text)) = overrides {
            let mut user: toml::Table =
                toml::from_str(text).map_err(|e| NeusError::Config(format!("{source}: {e}")))?;
            upgrade_flat_hash_keys(&mut user);
            merge(&mut base, user);
        }
        let source = overrides.map_or_else(|| format!("preset {preset}"), |(s, _)| s.to_owned());
        let config: Config = toml::Value::Table(base)
            .try_into()
            .map_err(|e: toml::de::Error| NeusError::Config(format!("{source}: {e}")))?;
        config
            .validate()
            .map_err(|m| NeusError::Config(format!("{source}: {m}")))?;
        Ok(config)
    }

    /// The configuration as TOML (written to the run folder).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a Config always serialises")
    }

    fn validate(&self) -> std::result::Result<(), String> {
        let s = &self.stage1;
        let positive = [
            ("stage1.iterations", s.iterations as f64),
            ("stage1.batch_rays", s.batch_rays as f64),
            ("stage1.checkpoint_every", s.checkpoint_every as f64),
            ("stage1.log_every", s.log_every as f64),
            ("stage1.sdf.hidden_width", s.sdf.hidden_width as f64),
            ("stage1.sdf.hidden_layers", s.sdf.hidden_layers as f64),
            ("stage1.sdf.feature_dim", s.sdf.feature_dim as f64),
            ("stage1.colour.hidden_width", s.colour.hidden_width as f64),
            (
                "stage1.sampler.coarse_samples",
                s.sampler.coarse_samples as f64,
            ),
        ];
        for (key, value) in positive {
            if value <= 0.0 {
                return Err(format!("{key} must be positive"));
            }
        }
        if s.sampler.coarse_samples < 2 {
            return Err("stage1.sampler.coarse_samples must be at least 2".into());
        }
        if s.sdf.skip_layer > s.sdf.hidden_layers {
            return Err(format!(
                "stage1.sdf.skip_layer {} is beyond the {} hidden layers",
                s.sdf.skip_layer, s.sdf.hidden_layers
            ));
        }
        if s.sdf.encoding == EncodingKind::Hash {
            s.sdf.hash.validate("stage1.sdf.hash", false)?;
            if s.sdf.hash_start_levels == 0 {
                return Err("stage1.sdf.hash_start_levels must be positive".into());
            }
        }
        s.colour.hash.validate("stage1.colour.hash", true)?;
        s.background
            .hash
            .validate("stage1.background.hash", false)?;
        if s.sampler.occupancy_resolution > 0
            && (s.sampler.occupancy_update_every == 0
                || !s
                    .checkpoint_every
                    .is_multiple_of(s.sampler.occupancy_update_every))
        {
            // Resuming recomputes the grid from the checkpointed SDF; that equals the uninterrupted run only
            // when every checkpoint falls on an update step.
            return Err("stage1.checkpoint_every must be a multiple of stage1.sampler.occupancy_update_every".into());
        }
        if !(s.normal_consistency_weight >= 0.0
            && s.normal_consistency_offset > 0.0
            && s.normal_consistency_offset.is_finite())
        {
            return Err("stage1.normal_consistency_weight must be ≥ 0 and stage1.normal_consistency_offset > 0".into());
        }
        if !(s.variance_cap_cells >= 0.0 && s.variance_cap_cells.is_finite()) {
            return Err("stage1.variance_cap_cells must be ≥ 0 (0: off)".into());
        }
        if !(s.learning_rate > 0.0 && s.grid_learning_rate > 0.0 && s.variance_learning_rate >= 0.0)
        {
            return Err("stage1 learning rates must be positive".into());
        }
        let scale = s.background.learning_rate_scale;
        if !(scale > 0.0 && scale.is_finite()) {
            return Err(format!(
                "stage1.background.learning_rate_scale must be positive, got {scale}"
            ));
        }
        self.validate_stage2()?;
        self.stage3.validate()
    }
}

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
    /// s depends on x only instead of (x, ω_r) (METHOD.md §5.1).
    pub view_independent_specular_albedo: bool,
    /// Weight of the KL sparsity loss on the BRDF latent (used only with `material.latent_dim` > 0).
    pub kl_weight: f64,
    /// Target activation ρ of the KL sparsity loss.
    pub kl_target: f64,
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
    /// The largest dielectric reflectance at normal incidence of metallic–roughness, s_d = this·σ, in (0, 1]:
    /// 0.08 covers the dielectrics up to η ≈ 1.79 (METHOD.md §3.3); 1 lets a dielectric take any grey F₀, such
    /// as the synthetic scenes' coated colours with F₀ = 0.3. Absent: 0.08.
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
    /// or in metallic–roughness the dielectric reflectance s_d, in (0, 0.08); absent: the bias is drawn like the
    /// others, so the sigmoid starts near 0.5.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_specular_albedo: Option<f32>,
}

/// The serde default of [`MaterialConfig::dielectric_f0_max`].
fn default_dielectric_f0_max() -> f32 {
    crate::stage3::material::DIELECTRIC_F0_MAX
}

impl Stage3Config {
    fn validate(&self) -> std::result::Result<(), String> {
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
        for (key, value) in positive {
            if value.is_nan() || value <= 0.0 {
                return Err(format!("{key} must be positive"));
            }
        }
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

impl Config {
    fn validate_stage2(&self) -> std::result::Result<(), String> {
        let s = &self.stage2;
        let m = &s.march;
        let positive = [
            ("stage2.iterations", s.iterations as f64),
            ("stage2.batch_points", s.batch_points as f64),
            ("stage2.pool_rays", s.pool_rays as f64),
            ("stage2.checkpoint_every", s.checkpoint_every as f64),
            ("stage2.log_every", s.log_every as f64),
            ("stage2.learning_rate", s.learning_rate as f64),
            (
                "stage2.indirect_learning_rate",
                s.indirect_learning_rate as f64,
            ),
            ("stage2.grid_learning_rate", s.grid_learning_rate as f64),
            ("stage2.march.length", m.length as f64),
            ("stage2.march.last_section", m.last_section as f64),
            (
                "stage2.march.importance_samples",
                m.importance_samples as f64,
            ),
            ("stage2.march.window_widths", m.window_widths as f64),
            ("stage2.march.window_samples", m.window_samples as f64),
            (
                "stage2.visibility.hidden_width",
                s.visibility.hidden_width as f64,
            ),
            (
                "stage2.indirect.hidden_width",
                s.indirect.hidden_width as f64,
            ),
        ];
        for (key, value) in positive {
            if value.is_nan() || value <= 0.0 {
                return Err(format!("{key} must be positive"));
            }
        }
        if m.coarse_samples < 2 {
            return Err("stage2.march.coarse_samples must be at least 2".into());
        }
        if m.start_offset_widths.is_nan() || m.start_offset_widths < 0.0 {
            return Err("stage2.march.start_offset_widths must be >= 0".into());
        }
        for (name, f) in [("visibility", &s.visibility), ("indirect", &s.indirect)] {
            if f.encoding == EncodingKind::Hash {
                f.hash.validate(&format!("stage2.{name}.hash"), false)?;
            }
        }
        Ok(())
    }
}

/// Recursively overwrites `base` with `user` (tables merge key by key; other values replace).
fn merge(base: &mut toml::Table, user: toml::Table) {
    for (key, value) in user {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(b)), toml::Value::Table(u)) => merge(b, u),
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_parse_and_differ_where_the_paper_does() {
        let fast = Config::preset("fast").unwrap();
        let paper = Config::preset("paper").unwrap();
        assert_eq!(fast.stage1.sdf.encoding, EncodingKind::Hash);
        assert_eq!(paper.stage1.sdf.encoding, EncodingKind::Frequency);
        assert_eq!(
            (
                paper.stage1.sdf.hidden_layers,
                paper.stage1.sdf.hidden_width
            ),
            (8, 256)
        );
        assert_eq!(paper.stage1.iterations, 300_000);
        assert_eq!(
            paper.stage1.sampler.upsample_steps * paper.stage1.sampler.samples_per_step as u32,
            64
        );
    }

    #[test]
    fn a_hash_grid_is_one_table_and_the_flat_keys_of_older_files_still_read() {
        let new = "[stage1.sdf]\nhash.levels = 12\nhash.finest_resolution = 1024\n\n[stage3.material]\nhash = { levels = 4, features = 4, log2_table = 15, base_resolution = 8, finest_resolution = 64 }\n";
        let old = "[stage1.sdf]\nhash_levels = 12\nhash_finest_resolution = 1024\n\n[stage3.material]\nhash_levels = 4\nhash_features = 4\nhash_log2_table = 15\nhash_base_resolution = 8\nhash_finest_resolution = 64\n";
        let a = Config::from_toml("fast", Some(("new.toml", new))).unwrap();
        let b = Config::from_toml("fast", Some(("old.toml", old))).unwrap();
        assert_eq!(a, b);
        let fast = Config::preset("fast").unwrap();
        assert_eq!(
            a.stage1.sdf.hash,
            HashGridSpec {
                levels: 12,
                finest_resolution: 1024,
                ..fast.stage1.sdf.hash
            }
        );
        assert_eq!(a.stage3.material.hash.features, 4);
        // What a run folder holds reads back to the same configuration.
        let again = Config::from_toml("fast", Some(("config.toml", &a.to_toml()))).unwrap();
        assert_eq!(again, a);
        let grid = a.stage1.sdf.hash.build().unwrap();
        assert_eq!((grid.config().levels, grid.config().bound), (12, HashGridSpec::BOUND));
        for (text, message) in [
            (
                "[stage2.visibility]\nhash.finest_resolution = 4\n",
                "stage2.visibility.hash.finest_resolution 4 is below base_resolution 16",
            ),
            (
                "[stage1.sdf]\nhash.levels = 0\n",
                "stage1.sdf.hash.levels must be positive",
            ),
            (
                "[stage3.material]\nhash.log2_table = 40\n",
                "stage3.material.hash.log2_table must be in 1..=28, got 40",
            ),
            ("[stage1.sdf]\nhash.level = 3\n", "unknown field `level`"),
        ] {
            let err = Config::from_toml("fast", Some(("my.toml", text)))
                .unwrap_err()
                .to_string();
            assert!(err.contains("my.toml") && err.contains(message), "{err}");
        }
        // The colour heads may go without a grid of their own.
        assert_eq!(fast.stage1.colour.hash.levels, 0);
    }

    #[test]
    fn overrides_merge_and_unknown_keys_are_rejected() {
        let c =
            Config::from_toml("fast", Some(("my.toml", "[stage1]\niterations = 77\n"))).unwrap();
        assert_eq!(c.stage1.iterations, 77);
        assert_eq!(
            c.stage1.batch_rays,
            Config::preset("fast").unwrap().stage1.batch_rays
        );
        let err =
            Config::from_toml("fast", Some(("my.toml", "[stage1]\niteratons = 77\n"))).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.contains("my.toml") && msg.contains("iteratons"),
            "{msg}"
        );
        let err = Config::preset("slow").unwrap_err().to_string();
        assert!(err.contains("unknown preset `slow`"), "{err}");
        let err =
            Config::from_toml("fast", Some(("b.toml", "[stage1]\nbatch_rays = 0\n"))).unwrap_err();
        assert!(
            err.to_string().contains("batch_rays must be positive"),
            "{err}"
        );
        let err = Config::from_toml(
            "fast",
            Some(("c.toml", "[stage1.background]\nlearning_rate_scale = 0\n")),
        )
        .unwrap_err();
        assert!(
            err.to_string()
                .contains("stage1.background.learning_rate_scale must be positive"),
            "{err}"
        );
        for (key, value, message) in [
            (
                "initial_roughness",
                "0.05",
                "must lie in (0.09, 0.99), got 0.05",
            ),
            (
                "initial_specular_albedo",
                "0.1",
                "must lie in (0, 0.08), got 0.1",
            ),
        ] {
            let text = format!("[stage3.material]\n{key} = {value}\n");
            let err = Config::from_toml("fast", Some(("m.toml", &text)))
                .unwrap_err()
                .to_string();
            assert!(
                err.contains(&format!("stage3.material.{key} {message}")),
                "{err}"
            );
        }
    }

    #[test]
    fn the_shipped_example_configs_merge_over_both_presets() {
        // (file, its text, normal-consistency weight, volume direction, linear volume, rays a step)
        for (name, text, consistency, direction, linear, rays) in [
            (
                "configs/smooth-glossy.toml",
                include_str!("../../../configs/smooth-glossy.toml"),
                2.0,
                VolumeDirection::Both,
                false,
                512,
            ),
            (
                "configs/glossy-surface.toml",
                include_str!("../../../configs/glossy-surface.toml"),
                2.0,
                VolumeDirection::Both,
                true,
                2048,
            ),
            (
                "configs/real-capture.toml",
                include_str!("../../../configs/real-capture.toml"),
                0.0,
                VolumeDirection::View,
                true,
                1024,
            ),
            (
                "configs/real-capture-unmasked.toml",
                include_str!("../../../configs/real-capture-unmasked.toml"),
                0.0,
                VolumeDirection::View,
                true,
                2048,
            ),
        ] {
            for preset in ["fast", "paper"] {
                let c = Config::from_toml(preset, Some((name, text))).unwrap();
                assert_eq!(c.stage1.normal_consistency_weight, consistency, "{name}");
                assert_eq!(c.stage1.colour.volume_direction, direction, "{name}");
                assert_eq!(c.stage1.colour.linear_volume, linear, "{name}");
                assert_eq!(c.stage1.batch_rays, rays, "{name}");
            }
        }
    }

    #[test]
    fn stage2_presets_follow_the_paper_where_they_say_so() {
        let paper = Config::preset("paper").unwrap().stage2;
        assert_eq!(paper.march.kind, MarchKind::Paper);
        assert_eq!(
            (paper.march.coarse_samples, paper.march.importance_samples),
            (512, 32)
        );
        assert_eq!((paper.iterations, paper.warmup_iterations), (10_000, 1000));
        assert_eq!(
            (paper.indirect.hidden_layers, paper.indirect.hidden_width),
            (4, 512)
        );
        let fast = Config::preset("fast").unwrap().stage2;
        assert_eq!(fast.march.kind, MarchKind::Fast);
        let err = Config::from_toml(
            "fast",
            Some(("s2.toml", "[stage2.march]\nkind = \"slow\"\n")),
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("s2.toml") && err.contains("slow"), "{err}");
        let err = Config::from_toml("fast", Some(("s2.toml", "[stage2]\nbatch_point = 3\n")))
            .unwrap_err()
            .to_string();
        assert!(err.contains("batch_point"), "{err}");
    }

    #[test]
    fn resolved_config_round_trips_through_toml() {
        let c = Config::preset("fast").unwrap();
        let again: Config = toml::from_str(&c.to_toml()).unwrap();
        assert_eq!(c, again);
    }

    #[test]
    fn stage3_presets_follow_the_paper_and_bad_stage3_keys_are_named() {
        let paper = Config::preset("paper").unwrap().stage3;
        assert_eq!((paper.iterations, paper.warmup_iterations), (40_000, 5000));
        assert_eq!((paper.light_lobes, paper.cone_samples), (128, 32));
        assert_eq!(
            (paper.material.latent_dim, paper.material.brdf_hidden_width),
            (32, 512)
        );
        assert!(paper.sai_on_direct && !paper.view_independent_specular_albedo);
        assert_eq!(paper.kl_weight, 0.01);
        let err = Config::from_toml(
            "fast",
            Some(("s3.toml", "[stage3]\nsai_on_directt = false\n")),
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("s3.toml") && err.contains("sai_on_directt"),
            "{err}"
        );
        let err = Config::from_toml("fast", Some(("s3.toml", "[stage3]\nlight_lobes = 7\n")))
            .unwrap_err()
            .to_string();
        assert!(err.contains("stage3.light_lobes"), "{err}");
        let c = Config::from_toml(
            "fast",
            Some((
                "s3.toml",
                "[stage3]\nview_independent_specular_albedo = true\n",
            )),
        )
        .unwrap();
        assert!(c.stage3.view_independent_specular_albedo);
    }

    #[test]
    fn the_material_parameterisation_defaults_to_grey_and_metallic_needs_its_lobe() {
        let fast = Config::preset("fast").unwrap().stage3;
        let paper = Config::preset("paper").unwrap().stage3;
        assert_eq!(
            fast.material.parameterisation,
            MaterialParameterisation::MetallicRoughness
        );
        assert_eq!(
            paper.material.parameterisation,
            MaterialParameterisation::Grey
        );
        // A configuration written before the key existed reads as grey.
        let mut table: toml::Table =
            toml::from_str(&toml::to_string(&fast.material).unwrap()).unwrap();
        assert!(table.remove("parameterisation").is_some());
        let old: MaterialConfig = toml::from_str(&toml::to_string(&table).unwrap()).unwrap();
        assert_eq!(old.parameterisation, MaterialParameterisation::Grey);
        assert_eq!(old.dielectric_f0_max, 0.08);
        let grey =
            "[stage3.material]\nparameterisation = \"grey\"\ninitial_specular_albedo = 0.5\n";
        assert!(Config::from_toml("fast", Some(("g.toml", grey))).is_ok());
        let err = Config::from_toml(
            "paper",
            Some((
                "p.toml",
                "[stage3.material]\nparameterisation = \"metallic_roughness\"\n",
            )),
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains(
                "needs stage3.specular_albedo = true, stage3.specular_albedo_sets_f0 = true"
            ),
            "{err}"
        );
        let err = Config::from_toml(
            "fast",
            Some((
                "p.toml",
                "[stage3.material]\nparameterisation = \"metal\"\n",
            )),
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("p.toml") && err.contains("metal"), "{err}");
        let wide = "[stage3.material]\ndielectric_f0_max = 1.0\ninitial_specular_albedo = 0.3\n";
        assert!(Config::from_toml("fast", Some(("w.toml", wide))).is_ok());
        let err = Config::from_toml(
            "fast",
            Some(("w.toml", "[stage3.material]\ndielectric_f0_max = 1.5\n")),
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("stage3.material.dielectric_f0_max must lie in (0, 1], got 1.5"),
            "{err}"
        );
    }
}
