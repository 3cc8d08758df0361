//! The stage-2 optimisation step (METHOD.md §2.3): L = L_vis + L_ind with
//! L_vis = Σ|V(x, ω) − V_gt| / (4·#points) and L_ind = Σ|L_ind(x, ω) − C_gt| / (4·3·#points), Adam with warm-up and
//! cosine decay, NaN guard, checkpoints.
//!
//! Each step draws `batch_points` surface points (with replacement) from the target pool, each with its four
//! directions. Determinism: the draws of step k come from a generator seeded by (seed, k), so a run resumed from a
//! checkpoint at step k draws exactly what the uninterrupted run drew (the pool itself is rebuilt from the seed).

use nn::{Adam, AdamConfig, LrSchedule, Parameter};
use rand::{RngExt, SeedableRng};
use serde::Serialize;

use super::decode::{INDIRECT_RAW, indirect_radiance, indirect_radiance_backward};
use super::fields::{FieldWorkspace, Stage2Fields};
use super::sampler::DIRECTIONS_PER_POINT;
use super::targets::TargetPool;
use crate::config::Stage2Config;
use crate::error::{NeusError, Result};
use crate::sg::V3;
use crate::trainer::{LossTerm, Optimised, StageTrainer, weighted_total};

/// Mixes the step into the seed so each step has its own independent stream.
const STEP_SEED_MIX: u64 = 0x9E37_79B9_7F4A_7C15;
/// Colour channels of the indirect loss.
const CHANNELS: usize = 3;

/// What one stage-2 step measured (one line of `log_stage2.jsonl`).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Stage2StepRecord {
    /// Steps completed after this one.
    pub step: u64,
    /// Total loss.
    pub loss: f64,
    /// Visibility L1.
    pub loss_visibility: f64,
    /// Indirect-radiance L1.
    pub loss_indirect: f64,
    /// Learning-rate factor of this step.
    pub lr_factor: f64,
}

/// Per-step buffers, kept between steps.
#[derive(Default)]
struct StepBuffers {
    chosen: Vec<usize>,
    points: Vec<f32>,
    pair_points: Vec<f32>,
    omega: Vec<f32>,
    visibility: Vec<f32>,
    raw: Vec<f32>,
    d_visibility: Vec<f32>,
    d_raw: Vec<f32>,
    ws: FieldWorkspace,
}

/// A stage-2 training run in memory.
pub struct Stage2Trainer {
    /// The fields being trained.
    pub fields: Stage2Fields,
    /// Their optimiser.
    pub adam: Adam,
    /// The targets.
    pub pool: TargetPool,
    config: Stage2Config,
    seed: u64,
    buffers: StepBuffers,
}

impl Stage2Trainer {
    /// A fresh run on `pool` (which must hold at least one point).
    pub fn new(config: &Stage2Config, pool: TargetPool, seed: u64) -> Result<Self> {
        if pool.is_empty() {
            return Err(NeusError::Dataset(
                "stage 2 found no surface point: no sampled camera ray crosses the stage-1 surface"
                    .into(),
            ));
        }
        let fields = Stage2Fields::new(config, seed)?;
        let schedule = LrSchedule {
            warmup_steps: config.warmup_iterations,
            total_steps: config.iterations,
            alpha: config.final_lr_factor,
        };
        let adam = Adam::new(AdamConfig::default(), schedule, &fields.params);
        Ok(Self {
            fields,
            adam,
            pool,
            config: config.clone(),
            seed,
            buffers: StepBuffers::default(),
        })
    }

