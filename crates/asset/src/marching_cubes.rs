//! Marching cubes over a regular grid of scalar samples: iso-level 0, negative inside (an SDF positive outside).
//!
//! The output has one vertex per crossing grid edge, shared by every triangle that uses it, placed by linear
//! interpolation of the two end values. Triangles wind counter-clockwise seen from outside (the positive side), so
//! their normals point along the field's gradient. Surfaces that leave the grid are open at its boundary.
//!
//! Two parallel passes keep memory proportional to the surface, not the grid: pass 1 finds the crossing edges of
//! each sample slice (sparse, per slice); pass 2 walks the cell layers in chunks, rebuilding a dense edge → vertex
//! lookup for just the two slices a layer touches.

use glam::DVec3;
use rayon::prelude::*;
use scene::mesh::TriMesh;

use crate::mc_tables::{CORNER_OFFSETS, EDGE_CORNERS, END, TRI_TABLE};

/// Cell layers handled by one pass-2 task; the two slice lookups are rebuilt once per task.
const LAYERS_PER_TASK: usize = 8;
/// Lookup entry for an edge with no vertex.
const NO_VERTEX: u32 = u32::MAX;
/// Number of edge directions per grid sample (+x, +y, +z).
const AXES: usize = 3;

/// Errors building a grid or meshing it.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum MeshingError {
    /// Marching cubes needs at least two samples along every axis.
    #[error("grid needs at least 2 samples per axis, got {dims:?}")]
    GridTooSmall {
        /// The offending sample counts.
        dims: [usize; 3],
    },
    /// The sample spacing must be finite and positive on every axis.
    #[error("grid spacing must be finite and positive on every axis, got {spacing}")]
    BadSpacing {
        /// The offending spacing.
        spacing: DVec3,
    },
    /// The number of values does not match the grid.
    #[error("grid of {dims:?} samples needs {expected} values, got {got}")]
    ValueCount {
        /// Grid sample counts.
        dims: [usize; 3],
        /// Values the grid needs.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// The batched field returned a different number of values than points it was given.
    #[error("field returned {got} values for a batch of {expected} points")]
    FieldBatch {
        /// Points in the batch.
        expected: usize,
        /// Values returned.
        got: usize,
    },
    /// The surface has more vertices than 32-bit triangle indices can address.
    #[error(
        "surface has {count} vertices, more than 32-bit indices can address; lower the resolution"
    )]
    TooManyVertices {
        /// Vertices the surface would need.
        count: usize,
    },
}

/// Where the samples of a regular grid lie: sample (i, j, k) is at `origin + spacing * (i, j, k)`, stored with i
/// fastest, then j, then k.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridSpec {
    /// Position of sample (0, 0, 0).
    pub origin: DVec3,
    /// Distance between neighbouring samples along each axis.
    pub spacing: DVec3,
    /// Samples along x, y and z.
    pub dims: [usize; 3],
}

impl GridSpec {
    /// A grid of `resolution` samples per axis spanning the box [min, max] inclusive (like `linspace(min, max, n)`).
    pub fn spanning(min: DVec3, max: DVec3, resolution: usize) -> Result<Self, MeshingError> {
        let dims = [resolution; 3];
        if resolution < 2 {
            return Err(MeshingError::GridTooSmall { dims });
        }
        let spec = Self {
            origin: min,
            spacing: (max - min) / (resolution - 1) as f64,
            dims,
        };
        spec.validate()?;
        Ok(spec)
    }

    /// Total number of samples.
    pub fn sample_count(&self) -> usize {
        self.dims.iter().product()
    }

    /// Position of the sample with flat index `index` (x fastest).
    pub fn sample_position(&self, index: usize) -> DVec3 {
        let [nx, ny, _] = self.dims;
        let (x, y, z) = (index % nx, (index / nx) % ny, index / (nx * ny));
        self.origin + self.spacing * DVec3::new(x as f64, y as f64, z as f64)
    }

    fn validate(&self) -> Result<(), MeshingError> {
        if self.dims.iter().any(|&n| n < 2) {
            return Err(MeshingError::GridTooSmall { dims: self.dims });
        }
        if !(self.spacing.is_finite() && self.spacing.min_element() > 0.0) {
            return Err(MeshingError::BadSpacing {
                spacing: self.spacing,
            });
        }
        Ok(())
    }
}

