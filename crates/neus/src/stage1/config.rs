//! Stage 1's configuration (`[stage1]` and its tables: the SDF, the colour heads, the sampler, the background),
//! beside the trainer it configures; the presets that fill it are `crates/neus/presets/`, docs/CONFIG.md says
//! what each key does.

use serde::{Deserialize, Serialize};

use crate::config::{EncodingKind, HashGridSpec, require_positive};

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

impl Stage1Config {
    /// Checks the stage-1 keys, naming the first that is out of range.
    pub(crate) fn validate(&self) -> std::result::Result<(), String> {
        let s = self;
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
        require_positive(&positive)?;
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
        Ok(())
    }
}