    /// Runs one optimisation step; fails (naming the step) if a loss or gradient is not finite.
    pub fn step(&mut self) -> Result<Stage2StepRecord> {
        let step = self.adam.step;
        let mut rng =
            rand_pcg::Pcg64::seed_from_u64(self.seed ^ (step + 1).wrapping_mul(STEP_SEED_MIX));
        let b = &mut self.buffers;
        let pool = &self.pool;
        let count = self.config.batch_points;
        let pairs = count * DIRECTIONS_PER_POINT;
        b.points.clear();
        b.pair_points.clear();
        b.omega.clear();
        b.chosen.clear();
        for _ in 0..count {
            let i = rng.random_range(0..pool.len());
            b.chosen.push(i);
            b.points.extend_from_slice(&pool.points[i]);
            for j in 0..DIRECTIONS_PER_POINT {
                b.pair_points.extend_from_slice(&pool.points[i]);
                b.omega
                    .extend_from_slice(&pool.dirs[i * DIRECTIONS_PER_POINT + j]);
            }
        }
        let fields = &self.fields;
        b.visibility.resize(pairs, 0.0);
        fields.visibility.forward(
            &fields.params,
            &b.pair_points,
            &b.omega,
            &mut b.visibility,
            &mut b.ws,
        );
        let (mut loss_visibility, mut loss_indirect) = (0.0f64, 0.0f64);
        b.d_visibility.resize(pairs, 0.0);
        let vis_scale = 1.0 / pairs as f64;
        for (k, (&v, d)) in b.visibility.iter().zip(&mut b.d_visibility).enumerate() {
            let target = pool.visibility[b.chosen[k / DIRECTIONS_PER_POINT] * DIRECTIONS_PER_POINT
                + k % DIRECTIONS_PER_POINT];
            let diff = v as f64 - target as f64;
            loss_visibility += diff.abs() * vis_scale;
            *d = (diff.signum() * vis_scale) as f32;
        }
        self.fields.visibility.backward(
            &mut self.fields.params,
            &b.pair_points,
            &b.d_visibility,
            &mut b.ws,
        );
        let fields = &self.fields;
        b.raw.resize(count * INDIRECT_RAW, 0.0);
        fields
            .indirect
            .forward(&fields.params, &b.points, &mut b.raw, &mut b.ws);
        b.d_raw.clear();
        b.d_raw.resize(count * INDIRECT_RAW, 0.0);
        let ind_scale = 1.0 / (pairs * CHANNELS) as f64;
        for (p, &i) in b.chosen.iter().enumerate() {
            let raw = &b.raw[p * INDIRECT_RAW..(p + 1) * INDIRECT_RAW];
            let d_raw = &mut b.d_raw[p * INDIRECT_RAW..(p + 1) * INDIRECT_RAW];
            for j in 0..DIRECTIONS_PER_POINT {
                let pair = i * DIRECTIONS_PER_POINT + j;
                let omega = V3::from_array(pool.dirs[pair]);
                let pred = indirect_radiance(raw, omega).to_array();
                let mut d = [0.0f32; CHANNELS];
                for c in 0..CHANNELS {
                    let diff = pred[c] as f64 - pool.indirect[pair][c] as f64;
                    loss_indirect += diff.abs() * ind_scale;
                    d[c] = (diff.signum() * ind_scale) as f32;
                }
                indirect_radiance_backward(raw, omega, V3::from_array(d), d_raw);
            }
        }
        self.fields
            .indirect
            .backward(&mut self.fields.params, &b.points, &b.d_raw, &mut b.ws);
        let loss = weighted_total(
            &[
                LossTerm::new("the visibility loss", 1.0, loss_visibility),
                LossTerm::new("the indirect loss", 1.0, loss_indirect),
            ],
            step,
        )
        .inspect_err(|_| self.clear_gradients())?;
        let lr_factor = self.adam.lr_factor();
        self.adam
            .step(&mut self.fields.params)
            .map_err(|e| NeusError::from_optimiser_step(step, e))?;
        Ok(Stage2StepRecord {
            step: self.adam.step,
            loss,
            loss_visibility,
            loss_indirect,
            lr_factor,
        })
    }

    fn clear_gradients(&mut self) {
        for p in &mut self.fields.params {
            p.zero_grad();
        }
    }
}

impl Optimised for Stage2Trainer {
    fn params(&self) -> &[Parameter] {
        &self.fields.params
    }

    fn adam(&self) -> &Adam {
        &self.adam
    }

    fn state_mut(&mut self) -> (&mut [Parameter], &mut Adam) {
        (&mut self.fields.params, &mut self.adam)
    }
}

impl StageTrainer for Stage2Trainer {
    type Record = Stage2StepRecord;

    fn step(&mut self) -> Result<Stage2StepRecord> {
        Stage2Trainer::step(self)
    }

