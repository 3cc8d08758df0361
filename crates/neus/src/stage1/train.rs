//! The stage-1 optimisation step and its bookkeeping (schedule, occupancy updates, NaN guard, checkpoints).
//!
//! Determinism: every random draw of step `k` comes from a generator seeded by (seed, k), so a run resumed from a
//! checkpoint at step k draws exactly what the uninterrupted run drew. The occupancy grid is not checkpointed: it
//! is recomputed from the SDF at the resume step, which equals the uninterrupted run's grid because checkpoints fall
//! on grid-update steps (the configuration enforces it).

use nn::{Adam, AdamConfig, LrSchedule, Parameter};
use rand::{RngExt, SeedableRng};
use scene::dataset::Dataset;
use serde::Serialize;

use super::model::Stage1Model;
use super::rays::{RayBatch, TrainingRays};
use super::trace::{ExtraPoints, RegulariserScales, TraceOptions, Tracer};
use crate::config::Stage1Config;
use crate::error::{NeusError, Result};
use crate::field::BackgroundWorkspace;
use crate::occupancy::OccupancyGrid;
use crate::render::alpha::cos_anneal_ratio;
use crate::render::loss::{
    colour_l1_backward, colour_l1_loss, mask_bce_backward, mask_bce_loss, surface_l1_backward,
    surface_l1_loss,
};
use crate::render::srgb::{SurfaceCurve, pixel_curve_backward, pixel_curve_forward};
use crate::trainer::{LossTerm, Optimised, StageTrainer, weighted_total};

/// Mixes the step into the seed so each step has its own independent stream.
const STEP_SEED_MIX: u64 = 0x9E37_79B9_7F4A_7C15;

/// What one step measured (one line of `log.jsonl`).
#[derive(Clone, Debug, Serialize)]
pub struct StepRecord {
    /// Steps completed after this one.
    pub step: u64,
    /// Total loss.
    pub loss: f64,
    /// Volume colour L1.
    pub loss_volume: f64,
    /// Surface colour L1 (with λ_surf inside).
    pub loss_surface: f64,
    /// Eikonal loss.
    pub loss_eikonal: f64,
    /// Mask BCE (0 without masks).
    pub loss_mask: f64,
    /// Boundary loss (0 when off).
    pub loss_boundary: f64,
    /// Normal-consistency loss (0 when off).
    pub loss_normal_consistency: f64,
    /// PSNR of the batch's volume colour against its targets (masked), in the loss's colour space.
    pub psnr: f64,
    /// Current NeuS sharpness inv_s.
    pub inv_s: f32,
    /// Learning-rate factor of this step.
    pub lr_factor: f64,
    /// Mean samples per ray that got the full evaluation.
    pub active_per_ray: f64,
    /// Fraction of occupied occupancy-grid cells (1 without a grid).
    pub occupied: f32,
}

/// Options of a stage-1 run that are not part of the model's configuration.
#[derive(Clone, Debug)]
pub struct TrainOptions {
    /// Seed of every random choice.
    pub seed: u64,
    /// Render and supervise the surface branch (false: plain NeuS, the ablation).
    pub surface_branch: bool,
    /// Use the dataset's masks (coverage-weighted colour losses and the mask loss); without them the model gets
    /// a background field.
    pub use_masks: bool,
}

/// A stage-1 training run in memory.
pub struct Trainer {
    /// The model being trained.
    pub model: Stage1Model,
    /// Its optimiser.
    pub adam: Adam,
    /// Empty-space skipping grid, if the configuration has one.
    pub grid: Option<OccupancyGrid>,
    options: TrainOptions,
    rays: TrainingRays,
    batch: RayBatch,
    tracer: Tracer,
    grid_step: Option<u64>,
    background_ws: BackgroundWorkspace,
    background_colour: Vec<[f32; 3]>,
    colour: Vec<[f32; 3]>,
    pixel_slope: Vec<[f32; 3]>,
}

