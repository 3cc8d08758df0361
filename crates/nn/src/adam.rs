//! Adam with per-group learning rates, the warm-up + cosine schedule of METHOD.md §1.10, dense updates for
//! networks and lazy sparse updates for hash tables.
//!
//! Sparse rule (lazy Adam, as TensorFlow's LazyAdam): a row's moments decay and its parameters move only on
//! steps where it received a gradient, and its bias correction uses its own count of such steps, so a row seen
//! for the t-th time is corrected by 1 − β^t exactly as if it were a dense parameter stepped t times. Untouched
//! rows cost nothing, which matters for tables of millions of rows of which a batch touches a fraction.

use rayon::prelude::*;

use crate::error::{NnError, Result};
use crate::isa::{ChunkKernel, dispatch, with_feature_count};
use crate::param::Parameter;

/// Values per parallel task of the dense update.
const DENSE_BLOCK: usize = 1 << 15;
/// Rows per parallel task of the sparse update.
const SPARSE_BLOCK: usize = 1 << 14;
/// Longest table of per-row bias corrections built per step (row step counts above it compute theirs directly).
const MAX_CORRECTION_TABLE: usize = 1 << 16;

/// Adam's constants (defaults: PyTorch's β = (0.9, 0.999), ε = 1e-8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdamConfig {
    /// Decay of the first moment.
    pub beta1: f32,
    /// Decay of the second moment.
    pub beta2: f32,
    /// Added to √v̂.
    pub eps: f32,
}

impl Default for AdamConfig {
    fn default() -> Self {
        AdamConfig {
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
        }
    }
}

/// Learning-rate factor: linear warm-up it/warm-up for it < warm-up, then cosine decay to `alpha` at `total`:
/// 0.5(1 + cos(πp))(1 − α) + α with p = (it − warm-up)/(total − warm-up). `it` counts steps already taken, so
/// (as in NeuS) the first step of a warm-up runs at factor 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LrSchedule {
    /// Warm-up length in steps.
    pub warmup_steps: u64,
    /// Step at which the cosine reaches `alpha`.
    pub total_steps: u64,
    /// Final factor.
    pub alpha: f64,
}

impl LrSchedule {
    /// A constant factor of 1.
    pub fn constant() -> Self {
        LrSchedule {
            warmup_steps: 0,
            total_steps: 0,
            alpha: 1.0,
        }
    }

    /// The factor at step `it`.
    pub fn factor(&self, it: u64) -> f64 {
        if it < self.warmup_steps {
            return it as f64 / self.warmup_steps as f64;
        }
        let span = self.total_steps.saturating_sub(self.warmup_steps);
        let p = if span == 0 {
            1.0
        } else {
            ((it - self.warmup_steps) as f64 / span as f64).min(1.0)
        };
        0.5 * (1.0 + (std::f64::consts::PI * p).cos()) * (1.0 - self.alpha) + self.alpha
    }
}

/// Adam's moments for one parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct AdamState {
    /// First moment.
    pub exp_avg: Vec<f32>,
    /// Second moment.
    pub exp_avg_sq: Vec<f32>,
    /// Steps taken by each row (sparse parameters only).
    pub row_steps: Option<Vec<u32>>,
}

/// The optimiser over a list of parameters (one group each).
#[derive(Clone, Debug)]
pub struct Adam {
    /// Constants.
    pub config: AdamConfig,
    /// Learning-rate schedule shared by all groups.
    pub schedule: LrSchedule,
    /// Steps taken.
    pub step: u64,
    /// State per parameter, in the order of the parameter list.
    pub states: Vec<AdamState>,
    /// Scratch: `corrections` for row step counts 1, 2, … of the current step (powers per row would dominate).
    correction_table: Vec<(f32, f32)>,
}

impl Adam {
    /// Fresh state for `params` (the list later passed to [`Adam::step`], in the same order).
    pub fn new(config: AdamConfig, schedule: LrSchedule, params: &[Parameter]) -> Self {
        let states = params
            .iter()
            .map(|p| AdamState {
                exp_avg: vec![0.0; p.data.len()],
                exp_avg_sq: vec![0.0; p.data.len()],
                row_steps: p.touched.as_ref().map(|t| vec![0; t.flags.len()]),
            })
            .collect();
        Adam {
            config,
            schedule,
            step: 0,
            states,
            correction_table: Vec::new(),
        }
    }

    /// Schedule factor of the next step.
    pub fn lr_factor(&self) -> f64 {
        self.schedule.factor(self.step)
    }

