//! A coarse occupancy grid over the cube [−1, 1]³ that bounds the unit sphere, used to skip empty space.
//!
//! Rule: a cell is occupied when it touches the unit sphere and the SDF at its centre is within
//! `half_diagonal + band` of zero. For a true distance field, |f(centre)| > half_diagonal means the surface cannot
//! cross the cell; `band` adds slack for a learned field whose gradient norm is not exactly 1 and for the width of
//! the NeuS density (the caller passes a few multiples of 1/inv_s). Cells deep inside or far outside the surface
//! carry negligible rendering weight and are skipped by [`OccupancyGrid::march`].

/// Lower corner of the grid's cube (the cube is [−1, 1]³).
const CUBE_MIN: f32 = -1.0;
/// Edge length of the grid's cube.
const CUBE_SIZE: f32 = 2.0;

/// SDF stored for cells that have not been measured yet (outside the unit sphere, or before the first update):
/// positive and far from zero, i.e. empty space.
const UNMEASURED_SDF: f32 = 1.0;

/// A boolean grid of `resolution³` cells over [−1, 1]³, x varying fastest, with the SDF measured at each cell
/// centre at the last update (used in place of the network for samples in empty cells).
#[derive(Clone, Debug)]
pub struct OccupancyGrid {
    resolution: usize,
    occupied: Vec<bool>,
    sdf: Vec<f32>,
}

impl OccupancyGrid {
    /// A grid with every cell that touches the unit sphere marked occupied.
    pub fn new(resolution: usize) -> Self {
        assert!(resolution > 0, "occupancy grid resolution must be positive");
        let cells = resolution.pow(3);
        let mut grid = Self {
            resolution,
            occupied: vec![false; cells],
            sdf: vec![UNMEASURED_SDF; cells],
        };
        for index in 0..grid.occupied.len() {
            grid.occupied[index] = grid.touches_unit_sphere(index);
        }
        grid
    }

    /// Cells per axis.
    pub fn resolution(&self) -> usize {
        self.resolution
    }

    /// Edge length of one cell.
    pub fn cell_size(&self) -> f32 {
        CUBE_SIZE / self.resolution as f32
    }

    /// The centre of every cell, in the grid's index order.
    pub fn cell_centres(&self) -> Vec<[f32; 3]> {
        (0..self.occupied.len()).map(|i| self.centre(i)).collect()
    }

    /// Re-marks cells from the SDF sampled at [`Self::cell_centres`] (see the module docs for the rule).
    pub fn update_from_sdf(&mut self, sdf_at_centres: &[f32], band: f32) {
        assert_eq!(
            sdf_at_centres.len(),
            self.occupied.len(),
            "one SDF value per cell"
        );
        let threshold = 0.5 * 3f32.sqrt() * self.cell_size() + band;
        self.sdf.copy_from_slice(sdf_at_centres);
        for (index, &f) in sdf_at_centres.iter().enumerate() {
            // A NaN SDF keeps the cell: dropping it would hide the failure instead of letting training report it.
            let near_surface = f.abs() <= threshold || f.is_nan();
            self.occupied[index] = self.touches_unit_sphere(index) && near_surface;
        }
    }

    /// Fraction of all cells that are occupied.
    pub fn occupied_fraction(&self) -> f32 {
        self.occupied.iter().filter(|&&o| o).count() as f32 / self.occupied.len() as f32
    }

    /// Whether the cell containing `p` is occupied (points outside the cube are not).
    pub fn is_occupied(&self, p: [f32; 3]) -> bool {
        self.cell_of(p).is_some_and(|i| self.occupied[i])
    }

    /// For a point in an empty cell, the SDF measured at that cell's centre (the network need not be asked);
    /// `None` when the cell is occupied.
    pub fn empty_space_sdf(&self, p: [f32; 3]) -> Option<f32> {
        match self.cell_of(p) {
            Some(i) if self.occupied[i] => None,
            Some(i) => Some(self.sdf[i]),
            None => Some(UNMEASURED_SDF),
        }
    }

    fn cell_of(&self, p: [f32; 3]) -> Option<usize> {
        // A multiply, not a division per axis: this runs for every sample of every ray.
        let cells_per_unit = self.resolution as f32 / CUBE_SIZE;
        let mut cell = [0usize; 3];
        for axis in 0..3 {
            let u = (p[axis] - CUBE_MIN) * cells_per_unit;
            if !(0.0..self.resolution as f32).contains(&u) {
                return None;
            }
            cell[axis] = u as usize;
        }
        Some(self.index(cell))
    }

