//! Multiresolution hash encoding (Instant-NGP) with trilinear interpolation and progressive level activation.
//!
//! Domain: positions in [−bound, bound]³ are mapped to u ∈ [0,1]³ (outside values are clamped, with zero gradient
//! along a clamped axis). Level l has resolution N_l = ⌊base·growth^l⌋ cells per axis; its (N_l+1)³ vertices are
//! indexed densely when they fit in 2^T rows, otherwise by the spatial hash (x·1 ⊕ y·2654435761 ⊕ z·805459861) mod
//! 2^T. The table is one buffer of `rows × F` values, level after level (checkpoint name `table`). Levels at or
//! above `active_levels` output zeros and receive no gradient (coarse-to-fine training).
//!
//! Forward keeps nothing: backward recomputes cell and weights, which is cheaper than storing 8 indices and weights
//! per level and point. The table gradient runs one task per level, so no two threads write the same row and rows
//! are summed in point order (deterministic); the input gradient runs over chunks of points.

use rand::{Rng, RngExt};
use rayon::prelude::*;

use crate::error::{NnError, Result};
use crate::param::TensorView;
use crate::real::Real;

/// Points per parallel task.
const CHUNK_POINTS: usize = 256;
/// Spatial-hash primes of Instant-NGP (the first is 1 for coherence along x).
const HASH_PRIMES: [u32; 3] = [1, 2_654_435_761, 805_459_861];
/// Half-width of the uniform initialisation of table entries (Instant-NGP).
const INIT_RANGE: f32 = 1e-4;

/// Shape of a hash grid.
#[derive(Clone, Debug, PartialEq)]
pub struct HashGridConfig {
    /// Number of levels L.
    pub levels: usize,
    /// Features per level F.
    pub features_per_level: usize,
    /// log2 of the largest table size T per level.
    pub log2_table_size: u32,
    /// Resolution of the coarsest level.
    pub base_resolution: u32,
    /// Resolution ratio between consecutive levels.
    pub growth_factor: f64,
    /// Half-width of the cube that maps onto the grid.
    pub bound: f32,
}

/// One level's place in the table.
#[derive(Clone, Copy, Debug)]
struct Level {
    resolution: u32,
    first_row: usize,
    rows: usize,
    dense: bool,
}

/// A multiresolution hash grid's shape; the table lives outside it.
#[derive(Clone, Debug)]
pub struct HashGrid {
    config: HashGridConfig,
    levels: Vec<Level>,
    rows: usize,
    active_levels: usize,
}

/// A raw pointer that may be shared by tasks that write disjoint ranges.
#[derive(Clone, Copy)]
struct SharedMut<T>(*mut T);
// SAFETY: only used where every task writes a disjoint range (one level's rows).
unsafe impl<T> Send for SharedMut<T> {}
unsafe impl<T> Sync for SharedMut<T> {}
impl<T> SharedMut<T> {
    fn get(self) -> *mut T {
        self.0
    }
}

/// A point's cell at one level: lowest vertex, fractional position, and d(position in cells)/d(input).
struct Cell<T> {
    vertex: [u32; 3],
    frac: [T; 3],
    slope: [T; 3],
}

