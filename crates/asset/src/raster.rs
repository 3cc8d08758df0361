//! Rasterising a triangle mesh into a camera's image: its silhouette (for silhouette-IoU checks against masks) and
//! its depth map (for carving the space the cameras see in front of the surface).
//!
//! Vertices go through [`Camera::project`] (so lens distortion applies to them); each triangle is then filled as a
//! straight-edged triangle in pixel space, which is exact for pinhole cameras and accurate for distorted ones when
//! triangles span few pixels. A pixel is covered when its **centre** lies inside or on the edge of some triangle;
//! pixel (i, j) has its centre at (i, j) (OpenCV). Depth is the camera-space z, interpolated as 1/z (which is
//! affine in screen space), nearest surface kept. Triangles with a vertex behind the camera are skipped, so the
//! object must lie in front of it.

use glam::{DVec2, DVec3};
use rayon::prelude::*;
use scene::camera::Camera;
use scene::mesh::TriMesh;

/// Image rows per parallel band; each band fills only the triangles binned to it.
const BAND_ROWS: usize = 16;

/// The mesh's silhouette in `camera`'s image: row-major, `width × height`, `true` where covered.
pub fn rasterise_silhouette(mesh: &TriMesh, camera: &Camera) -> Vec<bool> {
    rasterise(mesh, camera, false, |covered, _| *covered = true)
}

/// The mesh's depth map in `camera`'s image: row-major, `width × height`, the camera-space z of the nearest
/// surface at each pixel centre, `f32::INFINITY` where nothing is covered.
pub fn rasterise_depth(mesh: &TriMesh, camera: &Camera) -> Vec<f32> {
    rasterise(mesh, camera, f32::INFINITY, |depth, inv_z| {
        *depth = depth.min((1.0 / inv_z) as f32);
    })
}

/// A triangle in pixel space with the reciprocal camera depth of each vertex.
#[derive(Clone, Copy)]
struct ScreenTriangle {
    corners: [DVec2; 3],
    inv_z: [f64; 3],
}

/// Bins the projected triangles into row bands and calls `write(pixel, 1/z)` for every covered pixel centre.
fn rasterise<T, W>(mesh: &TriMesh, camera: &Camera, empty: T, write: W) -> Vec<T>
where
    T: Copy + Send + Sync,
    W: Fn(&mut T, f64) + Sync,
{
    let (w, h) = (
        camera.intrinsics.width as usize,
        camera.intrinsics.height as usize,
    );
    let mut image = vec![empty; w * h];
    if w == 0 || h == 0 {
        return image;
    }
    let world_to_camera = camera.rotation().transpose();
    let centre = camera.centre();
    let projected: Vec<Option<(DVec2, f64)>> = mesh
        .positions
        .par_iter()
        .map(|&p| {
            let z = (world_to_camera * (p - centre)).z;
            camera.project(p).map(|uv| (uv, 1.0 / z))
        })
        .collect();
    let band_count = h.div_ceil(BAND_ROWS);
    let mut bands: Vec<Vec<ScreenTriangle>> = vec![Vec::new(); band_count];
    for t in &mesh.triangles {
        let [Some(a), Some(b), Some(c)] = t.map(|v| projected[v as usize]) else {
            continue;
        };
        let tri = ScreenTriangle {
            corners: [a.0, b.0, c.0],
            inv_z: [a.1, b.1, c.1],
        };
        let [a, b, c] = tri.corners;
        let Some(rows) = covered_range(a.y.min(b.y).min(c.y), a.y.max(b.y).max(c.y), h) else {
            continue;
        };
        if covered_range(a.x.min(b.x).min(c.x), a.x.max(b.x).max(c.x), w).is_none() {
            continue;
        }
        for band in &mut bands[rows.0 / BAND_ROWS..=rows.1 / BAND_ROWS] {
            band.push(tri);
        }
    }
    image
        .par_chunks_mut(w * BAND_ROWS)
        .zip(bands.par_iter())
        .enumerate()
        .for_each(|(band, (rows, triangles))| {
            let first_row = band * BAND_ROWS;
            let row_count = rows.len() / w;
            for tri in triangles {
                fill_triangle(tri, first_row, row_count, w, rows, &write);
            }
        });
    image
}

