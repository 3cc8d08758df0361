//! The stage-3 optimisation step (METHOD.md §3.6) and its bookkeeping: batch sampling, loss, NaN guard, schedule
//! and checkpoints.
//!
//! L = Σ_hit Σ_rgb |C − C_gt|·M / (Σ_hit M + 1e-5) + w_KL·KL + w_smooth·L_smooth (the last is the `fast`
//! preset's material prior, `stage3::smoothness`). Determinism: every random draw of step k (the batch
//! and the cone directions) comes from a generator seeded by (seed, k), so a run resumed from a checkpoint at step
//! k continues exactly as the uninterrupted run (the smoothness jitter is drawn from the same stream).

use nn::{Adam, AdamConfig, LrSchedule, Parameter};
use rand::{RngExt, SeedableRng};
use scene::image::ColourSpace;
use serde::Serialize;

use super::cone::ConeSamples;
use super::light_prior::neutral_light_loss;
use super::material::{MaterialSamples, MaterialWorkspace, OutputGrads};
use super::model::{BatchWorkspace, LIGHT_PARAM, Stage3Model, batch_of};
use super::pixels::SurfacePixel;
use super::shading::{ShadingModel, output_colour};
use super::smoothness::{SmoothnessGrad, smoothness_loss};
use super::transport::LightTransport;
use crate::config::Stage3Config;
use crate::error::{NeusError, Result};
use crate::render::loss::{colour_l1_backward, colour_l1_loss};
use crate::render::srgb::SurfaceCurve;
use crate::sg::light::{decode_lobes, decode_lobes_backward};
use crate::sg::shade::MaterialGrad;
use crate::sg::{Sg, V3};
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
    /// Masked L1 colour loss.
    pub loss_rgb: f64,
    /// KL sparsity loss of the BRDF latent (0 without the auto-encoder), before its weight.
    pub loss_kl: f64,
    /// Material smoothness loss (0 when it is off), before its weight.
    pub loss_smooth: f64,
    /// The light-colour prior (0 when it is off), before its weight.
    pub loss_light_colour: f64,
    /// Learning-rate factor of this step.
    pub lr_factor: f64,
    /// Mean per-lobe visibility over the batch.
    pub mean_visibility: f64,
}

/// Options of a stage-3 run that are not part of the model's configuration.
#[derive(Clone, Copy, Debug)]
pub struct TrainOptions {
    /// Seed of every random choice.
    pub seed: u64,
    /// Colour space of the training images: the render goes through the sRGB curve for sRGB, the identity for
    /// linear (METHOD.md §3.5).
    pub colour_space: ColourSpace,
}

/// A stage-3 training run in memory.
pub struct Trainer {
    /// The model being trained.
    pub model: Stage3Model,
    /// Its optimiser.
    pub adam: Adam,
    options: TrainOptions,
    pixels: Vec<SurfacePixel>,
    batch: Vec<SurfacePixel>,
    ws: BatchWorkspace,
    colours: Vec<[f32; 3]>,
    slopes: Vec<[f32; 3]>,
    targets: Vec<[f32; 3]>,
    weights: Vec<f32>,
    d_colour: Vec<[f32; 3]>,
    d_linear: Vec<V3<f32>>,
    material_grads: Vec<MaterialGrad<f32>>,
    light_grads: Vec<Sg<f32>>,
    cones: ConeSamples,
    output_grads: OutputGrads,
    jitter: JitterPass,
}

/// The second material pass of the smoothness loss: the batch's points jittered, with their own buffers.
#[derive(Default)]
struct JitterPass {
    points: Vec<[f32; 3]>,
    materials: MaterialSamples,
    ws: MaterialWorkspace,
    grad: SmoothnessGrad,
}

impl Trainer {
    /// A fresh run on `pixels` (the hit pixels of the training views). Fails if there are none or one holds a
    /// non-finite value.
    pub fn new(
        config: &Stage3Config,
        pixels: Vec<SurfacePixel>,
        options: TrainOptions,
    ) -> Result<Self> {
        if pixels.is_empty() {
            return Err(NeusError::Dataset(
                "stage 3 needs surface pixels, but no training ray hits the stage-1 surface".into(),
            ));
        }
        if let Some(i) = pixels.iter().position(|p| {
            !p.point
                .iter()
                .chain(&p.normal)
                .chain(&p.view_dir)
                .chain(&p.target_rgb)
                .chain([&p.weight])
                .all(|v| v.is_finite())
        }) {
            return Err(NeusError::Dataset(format!(
                "stage-3 surface pixel {i} has a non-finite value"
            )));
        }
        let model = Stage3Model::new(config, options.seed)?;
        let schedule = LrSchedule {
            warmup_steps: config.warmup_iterations,
            total_steps: config.iterations,
            alpha: config.final_lr_factor,
        };
        let adam = Adam::new(AdamConfig::default(), schedule, &model.params);
        Ok(Self {
            model,
            adam,
            options,
            pixels,
            batch: Vec::new(),
            ws: BatchWorkspace::default(),
            colours: Vec::new(),
            slopes: Vec::new(),
            targets: Vec::new(),
            weights: Vec::new(),
            d_colour: Vec::new(),
            d_linear: Vec::new(),
            material_grads: Vec::new(),
            light_grads: Vec::new(),
            cones: ConeSamples::default(),
            output_grads: OutputGrads::default(),
            jitter: JitterPass::default(),
        })
    }