impl HashGrid {
    /// Checks the configuration and lays out the levels.
    pub fn new(config: HashGridConfig) -> Result<Self> {
        let bad = |m: String| Err(NnError::Config(format!("hash grid: {m}")));
        if config.levels == 0 || config.features_per_level == 0 {
            return bad(format!("needs levels and features > 0, got {config:?}"));
        }
        if !(1..=28).contains(&config.log2_table_size) {
            return bad(format!(
                "log2 table size must be in 1..=28, got {}",
                config.log2_table_size
            ));
        }
        if config.base_resolution < 1 || !(config.growth_factor >= 1.0) || !(config.bound > 0.0) {
            return bad(format!(
                "needs base resolution >= 1, growth >= 1 and bound > 0, got {config:?}"
            ));
        }
        let table = 1usize << config.log2_table_size;
        let mut levels = Vec::with_capacity(config.levels);
        let mut first_row = 0;
        for l in 0..config.levels {
            let res = (config.base_resolution as f64 * config.growth_factor.powi(l as i32)).floor();
            if res > (1u64 << 30) as f64 {
                return bad(format!("level {l} resolution {res} is too large"));
            }
            let resolution = res as u32;
            let vertices = (resolution as usize + 1).pow(3);
            let dense = vertices <= table;
            let rows = if dense { vertices } else { table };
            levels.push(Level {
                resolution,
                first_row,
                rows,
                dense,
            });
            first_row += rows;
        }
        Ok(HashGrid {
            active_levels: config.levels,
            config,
            levels,
            rows: first_row,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &HashGridConfig {
        &self.config
    }

    /// Output width L·F.
    pub fn output_dim(&self) -> usize {
        self.config.levels * self.config.features_per_level
    }

    /// Rows of the table (over all levels); each row holds F values.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Length of the table buffer.
    pub fn table_len(&self) -> usize {
        self.rows * self.config.features_per_level
    }

    /// Cells per axis of level `l`.
    pub fn level_resolution(&self, l: usize) -> u32 {
        self.levels[l].resolution
    }

    /// Levels currently in use (the coarsest ones).
    pub fn active_levels(&self) -> usize {
        self.active_levels
    }

    /// Uses only the `n` coarsest levels (clamped to 1..=L); the others output zero and get no gradient.
    pub fn set_active_levels(&mut self, n: usize) {
        self.active_levels = n.clamp(1, self.config.levels);
    }

    /// A fresh table, uniform in ±1e-4.
    pub fn init_table(&self, rng: &mut impl Rng) -> Vec<f32> {
        (0..self.table_len())
            .map(|_| rng.random_range(-INIT_RANGE..INIT_RANGE))
            .collect()
    }

    /// Checkpoint layout of the table.
    pub fn tensor_views(&self) -> Vec<TensorView> {
        vec![TensorView {
            name: "table".into(),
            shape: vec![self.rows, self.config.features_per_level],
            offset: 0,
        }]
    }

    #[inline(always)]
    fn cell<T: Real>(&self, level: &Level, x: &[T]) -> Cell<T> {
        let bound = T::from_f64(self.config.bound as f64);
        let inv_width = T::ONE / (bound + bound);
        let res = T::from_f64(level.resolution as f64);
        let mut cell = Cell {
            vertex: [0; 3],
            frac: [T::ZERO; 3],
            slope: [T::ZERO; 3],
        };
        for d in 0..3 {
            let u = (x[d] + bound) * inv_width;
            let inside = u >= T::ZERO && u <= T::ONE;
            let pos = u.max(T::ZERO).min(T::ONE) * res;
            let i = pos.floor().min(res - T::ONE);
            cell.vertex[d] = i.to_f64() as u32;
            cell.frac[d] = pos - i;
            cell.slope[d] = if inside { res * inv_width } else { T::ZERO };
        }
        cell
    }

    /// Table row (within the level) of the cell corner `corner` (bit d set: +1 along axis d).
    #[inline(always)]
    fn corner_row(&self, level: &Level, vertex: [u32; 3], corner: usize) -> usize {
        let v = [0, 1, 2].map(|d| vertex[d] + ((corner >> d) & 1) as u32);
        if level.dense {
            let side = level.resolution as usize + 1;
            v[0] as usize + side * (v[1] as usize + side * v[2] as usize)
        } else {
            let h = v[0].wrapping_mul(HASH_PRIMES[0])
                ^ v[1].wrapping_mul(HASH_PRIMES[1])
                ^ v[2].wrapping_mul(HASH_PRIMES[2]);
            (h as usize) & (level.rows - 1)
        }
    }

    /// Trilinear weight of `corner`, and its derivatives w.r.t. the three fractional coordinates.
    #[inline(always)]
    fn corner_weight<T: Real>(frac: &[T; 3], corner: usize) -> (T, [T; 3]) {
        let mut w = [T::ZERO; 3];
        let mut dw = [T::ZERO; 3];
        for d in 0..3 {
            if (corner >> d) & 1 == 1 {
                w[d] = frac[d];
                dw[d] = T::ONE;
            } else {
                w[d] = T::ONE - frac[d];
                dw[d] = -T::ONE;
            }
        }
        (
            w[0] * w[1] * w[2],
            [
                dw[0] * w[1] * w[2],
                w[0] * dw[1] * w[2],
                w[0] * w[1] * dw[2],
            ],
        )
    }

    fn check_lengths<T>(&self, table: &[T], positions: &[T], per_point: &[T]) -> usize {
        let n = positions.len() / 3;
        assert_eq!(
            positions.len(),
            n * 3,
            "hash grid: positions must be points × 3"
        );
        assert_eq!(table.len(), self.table_len(), "hash grid: table length");
        assert_eq!(
            per_point.len(),
            n * self.output_dim(),
            "hash grid: output length"
        );
        n
    }

    /// Encodes `positions` (`points × 3`) into `output` (`points × L·F`).
    pub fn forward<T: Real>(&self, table: &[T], positions: &[T], output: &mut [T]) {
        self.check_lengths(table, positions, output);
        let (f, width) = (self.config.features_per_level, self.output_dim());
        output
            .par_chunks_mut(CHUNK_POINTS * width)
            .zip(positions.par_chunks(CHUNK_POINTS * 3))
            .for_each(|(out, xs)| {
                out.iter_mut().for_each(|v| *v = T::ZERO);
                for (l, level) in self.levels.iter().enumerate().take(self.active_levels) {
                    let level_table =
                        &table[level.first_row * f..(level.first_row + level.rows) * f];
                    for (o, x) in out.chunks_exact_mut(width).zip(xs.chunks_exact(3)) {
                        let cell = self.cell(level, x);
                        let o = &mut o[l * f..(l + 1) * f];
                        for corner in 0..8 {
                            let (w, _) = Self::corner_weight(&cell.frac, corner);
                            let row = self.corner_row(level, cell.vertex, corner);
                            for (ov, tv) in o.iter_mut().zip(&level_table[row * f..(row + 1) * f]) {
                                *ov += w * *tv;
                            }
                        }
                    }
                }
            });
    }

    /// Adds the table gradient for `d_output` into `table_grad` and flags the touched rows; if given, overwrites
    /// `d_positions` (`points × 3`) with the gradient w.r.t. the positions.
    pub fn backward<T: Real>(
        &self,
        table: &[T],
        positions: &[T],
        d_output: &[T],
        table_grad: &mut [T],
        touched: Option<&mut [u8]>,
        d_positions: Option<&mut [T]>,
    ) {
        let n = self.check_lengths(table, positions, d_output);
        assert_eq!(
            table_grad.len(),
            self.table_len(),
            "hash grid: table gradient length"
        );
        let (f, width) = (self.config.features_per_level, self.output_dim());
        let touched_len = touched.as_ref().map(|t| t.len());
        if let Some(len) = touched_len {
            assert_eq!(
                len, self.rows,
                "hash grid: touched flags must have one entry per row"
            );
        }
        let grad_ptr = SharedMut(table_grad.as_mut_ptr());
        let touched_ptr = touched.map(|t| SharedMut(t.as_mut_ptr()));
        self.levels[..self.active_levels]
            .par_iter()
            .enumerate()
            .for_each(|(l, level)| {
                // SAFETY: levels occupy disjoint row ranges of the table (and of the flags), and each level is one task.
                let grad = unsafe {
                    std::slice::from_raw_parts_mut(
                        grad_ptr.get().add(level.first_row * f),
                        level.rows * f,
                    )
                };
                let mut flags = touched_ptr.map(|p| unsafe {
                    std::slice::from_raw_parts_mut(p.get().add(level.first_row), level.rows)
                });
                for p in 0..n {
                    let cell = self.cell(level, &positions[p * 3..p * 3 + 3]);
                    let g = &d_output[p * width + l * f..p * width + (l + 1) * f];
                    for corner in 0..8 {
                        let (w, _) = Self::corner_weight(&cell.frac, corner);
                        let row = self.corner_row(level, cell.vertex, corner);
                        for (gv, dv) in grad[row * f..(row + 1) * f].iter_mut().zip(g) {
                            *gv += w * *dv;
                        }
                        if let Some(flags) = flags.as_deref_mut() {
                            flags[row] = 1;
                        }
                    }
                }
            });
        if let Some(dx) = d_positions {
            assert_eq!(dx.len(), n * 3, "hash grid: position gradient length");
            self.position_gradient(table, positions, d_output, dx);
        }
    }

    /// d_positions = Σ_levels Σ_corners (∂w/∂x)·⟨table row, upstream gradient⟩.
    fn position_gradient<T: Real>(
        &self,
        table: &[T],
        positions: &[T],
        d_output: &[T],
        d_positions: &mut [T],
    ) {
        let (f, width) = (self.config.features_per_level, self.output_dim());
        d_positions
            .par_chunks_mut(CHUNK_POINTS * 3)
            .zip(
                positions
                    .par_chunks(CHUNK_POINTS * 3)
                    .zip(d_output.par_chunks(CHUNK_POINTS * width)),
            )
            .for_each(|(dx, (xs, gs))| {
                dx.iter_mut().for_each(|v| *v = T::ZERO);
                for (l, level) in self.levels.iter().enumerate().take(self.active_levels) {
                    let level_table =
                        &table[level.first_row * f..(level.first_row + level.rows) * f];
                    for ((d, x), g) in dx
                        .chunks_exact_mut(3)
                        .zip(xs.chunks_exact(3))
                        .zip(gs.chunks_exact(width))
                    {
                        let cell = self.cell(level, x);
                        let g = &g[l * f..(l + 1) * f];
                        let mut d_frac = [T::ZERO; 3];
                        for corner in 0..8 {
                            let (_, dw) = Self::corner_weight(&cell.frac, corner);
                            let row = self.corner_row(level, cell.vertex, corner);
                            let mut dot = T::ZERO;
                            for (tv, gv) in level_table[row * f..(row + 1) * f].iter().zip(g) {
                                dot += *tv * *gv;
                            }
                            for a in 0..3 {
                                d_frac[a] += dw[a] * dot;
                            }
                        }
                        for a in 0..3 {
                            d[a] += d_frac[a] * cell.slope[a];
                        }
                    }
                }
            });
    }
}