/// Scalar samples on a regular grid, ready for [`marching_cubes`].
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarGrid {
    /// Sample positions.
    pub spec: GridSpec,
    /// One value per sample, in [`GridSpec`] order.
    pub values: Vec<f32>,
}

impl ScalarGrid {
    /// Wraps values the caller computed; fails when the count does not match the grid.
    pub fn new(spec: GridSpec, values: Vec<f32>) -> Result<Self, MeshingError> {
        spec.validate()?;
        let expected = spec.sample_count();
        if values.len() != expected {
            return Err(MeshingError::ValueCount {
                dims: spec.dims,
                expected,
                got: values.len(),
            });
        }
        Ok(Self { spec, values })
    }

    /// Evaluates a batched field at every sample, `batch_len` points per call, batches spread over threads.
    /// The field gets sample positions and must return one value per position.
    pub fn from_batched_field<F>(
        spec: GridSpec,
        batch_len: usize,
        field: F,
    ) -> Result<Self, MeshingError>
    where
        F: Fn(&[DVec3]) -> Vec<f32> + Sync,
    {
        spec.validate()?;
        let batch_len = batch_len.max(1);
        let mut values = vec![0.0f32; spec.sample_count()];
        values
            .par_chunks_mut(batch_len)
            .enumerate()
            .try_for_each(|(batch, out)| {
                let start = batch * batch_len;
                let points: Vec<DVec3> = (start..start + out.len())
                    .map(|i| spec.sample_position(i))
                    .collect();
                let got = field(&points);
                if got.len() != out.len() {
                    return Err(MeshingError::FieldBatch {
                        expected: out.len(),
                        got: got.len(),
                    });
                }
                out.copy_from_slice(&got);
                Ok(())
            })?;
        Ok(Self { spec, values })
    }
}

/// The crossing edges whose lower end lies in one sample slice, in increasing key order.
struct SliceVertices {
    /// `(y * nx + x) * 3 + axis` of each crossing edge.
    keys: Vec<u32>,
    positions: Vec<DVec3>,
    /// Whether any crossing edge leaves each sample row `y`; a cell row whose four sample rows have none is empty.
    active_rows: Vec<bool>,
}

/// Where a cube edge's vertex lives relative to the cell's lowest sample.
#[derive(Clone, Copy)]
struct EdgeSlot {
    /// 0: the cell's lower slice, 1: its upper slice.
    slice: usize,
    /// Added to the cell's `(y * nx + x) * 3` to get the edge key within that slice.
    key_offset: usize,
}