    /// The training pixels.
    pub fn pixels(&self) -> &[SurfacePixel] {
        &self.pixels
    }

    /// The output curve of the training colour space.
    pub fn curve(&self) -> SurfaceCurve {
        SurfaceCurve::from(self.options.colour_space)
    }

    /// Runs one optimisation step on a fresh batch under `transport`; fails (naming the step) if the loss or a
    /// gradient is not finite.
    pub fn step(&mut self, transport: &dyn LightTransport) -> Result<StepRecord> {
        let step = self.adam.step;
        let config = &self.model.config;
        let (batch_size, cone_samples, shading) = (
            config.batch_pixels,
            config.cone_samples,
            self.model.shading_model(),
        );
        let (kl_weight, rho) = (config.kl_weight, config.kl_target);
        let (smooth_weight, smooth_offset) = (config.smoothness_weight, config.smoothness_offset);
        let light_neutral_weight = config.light_neutral_weight;
        let mut rng = rand_pcg::Pcg64::seed_from_u64(
            self.options.seed ^ (step + 1).wrapping_mul(STEP_SEED_MIX),
        );
        self.batch.clear();
        for _ in 0..batch_size {
            self.batch
                .push(self.pixels[rng.random_range(0..self.pixels.len())]);
        }
        let raw = self.model.params[LIGHT_PARAM].data.clone();
        let encoding = self.model.config.light_encoding;
        let lights = decode_lobes(&raw, encoding);
        self.cones.redraw(&lights, cone_samples, &mut rng);
        self.model.forward_batch(
            &self.batch,
            &lights,
            &self.cones,
            transport,
            true,
            shading,
            &mut self.ws,
        );

        // The loss terms (METHOD.md §3.6), in the order their gradients are summed.
        let loss_rgb = self.colour_loss();
        let loss_kl = self.model.material.kl_loss(rho, &self.ws.material_ws);
        let loss_smooth = if smooth_weight > 0.0 {
            self.smoothness_loss(smooth_weight, smooth_offset, &mut rng)
        } else {
            0.0
        };
        self.light_grads.clear();
        self.light_grads.resize(lights.len(), Sg::ZERO);
        let loss_light_colour = if light_neutral_weight > 0.0 {
            neutral_light_loss(&lights, light_neutral_weight as f32, &mut self.light_grads)
        } else {
            0.0
        };
        let loss = weighted_total(
            &[
                LossTerm::new("the colour loss", 1.0, loss_rgb),
                LossTerm::new("the KL loss", kl_weight, loss_kl),
                LossTerm::new("the smoothness loss", smooth_weight, loss_smooth),
                LossTerm::new(
                    "the light-colour prior",
                    light_neutral_weight,
                    loss_light_colour,
                ),
            ],
            step,
        )?;

        self.colour_backward(&lights, shading);
        decode_lobes_backward(
            &raw,
            encoding,
            &self.light_grads,
            &mut self.model.params[LIGHT_PARAM].grad,
        );
        self.material_backward(kl_weight, rho, smooth_weight);
        let mean_visibility = self
            .ws
            .visibility
            .iter()
            .map(|&v| f64::from(v))
            .sum::<f64>()
            / self.ws.visibility.len().max(1) as f64;
        let lr_factor = self.adam.lr_factor();
        self.adam
            .step(&mut self.model.params)
            .map_err(|e| NeusError::from_optimiser_step(step, e))?;
        Ok(StepRecord {
            step: self.adam.step,
            loss,
            loss_rgb,
            loss_kl,
            loss_smooth,
            loss_light_colour,
            lr_factor,
            mean_visibility,
        })
    }