impl Trainer {
    /// A fresh run on `dataset`.
    pub fn new(config: &Stage1Config, dataset: &Dataset, options: TrainOptions) -> Result<Self> {
        let model = if options.use_masks {
            Stage1Model::new(config, options.seed)?
        } else {
            Stage1Model::with_background(config, options.seed)?
        };
        let rays = TrainingRays::new(dataset, options.use_masks)?;
        let schedule = LrSchedule {
            warmup_steps: config.warmup_iterations,
            total_steps: config.iterations,
            alpha: config.final_lr_factor,
        };
        let adam = Adam::new(AdamConfig::default(), schedule, &model.params);
        let grid = (config.sampler.occupancy_resolution > 0)
            .then(|| OccupancyGrid::new(config.sampler.occupancy_resolution));
        Ok(Self {
            model,
            adam,
            grid,
            options,
            rays,
            batch: RayBatch::default(),
            tracer: Tracer::default(),
            grid_step: None,
            background_ws: BackgroundWorkspace::default(),
            background_colour: Vec::new(),
            colour: Vec::new(),
            pixel_slope: Vec::new(),
        })
    }

    /// Recomputes the occupancy grid from the current SDF.
    fn update_grid(&mut self) {
        self.grid = self.model.occupancy_grid();
    }

    /// Composites the background field behind the object into the batch's colours (scenes without masks), with
    /// its own stratified samples from `rng`; whether there was a background.
    fn composite_behind(&mut self, rng: &mut rand_pcg::Pcg64) -> bool {
        let rays = self.batch.origins.len();
        let jitter: Vec<f32> = self
            .model
            .background
            .as_ref()
            .map_or_else(Vec::new, |background| {
                (0..rays * background.samples())
                    .map(|_| rng.random::<f32>())
                    .collect()
            });
        let behind = self.model.behind_object(
            &self.batch.origins,
            &self.batch.dirs,
            Some(&jitter),
            &mut self.background_colour,
            &mut self.background_ws,
        );
        if behind {
            composite_background(
                &mut self.colour,
                &self.tracer.out.opacity,
                &self.background_colour,
            );
        }
        behind
    }

    /// The six terms of the stage-1 loss of the traced batch (METHOD.md §1.6), in the order they are summed:
    /// volume colour, surface colour, eikonal, mask, boundary, normal consistency.
    fn loss_terms(
        &self,
        config: &Stage1Config,
        mask_weight: f64,
        boundary_weight: f64,
    ) -> [LossTerm; 6] {
        let (batch, out) = (&self.batch, &self.tracer.out);
        let loss_surface = if self.options.surface_branch {
            surface_l1_loss(
                &out.surface,
                &batch.targets,
                &batch.mask,
                self.tracer.brackets(),
            )
        } else {
            0.0
        };
        let loss_mask = if mask_weight > 0.0 {
            mask_bce_loss(&out.opacity, &batch.mask)
        } else {
            0.0
        };
        let boundary_values = &self.tracer.extra_values()[config.eikonal_random_points..];
        [
            LossTerm::new(
                "the volume colour loss",
                1.0,
                colour_l1_loss(&self.colour, &batch.targets, &batch.mask),
            ),
            LossTerm::new(
                "the surface colour loss",
                config.surface_weight,
                loss_surface,
            ),
            LossTerm::new(
                "the eikonal loss",
                config.eikonal_weight,
                self.tracer.eikonal_loss(),
            ),
            LossTerm::new("the mask loss", mask_weight, loss_mask),
            LossTerm::new(
                "the boundary loss",
                boundary_weight,
                boundary_loss(boundary_values),
            ),
            LossTerm::new(
                "the normal-consistency loss",
                config.normal_consistency_weight,
                self.tracer.normal_consistency_loss(),
            ),
        ]
    }