/// Extracts the zero level set of `grid` (negative inside) as a welded, outward-wound triangle mesh in the grid's
/// coordinates. Values exactly 0 and NaN count as outside.
pub fn marching_cubes(grid: &ScalarGrid) -> Result<TriMesh, MeshingError> {
    let spec = grid.spec;
    spec.validate()?;
    let expected = spec.sample_count();
    if grid.values.len() != expected {
        return Err(MeshingError::ValueCount {
            dims: spec.dims,
            expected,
            got: grid.values.len(),
        });
    }
    let [nx, ny, nz] = spec.dims;
    let slices: Vec<SliceVertices> = (0..nz)
        .into_par_iter()
        .map(|z| crossing_edges(grid, z))
        .collect();

    let mut slice_offsets = Vec::with_capacity(nz + 1);
    let mut total = 0usize;
    for slice in &slices {
        slice_offsets.push(total);
        total += slice.keys.len();
    }
    slice_offsets.push(total);
    if total >= NO_VERTEX as usize {
        return Err(MeshingError::TooManyVertices { count: total });
    }

    let edge_slots = edge_slots(nx);
    let corner_deltas = CORNER_OFFSETS.map(|[dx, dy, dz]| dx + nx * (dy + ny * dz));
    let layer_count = nz - 1;
    let task_count = layer_count.div_ceil(LAYERS_PER_TASK);
    let triangle_chunks: Vec<Vec<[u32; 3]>> = (0..task_count)
        .into_par_iter()
        .map(|task| {
            let layers = task * LAYERS_PER_TASK..((task + 1) * LAYERS_PER_TASK).min(layer_count);
            let mut lower = vec![NO_VERTEX; nx * ny * AXES];
            let mut upper = vec![NO_VERTEX; nx * ny * AXES];
            fill_lookup(
                &mut lower,
                &slices[layers.start],
                slice_offsets[layers.start],
            );
            fill_lookup(
                &mut upper,
                &slices[layers.start + 1],
                slice_offsets[layers.start + 1],
            );
            let mut triangles = Vec::new();
            for z in layers.clone() {
                if z > layers.start {
                    // The previous upper slice becomes the lower one; only the new upper slice is rebuilt.
                    std::mem::swap(&mut lower, &mut upper);
                    clear_lookup(&mut upper, &slices[z - 1]);
                    fill_lookup(&mut upper, &slices[z + 1], slice_offsets[z + 1]);
                }
                triangulate_layer(
                    grid,
                    z,
                    &corner_deltas,
                    &edge_slots,
                    [&lower, &upper],
                    [&slices[z].active_rows, &slices[z + 1].active_rows],
                    &mut triangles,
                );
            }
            triangles
        })
        .collect();

    let positions = slices.into_iter().flat_map(|s| s.positions).collect();
    let triangles = triangle_chunks.concat();
    Ok(TriMesh {
        positions,
        triangles,
    })
}

/// Pass 1: the vertices on the +x, +y and +z edges leaving the samples of slice `z`.
fn crossing_edges(grid: &ScalarGrid, z: usize) -> SliceVertices {
    let spec = &grid.spec;
    let [nx, ny, nz] = spec.dims;
    let values = &grid.values;
    let strides = [1, nx, nx * ny];
    let limits = [nx, ny, nz];
    let mut keys = Vec::new();
    let mut positions = Vec::new();
    let mut active_rows = vec![false; ny];
    for (y, active) in active_rows.iter_mut().enumerate() {
        let start = nx * (y + ny * z);
        let row = &values[start..start + nx];
        let neighbour_row = |stride: usize| values.get(start + stride..start + stride + nx);
        // A branch-free scan first: most rows of a fine grid are far from the surface.
        let crosses = any_sign_change(&row[..nx - 1], &row[1..])
            || (y + 1 < ny && neighbour_row(nx).is_some_and(|next| any_sign_change(row, next)))
            || (z + 1 < nz
                && neighbour_row(nx * ny).is_some_and(|next| any_sign_change(row, next)));
        if !crosses {
            continue;
        }
        *active = true;
        for x in 0..nx {
            let index = x + nx * (y + ny * z);
            let here = values[index];
            let coords = [x, y, z];
            for axis in 0..AXES {
                if coords[axis] + 1 >= limits[axis] {
                    continue;
                }
                let there = values[index + strides[axis]];
                if (here < 0.0) == (there < 0.0) {
                    continue;
                }
                let mut t = f64::from(here) / (f64::from(here) - f64::from(there));
                if !t.is_finite() {
                    t = 0.5;
                }
                let mut p = DVec3::new(x as f64, y as f64, z as f64);
                p[axis] += t.clamp(0.0, 1.0);
                keys.push(((y * nx + x) * AXES + axis) as u32);
                positions.push(spec.origin + spec.spacing * p);
            }
        }
    }
    SliceVertices {
        keys,
        positions,
        active_rows,
    }
}

/// Whether any pair `(a[i], b[i])` lies on opposite sides of the iso-level (written to vectorise).
fn any_sign_change(a: &[f32], b: &[f32]) -> bool {
    a.iter()
        .zip(b)
        .fold(false, |acc, (&p, &q)| acc | ((p < 0.0) != (q < 0.0)))
}