    /// Applies one step with the accumulated gradients and clears them (and the touched flags).
    ///
    /// A NaN or infinite gradient value is detected in the same sweep (a separate scan would read every gradient
    /// once more, tens of MB a step for the hash tables) and reported as [`NnError::NonFiniteGradient`] naming the
    /// first such parameter, after the whole step has been applied: the parameters are then unusable.
    pub fn step(&mut self, params: &mut [Parameter]) -> Result<()> {
        if params.len() != self.states.len() {
            return Err(NnError::Config(format!(
                "Adam was built for {} parameters, stepped with {}",
                self.states.len(),
                params.len()
            )));
        }
        let factor = self.lr_factor();
        self.step += 1;
        let cfg = self.config;
        let mut non_finite: Option<String> = None;
        for (p, state) in params.iter_mut().zip(&mut self.states) {
            if state.exp_avg.len() != p.data.len() {
                return Err(NnError::Config(format!(
                    "Adam state of {} has the wrong length",
                    p.name
                )));
            }
            let lr = p.lr as f64 * factor;
            let bad = match (&mut p.touched, &mut state.row_steps) {
                (Some(touched), Some(row_steps)) => {
                    let f = touched.row_width;
                    // A row has been stepped at most `self.step` times.
                    let table_len = (self.step as usize).min(MAX_CORRECTION_TABLE);
                    self.correction_table.clear();
                    // Running powers β^t (relative rounding below t·1e-16) instead of a powi per entry.
                    let (mut p1, mut p2) = (1.0f64, 1.0f64);
                    self.correction_table.extend((0..table_len).map(|_| {
                        p1 *= cfg.beta1 as f64;
                        p2 *= cfg.beta2 as f64;
                        ((lr / (1.0 - p1)) as f32, (1.0 - p2).sqrt() as f32)
                    }));
                    let table = &self.correction_table;
                    touched
                        .flags
                        .par_chunks_mut(SPARSE_BLOCK)
                        .zip(row_steps.par_chunks_mut(SPARSE_BLOCK))
                        .zip(
                            p.data
                                .par_chunks_mut(SPARSE_BLOCK * f)
                                .zip(p.grad.par_chunks_mut(SPARSE_BLOCK * f)),
                        )
                        .zip(
                            state
                                .exp_avg
                                .par_chunks_mut(SPARSE_BLOCK * f)
                                .zip(state.exp_avg_sq.par_chunks_mut(SPARSE_BLOCK * f)),
                        )
                        .map(|(((flags, steps), (data, grad)), (m, v))| {
                            let mut block = SparseBlock {
                                cfg,
                                lr,
                                table,
                                row_width: f,
                                flags,
                                steps,
                                data,
                                grad,
                                m,
                                v,
                                non_finite: false,
                            };
                            dispatch(&mut block);
                            block.non_finite
                        })
                        .reduce(|| false, |a, b| a | b)
                }
                (None, None) => {
                    let (size, bc2) = corrections(cfg, lr, self.step);
                    p.data
                        .par_chunks_mut(DENSE_BLOCK)
                        .zip(p.grad.par_chunks_mut(DENSE_BLOCK))
                        .zip(
                            state
                                .exp_avg
                                .par_chunks_mut(DENSE_BLOCK)
                                .zip(state.exp_avg_sq.par_chunks_mut(DENSE_BLOCK)),
                        )
                        .map(|((data, grad), (m, v))| update(cfg, size, bc2, data, grad, m, v))
                        .reduce(|| false, |a, b| a | b)
                }
                _ => {
                    return Err(NnError::Config(format!(
                        "Adam state of {} disagrees on sparsity",
                        p.name
                    )));
                }
            };
            if bad && non_finite.is_none() {
                non_finite = Some(p.name.clone());
            }
        }
        match non_finite {
            Some(parameter) => Err(NnError::NonFiniteGradient { parameter }),
            None => Ok(()),
        }
    }
}

/// Step size lr/(1 − β1^t) and √(1 − β2^t), as PyTorch computes them.
fn corrections(cfg: AdamConfig, lr: f64, t: u64) -> (f32, f32) {
    let t = t.min(i32::MAX as u64) as i32;
    let bc1 = 1.0 - (cfg.beta1 as f64).powi(t);
    let bc2 = 1.0 - (cfg.beta2 as f64).powi(t);
    ((lr / bc1) as f32, bc2.sqrt() as f32)
}

/// Adam's update of one value: the new (parameter, first moment, second moment).
#[inline(always)]
fn update_value(
    cfg: AdamConfig,
    step_size: f32,
    bc2_sqrt: f32,
    p: f32,
    g: f32,
    m: f32,
    v: f32,
) -> (f32, f32, f32) {
    let (b1, b2) = (cfg.beta1, cfg.beta2);
    let m = b1 * m + (1.0 - b1) * g;
    let v = b2 * v + (1.0 - b2) * g * g;
    (p - step_size * m / (v.sqrt() / bc2_sqrt + cfg.eps), m, v)
}

