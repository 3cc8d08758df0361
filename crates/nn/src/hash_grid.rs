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
use crate::isa::{ChunkKernel, dispatch, with_feature_count};
use crate::mlp::ensure_len;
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

impl HashGridConfig {
    /// The configuration whose levels grow geometrically from `base_resolution` to `finest_resolution` (the
    /// Instant-NGP growth factor b = (N_max/N_min)^(1/(L−1)); 1 for a single level).
    pub fn from_resolutions(
        levels: usize,
        features_per_level: usize,
        log2_table_size: u32,
        base_resolution: u32,
        finest_resolution: u32,
        bound: f32,
    ) -> Self {
        let growth_factor = if levels > 1 {
            (f64::from(finest_resolution) / f64::from(base_resolution))
                .powf(1.0 / (levels - 1) as f64)
        } else {
            1.0
        };
        Self {
            levels,
            features_per_level,
            log2_table_size,
            base_resolution,
            growth_factor,
            bound,
        }
    }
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

/// The cells of a batch of points at one level, lane i for point i: the 8 corner rows (within the level), their
/// trilinear weights, the fractional position and d(position in cells)/d(input) per axis (zero where clamped).
struct CellBatch<T> {
    rows: [[u32; GATHER_BATCH]; 8],
    weights: [[T; GATHER_BATCH]; 8],
    frac: [[T; GATHER_BATCH]; 3],
    slope: [[T; GATHER_BATCH]; 3],
}

impl<T: Real> CellBatch<T> {
    fn new() -> Self {
        CellBatch {
            rows: [[0; GATHER_BATCH]; 8],
            weights: [[T::ZERO; GATHER_BATCH]; 8],
            frac: [[T::ZERO; GATHER_BATCH]; 3],
            slope: [[T::ZERO; GATHER_BATCH]; 3],
        }
    }
}

/// Points whose cells are computed (and their rows prefetched) before any of their rows is read, so that many
/// table reads are in flight at once: the fine levels are bound by memory latency, not arithmetic.
const GATHER_BATCH: usize = 16;

/// Asks the cache for the line holding `p` (a hint; no effect on results).
#[inline(always)]
fn prefetch<T>(p: *const T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: prefetch never faults, whatever the address.
    unsafe {
        std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(p as *const i8)
    };
    #[cfg(not(target_arch = "x86_64"))]
    let _ = p;
}

/// Corner c has offset bit d set when it lies at +1 along axis d.
#[inline(always)]
fn bit(c: usize, d: usize) -> usize {
    (c >> d) & 1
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
        if config.base_resolution < 1
            || config.growth_factor.is_nan()
            || config.growth_factor < 1.0
            || config.bound.is_nan()
            || config.bound <= 0.0
        {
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

    /// Features per level: the constant `F` of a kernel specialised by `with_feature_count!`, or the
    /// configured count when `F` is 0.
    #[inline(always)]
    fn features<const F: usize>(&self) -> usize {
        if F == 0 {
            self.config.features_per_level
        } else {
            F
        }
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

    /// Cell edge length of the finest active level in input units: the natural finite-difference step for
    /// normals (Neuralangelo ties it to this level as levels are activated).
    pub fn finest_active_cell_size(&self) -> f64 {
        2.0 * self.config.bound as f64 / self.levels[self.active_levels - 1].resolution as f64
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

    /// Cells of up to `GATHER_BATCH` consecutive points `xs` at `level`, computed lane by lane (structure of
    /// arrays, so the index and weight arithmetic vectorises), prefetching the rows at `rows_of` (a level's first
    /// row of the table or of the gradient; prefetches never fault, so a raw pointer suffices).
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // lane loops over parallel arrays vectorise best as index loops
    fn batch_cells<T: Real, U, const F: usize>(
        &self,
        level: &Level,
        xs: &[T],
        rows_of: *const U,
        b: &mut CellBatch<T>,
    ) {
        let n = xs.len() / 3;
        let bound = T::from_f64(self.config.bound as f64);
        let inv_width = T::ONE / (bound + bound);
        let res = T::from_f64(level.resolution as f64);
        let last_cell = level.resolution - 1;
        let mut vertex = [[0u32; GATHER_BATCH]; 3];
        for d in 0..3 {
            for i in 0..GATHER_BATCH {
                let x = if i < n { xs[i * 3 + d] } else { T::ZERO };
                let u = (x + bound) * inv_width;
                let inside = u >= T::ZERO && u <= T::ONE;
                let pos = u.max(T::ZERO).min(T::ONE) * res;
                // pos ≥ 0, so truncation is floor; the top face belongs to the last cell.
                let v = (pos.to_f64() as u32).min(last_cell);
                vertex[d][i] = v;
                b.frac[d][i] = pos - T::from_f64(v as f64);
                b.slope[d][i] = if inside { res * inv_width } else { T::ZERO };
            }
        }
        if level.dense {
            let side = level.resolution + 1;
            for i in 0..GATHER_BATCH {
                let base = vertex[0][i] + side * (vertex[1][i] + side * vertex[2][i]);
                for c in 0..8 {
                    b.rows[c][i] = base
                        + bit(c, 0) as u32
                        + side * (bit(c, 1) as u32 + side * bit(c, 2) as u32);
                }
            }
        } else {
            let mask = (level.rows - 1) as u32;
            let mut hashed = [[[0u32; GATHER_BATCH]; 2]; 3];
            for d in 0..3 {
                for step in 0..2 {
                    for i in 0..GATHER_BATCH {
                        hashed[d][step][i] =
                            (vertex[d][i] + step as u32).wrapping_mul(HASH_PRIMES[d]);
                    }
                }
            }
            for c in 0..8 {
                for i in 0..GATHER_BATCH {
                    b.rows[c][i] = (hashed[0][bit(c, 0)][i]
                        ^ hashed[1][bit(c, 1)][i]
                        ^ hashed[2][bit(c, 2)][i])
                        & mask;
                }
            }
            // Corners c and c+1 differ only in x, whose hash prime is 1, so they usually share a cache line; but
            // about one in eight (x at the end of a line) does not, and an unprefetched miss stalls a whole L3
            // latency, so every corner is prefetched (a second prefetch of a line in flight costs next to nothing).
            let f = self.features::<F>();
            for c in 0..8 {
                for &row in &b.rows[c][..n] {
                    prefetch(rows_of.wrapping_add(row as usize * f));
                }
            }
        }
        for c in 0..8 {
            for i in 0..GATHER_BATCH {
                let axis = |d: usize| {
                    if bit(c, d) == 1 {
                        b.frac[d][i]
                    } else {
                        T::ONE - b.frac[d][i]
                    }
                };
                b.weights[c][i] = axis(0) * axis(1) * axis(2);
            }
        }
    }

    /// Derivatives of corner `c`'s trilinear weight w.r.t. the three fractional coordinates of lane `i`.
    #[inline(always)]
    fn weight_gradient<T: Real>(b: &CellBatch<T>, c: usize, i: usize) -> [T; 3] {
        let axis = |d: usize| {
            if bit(c, d) == 1 {
                b.frac[d][i]
            } else {
                T::ONE - b.frac[d][i]
            }
        };
        let sign = |d: usize| if bit(c, d) == 1 { T::ONE } else { -T::ONE };
        [
            sign(0) * axis(1) * axis(2),
            axis(0) * sign(1) * axis(2),
            axis(0) * axis(1) * sign(2),
        ]
    }

    fn check_lengths<T>(
        &self,
        table: &[T],
        positions: &[T],
        per_point: &[T],
        layout: RowLayout,
    ) -> usize {
        let n = positions.len() / 3;
        assert_eq!(
            positions.len(),
            n * 3,
            "hash grid: positions must be points × 3"
        );
        assert_eq!(table.len(), self.table_len(), "hash grid: table length");
        assert!(
            layout.offset + self.output_dim() <= layout.stride,
            "hash grid: {} features at column {} do not fit rows of {}",
            self.output_dim(),
            layout.offset,
            layout.stride
        );
        assert_eq!(
            per_point.len(),
            n * layout.stride,
            "hash grid: output length"
        );
        n
    }

    /// Encodes `positions` (`points × 3`) into `output` (`points × L·F`).
    pub fn forward<T: Real>(
        &self,
        table: &[T],
        positions: &[T],
        output: &mut [T],
        ws: &mut HashGridWorkspace<T>,
    ) {
        let layout = RowLayout::packed(self.output_dim());
        self.forward_into_rows(table, positions, output, layout, ws);
    }

    /// [`Self::forward`] into columns `layout.offset..layout.offset + L·F` of rows of `layout.stride` values (the
    /// other columns are left as they are), so that the features land in a network's input rows without a copy.
    pub fn forward_into_rows<T: Real>(
        &self,
        table: &[T],
        positions: &[T],
        output: &mut [T],
        layout: RowLayout,
        ws: &mut HashGridWorkspace<T>,
    ) {
        let n = self.check_lengths(table, positions, output, layout);
        if n == 0 {
            return;
        }
        let f = self.config.features_per_level;
        ensure_len(&mut ws.level_major, self.config.levels * n * f);
        ws.level_major
            .par_chunks_mut(n * f)
            .enumerate()
            .for_each(|(l, out)| {
                if l < self.active_levels {
                    dispatch(&mut ForwardLevel {
                        grid: self,
                        l,
                        table,
                        positions,
                        out,
                    });
                } else {
                    out.iter_mut().for_each(|v| *v = T::ZERO);
                }
            });
        self.level_major_to_points(&ws.level_major, output, layout);
    }

    /// Adds the table gradient for `d_output` into `table_grad` and flags the touched rows; if given, overwrites
    /// `d_positions` (`points × 3`) with the gradient w.r.t. the positions.
    #[allow(clippy::too_many_arguments)]
    pub fn backward<T: Real>(
        &self,
        table: &[T],
        positions: &[T],
        d_output: &[T],
        table_grad: &mut [T],
        touched: Option<&mut [u8]>,
        d_positions: Option<&mut [T]>,
        ws: &mut HashGridWorkspace<T>,
    ) {
        let layout = RowLayout::packed(self.output_dim());
        self.backward_from_rows(
            table,
            positions,
            d_output,
            layout,
            table_grad,
            touched,
            d_positions,
            ws,
        );
    }

    /// [`Self::backward`] with the output gradient in columns `layout.offset..layout.offset + L·F` of rows of
    /// `layout.stride` values (the layout of [`Self::forward_into_rows`]).
    #[allow(clippy::too_many_arguments)]
    pub fn backward_from_rows<T: Real>(
        &self,
        table: &[T],
        positions: &[T],
        d_output: &[T],
        layout: RowLayout,
        table_grad: &mut [T],
        touched: Option<&mut [u8]>,
        d_positions: Option<&mut [T]>,
        ws: &mut HashGridWorkspace<T>,
    ) {
        let n = self.check_lengths(table, positions, d_output, layout);
        if n == 0 {
            return;
        }
        assert_eq!(
            table_grad.len(),
            self.table_len(),
            "hash grid: table gradient length"
        );
        if let Some(t) = &touched {
            assert_eq!(
                t.len(),
                self.rows,
                "hash grid: touched flags must have one entry per row"
            );
        }
        let f = self.config.features_per_level;
        ensure_len(&mut ws.level_major, self.config.levels * n * f);
        self.points_to_level_major(d_output, layout, &mut ws.level_major);
        let level_major = &ws.level_major;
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
                let flags = touched_ptr.map(|p| unsafe {
                    std::slice::from_raw_parts_mut(p.get().add(level.first_row), level.rows)
                });
                let d_level = &level_major[l * n * f..(l + 1) * n * f];
                dispatch(&mut TableGradLevel {
                    grid: self,
                    l,
                    positions,
                    d_level,
                    grad,
                    flags,
                });
            });
        if let Some(dx) = d_positions {
            assert_eq!(
                dx.len(),
                positions.len(),
                "hash grid: position gradient length"
            );
            dx.par_chunks_mut(CHUNK_POINTS * 3)
                .zip(
                    positions
                        .par_chunks(CHUNK_POINTS * 3)
                        .zip(d_output.par_chunks(CHUNK_POINTS * layout.stride)),
                )
                .for_each(|(dx, (xs, gs))| {
                    dispatch(&mut PositionGradChunk {
                        grid: self,
                        table,
                        xs,
                        gs,
                        layout,
                        dx,
                    })
                });
        }
    }

    /// `points × L·F` from `L × points × F`, block by block so both sides stay in cache.
    fn level_major_to_points<T: Real>(
        &self,
        level_major: &[T],
        output: &mut [T],
        layout: RowLayout,
    ) {
        with_feature_count!(self.config.features_per_level, F => self.gather_points::<T, F>(level_major, output, layout))
    }

    #[inline(always)]
    fn gather_points<T: Real, const F: usize>(
        &self,
        level_major: &[T],
        output: &mut [T],
        layout: RowLayout,
    ) {
        let RowLayout { stride, offset } = layout;
        let n = output.len() / stride;
        output
            .par_chunks_mut(CHUNK_POINTS * stride)
            .enumerate()
            .for_each(|(b, out)| {
                // `f` is evaluated inside the closure, where it is the constant F: a value captured from outside
                // is read through the closure's environment, the copies below become `memcpy` calls of run-time
                // length, and the F instances fold into one.
                let f = self.features::<F>();
                let p0 = b * CHUNK_POINTS;
                for l in 0..self.config.levels {
                    let src = &level_major[(l * n + p0) * f..];
                    let column = offset + l * f;
                    for (o, s) in out.chunks_exact_mut(stride).zip(src.chunks_exact(f)) {
                        o[column..column + f].copy_from_slice(&s[..f]);
                    }
                }
            });
    }

    /// `L × points × F` from `points × L·F` (the inverse of `level_major_to_points`).
    fn points_to_level_major<T: Real>(
        &self,
        per_point: &[T],
        layout: RowLayout,
        level_major: &mut [T],
    ) {
        with_feature_count!(self.config.features_per_level, F => self.scatter_levels::<T, F>(per_point, layout, level_major))
    }

    #[inline(always)]
    fn scatter_levels<T: Real, const F: usize>(
        &self,
        per_point: &[T],
        layout: RowLayout,
        level_major: &mut [T],
    ) {
        let RowLayout { stride, offset } = layout;
        let n = per_point.len() / stride;
        let dst = SharedMut(level_major.as_mut_ptr());
        per_point
            .par_chunks(CHUNK_POINTS * stride)
            .enumerate()
            .for_each(|(b, rows)| {
                // Inside the closure for the reason given in `gather_points`.
                let f = self.features::<F>();
                let p0 = b * CHUNK_POINTS;
                let count = rows.len() / stride;
                for l in 0..self.config.levels {
                    // SAFETY: block b writes only points p0..p0+count of each level, disjoint from other blocks.
                    let out = unsafe {
                        std::slice::from_raw_parts_mut(dst.get().add((l * n + p0) * f), count * f)
                    };
                    let column = offset + l * f;
                    for (o, r) in out.chunks_exact_mut(f).zip(rows.chunks_exact(stride)) {
                        o[..f].copy_from_slice(&r[column..column + f]);
                    }
                }
            });
    }
}

/// Where a grid's `L·F` features sit in per-point rows: columns `offset..offset + L·F` of rows of `stride` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RowLayout {
    /// Values per row.
    pub stride: usize,
    /// Column of the first feature.
    pub offset: usize,
}

impl RowLayout {
    /// Rows that hold the features and nothing else.
    pub fn packed(width: usize) -> Self {
        RowLayout {
            stride: width,
            offset: 0,
        }
    }
}

/// Scratch of a hash-grid pass: features (or their gradients) level by level, `L × points × F`, so that each level
/// is one task sweeping contiguous memory while its table is hot in cache.
#[derive(Debug, Default)]
pub struct HashGridWorkspace<T> {
    level_major: Vec<T>,
}

impl<T: Real> HashGridWorkspace<T> {
    /// An empty workspace (it grows on first use and is then reused without allocation).
    pub fn new() -> Self {
        HashGridWorkspace {
            level_major: Vec::new(),
        }
    }
}

/// Forward of one level over all points.
struct ForwardLevel<'a, T> {
    grid: &'a HashGrid,
    l: usize,
    table: &'a [T],
    positions: &'a [T],
    out: &'a mut [T],
}