    /// ∂L/∂(volume colour, surface colour, opacity, extra points' SDF values) of the traced batch, the adjoints
    /// the tracer's backward takes (the background's share of ∂L/∂opacity is added after).
    fn loss_adjoints(
        &self,
        config: &Stage1Config,
        mask_weight: f64,
        boundary_weight: f64,
        encodes_pixels: bool,
    ) -> LossAdjoints {
        let (batch, out) = (&self.batch, &self.tracer.out);
        let rays = batch.origins.len();
        let mut colour = vec![[0.0f32; 3]; rays];
        colour_l1_backward(&self.colour, &batch.targets, &batch.mask, 1.0, &mut colour);
        if encodes_pixels {
            pixel_curve_backward(&self.pixel_slope, &mut colour);
        }
        let mut surface = vec![[0.0f32; 3]; rays];
        if self.options.surface_branch {
            surface_l1_backward(
                &out.surface,
                &batch.targets,
                &batch.mask,
                self.tracer.brackets(),
                config.surface_weight,
                &mut surface,
            );
        }
        let mut opacity = vec![0.0f32; rays];
        if mask_weight > 0.0 {
            mask_bce_backward(&out.opacity, &batch.mask, mask_weight, &mut opacity);
        }
        let boundary_values = &self.tracer.extra_values()[config.eikonal_random_points..];
        let mut extra = vec![0.0f32; config.eikonal_random_points];
        extra.extend(boundary_loss_backward(boundary_values, boundary_weight));
        LossAdjoints {
            colour,
            surface,
            opacity,
            extra,
        }
    }

    /// Runs one optimisation step on a fresh batch; fails (naming the step) if a loss is not finite.
    pub fn step(&mut self) -> Result<StepRecord> {
        let step = self.adam.step;
        let config = self.model.config.clone();
        self.model.set_step(step);
        let update_every = config.sampler.occupancy_update_every.max(1);
        if self.grid.is_some()
            && (self.grid_step.is_none() || step.is_multiple_of(update_every))
            && self.grid_step != Some(step)
        {
            self.update_grid();
            self.grid_step = Some(step);
        }
        let mut rng = rand_pcg::Pcg64::seed_from_u64(
            self.options.seed ^ (step + 1).wrapping_mul(STEP_SEED_MIX),
        );
        self.rays
            .sample(config.batch_rays, &mut rng, &mut self.batch);
        let StepDraws {
            jitter,
            extra,
            consistency_offsets,
            boundary_weight,
        } = StepDraws::new(&config, self.options.use_masks, &mut rng);
        let options = TraceOptions {
            anneal: cos_anneal_ratio(step, config.anneal_end),
            surface: self.options.surface_branch,
            curve: SurfaceCurve::from(self.rays.colour_space),
        };
        let batch = &self.batch;
        self.tracer.forward(
            &self.model,
            self.grid.as_ref(),
            &batch.origins,
            &batch.dirs,
            Some(&jitter),
            ExtraPoints {
                eikonal: &extra,
                consistency_offsets: &consistency_offsets,
            },
            options,
        );
        let rays = batch.origins.len();
        self.colour.clear();
        self.colour.extend_from_slice(&self.tracer.out.colour);
        let behind = self.composite_behind(&mut rng);
        let encodes_pixels = self.model.encodes_pixels(options.curve);
        if encodes_pixels {
            pixel_curve_forward(options.curve, &mut self.colour, &mut self.pixel_slope);
        }
        let mask_weight = if self.options.use_masks {
            config.mask_weight
        } else {
            0.0
        };
        let terms = self.loss_terms(&config, mask_weight, boundary_weight);
        let loss = weighted_total(&terms, step)?;
        let [
            loss_volume,
            loss_surface,
            loss_eikonal,
            loss_mask,
            loss_boundary,
            loss_normal_consistency,
        ] = terms.map(|t| t.value);
        let LossAdjoints {
            colour: d_colour,
            surface: d_surface,
            opacity: mut d_opacity,
            extra: d_extra_value,
        } = self.loss_adjoints(&config, mask_weight, boundary_weight, encodes_pixels);
        let (batch, out, colour) = (&self.batch, &self.tracer.out, &self.colour);
        let psnr = batch_psnr(colour, &batch.targets, &batch.mask);
        let d_background = behind.then(|| {
            composite_background_backward(
                &out.opacity,
                &self.background_colour,
                &d_colour,
                &mut d_opacity,
            )
        });
        let active_per_ray = self.tracer.active_samples() as f64 / rays as f64;
        self.tracer.backward(
            &mut self.model,
            &d_colour,
            &d_opacity,
            &d_surface,
            &d_extra_value,
            RegulariserScales {
                eikonal: config.eikonal_weight,
                normal_consistency: config.normal_consistency_weight,
            },
        );
        if let Some(d_background) = d_background {
            self.model
                .behind_object_backward(&d_background, &mut self.background_ws);
        }
        let lr_factor = self.adam.lr_factor();
        self.adam
            .step(&mut self.model.params)
            .map_err(|e| NeusError::from_optimiser_step(step, e))?;
        self.model.clamp_variance();
        Ok(StepRecord {
            step: self.adam.step,
            loss,
            loss_volume,
            loss_surface,
            loss_eikonal,
            loss_mask,
            loss_boundary,
            loss_normal_consistency,
            psnr,
            inv_s: self.model.inv_s().value,
            lr_factor,
            active_per_ray,
            occupied: self.grid.as_ref().map_or(1.0, |g| g.occupied_fraction()),
        })
    }
}

