//! The stage-1 model: SDF field, colour heads and the NeuS variance, with one parameter list for Adam and
//! checkpoints.

use nn::{Parameter, TensorView};
use rand::SeedableRng;

use crate::config::Stage1Config;
use crate::error::Result;
use crate::field::{BackgroundField, ColourHeads, SdfField};
use crate::render::alpha::InvS;
use crate::render::srgb::SurfaceCurve;

/// Everything stage 1 trains.
#[derive(Clone, Debug)]
pub struct Stage1Model {
    /// The configuration it was built from.
    pub config: Stage1Config,
    /// f(x) → (sdf, z).
    pub sdf: SdfField,
    /// Volume, diffuse and specular colour heads.
    pub heads: ColourHeads,
    /// What lies outside the unit sphere, for runs trained without masks (`None` with masks).
    pub background: Option<BackgroundField>,
    /// The learned backdrop colour's parameter (`stage1.learned_backdrop`, runs with masks only).
    backdrop: Option<usize>,
    /// All trainable values, in a fixed order (the checkpoint and optimiser order).
    pub params: Vec<Parameter>,
    variance: usize,
}

/// Prefix of the background field's parameter names, by which a checkpoint shows that it has one.
const BACKGROUND_PREFIX: &str = "background.";

impl Stage1Model {
    /// A freshly initialised model (deterministic for `seed`), without a background field.
    pub fn new(config: &Stage1Config, seed: u64) -> Result<Self> {
        Self::build(config, seed, false)
    }

    /// A freshly initialised model with a background field (its parameters come after all the others, so the
    /// object's fields start exactly as in [`Self::new`]).
    pub fn with_background(config: &Stage1Config, seed: u64) -> Result<Self> {
        Self::build(config, seed, true)
    }

    fn build(config: &Stage1Config, seed: u64, background: bool) -> Result<Self> {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
        let mut params = Vec::new();
        let rate_scale = if background {
            config.background.learning_rate_scale
        } else {
            1.0
        };
        let (learning_rate, grid_learning_rate) = (
            config.learning_rate * rate_scale,
            config.grid_learning_rate * rate_scale,
        );
        let sdf = SdfField::new(
            &config.sdf,
            learning_rate,
            grid_learning_rate,
            &mut params,
            &mut rng,
        )?;
        let heads = ColourHeads::new(
            &config.colour,
            config.sdf.feature_dim,
            config.sdf.weight_norm,
            learning_rate,
            grid_learning_rate,
            &mut params,
            &mut rng,
        )?;
        let variance_rate = if background {
            config.background.variance_learning_rate
        } else {
            config.variance_learning_rate
        };
        let variance = push_vector(
            &mut params,
            ("variance", "value"),
            vec![config.variance_init],
            variance_rate,
        );
        // Logits of b: 0 starts it at mid-grey.
        let backdrop = (config.learned_backdrop && !background).then(|| {
            push_vector(
                &mut params,
                ("backdrop", "rgb"),
                vec![0.0; 3],
                learning_rate,
            )
        });
        let background = if background {
            Some(BackgroundField::new(
                &config.background,
                learning_rate,
                grid_learning_rate,
                &mut params,
                &mut rng,
            )?)
        } else {
            None
        };
        let mut model = Self {
            config: config.clone(),
            sdf,
            heads,
            background,
            backdrop,
            params,
            variance,
        };
        model.set_step(0);
        Ok(model)
    }

    /// Reads a trained model from a checkpoint written by [`crate::stage1::Trainer::save`] (with a background
    /// field when the checkpoint has one); returns it with the number of steps it was trained for (its
    /// progressive levels set accordingly).
    pub fn load(config: &Stage1Config, path: &std::path::Path) -> Result<(Self, u64)> {
        let checkpoint_error = |e| crate::trainer::checkpoint_error(path, e);
        let names = nn::checkpoint::tensor_names(path).map_err(checkpoint_error)?;
        let background = names.iter().any(|n| n.starts_with(BACKGROUND_PREFIX));
        let mut model = Self::build(config, 0, background)?;
        let mut adam = nn::Adam::new(
            nn::AdamConfig::default(),
            nn::LrSchedule::constant(),
            &model.params,
        );
        nn::checkpoint::load(path, &mut model.params, &mut adam).map_err(checkpoint_error)?;
        model.set_step(adam.step);
        Ok((model, adam.step))
    }