impl<T: Real> ChunkKernel for ForwardLevel<'_, T> {
    #[inline(always)]
    fn run<const FMA: bool, const MR: usize, const NR: usize>(&mut self) {
        with_feature_count!(self.grid.config.features_per_level, F => self.sweep::<FMA, F>())
    }
}

impl<T: Real> ForwardLevel<'_, T> {
    #[inline(always)]
    fn sweep<const FMA: bool, const F: usize>(&mut self) {
        let grid = self.grid;
        let f = grid.features::<F>();
        let level = &grid.levels[self.l];
        let level_table = &self.table[level.first_row * f..(level.first_row + level.rows) * f];
        let mut cells = CellBatch::new();
        for (outs, xs) in self
            .out
            .chunks_mut(GATHER_BATCH * f)
            .zip(self.positions.chunks(GATHER_BATCH * 3))
        {
            grid.batch_cells::<T, T, F>(level, xs, level_table.as_ptr(), &mut cells);
            for (i, o) in outs.chunks_exact_mut(f).enumerate() {
                o.iter_mut().for_each(|v| *v = T::ZERO);
                for c in 0..8 {
                    let (row, w) = (cells.rows[c][i] as usize, cells.weights[c][i]);
                    for (ov, tv) in o.iter_mut().zip(&level_table[row * f..(row + 1) * f]) {
                        *ov = w.mul_add_opt::<FMA>(*tv, *ov);
                    }
                }
            }
        }
    }
}