    /// L_rgb of the rendered batch: its colours through the output curve against the photo colours, masked L1.
    /// Keeps the colours and the curve's slopes for [`Self::colour_backward`].
    fn colour_loss(&mut self) -> f64 {
        let curve = self.curve();
        self.colours.clear();
        self.slopes.clear();
        for r in &self.ws.renders {
            let (c, d) = output_colour(curve, r.linear);
            self.colours.push(c);
            self.slopes.push(d);
        }
        self.targets.clear();
        self.targets.extend(self.batch.iter().map(|p| p.target_rgb));
        self.weights.clear();
        self.weights.extend(self.batch.iter().map(|p| p.weight));
        colour_l1_loss(&self.colours, &self.targets, &self.weights)
    }

    /// L_smooth: the batch's materials against those of its points jittered by N(0, `offset`²); keeps the second
    /// pass and the loss's gradient for [`Self::material_backward`].
    fn smoothness_loss(&mut self, weight: f64, offset: f64, rng: &mut rand_pcg::Pcg64) -> f64 {
        let j = &mut self.jitter;
        j.points.clear();
        for p in &self.batch {
            j.points
                .push(p.point.map(|c| c + nn::normal(rng, 0.0, offset) as f32));
        }
        // the jittered points keep their pixel's reflection direction
        self.model.material.forward(
            &self.model.params,
            &j.points,
            &self.ws.reflect,
            &mut j.materials,
            &mut j.ws,
        );
        smoothness_loss(&self.ws.materials, &j.materials, weight as f32, &mut j.grad)
    }

    /// ∂L_rgb/∂(materials, lights): through the output curve and the shading, into the per-pixel material
    /// adjoints and (added to what the light prior left there) the decoded lobes' adjoints.
    fn colour_backward(&mut self, lights: &[Sg<f32>], shading: ShadingModel) {
        let n = self.batch.len();
        self.d_colour.clear();
        self.d_colour.resize(n, [0.0; 3]);
        colour_l1_backward(
            &self.colours,
            &self.targets,
            &self.weights,
            1.0,
            &mut self.d_colour,
        );
        self.d_linear.clear();
        self.d_linear.extend(
            self.d_colour
                .iter()
                .zip(&self.slopes)
                .map(|(d, s)| V3::new(d[0] * s[0], d[1] * s[1], d[2] * s[2])),
        );
        self.material_grads.clear();
        self.material_grads.resize(n, MaterialGrad::default());
        batch_of(&self.ws, lights, shading).backward(
            &self.ws.renders,
            &self.d_linear,
            &mut self.material_grads,
            &mut self.light_grads,
        );
    }

    /// The material networks' gradients: the shading adjoints and the smoothness loss's through the outputs, the
    /// KL term inside, then the jittered pass's share.
    fn material_backward(&mut self, kl_weight: f64, rho: f64, smooth_weight: f64) {
        self.model.material.chain_shading(
            &self.ws.material_ws,
            &self.material_grads,
            &mut self.output_grads,
        );
        if smooth_weight > 0.0 {
            self.output_grads.add(&self.jitter.grad.at);
        }
        self.model.material.backward(
            &mut self.model.params,
            &self.output_grads,
            kl_weight,
            rho,
            &mut self.ws.material_ws,
        );
        if smooth_weight > 0.0 {
            let j = &mut self.jitter;
            self.model.material.backward(
                &mut self.model.params,
                &j.grad.jittered,
                0.0,
                rho,
                &mut j.ws,
            );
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
}

/// The stage-3 trainer under one light transport: what the training loop steps.
pub struct TrainerUnder<'a> {
    trainer: &'a mut Trainer,
    transport: &'a dyn LightTransport,
}

impl Trainer {
    /// This trainer stepping under `transport` (stage 2's visibility and indirect light).
    pub fn under<'a>(&'a mut self, transport: &'a dyn LightTransport) -> TrainerUnder<'a> {
        TrainerUnder {
            trainer: self,
            transport,
        }
    }
}

impl Optimised for TrainerUnder<'_> {
    fn params(&self) -> &[Parameter] {
        self.trainer.params()
    }

    fn adam(&self) -> &Adam {
        self.trainer.adam()
    }

    fn state_mut(&mut self) -> (&mut [Parameter], &mut Adam) {
        self.trainer.state_mut()
    }
}

