//! The SDF network f(x) → (sdf, z): an encoding of x (hash grid or γ_L) followed by an MLP (METHOD.md §1.1).
//!
//! Input to the MLP: [x (3), hash-grid features] for the hash encoding, γ_L(x) (which starts with x) for the
//! frequency encoding; the geometric initialisation switches the encoding channels off at step 0, so the field
//! starts as the SDF of a sphere of `init_radius`.

use nn::{Activation, Mlp, MlpConfig, MlpInit, Parameter};
use rand::Rng;

use crate::config::SdfConfig;
use crate::encoding::{
    EncodedMlp, EncodedMlpWorkspace, PositionEncoding, PositionEncodingSpec, RAW_DIMS,
};
use crate::error::{NeusError, Result};

/// Softplus sharpness of the SDF MLP's hidden layers (NeuS: β = 100).
const SOFTPLUS_BETA: f32 = 100.0;

/// The SDF network's shape and where its parameters are.
#[derive(Clone, Debug)]
pub struct SdfField {
    net: EncodedMlp,
    feature_dim: usize,
}

/// Buffers of one SDF pass, reused across steps.
pub type SdfWorkspace = EncodedMlpWorkspace;

impl SdfField {
    /// Builds the field and appends its freshly initialised parameters to `params`.
    pub fn new(
        config: &SdfConfig,
        mlp_lr: f32,
        grid_lr: f32,
        params: &mut Vec<Parameter>,
        rng: &mut impl Rng,
    ) -> Result<Self> {
        let nn_err = |e: nn::NnError| NeusError::Config(format!("stage1.sdf: {e}"));
        let spec = PositionEncodingSpec::new(config.encoding, config.frequency_levels, config.hash);
        let mut position =
            PositionEncoding::new(spec, "sdf.grid", grid_lr, params, rng).map_err(nn_err)?;
        position.set_active_levels(config.hash_start_levels);
        let skip = (config.skip_layer > 0).then_some(config.skip_layer);
        let mlp_config = MlpConfig::neus(
            position.output_dim(),
            config.hidden_width,
            config.hidden_layers,
            1 + config.feature_dim,
            skip,
            Activation::Softplus {
                beta: SOFTPLUS_BETA,
            },
            config.weight_norm,
        );
        let mlp = Mlp::new(mlp_config).map_err(nn_err)?;
        let weights = mlp.init_params(
            MlpInit::Geometric {
                radius: config.init_radius,
                raw_dims: RAW_DIMS,
            },
            rng,
        );
        Ok(Self {
            net: EncodedMlp::new(position, mlp, weights, "sdf", mlp_lr, params),
            feature_dim: config.feature_dim,
        })
    }

    /// Width of one output row: 1 SDF value + the feature vector.
    pub fn output_dim(&self) -> usize {
        1 + self.feature_dim
    }

    /// Width of the feature vector z.
    pub fn feature_dim(&self) -> usize {
        self.feature_dim
    }

    /// Activates the first `levels` hash levels (no effect for the frequency encoding).
    pub fn set_active_levels(&mut self, levels: usize) {
        self.net.position_mut().set_active_levels(levels);
    }

    /// The cell edge of the finest active hash level (`None` for the frequency encoding, which has no cells).
    pub fn finest_active_cell_size(&self) -> Option<f64> {
        self.net.position().finest_active_cell_size()
    }

    /// The finite-difference step for normals: `cells` × the finest active hash cell, or `fixed` for γ_L.
    pub fn normal_step(&self, cells: f32, fixed: f32) -> f32 {
        self.finest_active_cell_size()
            .map_or(fixed, |cell| cells * cell as f32)
    }

    /// Evaluates `points` (`n × 3`) into `out` (`n × output_dim`), keeping what backward needs in `ws`.
    pub fn forward(
        &self,
        params: &[Parameter],
        points: &[f32],
        out: &mut [f32],
        ws: &mut SdfWorkspace,
    ) {
        self.net.forward(params, points, out, ws);
    }