    /// The occupancy grid the sampler uses, built from the current SDF (`None` when the configuration has none).
    pub fn occupancy_grid(&self) -> Option<crate::occupancy::OccupancyGrid> {
        let sampler = &self.config.sampler;
        (sampler.occupancy_resolution > 0).then(|| {
            let mut grid = crate::occupancy::OccupancyGrid::new(sampler.occupancy_resolution);
            let values = self.sdf_values(&grid.cell_centres());
            grid.update_from_sdf(&values, sampler.occupancy_band / self.inv_s().value);
            grid
        })
    }

    /// Whether a rendered pixel goes through `curve` after compositing: the volume colour is linear light
    /// (`stage1.colour.linear_volume`) and the data sRGB.
    pub fn encodes_pixels(&self, curve: SurfaceCurve) -> bool {
        self.config.colour.linear_volume && curve == SurfaceCurve::Srgb
    }

    /// The learned backdrop colour b = sigmoid(θ), in the volume colour's space (`None` when the run has none).
    pub fn backdrop_colour(&self) -> Option<[f32; 3]> {
        self.backdrop.map(|i| {
            std::array::from_fn(|ch| crate::render::math::sigmoid(self.params[i].data[ch]))
        })
    }

    /// Adds ∂L/∂θ of the backdrop to its gradient, from ∂L/∂b of every ray that saw it: Σ_rays ∂L/∂b · b(1 − b).
    fn add_backdrop_grad(&mut self, d_backdrop: &[[f32; 3]]) {
        let (Some(index), Some(b)) = (self.backdrop, self.backdrop_colour()) else {
            return;
        };
        for ch in 0..3 {
            let sum: f64 = d_backdrop.iter().map(|d| f64::from(d[ch])).sum();
            self.params[index].grad[ch] += (sum * f64::from(b[ch] * (1.0 - b[ch]))) as f32;
        }
    }

    /// Writes into `out` the per-ray colour behind the object for rays `origins`/`dirs`: the background field's,
    /// or the learned backdrop's. Returns false, leaving `out` alone, when there is neither (black).
    pub fn behind_object(
        &self,
        origins: &[[f32; 3]],
        dirs: &[[f32; 3]],
        jitter: Option<&[f32]>,
        out: &mut Vec<[f32; 3]>,
        ws: &mut crate::field::BackgroundWorkspace,
    ) -> bool {
        if let Some(background) = &self.background {
            out.resize(origins.len(), [0.0; 3]);
            background.forward(&self.params, origins, dirs, jitter, out, ws);
            true
        } else if let Some(b) = self.backdrop_colour() {
            out.clear();
            out.resize(origins.len(), b);
            true
        } else {
            false
        }
    }

    /// Backward of [`Self::behind_object`]: accumulates the parameter gradients of whatever it evaluated from
    /// ∂L/∂(colour behind) per ray.
    pub fn behind_object_backward(
        &mut self,
        d_behind: &[[f32; 3]],
        ws: &mut crate::field::BackgroundWorkspace,
    ) {
        if let Some(background) = &self.background {
            background.backward(&mut self.params, d_behind, ws);
        } else {
            self.add_backdrop_grad(d_behind);
        }
    }

    /// inv_s = exp(10 v) (clipped) and its derivative with respect to v.
    pub fn inv_s(&self) -> InvS<f32> {
        InvS::from_variance(self.params[self.variance].data[0])
    }

    /// Projects the variance parameter onto `stage1.variance_cap_cells`'s bound at the current levels. Early on
    /// only coarse levels are active, and a density sharper than their cells lets inv_s run away (the
    /// textured-mid scene reached inv_s ≈ 1000 at step 500 with 58-cell levels and then diverged); the bound rises
    /// with each level, so a model that sharpens at the pace its grid resolves never meets it.
    pub fn clamp_variance(&mut self) {
        let cap = self.config.variance_cap_cells as f64;
        if let (true, Some(cell)) = (cap > 0.0, self.sdf.finest_active_cell_size()) {
            let v_max = ((cap / cell).ln() / crate::render::alpha::VARIANCE_SCALE) as f32;
            let v = &mut self.params[self.variance].data[0];
            *v = v.min(v_max);
        }
    }