/// Table gradient of one level over all points, in point order.
struct TableGradLevel<'a, T> {
    grid: &'a HashGrid,
    l: usize,
    positions: &'a [T],
    /// This level's output gradient, `points × F`.
    d_level: &'a [T],
    grad: &'a mut [T],
    flags: Option<&'a mut [u8]>,
}

impl<T: Real> ChunkKernel for TableGradLevel<'_, T> {
    #[inline(always)]
    fn run<const FMA: bool, const MR: usize, const NR: usize>(&mut self) {
        with_feature_count!(self.grid.config.features_per_level, F => self.sweep::<FMA, F>())
    }
}

impl<T: Real> TableGradLevel<'_, T> {
    #[inline(always)]
    fn sweep<const FMA: bool, const F: usize>(&mut self) {
        let grid = self.grid;
        let f = grid.features::<F>();
        let level = &grid.levels[self.l];
        let mut cells = CellBatch::new();
        for (xs, gs) in self
            .positions
            .chunks(GATHER_BATCH * 3)
            .zip(self.d_level.chunks(GATHER_BATCH * f))
        {
            grid.batch_cells::<T, T, F>(level, xs, self.grad.as_ptr(), &mut cells);
            for (i, g) in gs.chunks_exact(f).enumerate() {
                for c in 0..8 {
                    let (row, w) = (cells.rows[c][i] as usize, cells.weights[c][i]);
                    for (gv, dv) in self.grad[row * f..(row + 1) * f].iter_mut().zip(g) {
                        *gv = w.mul_add_opt::<FMA>(*dv, *gv);
                    }
                    if let Some(flags) = self.flags.as_deref_mut() {
                        flags[row] = 1;
                    }
                }
            }
        }
    }
}