    /// Back-propagates `d_out` (`n × output_dim`) through the last [`Self::forward`] on the same `points`,
    /// accumulating parameter gradients (positions get no gradient: normals come from finite differences).
    pub fn backward(
        &self,
        params: &mut [Parameter],
        points: &[f32],
        d_out: &[f32],
        ws: &mut SdfWorkspace,
    ) {
        self.net.backward(params, points, d_out, ws);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use rand::SeedableRng;

    fn field(preset: &str) -> (SdfField, Vec<Parameter>) {
        let config = Config::preset(preset).unwrap();
        let mut params = Vec::new();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        let field = SdfField::new(&config.stage1.sdf, 1e-3, 1e-2, &mut params, &mut rng).unwrap();
        (field, params)
    }

    #[test]
    fn both_presets_start_as_a_sphere_near_the_init_radius() {
        // The random-feature construction is only approximately |x| − r: with Softplus(100) every unit adds up to
        // ln 2/100, which shifts the zero level, and a 64-wide layer is lumpy. A NumPy transcription of the NeuS
        // formula (seed 0) puts the paper network's zero level at r = 0.32–0.40 with sdf(0) = −0.18, as here.
        for preset in ["fast", "paper"] {
            let (field, params) = field(preset);
            let directions = [
                [1.0f32, 0.0, 0.0],
                [0.0, -1.0, 0.0],
                [0.0, 0.6, 0.8],
                [-0.577, 0.577, 0.577],
            ];
            for dir in directions {
                let radii: Vec<f32> = (0..=100).map(|i| i as f32 * 0.01).collect();
                let points: Vec<f32> = radii.iter().flat_map(|r| dir.map(|c| c * r)).collect();
                let mut out = vec![0.0; radii.len() * field.output_dim()];
                field.forward(&params, &points, &mut out, &mut SdfWorkspace::default());
                let sdf: Vec<f32> = out
                    .chunks_exact(field.output_dim())
                    .map(|row| row[0])
                    .collect();
                assert!(
                    sdf[0] < -0.1 && sdf[100] > 0.2,
                    "{preset}: sdf {} at 0, {} at 1",
                    sdf[0],
                    sdf[100]
                );
                let crossing = sdf.iter().position(|&f| f > 0.0).map(|i| radii[i]).unwrap();
                assert!(
                    (0.25..0.65).contains(&crossing),
                    "{preset}: zero level along {dir:?} at r = {crossing}"
                );
            }
        }
    }

    #[test]
    fn backward_matches_finite_differences_of_a_weighted_output() {
        let (field, mut params) = field("fast");
        // Perturb the table so the grid's gradient path is exercised away from its zero initialisation.
        // Perturb the table and the MLP (whose geometric init switches the grid channels off) so the grid's gradient
        // path is exercised.
        for (i, v) in params[0].data.iter_mut().enumerate() {
            *v = ((i * 7919) % 1000) as f32 * 1e-4 - 0.05;
        }
        for (i, v) in params[1].data.iter_mut().enumerate() {
            *v += ((i * 104_729) % 1000) as f32 * 2e-4 - 0.1;
        }
        let points = [0.11f32, -0.23, 0.31, -0.4, 0.05, 0.2];
        let width = field.output_dim();
        let weights: Vec<f32> = (0..2 * width)
            .map(|i| ((i % 5) as f32 - 2.0) * 0.3)
            .collect();
        let loss = |params: &[Parameter]| {
            let mut out = vec![0.0; 2 * width];
            field.forward(params, &points, &mut out, &mut SdfWorkspace::default());
            out.iter()
                .zip(&weights)
                .map(|(o, w)| (*o as f64) * (*w as f64))
                .sum::<f64>()
        };
        let mut ws = SdfWorkspace::default();
        let mut out = vec![0.0; 2 * width];
        field.forward(&params, &points, &mut out, &mut ws);
        field.backward(&mut params, &points, &weights, &mut ws);
        let touched: Vec<usize> = params[0]
            .grad
            .iter()
            .enumerate()
            .filter(|(_, g)| g.abs() > 1e-4)
            .map(|(i, _)| i)
            .collect();
        assert!(!touched.is_empty(), "the grid receives gradient");
        for (p, idx) in [
            (0usize, touched[0]),
            (0, touched[touched.len() / 2]),
            (1, 5),
            (1, 100),
        ] {
            let analytic = params[p].grad[idx] as f64;
            let h = 1e-2f32;
            let mut plus = params.clone();
            plus[p].data[idx] += h;
            let mut minus = params.clone();
            minus[p].data[idx] -= h;
            let numeric = (loss(&plus) - loss(&minus)) / (2.0 * h as f64);
            assert!(
                (numeric - analytic).abs() < 2e-2 * (1.0 + analytic.abs()),
                "param {p}[{idx}]: analytic {analytic} numeric {numeric}"
            );
        }
    }
}