    /// Adds ∂L/∂v to the variance gradient.
    pub fn add_variance_grad(&mut self, d_v: f64) {
        self.params[self.variance].grad[0] += d_v as f32;
    }

    /// Activates the hash levels the progressive schedule allows at step `step`.
    pub fn set_step(&mut self, step: u64) {
        let sdf = &self.config.sdf;
        let levels = match step.checked_div(sdf.hash_level_every) {
            Some(added) => sdf.hash_start_levels + added as usize,
            None => sdf.hash.levels,
        };
        self.sdf.set_active_levels(levels);
    }

    /// The SDF at `points` (forward only, in batches), e.g. for the occupancy grid and marching cubes.
    pub fn sdf_values(&self, points: &[[f32; 3]]) -> Vec<f32> {
        const BATCH: usize = 1 << 16;
        let width = self.sdf.output_dim();
        let mut values = Vec::with_capacity(points.len());
        let mut out = vec![0.0; BATCH * width];
        let mut ws = crate::field::SdfWorkspace::default();
        for chunk in points.chunks(BATCH) {
            let flat = chunk.as_flattened();
            let out = &mut out[..chunk.len() * width];
            self.sdf.forward(&self.params, flat, out, &mut ws);
            values.extend(out.chunks_exact(width).map(|row| row[0]));
        }
        values
    }

    /// Finite-difference step of the normals at the current level schedule.
    pub fn normal_step(&self) -> f32 {
        self.sdf.normal_step(
            self.config.sdf.normal_step_cells,
            self.config.sdf.normal_step,
        )
    }
}

/// Appends a dense parameter of one tensor, named (parameter, tensor), and returns its index.
fn push_vector(
    params: &mut Vec<Parameter>,
    (name, tensor): (&str, &str),
    values: Vec<f32>,
    lr: f32,
) -> usize {
    let view = TensorView {
        name: tensor.into(),
        shape: vec![values.len()],
        offset: 0,
    };
    params.push(Parameter::dense(name, values, vec![view], lr));
    params.len() - 1
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    #[test]
    fn the_variance_cap_follows_the_finest_active_level() {
        let mut config = Config::preset("fast").unwrap().stage1;
        config.sdf.hash.log2_table = 12;
        config.variance_cap_cells = 4.0;
        let mut model = Stage1Model::new(&config, 0).unwrap();
        let variance = model.variance;
        let capped_at = |model: &mut Stage1Model, step: u64| {
            model.set_step(step);
            model.params[variance].data[0] = 2.0;
            model.clamp_variance();
            let cell = model.sdf.finest_active_cell_size().unwrap();
            (model.inv_s().value as f64, 4.0 / cell)
        };
        let (early, early_cap) = capped_at(&mut model, 0);
        let (late, late_cap) = capped_at(&mut model, 10 * config.sdf.hash_level_every);
        assert!(
            (early / early_cap - 1.0).abs() < 1e-4,
            "{early} vs {early_cap}"
        );
        assert!((late / late_cap - 1.0).abs() < 1e-4, "{late} vs {late_cap}");
        assert!(
            late > 20.0 * early,
            "the bound rises with the levels: {early} → {late}"
        );
        // Below the bound the variance is left alone.
        model.params[variance].data[0] = 0.3;
        model.clamp_variance();
        assert_eq!(model.params[variance].data[0], 0.3);
    }

    #[test]
    fn runs_with_a_background_scale_every_network_rate_but_the_variance() {
        let mut config = Config::preset("fast").unwrap().stage1;
        config.sdf.hash.log2_table = 12;
        config.background.learning_rate_scale = 0.25;
        let plain = Stage1Model::new(&config, 0).unwrap();
        let with_background = Stage1Model::with_background(&config, 0).unwrap();
        for (a, b) in plain.params.iter().zip(&with_background.params) {
            assert_eq!(a.name, b.name);
            let want = if a.name == "variance" {
                config.background.variance_learning_rate
            } else {
                0.25 * a.lr
            };
            assert_eq!(b.lr, want, "{}", a.name);
        }
        let background = &with_background.params[plain.params.len()..];
        assert!(!background.is_empty());
        for p in background {
            assert!(
                p.lr == 0.25 * config.learning_rate || p.lr == 0.25 * config.grid_learning_rate,
                "{} at {}",
                p.name,
                p.lr
            );
        }
    }
}