/// Position gradient of one chunk: Σ_levels Σ_corners (∂w/∂x)·⟨table row, upstream gradient⟩.
struct PositionGradChunk<'a, T> {
    grid: &'a HashGrid,
    table: &'a [T],
    xs: &'a [T],
    gs: &'a [T],
    layout: RowLayout,
    dx: &'a mut [T],
}

impl<T: Real> ChunkKernel for PositionGradChunk<'_, T> {
    #[inline(always)]
    fn run<const FMA: bool, const MR: usize, const NR: usize>(&mut self) {
        with_feature_count!(self.grid.config.features_per_level, F => self.sweep::<F>())
    }
}

impl<T: Real> PositionGradChunk<'_, T> {
    #[inline(always)]
    fn sweep<const F: usize>(&mut self) {
        let grid = self.grid;
        let f = grid.features::<F>();
        let RowLayout { stride, offset } = self.layout;
        self.dx.iter_mut().for_each(|v| *v = T::ZERO);
        let mut cells = CellBatch::new();
        for (l, level) in grid.levels.iter().enumerate().take(grid.active_levels) {
            let level_table = &self.table[level.first_row * f..(level.first_row + level.rows) * f];
            for ((ds, xs), gs) in self
                .dx
                .chunks_mut(GATHER_BATCH * 3)
                .zip(self.xs.chunks(GATHER_BATCH * 3))
                .zip(self.gs.chunks(GATHER_BATCH * stride))
            {
                grid.batch_cells::<T, T, F>(level, xs, level_table.as_ptr(), &mut cells);
                for (i, (d, g)) in ds
                    .chunks_exact_mut(3)
                    .zip(gs.chunks_exact(stride))
                    .enumerate()
                {
                    let g = &g[offset + l * f..offset + (l + 1) * f];
                    let mut d_frac = [T::ZERO; 3];
                    for c in 0..8 {
                        let row = cells.rows[c][i] as usize;
                        let dw = HashGrid::weight_gradient(&cells, c, i);
                        let mut dot = T::ZERO;
                        for (tv, gv) in level_table[row * f..(row + 1) * f].iter().zip(g) {
                            dot += *tv * *gv;
                        }
                        for a in 0..3 {
                            d_frac[a] += dw[a] * dot;
                        }
                    }
                    for a in 0..3 {
                        d[a] += d_frac[a] * cells.slope[a][i];
                    }
                }
            }
        }
    }
}