/// The adjoints of the stage-1 loss with respect to what the tracer computed, per ray or per extra point.
struct LossAdjoints {
    colour: Vec<[f32; 3]>,
    surface: Vec<[f32; 3]>,
    opacity: Vec<f32>,
    extra: Vec<f32>,
}

/// The random draws of a step besides the ray batch, in the order the generator gives them.
struct StepDraws {
    /// Per-ray offsets of the stratified samples.
    jitter: Vec<f32>,
    /// Eikonal points in the unit ball, then (with the boundary loss) points on its sphere.
    extra: Vec<[f32; 3]>,
    /// Offsets of the normal-consistency partners (empty when that loss is off).
    consistency_offsets: Vec<[f32; 3]>,
    /// The boundary loss's weight this run: 0 without masks, where the scene legitimately crosses the sphere.
    boundary_weight: f64,
}

impl StepDraws {
    fn new(config: &Stage1Config, use_masks: bool, rng: &mut rand_pcg::Pcg64) -> Self {
        let jitter: Vec<f32> = (0..config.batch_rays)
            .map(|_| rng.random::<f32>())
            .collect();
        let mut extra: Vec<[f32; 3]> = (0..config.eikonal_random_points)
            .map(|_| uniform_in_ball(rng))
            .collect();
        let boundary_weight = if config.boundary_points > 0 && use_masks {
            config.boundary_weight
        } else {
            0.0
        };
        if boundary_weight > 0.0 {
            extra.extend((0..config.boundary_points).map(|_| uniform_on_sphere(rng)));
        }
        let consistency_offsets = if config.normal_consistency_weight > 0.0 {
            (0..config.batch_rays)
                .map(|_| uniform_on_sphere(rng).map(|c| c * config.normal_consistency_offset))
                .collect()
        } else {
            Vec::new()
        };
        Self {
            jitter,
            extra,
            consistency_offsets,
            boundary_weight,
        }
    }
}

impl Optimised for Trainer {
    fn params(&self) -> &[Parameter] {
        &self.model.params
    }

    fn adam(&self) -> &Adam {
        &self.adam
    }

    fn state_mut(&mut self) -> (&mut [Parameter], &mut Adam) {
        (&mut self.model.params, &mut self.adam)
    }

    /// The occupancy grid is rebuilt from the restored SDF at the next step.
    fn restored(&mut self) {
        self.grid_step = None;
    }
}

impl StageTrainer for Trainer {
    type Record = StepRecord;

    fn step(&mut self) -> Result<StepRecord> {
        Trainer::step(self)
    }

    fn summary(record: &StepRecord) -> String {
        format!(
            "loss {:.4}  psnr {:.2}  inv_s {:.0}",
            record.loss, record.psnr, record.inv_s
        )
    }

    fn rays_per_step(&self) -> Option<usize> {
        Some(self.model.config.batch_rays)
    }
}