/// For each of the 12 cube edges, which slice its vertex lives in and its key offset there.
fn edge_slots(nx: usize) -> [EdgeSlot; 12] {
    EDGE_CORNERS.map(|[a, b]| {
        let (ca, cb) = (CORNER_OFFSETS[a], CORNER_OFFSETS[b]);
        let low = [ca[0].min(cb[0]), ca[1].min(cb[1]), ca[2].min(cb[2])];
        let axis = (0..AXES)
            .find(|&i| ca[i] != cb[i])
            .expect("a cube edge joins corners that differ on one axis");
        EdgeSlot {
            slice: low[2],
            key_offset: (low[1] * nx + low[0]) * AXES + axis,
        }
    })
}

fn fill_lookup(lookup: &mut [u32], slice: &SliceVertices, offset: usize) {
    for (i, &key) in slice.keys.iter().enumerate() {
        lookup[key as usize] = (offset + i) as u32;
    }
}

fn clear_lookup(lookup: &mut [u32], slice: &SliceVertices) {
    for &key in &slice.keys {
        lookup[key as usize] = NO_VERTEX;
    }
}

/// Pass 2: the triangles of the cells between sample slices `z` and `z + 1`.
fn triangulate_layer(
    grid: &ScalarGrid,
    z: usize,
    corner_deltas: &[usize; 8],
    edge_slots: &[EdgeSlot; 12],
    lookups: [&[u32]; 2],
    active_rows: [&[bool]; 2],
    triangles: &mut Vec<[u32; 3]>,
) {
    let [nx, ny, _] = grid.spec.dims;
    let values = &grid.values;
    for y in 0..ny - 1 {
        if !(active_rows[0][y]
            || active_rows[0][y + 1]
            || active_rows[1][y]
            || active_rows[1][y + 1])
        {
            continue;
        }
        for x in 0..nx - 1 {
            let base = x + nx * (y + ny * z);
            let mut case = 0usize;
            for (corner, &delta) in corner_deltas.iter().enumerate() {
                case |= usize::from(values[base + delta] < 0.0) << corner;
            }
            if case == 0 || case == 0xff {
                continue;
            }
            let cell_key = (y * nx + x) * AXES;
            let vertex = |edge: i8| {
                let slot = edge_slots[edge as usize];
                lookups[slot.slice][cell_key + slot.key_offset]
            };
            for tri in TRI_TABLE[case].chunks_exact(3) {
                if tri[0] == END {
                    break;
                }
                // The table winds clockwise seen from outside in this corner layout; swap two to wind outward.
                triangles.push([vertex(tri[0]), vertex(tri[2]), vertex(tri[1])]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{enclosed_volume, triangle_corners};
    use rand::{RngExt, SeedableRng};
    use std::collections::HashMap;

    const RADIUS: f64 = 0.7;

    fn unit_box_grid(resolution: usize, field: impl Fn(DVec3) -> f64 + Sync) -> ScalarGrid {
        let spec = GridSpec::spanning(DVec3::splat(-1.0), DVec3::splat(1.0), resolution).unwrap();
        ScalarGrid::from_batched_field(spec, 1000, |points| {
            points.iter().map(|&p| field(p) as f32).collect()
        })
        .unwrap()
    }

    /// Every directed edge appears once and its opposite once: closed, manifold along edges, consistently wound.
    pub(crate) fn assert_closed_and_oriented(mesh: &TriMesh) {
        let mut directed: HashMap<(u32, u32), usize> = HashMap::new();
        for t in &mesh.triangles {
            for k in 0..3 {
                *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            }
        }
        for (&(a, b), &n) in &directed {
            assert_eq!(n, 1, "directed edge {a}->{b} used {n} times");
            assert_eq!(
                directed.get(&(b, a)),
                Some(&1),
                "edge {a}-{b} has no opposite half-edge"
            );
        }
    }

    #[test]
    fn sphere_at_64_is_accurate_closed_and_outward() {
        let grid = unit_box_grid(64, |p| p.length() - RADIUS);
        let cell = grid.spec.spacing.x;
        let mesh = marching_cubes(&grid).unwrap();
        assert!(
            mesh.triangles.len() > 5000,
            "only {} triangles",
            mesh.triangles.len()
        );
        let worst = mesh
            .positions
            .iter()
            .map(|p| (p.length() - RADIUS).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 0.02 * cell,
            "vertex off the sphere by {} cells",
            worst / cell
        );
        assert_closed_and_oriented(&mesh);
        let exact = 4.0 / 3.0 * std::f64::consts::PI * RADIUS.powi(3);
        let volume = enclosed_volume(&mesh);
        assert!(
            (volume / exact - 1.0).abs() < 0.01,
            "volume {volume} vs {exact}"
        );
        let mut mean_alignment = 0.0;
        for t in 0..mesh.triangles.len() {
            let [a, b, c] = triangle_corners(&mesh, t);
            let normal = (b - a).cross(c - a);
            if normal.length() < 1e-9 * cell * cell {
                continue;
            }
            let alignment = normal.normalize().dot(((a + b + c) / 3.0).normalize());
            assert!(
                alignment > 0.5,
                "triangle {t} faces inward or sideways: {alignment}"
            );
            mean_alignment += alignment / mesh.triangles.len() as f64;
        }
        assert!(
            mean_alignment > 0.99,
            "mean normal alignment {mean_alignment}"
        );
    }

    #[test]
    fn plane_vertices_are_interpolated_exactly() {
        let offset = 0.123;
        let grid = unit_box_grid(9, |p| p.x - offset);
        let mesh = marching_cubes(&grid).unwrap();
        assert_eq!(mesh.positions.len(), 81, "one vertex per crossing x-edge");
        for p in &mesh.positions {
            assert!((p.x - offset).abs() < 1e-6, "vertex at x = {}", p.x);
        }
        for t in 0..mesh.triangles.len() {
            let [a, b, c] = triangle_corners(&mesh, t);
            assert!(
                (b - a).cross(c - a).x > 0.0,
                "triangle {t} does not face +x"
            );
        }
    }

    #[test]
    fn random_fields_give_closed_oriented_surfaces_for_every_case() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        let n = 26;
        let spec = GridSpec {
            origin: DVec3::ZERO,
            spacing: DVec3::ONE,
            dims: [n; 3],
        };
        let mut values = vec![1.0f32; n * n * n];
        for z in 1..n - 1 {
            for y in 1..n - 1 {
                for x in 1..n - 1 {
                    values[x + n * (y + n * z)] = rng.random_range(-1.0f32..1.0);
                }
            }
        }
        let mut seen = [false; 256];
        for z in 0..n - 1 {
            for y in 0..n - 1 {
                for x in 0..n - 1 {
                    let mut case = 0;
                    for (c, [dx, dy, dz]) in CORNER_OFFSETS.iter().enumerate() {
                        case |=
                            usize::from(values[x + dx + n * (y + dy + n * (z + dz))] < 0.0) << c;
                    }
                    seen[case] = true;
                }
            }
        }
        assert!(
            seen.iter().all(|&s| s),
            "not every case occurs; pick another seed"
        );
        let mesh = marching_cubes(&ScalarGrid::new(spec, values).unwrap()).unwrap();
        assert_closed_and_oriented(&mesh);
        assert!(enclosed_volume(&mesh) > 0.0, "surface wound inward");
    }

    #[test]
    fn bad_grids_are_reported() {
        let spec = GridSpec {
            origin: DVec3::ZERO,
            spacing: DVec3::ONE,
            dims: [3, 3, 3],
        };
        assert_eq!(
            ScalarGrid::new(spec, vec![0.0; 26]).unwrap_err(),
            MeshingError::ValueCount {
                dims: [3, 3, 3],
                expected: 27,
                got: 26
            }
        );
        assert_eq!(
            GridSpec::spanning(DVec3::ZERO, DVec3::ONE, 1).unwrap_err(),
            MeshingError::GridTooSmall { dims: [1, 1, 1] }
        );
        let flat = GridSpec {
            spacing: DVec3::new(1.0, 0.0, 1.0),
            ..spec
        };
        assert!(matches!(
            ScalarGrid::new(flat, vec![0.0; 27]),
            Err(MeshingError::BadSpacing { .. })
        ));
        let short = ScalarGrid::from_batched_field(spec, 10, |p| vec![0.0; p.len() - 1]);
        assert_eq!(
            short.unwrap_err(),
            MeshingError::FieldBatch {
                expected: 10,
                got: 9
            }
        );
    }
}
