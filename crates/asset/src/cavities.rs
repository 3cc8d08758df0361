//! Filling the space no camera sees, so that marching cubes returns only the surface seen from outside.
//!
//! A field trained from images is constrained only where rays reach; inside the object it is free, and a hash-grid
//! SDF readily turns positive again there (hash collisions with surface cells write arbitrary features into
//! interior cells), leaving inner shells and pockets that no camera can see but that marching cubes extracts and
//! that a Chamfer distance punishes. They are often joined to the outer surface through small tunnels, so a flood
//! fill from the grid boundary does not remove them.
//!
//! The rule, space carving with the reconstructed surface itself: a sample is **seen empty** when some view sees it
//! in front of the surface, i.e. it projects inside that view's image and its camera depth is less than the view's
//! depth map (of a first marching-cubes pass) plus `margin`; pixels the surface does not cover have infinite depth,
//! so everything on their rays is seen. Every positive sample that no view sees empty is made negative (its value
//! mirrored). The margin (a couple of grid cells) keeps the positive samples just outside a visible surface, which
//! the pixel-centre depth test could otherwise miss, so every visible surface stays where it was; hidden shells
//! further than the margin behind everything the views see are removed, and unobserved exterior pockets
//! (concavities no camera looks into) are closed, which is all the views can tell.

use glam::DVec3;
use rayon::prelude::*;
use scene::camera::Camera;

use crate::marching_cubes::ScalarGrid;

/// A camera with the depth map of the surface it sees, in the grid's coordinates.
#[derive(Clone, Copy, Debug)]
pub struct DepthView<'a> {
    /// The view's camera.
    pub camera: &'a Camera,
    /// Camera-space depth of the nearest surface per pixel, row-major, `f32::INFINITY` where none
    /// (see [`crate::raster::rasterise_depth`]).
    pub depth: &'a [f32],
}

/// Makes every positive sample that no view sees in front of the surface negative (see the module docs); returns
/// how many samples changed.
pub fn fill_unseen(grid: &mut ScalarGrid, views: &[DepthView<'_>], margin: f64) -> usize {
    let spec = grid.spec;
    let frames: Vec<_> = views
        .iter()
        .map(|v| (v.camera.rotation().transpose(), v.camera.centre()))
        .collect();
    let seen_empty = |p: DVec3| {
        views
            .iter()
            .zip(&frames)
            .any(|(view, (to_camera, centre))| {
                let z = (*to_camera * (p - *centre)).z;
                let Some(uv) = view.camera.project(p) else {
                    return false;
                };
                let k = &view.camera.intrinsics;
                let (x, y) = (uv.x.round(), uv.y.round());
                if x < 0.0 || y < 0.0 || x >= f64::from(k.width) || y >= f64::from(k.height) {
                    return false;
                }
                let surface = view.depth[y as usize * k.width as usize + x as usize];
                z < f64::from(surface) + margin
            })
    };
    grid.values
        .par_iter_mut()
        .enumerate()
        .map(|(i, value)| {
            if *value > 0.0 && !seen_empty(spec.sample_position(i)) {
                *value = -*value;
                1
            } else {
                0
            }
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use scene::camera::{Intrinsics, look_at_pose};

    use super::*;
    use crate::marching_cubes::{GridSpec, marching_cubes};
    use crate::raster::rasterise_depth;

    fn cameras() -> Vec<Camera> {
        let intrinsics = Intrinsics {
            fx: 80.0,
            fy: 80.0,
            cx: 31.5,
            cy: 31.5,
            width: 64,
            height: 64,
        };
        [
            DVec3::new(3.0, 0.0, 0.5),
            DVec3::new(-3.0, 0.2, 0.0),
            DVec3::new(0.0, 3.0, -0.5),
            DVec3::new(0.1, -3.0, 0.0),
            DVec3::new(0.0, 0.3, 3.0),
            DVec3::new(0.2, 0.0, -3.0),
        ]
        .into_iter()
        .map(|eye| Camera {
            intrinsics,
            distortion: None,
            camera_to_world: look_at_pose(eye, DVec3::ZERO, DVec3::Z),
        })
        .collect()
    }

    fn grid_of(field: impl Fn(DVec3) -> f64) -> ScalarGrid {
        let spec = GridSpec::spanning(DVec3::splat(-1.0), DVec3::splat(1.0), 48).unwrap();
        let values = (0..spec.sample_count())
            .map(|i| field(spec.sample_position(i)) as f32)
            .collect();
        ScalarGrid::new(spec, values).unwrap()
    }

    fn carve(grid: &mut ScalarGrid) -> usize {
        let mesh = marching_cubes(grid).unwrap();
        let cams = cameras();
        let depths: Vec<Vec<f32>> = cams.iter().map(|c| rasterise_depth(&mesh, c)).collect();
        let views: Vec<DepthView<'_>> = cams
            .iter()
            .zip(&depths)
            .map(|(camera, depth)| DepthView { camera, depth })
            .collect();
        fill_unseen(grid, &views, 2.0 * grid.spec.spacing.max_element())
    }

    #[test]
    fn removes_a_hidden_shell_joined_to_the_outside_by_a_tunnel() {
        // A ball of radius 0.8 with a cavity of radius 0.4 and a thin tunnel (radius 0.06) from the cavity out
        // along a diagonal no camera looks down: a flood fill from outside would reach the cavity; carving does
        // not.
        let axis = DVec3::ONE.normalize();
        let mut grid = grid_of(|p| {
            let hollow = (p.length() - 0.8).max(0.4 - p.length());
            let along = p.dot(axis);
            let tunnel = 0.06 - (p - along * axis).length();
            if along > 0.0 {
                hollow.max(tunnel)
            } else {
                hollow
            }
        });
        let before = marching_cubes(&grid).unwrap();
        let inner = |mesh: &scene::mesh::TriMesh| {
            mesh.positions.iter().filter(|p| p.length() < 0.6).count()
        };
        assert!(inner(&before) > 100, "the test field has its hidden shell");
        let filled = carve(&mut grid);
        assert!(filled > 0);
        let after = marching_cubes(&grid).unwrap();
        // What remains of the inner shell is at most the tunnel's few cells near the cavity.
        assert!(
            inner(&after) * 20 < inner(&before),
            "{} of {} inner vertices left",
            inner(&after),
            inner(&before)
        );
        let outer = after
            .positions
            .iter()
            .filter(|p| (p.length() - 0.8).abs() < 0.03)
            .count();
        assert!(
            outer * 10 > after.positions.len() * 8,
            "the outer surface is kept"
        );
    }

    #[test]
    fn leaves_a_visible_surface_where_it_was() {
        // A ball with a wide dimple that the +x camera looks into.
        let field =
            |p: DVec3| (p.length() - 0.6).max(0.3 - (p - DVec3::new(0.7, 0.0, 0.0)).length());
        let mut grid = grid_of(field);
        let before = grid.values.clone();
        carve(&mut grid);
        let changed_near_surface = grid
            .values
            .iter()
            .zip(&before)
            .filter(|(a, b)| a != b && b.abs() < 0.1)
            .count();
        assert_eq!(changed_near_surface, 0, "carving moved the visible surface");
    }
}