/// C = C_object + (1 − opacity)·C_background per ray (see `field::background`), in place.
pub(crate) fn composite_background(
    colour: &mut [[f32; 3]],
    opacity: &[f32],
    background: &[[f32; 3]],
) {
    for ((c, &o), b) in colour.iter_mut().zip(opacity).zip(background) {
        for ch in 0..3 {
            c[ch] += (1.0 - o) * b[ch];
        }
    }
}

/// Backward of [`composite_background`]: adds −dL/dC·C_background to dL/d(opacity) and returns
/// dL/dC_background = (1 − opacity)·dL/dC.
fn composite_background_backward(
    opacity: &[f32],
    background: &[[f32; 3]],
    d_colour: &[[f32; 3]],
    d_opacity: &mut [f32],
) -> Vec<[f32; 3]> {
    opacity
        .iter()
        .zip(background)
        .zip(d_colour)
        .zip(d_opacity.iter_mut())
        .map(|(((&o, b), dc), d_o)| {
            *d_o -= dc[0] * b[0] + dc[1] * b[1] + dc[2] * b[2];
            dc.map(|g| (1.0 - o) * g)
        })
        .collect()
}

/// The SDF must exceed this on the region of interest's boundary (normalised units).
const BOUNDARY_MARGIN: f32 = 0.05;

/// mean(max(0, margin − f)) over the boundary points (0 when there are none).
fn boundary_loss(values: &[f32]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    let sum: f64 = values
        .iter()
        .map(|&f| f64::from((BOUNDARY_MARGIN - f).max(0.0)))
        .sum();
    sum / values.len() as f64
}

/// dL/df of `weight`·[`boundary_loss`] at each boundary point.
fn boundary_loss_backward(values: &[f32], weight: f64) -> Vec<f32> {
    let scale = (weight / values.len().max(1) as f64) as f32;
    values
        .iter()
        .map(|&f| if f < BOUNDARY_MARGIN { -scale } else { 0.0 })
        .collect()
}

/// A point uniform on the unit sphere (a normalised Gaussian-free rejection sample from the ball).
fn uniform_on_sphere(rng: &mut impl rand::Rng) -> [f32; 3] {
    loop {
        let p = uniform_in_ball(rng);
        let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        if r > 1e-3 {
            return p.map(|c| c / r);
        }
    }
}

/// A point uniform in the unit ball (rejection sampling).
fn uniform_in_ball(rng: &mut impl rand::Rng) -> [f32; 3] {
    loop {
        let p: [f32; 3] = [0, 1, 2].map(|_| 2.0 * rng.random::<f32>() - 1.0);
        if p.iter().map(|c| c * c).sum::<f32>() <= 1.0 {
            return p;
        }
    }
}