    /// Appends to `intervals` the parameter ranges [t0, t1] ⊂ [t_near, t_far] where the ray `origin + t·dir`
    /// crosses occupied cells, adjacent cells merged (3-D DDA of Amanatides and Woo).
    pub fn march(
        &self,
        origin: [f32; 3],
        dir: [f32; 3],
        t_near: f32,
        t_far: f32,
        intervals: &mut Vec<[f32; 2]>,
    ) {
        let Some((t_enter, t_exit)) = clip_to_cube(origin, dir, t_near, t_far) else {
            return;
        };
        let size = self.cell_size();
        let res = self.resolution as i64;
        let mut cell = [0i64; 3];
        let mut step = [0i64; 3];
        let mut t_next = [f32::INFINITY; 3];
        let mut t_delta = [f32::INFINITY; 3];
        // Locate the first cell from a point just past the entry, so a ray entering on a face does not start in
        // the neighbouring cell.
        let t_first = t_enter + 0.5 * (1e-3 * size).min(t_exit - t_enter);
        for axis in 0..3 {
            let p = origin[axis] + t_first * dir[axis];
            cell[axis] = (((p - CUBE_MIN) / size).floor() as i64).clamp(0, res - 1);
            if dir[axis] > 0.0 {
                step[axis] = 1;
                let boundary = CUBE_MIN + (cell[axis] + 1) as f32 * size;
                t_next[axis] = (boundary - origin[axis]) / dir[axis];
                t_delta[axis] = size / dir[axis];
            } else if dir[axis] < 0.0 {
                step[axis] = -1;
                let boundary = CUBE_MIN + cell[axis] as f32 * size;
                t_next[axis] = (boundary - origin[axis]) / dir[axis];
                t_delta[axis] = -size / dir[axis];
            }
        }
        let mut t = t_enter;
        let mut open: Option<f32> = None;
        loop {
            let axis = if t_next[0] <= t_next[1] && t_next[0] <= t_next[2] {
                0
            } else if t_next[1] <= t_next[2] {
                1
            } else {
                2
            };
            let t_leave = t_next[axis].min(t_exit);
            let occupied = self.occupied[self.index(cell.map(|c| c as usize))];
            match (occupied, open) {
                (true, None) => open = Some(t),
                (false, Some(start)) => {
                    intervals.push([start, t]);
                    open = None;
                }
                _ => {}
            }
            t = t_leave;
            cell[axis] += step[axis];
            t_next[axis] += t_delta[axis];
            if t >= t_exit || cell[axis] < 0 || cell[axis] >= res {
                break;
            }
        }
        if let Some(start) = open {
            intervals.push([start, t_exit]);
        }
    }

    fn index(&self, cell: [usize; 3]) -> usize {
        (cell[2] * self.resolution + cell[1]) * self.resolution + cell[0]
    }

    fn centre(&self, index: usize) -> [f32; 3] {
        let r = self.resolution;
        let cell = [index % r, (index / r) % r, index / (r * r)];
        cell.map(|c| CUBE_MIN + (c as f32 + 0.5) * self.cell_size())
    }

    fn touches_unit_sphere(&self, index: usize) -> bool {
        let centre = self.centre(index);
        let half = 0.5 * self.cell_size();
        let nearest_sq: f32 = centre
            .iter()
            .map(|&c| (c.abs() - half).max(0.0).powi(2))
            .sum();
        nearest_sq <= 1.0
    }
}