    fn summary(record: &Stage2StepRecord) -> String {
        format!(
            "loss {:.4}  vis {:.4}  ind {:.4}",
            record.loss, record.loss_visibility, record.loss_indirect
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::surface::SurfaceHit;
    use crate::surface::testing::SphereOnPlane;
    use scene::image::ColourSpace;

    /// A small pool on the sphere-on-plane scene: plane points around the sphere's foot.
    fn pool() -> TargetPool {
        let mut scene = SphereOnPlane::resting(0.3);
        let hits: Vec<SurfaceHit> = (0..96)
            .map(|k| {
                let (a, r) = (k as f32 * 0.83, 0.05 + 0.006 * k as f32);
                SurfaceHit {
                    t: 0.0,
                    point: [r * a.cos(), r * a.sin(), 0.0],
                    normal: [0.0, 0.0, 1.0],
                }
            })
            .collect();
        let config = small_config();
        let mut pool = TargetPool::default();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(2);
        pool.extend(
            &mut scene,
            None,
            &config,
            800.0,
            ColourSpace::Srgb,
            &hits,
            &mut rng,
        );
        pool
    }

    fn small_config() -> Stage2Config {
        let mut c = Config::preset("fast").unwrap().stage2;
        c.batch_points = 32;
        c.iterations = 60;
        c.warmup_iterations = 5;
        // Fast enough for the 60 steps of the tests to show both losses falling.
        c.indirect_learning_rate = c.learning_rate;
        for f in [&mut c.visibility, &mut c.indirect] {
            f.hash.log2_table = 12;
            f.hidden_width = 32;
        }
        c
    }

    #[test]
    fn training_fits_the_targets_and_resumes_bit_exactly() {
        let config = small_config();
        let pool = pool();
        let mut full = Stage2Trainer::new(&config, pool.clone(), 9).unwrap();
        let mut records = Vec::new();
        for _ in 0..config.iterations {
            records.push(full.step().unwrap());
        }
        let first: f64 = records[..5].iter().map(|r| r.loss).sum::<f64>() / 5.0;
        let last: f64 = records[records.len() - 5..]
            .iter()
            .map(|r| r.loss)
            .sum::<f64>()
            / 5.0;
        assert!(last < 0.7 * first, "loss {first} → {last}");
        let indirect = |r: &[Stage2StepRecord]| {
            r.iter().map(|r| r.loss_indirect).sum::<f64>() / r.len() as f64
        };
        let (first, last) = (
            indirect(&records[..5]),
            indirect(&records[records.len() - 5..]),
        );
        assert!(last < 0.8 * first, "indirect loss {first} → {last}");

        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("stage2.safetensors");
        let mut a = Stage2Trainer::new(&config, pool.clone(), 9).unwrap();
        for _ in 0..25 {
            a.step().unwrap();
        }
        a.save(&path).unwrap();
        let mut b = Stage2Trainer::new(&config, pool, 9).unwrap();
        b.load(&path).unwrap();
        assert_eq!(b.step_count(), 25);
        let mut resumed = Vec::new();
        for _ in 25..config.iterations {
            resumed.push(b.step().unwrap());
        }
        assert_eq!(resumed, records[25..].to_vec());
        for (p, q) in b.fields.params.iter().zip(&full.fields.params) {
            assert_eq!(p.data, q.data, "{}", p.name);
        }
        let (loaded, steps) = Stage2Fields::load(&config, &path).unwrap();
        assert_eq!(steps, 25);
        assert_eq!(loaded.params[0].data, a.fields.params[0].data);
    }

    #[test]
    fn a_nan_target_stops_training_naming_the_step() {
        let config = small_config();
        let mut pool = pool();
        pool.visibility.iter_mut().for_each(|v| *v = f32::NAN);
        let mut trainer = Stage2Trainer::new(&config, pool, 1).unwrap();
        let err = trainer.step().unwrap_err().to_string();
        assert!(
            err.contains("step 0") && err.contains("visibility"),
            "{err}"
        );
        let err = Stage2Trainer::new(&config, TargetPool::default(), 1)
            .err()
            .unwrap()
            .to_string();
        assert!(err.contains("no surface point"), "{err}");
        // The pool the other tests train on really holds occluded directions.
        assert!(super::tests::pool().visibility.iter().any(|&v| v < 0.1));
    }
}