/// PSNR over the coverage-weighted pixels of a batch (peak 1).
fn batch_psnr(pred: &[[f32; 3]], target: &[[f32; 3]], mask: &[f32]) -> f64 {
    let (mut se, mut count) = (0.0f64, 0.0f64);
    for ((p, t), &m) in pred.iter().zip(target).zip(mask) {
        for c in 0..3 {
            se += m as f64 * ((p[c] - t[c]) as f64).powi(2);
        }
        count += 3.0 * m as f64;
    }
    if count == 0.0 {
        return 0.0;
    }
    -10.0 * (se / count).max(1e-12).log10()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_loss_backward_matches_finite_differences() {
        let values = [0.3f32, 0.01, -0.2, 0.049];
        let (weight, h) = (0.5, 1e-3f32);
        let grad = boundary_loss_backward(&values, weight);
        for i in 0..values.len() {
            let (mut up, mut down) = (values, values);
            up[i] += h;
            down[i] -= h;
            let numeric =
                weight * (boundary_loss(&up) - boundary_loss(&down)) / (2.0 * f64::from(h));
            assert!(
                (f64::from(grad[i]) - numeric).abs() < 1e-4,
                "point {i}: {} vs {numeric}",
                grad[i]
            );
        }
        assert_eq!(boundary_loss(&[]), 0.0);
    }

    #[test]
    fn the_learned_backdrop_gradient_matches_finite_differences() {
        let mut config = crate::config::Config::preset("fast").unwrap().stage1;
        (config.sdf.hash.log2_table, config.learned_backdrop) = (10, true);
        let mut model = Stage1Model::new(&config, 0).unwrap();
        let index = model
            .params
            .iter()
            .position(|p| p.name == "backdrop")
            .unwrap();
        model.params[index].data.copy_from_slice(&[0.4, -1.2, 2.0]);
        // Two rays, one half covered and one nearly opaque; L = Σ (C − target)².
        let (opacity, object) = ([0.5f32, 0.9], [[0.2f32, 0.1, 0.3], [0.6, 0.5, 0.05]]);
        let target = [[0.7f32, 0.2, 0.9], [0.6, 0.45, 0.1]];
        let loss = |model: &Stage1Model| {
            let mut c = object;
            composite_background(&mut c, &opacity, &[model.backdrop_colour().unwrap(); 2]);
            let (c, t) = (c.as_flattened(), target.as_flattened());
            c.iter()
                .zip(t)
                .map(|(a, b)| f64::from(a - b).powi(2))
                .sum::<f64>()
        };
        let mut c = object;
        let behind = [model.backdrop_colour().unwrap(); 2];
        composite_background(&mut c, &opacity, &behind);
        let d_colour: Vec<[f32; 3]> = c
            .iter()
            .zip(&target)
            .map(|(c, t)| [0, 1, 2].map(|i| 2.0 * (c[i] - t[i])))
            .collect();
        let mut d_opacity = [0.0f32; 2];
        let d_backdrop =
            composite_background_backward(&opacity, &behind, &d_colour, &mut d_opacity);
        model.behind_object_backward(&d_backdrop, &mut BackgroundWorkspace::default());
        let analytic = model.params[index].grad.clone();
        let h = 1e-3;
        for (ch, &grad) in analytic.iter().enumerate() {
            let mut probe = model.clone();
            probe.params[index].data[ch] += h;
            let up = loss(&probe);
            probe.params[index].data[ch] -= 2.0 * h;
            let numeric = (up - loss(&probe)) / (2.0 * f64::from(h));
            assert!(
                (f64::from(grad) - numeric).abs() < 1e-3 * (1.0 + numeric.abs()),
                "channel {ch}: {grad} vs {numeric}"
            );
        }
        // Without the key, or with a background field, there is no backdrop.
        config.learned_backdrop = false;
        assert!(
            Stage1Model::new(&config, 0)
                .unwrap()
                .backdrop_colour()
                .is_none()
        );
        config.learned_backdrop = true;
        assert!(
            Stage1Model::with_background(&config, 0)
                .unwrap()
                .backdrop_colour()
                .is_none()
        );
    }

    #[test]
    fn background_composition_backward_matches_finite_differences() {
        let (opacity, background, target) = (0.3f32, [0.2f32, 0.7, 0.5], [0.9f32, 0.1, 0.4]);
        let object = [0.25f32, 0.05, 0.1];
        // L = Σ (C − target)², so dL/dC = 2 (C − target).
        let loss = |o: f32, b: [f32; 3]| {
            let mut c = [object];
            composite_background(&mut c, &[o], &[b]);
            (0..3).map(|i| (c[0][i] - target[i]).powi(2)).sum::<f32>()
        };
        let mut c = [object];
        composite_background(&mut c, &[opacity], &[background]);
        let d_colour = [[0, 1, 2].map(|i| 2.0 * (c[0][i] - target[i]))];
        let mut d_opacity = [0.0f32];
        let d_background =
            composite_background_backward(&[opacity], &[background], &d_colour, &mut d_opacity);
        let h = 1e-3;
        let numeric = (loss(opacity + h, background) - loss(opacity - h, background)) / (2.0 * h);
        assert!(
            (d_opacity[0] - numeric).abs() < 1e-3,
            "{} vs {numeric}",
            d_opacity[0]
        );
        for ch in 0..3 {
            let (mut up, mut down) = (background, background);
            up[ch] += h;
            down[ch] -= h;
            let numeric = (loss(opacity, up) - loss(opacity, down)) / (2.0 * h);
            assert!((d_background[0][ch] - numeric).abs() < 1e-3, "channel {ch}");
        }
    }
}