impl StageTrainer for TrainerUnder<'_> {
    type Record = StepRecord;

    fn step(&mut self) -> Result<StepRecord> {
        self.trainer.step(self.transport)
    }

    fn summary(record: &StepRecord) -> String {
        format!(
            "loss {:.4}  rgb {:.4}  vis {:.3}",
            record.loss, record.loss_rgb, record.mean_visibility
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::stage3::transport::{Unoccluded, doubles::GroundPlane};

    /// Pixels on the upper half of a sphere of radius 0.5 with a view 30° off the normal and a flat grey target.
    fn pixels(n: usize) -> Vec<SurfacePixel> {
        (0..n)
            .map(|i| {
                let t = i as f32 / n as f32;
                let (phi, theta) = (t * 40.0, 0.2 + 1.2 * t);
                let normal = [
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    theta.cos(),
                ];
                let tangent = [-phi.sin(), phi.cos(), 0.0];
                let (s, c) = 0.5f32.sin_cos();
                SurfacePixel {
                    point: normal.map(|v| 0.5 * v),
                    normal,
                    view_dir: [0, 1, 2].map(|a| c * normal[a] + s * tangent[a]),
                    target_rgb: [0.4, 0.3, 0.2],
                    weight: 1.0,
                }
            })
            .collect()
    }

    fn config() -> Stage3Config {
        let mut c = Config::preset("fast").unwrap().stage3;
        c.batch_pixels = 64;
        c.light_lobes = 16;
        c.cone_samples = 4;
        c.iterations = 20;
        c.warmup_iterations = 2;
        c
    }

    fn options() -> TrainOptions {
        TrainOptions {
            seed: 9,
            colour_space: ColourSpace::Srgb,
        }
    }

    #[test]
    fn resume_from_a_checkpoint_is_bit_exact() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("stage3.safetensors");
        let ground = GroundPlane {
            indirect: vec![Sg::new(V3::new(0.0, 0.0, 1.0), 4.0, V3::splat(0.05))],
        };
        let mut straight = Trainer::new(&config(), pixels(200), options()).unwrap();
        for _ in 0..3 {
            straight.step(&ground).unwrap();
        }
        straight.save(&path).unwrap();
        let mut resumed = Trainer::new(&config(), pixels(200), options()).unwrap();
        resumed.load(&path).unwrap();
        assert_eq!(resumed.step_count(), 3);
        for _ in 0..3 {
            let (a, b) = (
                straight.step(&ground).unwrap(),
                resumed.step(&ground).unwrap(),
            );
            assert_eq!(a.loss.to_bits(), b.loss.to_bits());
        }
        for (p, q) in straight.model.params.iter().zip(&resumed.model.params) {
            assert!(
                p.data
                    .iter()
                    .zip(&q.data)
                    .all(|(x, y)| x.to_bits() == y.to_bits()),
                "{}",
                p.name
            );
        }
        let err = resumed
            .load(&dir.path().join("missing.safetensors"))
            .unwrap_err();
        assert!(err.to_string().contains("missing.safetensors"), "{err}");
    }

    #[test]
    fn loss_falls_and_a_nan_names_the_step() {
        let mut t = Trainer::new(&config(), pixels(200), options()).unwrap();
        let first = t.step(&Unoccluded).unwrap();
        let mut last = first.clone();
        for _ in 0..19 {
            last = t.step(&Unoccluded).unwrap();
        }
        assert!(
            last.loss < 0.7 * first.loss,
            "{} → {}",
            first.loss,
            last.loss
        );
        assert!((first.mean_visibility - last.mean_visibility).abs() < 0.5);
        t.model.params[LIGHT_PARAM].data[3] = f32::NAN;
        let err = t.step(&Unoccluded).unwrap_err().to_string();
        assert!(err.contains("step 20"), "{err}");
        let mut bad = pixels(3);
        bad[1].normal[0] = f32::INFINITY;
        let err = Trainer::new(&config(), bad, options())
            .err()
            .unwrap()
            .to_string();
        assert!(err.contains("pixel 1"), "{err}");
        assert!(Trainer::new(&config(), Vec::new(), options()).is_err());
    }

    #[test]
    #[ignore = "throughput figure: cargo test -p neus --release stage3 -- --ignored --nocapture"]
    fn throughput_of_a_training_step() {
        // Each preset twice: the first round warms the thread pool and the allocator up.
        for preset in ["fast", "paper", "fast", "paper"] {
            let config = Config::preset(preset).unwrap().stage3;
            let mut t = Trainer::new(&config, pixels(2000), options()).unwrap();
            t.step(&Unoccluded).unwrap();
            let steps = 3;
            let start = std::time::Instant::now();
            for _ in 0..steps {
                assert!(t.step(&Unoccluded).unwrap().loss.is_finite());
            }
            eprintln!(
                "{preset}: {:.1} ms per step ({} pixels, {} lobes, {} cone samples, unoccluded) on {} threads",
                start.elapsed().as_secs_f64() * 1e3 / steps as f64,
                config.batch_pixels,
                config.light_lobes,
                config.cone_samples,
                rayon::current_num_threads()
            );
        }
    }
}