/// The Adam update of one run of values; clears their gradient. Returns whether a gradient value was NaN or
/// infinite.
#[inline]
fn update(
    cfg: AdamConfig,
    step_size: f32,
    bc2_sqrt: f32,
    data: &mut [f32],
    grad: &mut [f32],
    m: &mut [f32],
    v: &mut [f32],
) -> bool {
    let mut non_finite = false;
    for (((p, g), m), v) in data
        .iter_mut()
        .zip(grad.iter_mut())
        .zip(m.iter_mut())
        .zip(v.iter_mut())
    {
        non_finite |= !g.is_finite();
        (*p, *m, *v) = update_value(cfg, step_size, bc2_sqrt, *p, *g, *m, *v);
        *g = 0.0;
    }
    non_finite
}

/// Values per lane group of the sparse update: the rows' corrections are looked up into arrays of this length
/// first, so the update itself runs branch-free over whole vectors (a touched row is a coin flip to the branch
/// predictor when a batch touches about half the rows of a level).
const LANE_VALUES: usize = 256;

/// The lazy sparse update of one block of rows; clears their gradient and flags.
struct SparseBlock<'a> {
    cfg: AdamConfig,
    lr: f64,
    /// Corrections for row step counts 1, 2, …
    table: &'a [(f32, f32)],
    row_width: usize,
    flags: &'a mut [u8],
    steps: &'a mut [u32],
    data: &'a mut [f32],
    grad: &'a mut [f32],
    m: &'a mut [f32],
    v: &'a mut [f32],
    /// Set when a gradient value of the block was NaN or infinite.
    non_finite: bool,
}

impl SparseBlock<'_> {
    /// Step size and √(1 − β2^t) of a row stepped for the t-th time (t ≥ 1).
    #[inline(always)]
    fn row_corrections(&self, t: u32) -> (f32, f32) {
        match self.table.get(t as usize - 1) {
            Some(&c) => c,
            None => corrections(self.cfg, self.lr, t as u64),
        }
    }
}

impl ChunkKernel for SparseBlock<'_> {
    #[inline(always)]
    fn run<const FMA: bool, const MR: usize, const NR: usize>(&mut self) {
        with_feature_count!(self.row_width, F => self.sweep::<F>())
    }
}

impl SparseBlock<'_> {
    /// The update with rows of `F` values (`F` = 0: `row_width`, read at run time).
    #[inline(always)]
    fn sweep<const F: usize>(&mut self) {
        let f = if F == 0 { self.row_width } else { F };
        if f > LANE_VALUES {
            // Rows wider than a lane group are vectors by themselves.
            for r in 0..self.flags.len() {
                if self.flags[r] == 0 {
                    continue;
                }
                self.flags[r] = 0;
                self.steps[r] += 1;
                let (size, bc2) = self.row_corrections(self.steps[r]);
                let span = r * f..(r + 1) * f;
                self.non_finite |= update(
                    self.cfg,
                    size,
                    bc2,
                    &mut self.data[span.clone()],
                    &mut self.grad[span.clone()],
                    &mut self.m[span.clone()],
                    &mut self.v[span],
                );
            }
            return;
        }
        let rows_per_group = LANE_VALUES / f;
        let mut size = [0.0f32; LANE_VALUES];
        let mut bc2 = [1.0f32; LANE_VALUES];
        let mut on = [false; LANE_VALUES];
        for r0 in (0..self.flags.len()).step_by(rows_per_group) {
            let r1 = (r0 + rows_per_group).min(self.flags.len());
            // An OR over the group, not `all`: a loop that can stop early is not vectorised, and this test runs for
            // every group of every table while only a fraction of the rows were touched.
            if self.flags[r0..r1].iter().fold(0u8, |acc, &x| acc | x) == 0 {
                continue;
            }
            for r in r0..r1 {
                let hit = self.flags[r] != 0;
                self.flags[r] = 0;
                self.steps[r] += hit as u32;
                let (s, b) = if hit {
                    self.row_corrections(self.steps[r])
                } else {
                    (0.0, 1.0)
                };
                let j = (r - r0) * f;
                size[j..j + f].fill(s);
                bc2[j..j + f].fill(b);
                on[j..j + f].fill(hit);
            }
            let span = r0 * f..r1 * f;
            let n = span.len();
            let (data, grad) = (&mut self.data[span.clone()], &mut self.grad[span.clone()]);
            let (m, v) = (&mut self.m[span.clone()], &mut self.v[span]);
            let mut bad = false;
            for ((((p, g), (m, v)), (&s, &b)), &hit) in data
                .iter_mut()
                .zip(grad.iter_mut())
                .zip(m.iter_mut().zip(v.iter_mut()))
                .zip(size[..n].iter().zip(&bc2[..n]))
                .zip(&on[..n])
            {
                // Untouched rows hold zero gradients, so the test needs no mask.
                bad |= !g.is_finite();
                let (pn, mn, vn) = update_value(self.cfg, s, b, *p, *g, *m, *v);
                *p = if hit { pn } else { *p };
                *m = if hit { mn } else { *m };
                *v = if hit { vn } else { *v };
                *g = if hit { 0.0 } else { *g };
            }
            self.non_finite |= bad;
        }
    }
}
