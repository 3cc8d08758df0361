//! Stage 2's configuration (`[stage2]`: the marched targets and the two fields), beside the trainer it configures;
//! docs/CONFIG.md says what each key does.

use serde::{Deserialize, Serialize};

use crate::config::{EncodingKind, HashGridSpec, require_positive};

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

impl Stage2Config {
    /// Checks the stage-2 keys, naming the first that is out of range.
    pub(crate) fn validate(&self) -> std::result::Result<(), String> {
        let s = self;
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
        require_positive(&positive)?;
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