/// Intersects the ray's [t_near, t_far] range with the cube; `None` when they do not overlap.
fn clip_to_cube(origin: [f32; 3], dir: [f32; 3], t_near: f32, t_far: f32) -> Option<(f32, f32)> {
    let (mut t0, mut t1) = (t_near, t_far);
    for axis in 0..3 {
        let lo = CUBE_MIN;
        let hi = CUBE_MIN + CUBE_SIZE;
        if dir[axis] == 0.0 {
            if origin[axis] < lo || origin[axis] > hi {
                return None;
            }
            continue;
        }
        let a = (lo - origin[axis]) / dir[axis];
        let b = (hi - origin[axis]) / dir[axis];
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
    }
    (t0 < t1).then_some((t0, t1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere_grid(radius: f32, resolution: usize) -> OccupancyGrid {
        let mut grid = OccupancyGrid::new(resolution);
        let sdf: Vec<f32> = grid
            .cell_centres()
            .iter()
            .map(|c| (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt() - radius)
            .collect();
        grid.update_from_sdf(&sdf, 0.0);
        grid
    }

    #[test]
    fn a_sphere_shell_occupies_only_cells_near_its_surface() {
        let grid = sphere_grid(0.5, 32);
        assert!(grid.is_occupied([0.5, 0.0, 0.0]));
        assert!(!grid.is_occupied([0.0, 0.0, 0.0]));
        assert!(!grid.is_occupied([0.9, 0.0, 0.0]));
        // The shell is roughly 4πr²·(2·half-diagonal) / 8 ≈ 0.042 of the cube's volume.
        let fraction = grid.occupied_fraction();
        assert!(
            fraction > 0.03 && fraction < 0.06,
            "occupied fraction {fraction}"
        );
    }

    #[test]
    fn marching_through_the_centre_finds_both_crossings_of_the_shell() {
        let grid = sphere_grid(0.5, 32);
        let mut intervals = Vec::new();
        grid.march(
            [-3.0, 0.01, 0.02],
            [1.0, 0.0, 0.0],
            0.0,
            6.0,
            &mut intervals,
        );
        assert_eq!(intervals.len(), 2, "{intervals:?}");
        // Crossings at x = ±0.5, i.e. t = 2.5 and 3.5; each interval must contain one.
        assert!(
            intervals[0][0] <= 2.5 && intervals[0][1] >= 2.5,
            "{intervals:?}"
        );
        assert!(
            intervals[1][0] <= 3.5 && intervals[1][1] >= 3.5,
            "{intervals:?}"
        );
        // And they are tight: at most a few cells wide.
        for [a, b] in &intervals {
            assert!(b - a < 4.0 * grid.cell_size(), "{intervals:?}");
        }
    }

    #[test]
    fn march_agrees_with_point_queries_along_diagonal_rays() {
        let grid = sphere_grid(0.6, 24);
        let dirs = [[0.48_f32, 0.6, 0.64], [-0.36, 0.48, -0.8], [0.0, -0.6, 0.8]];
        for dir in dirs {
            let origin = dir.map(|d| -2.5 * d + 0.013);
            let mut intervals = Vec::new();
            grid.march(origin, dir, 0.0, 5.0, &mut intervals);
            for i in 0..5000 {
                let t = 5.0 * (i as f32 + 0.5) / 5000.0;
                let p = [0, 1, 2].map(|a| origin[a] + t * dir[a]);
                let inside = intervals.iter().any(|[a, b]| t >= *a && t <= *b);
                let occupied = grid.is_occupied(p);
                // Points within a hair of a cell boundary may disagree by rounding; skip those.
                let near_boundary = p.iter().any(|&c| {
                    let u = (c - CUBE_MIN) / grid.cell_size();
                    (u - u.round()).abs() < 1e-3
                });
                if !near_boundary {
                    assert_eq!(inside, occupied, "t={t} p={p:?} intervals={intervals:?}");
                }
            }
        }
    }

    #[test]
    fn empty_cells_answer_with_their_measured_sdf() {
        let grid = sphere_grid(0.5, 32);
        assert_eq!(grid.empty_space_sdf([0.5, 0.0, 0.0]), None);
        let inside = grid.empty_space_sdf([0.01, 0.02, 0.0]).unwrap();
        assert!(
            inside < -0.4,
            "the centre cell keeps a negative SDF: {inside}"
        );
        let outside = grid.empty_space_sdf([0.0, 0.0, 0.9]).unwrap();
        assert!(outside > 0.3, "{outside}");
        assert_eq!(grid.empty_space_sdf([0.0, 0.0, 1.5]), Some(UNMEASURED_SDF));
    }

    #[test]
    fn rays_that_miss_the_cube_give_no_intervals() {
        let grid = OccupancyGrid::new(8);
        let mut intervals = Vec::new();
        grid.march([-3.0, 2.0, 0.0], [1.0, 0.0, 0.0], 0.0, 10.0, &mut intervals);
        assert!(intervals.is_empty());
    }
}