/// Pixel indices whose centres fall in [lo, hi], clamped to 0..n; `None` when there are none.
fn covered_range(lo: f64, hi: f64, n: usize) -> Option<(usize, usize)> {
    let first = lo.ceil().max(0.0);
    let last = hi.floor().min(n as f64 - 1.0);
    (first <= last).then_some((first as usize, last as usize))
}

/// Writes the pixels of rows `first_row .. first_row + row_count` (stored in `rows`) whose centres lie in `tri`.
fn fill_triangle<T>(
    tri: &ScreenTriangle,
    first_row: usize,
    row_count: usize,
    width: usize,
    rows: &mut [T],
    write: &impl Fn(&mut T, f64),
) {
    let [a, b, c] = tri.corners;
    let area = (b - a).perp_dot(c - a);
    if area == 0.0 || !area.is_finite() {
        return;
    }
    // Barycentric weights from the edge functions; dividing by the signed area makes them non-negative inside
    // whatever the screen-space winding.
    let weights = |p: DVec2| {
        DVec3::new(
            (c - b).perp_dot(p - b),
            (a - c).perp_dot(p - c),
            (b - a).perp_dot(p - a),
        ) / area
    };
    let inv_z = DVec3::from_array(tri.inv_z);
    let band_end = first_row + row_count - 1;
    let Some((y0, y1)) = covered_range(a.y.min(b.y).min(c.y), a.y.max(b.y).max(c.y), band_end + 1)
    else {
        return;
    };
    let Some((x0, x1)) = covered_range(a.x.min(b.x).min(c.x), a.x.max(b.x).max(c.x), width) else {
        return;
    };
    for y in y0.max(first_row)..=y1 {
        let row = &mut rows[(y - first_row) * width..(y - first_row + 1) * width];
        for (x, pixel) in row.iter_mut().enumerate().take(x1 + 1).skip(x0) {
            let bary = weights(DVec2::new(x as f64, y as f64));
            if bary.min_element() >= 0.0 {
                write(pixel, bary.dot(inv_z));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::marching_cubes::{GridSpec, ScalarGrid, marching_cubes};
    use glam::{DMat4, DVec3};
    use scene::camera::{Distortion, Intrinsics};

    fn camera(distortion: Option<Distortion>) -> Camera {
        Camera {
            intrinsics: Intrinsics {
                fx: 60.0,
                fy: 60.0,
                cx: 31.5,
                cy: 23.5,
                width: 64,
                height: 48,
            },
            distortion,
            camera_to_world: DMat4::IDENTITY,
        }
    }

    #[test]
    fn square_covers_exactly_the_pixel_centres_inside_it() {
        // At depth 2 with f = 60, x ∈ [−0.2, 0.3] maps to u ∈ [25.5, 40.5], y ∈ [−0.1, 0.1] to v ∈ [20.5, 26.5].
        let positions = vec![
            DVec3::new(-0.2, -0.1, 2.0),
            DVec3::new(0.3, -0.1, 2.0),
            DVec3::new(0.3, 0.1, 2.0),
            DVec3::new(-0.2, 0.1, 2.0),
        ];
        let mesh = TriMesh {
            positions,
            triangles: vec![[0, 1, 2], [0, 2, 3]],
        };
        let mask = rasterise_silhouette(&mesh, &camera(None));
        for y in 0..48 {
            for x in 0..64 {
                let expected = (26..=40).contains(&x) && (21..=26).contains(&y);
                assert_eq!(mask[y * 64 + x], expected, "pixel ({x},{y})");
            }
        }
    }

    #[test]
    fn sphere_silhouette_is_the_projected_disc() {
        let (radius, depth) = (0.5, 3.0);
        let spec = GridSpec::spanning(DVec3::splat(-0.6), DVec3::splat(0.6), 48).unwrap();
        let grid = ScalarGrid::from_batched_field(spec, 4096, |p| {
            p.iter().map(|q| (q.length() - radius) as f32).collect()
        })
        .unwrap();
        let mut mesh = marching_cubes(&grid).unwrap();
        mesh.positions.iter_mut().for_each(|p| p.z += depth);
        let cam = camera(None);
        let mask = rasterise_silhouette(&mesh, &cam);
        // The cone tangent to a sphere centred on the axis cuts the image plane in a circle of this radius.
        let disc = cam.intrinsics.fx * radius / (depth * depth - radius * radius).sqrt();
        let mut wrong = 0;
        for y in 0..48 {
            for x in 0..64 {
                let r = ((x as f64 - 31.5).powi(2) + (y as f64 - 23.5).powi(2)).sqrt();
                if (r - disc).abs() > 0.5 && mask[y * 64 + x] != (r < disc) {
                    wrong += 1;
                }
            }
        }
        assert_eq!(
            wrong, 0,
            "{wrong} pixels away from the rim disagree with the analytic disc"
        );
    }

    #[test]
    fn distortion_moves_the_silhouette_with_the_projection() {
        let small = 0.04;
        let centre = DVec3::new(0.4, 0.25, 1.0);
        let mesh = TriMesh {
            positions: vec![
                centre + DVec3::new(-small, -small, 0.0),
                centre + DVec3::new(small, -small, 0.0),
                centre + DVec3::new(0.0, small, 0.0),
            ],
            triangles: vec![[0, 1, 2]],
        };
        let distorted = camera(Some(Distortion {
            k1: -0.6,
            k2: 0.05,
            ..Default::default()
        }));
        let mask = rasterise_silhouette(&mesh, &distorted);
        let covered: Vec<DVec2> = (0..mask.len())
            .filter(|&i| mask[i])
            .map(|i| DVec2::new((i % 64) as f64, (i / 64) as f64))
            .collect();
        assert!(!covered.is_empty());
        let mean = covered.iter().copied().sum::<DVec2>() / covered.len() as f64;
        let centroid = mesh.positions.iter().sum::<DVec3>() / 3.0;
        let expected = distorted.project(centroid).unwrap();
        let pinhole = camera(None).project(centroid).unwrap();
        assert!(
            (mean - expected).length() < 1.0,
            "silhouette at {mean}, projection at {expected}"
        );
        assert!(
            (pinhole - expected).length() > 3.0,
            "test distortion too weak to tell apart"
        );
    }

    #[test]
    fn depth_of_a_tilted_plane_matches_the_ray_intersection() {
        // The plane z = 2 + 0.5 x, seen by the identity camera: a pixel's ray (u, v, 1)·t meets it at
        // t = 2 / (1 − 0.5 u), so the depth there is that t.
        let positions = vec![
            DVec3::new(-0.5, -0.4, 2.0 - 0.25),
            DVec3::new(0.5, -0.4, 2.0 + 0.25),
            DVec3::new(0.5, 0.4, 2.0 + 0.25),
            DVec3::new(-0.5, 0.4, 2.0 - 0.25),
        ];
        let mesh = TriMesh {
            positions,
            triangles: vec![[0, 1, 2], [0, 2, 3]],
        };
        let cam = camera(None);
        let depth = rasterise_depth(&mesh, &cam);
        let mut checked = 0;
        for y in 0..48 {
            for x in 0..64 {
                let d = depth[y * 64 + x];
                if d.is_finite() {
                    let u = (x as f64 - 31.5) / 60.0;
                    let expected = 2.0 / (1.0 - 0.5 * u);
                    assert!(
                        (f64::from(d) - expected).abs() < 1e-5,
                        "pixel ({x},{y}): {d} vs {expected}"
                    );
                    checked += 1;
                }
            }
        }
        assert!(checked > 500, "only {checked} pixels covered");
        // A second, nearer triangle wins where it overlaps.
        let mut both = mesh.clone();
        let base = both.positions.len() as u32;
        both.positions.extend([
            DVec3::new(-0.1, -0.1, 1.0),
            DVec3::new(0.1, -0.1, 1.0),
            DVec3::new(0.0, 0.1, 1.0),
        ]);
        both.triangles.push([base, base + 1, base + 2]);
        let near = rasterise_depth(&both, &cam);
        assert!((near[24 * 64 + 32] - 1.0).abs() < 1e-6);
    }
}
