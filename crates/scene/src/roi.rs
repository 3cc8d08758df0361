//! Automatic region of interest: the sphere that becomes the unit sphere of normalised space.
//!
//! Sources, in order of preference (see [`crate::dataset::Dataset::load`]): a user override; the bounding sphere of
//! the visual hull carved from the masks on a coarse grid; NeuS's `scale_mat`; COLMAP's sparse points (robust
//! central percentile); the point all cameras look at.

use glam::{DMat3, DVec3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::camera::Camera;
use crate::image::Mask;

/// Voxels per axis of each visual-hull carving pass.
const HULL_GRID: usize = 48;
/// Carving passes; each re-grids the previous hull's bounding box for a finer result.
const HULL_PASSES: usize = 2;
/// The ROI is this much larger than the visual hull's bounding sphere (room for mask errors).
pub const HULL_MARGIN: f64 = 1.1;
/// Fraction of sparse points the sphere must hold (the rest are treated as outliers).
const SPARSE_PERCENTILE: f64 = 0.9;
/// The look-at ROI fills this fraction of the narrowest half field of view at the median camera distance: captures
/// frame the object to fill most of the picture.
const LOOK_AT_FILL: f64 = 0.9;
/// A frame counts as "the ROI leaves the image" when less than this fraction of the ROI's projected disc is in view.
const MIN_DISC_IN_VIEW: f64 = 0.5;
/// Rings × spokes of the area-uniform samples of the ROI's projected disc.
const DISC_RINGS: usize = 12;
const DISC_SPOKES: usize = 24;
/// Fraction of frames above which that is reported.
const CLIPPED_FRACTION: f64 = 0.5;

/// A sphere in world units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sphere {
    /// Centre.
    pub center: DVec3,
    /// Radius.
    pub radius: f64,
}

/// Where the ROI came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RoiSource {
    /// Given by the user (`--roi`).
    Override,
    /// Bounding sphere of the masks' visual hull.
    VisualHull,
    /// NeuS's `scale_mat`.
    ScaleMat,
    /// COLMAP's sparse points.
    SparsePoints,
    /// The cameras' common look-at point.
    CameraLookAt,
}

impl RoiSource {
    /// A short description for summaries.
    pub fn describe(self) -> &'static str {
        match self {
            Self::Override => "given by the user",
            Self::VisualHull => "visual hull of the masks",
            Self::ScaleMat => "scale_mat of the cameras file",
            Self::SparsePoints => "sparse points (central 90%)",
            Self::CameraLookAt => "cameras' common look-at point",
        }
    }
}

/// Bounding sphere (times [`HULL_MARGIN`]) of the visual hull of `masks` seen by `cameras`, carved inside `bounds`.
/// A voxel survives when it projects inside every image onto foreground: the object is assumed in view everywhere,
/// so supports that reach past the image borders (DTU's bricks) do not inflate the hull.
/// Returns `None` when nothing survives.
pub fn visual_hull_sphere(cameras: &[Camera], masks: &[&Mask], bounds: Sphere) -> Option<Sphere> {
    let mut lo = bounds.center - DVec3::splat(bounds.radius);
    let mut hi = bounds.center + DVec3::splat(bounds.radius);
    let mut kept = Vec::new();
    let mut voxel = DVec3::ZERO;
    for _ in 0..HULL_PASSES {
        voxel = (hi - lo) / HULL_GRID as f64;
        kept = carve(cameras, masks, lo, voxel);
        if kept.is_empty() {
            return None;
        }
        let (min, max) = kept
            .iter()
            .fold((DVec3::MAX, DVec3::MIN), |(a, b), p| (a.min(*p), b.max(*p)));
        // One voxel of slack: the surface may lie anywhere within a surviving voxel's neighbours.
        lo = min - voxel;
        hi = max + voxel;
    }
    let (min, max) = kept
        .iter()
        .fold((DVec3::MAX, DVec3::MIN), |(a, b), p| (a.min(*p), b.max(*p)));
    let center = 0.5 * (min + max);
    let reach = kept
        .iter()
        .map(|p| (*p - center).length())
        .fold(0.0, f64::max)
        + 0.5 * voxel.length();
    Some(Sphere {
        center,
        radius: reach * HULL_MARGIN,
    })
}

/// Centres of the voxels of a `HULL_GRID`³ grid from `lo` that survive carving.
fn carve(cameras: &[Camera], masks: &[&Mask], lo: DVec3, voxel: DVec3) -> Vec<DVec3> {
    (0..HULL_GRID)
        .into_par_iter()
        .flat_map_iter(|z| {
            let mut out = Vec::new();
            for y in 0..HULL_GRID {
                for x in 0..HULL_GRID {
                    let p = lo + (DVec3::new(x as f64, y as f64, z as f64) + 0.5) * voxel;
                    if survives(cameras, masks, p) {
                        out.push(p);
                    }
                }
            }
            out
        })
        .collect()
}

fn survives(cameras: &[Camera], masks: &[&Mask], p: DVec3) -> bool {
    cameras.iter().zip(masks).all(|(camera, mask)| {
        camera
            .project(p)
            .filter(|q| camera.intrinsics.contains(*q))
            .is_some_and(|px| {
                let (x, y) = ((px.x + 0.5) as u32, (px.y + 0.5) as u32);
                x < mask.width && y < mask.height && mask.is_foreground(x, y)
            })
    })
}

/// Robust sphere of a sparse point cloud: per-axis median centre, radius holding [`SPARSE_PERCENTILE`] of the points.
pub fn sparse_points_sphere(points: &[DVec3]) -> Option<Sphere> {
    if points.is_empty() {
        return None;
    }
    let median = |axis: fn(&DVec3) -> f64| {
        let mut v: Vec<f64> = points.iter().map(axis).collect();
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let center = DVec3::new(median(|p| p.x), median(|p| p.y), median(|p| p.z));
    let mut d: Vec<f64> = points.iter().map(|p| (*p - center).length()).collect();
    d.sort_by(f64::total_cmp);
    let radius = d[((d.len() - 1) as f64 * SPARSE_PERCENTILE).round() as usize];
    (radius > 0.0).then_some(Sphere { center, radius })
}

/// The point closest (least squares) to every camera's optical axis, with a radius that fills
/// [`LOOK_AT_FILL`] of the narrowest view at the median distance. `None` when the axes are all parallel.
pub fn look_at_sphere(cameras: &[Camera]) -> Option<Sphere> {
    let mut a = DMat3::ZERO;
    let mut b = DVec3::ZERO;
    for camera in cameras {
        let d = camera.rotation().z_axis;
        let projector = DMat3::IDENTITY - DMat3::from_cols(d * d.x, d * d.y, d * d.z);
        a += projector;
        b += projector * camera.centre();
    }
    if a.determinant().abs() < 1e-9 * cameras.len().pow(3) as f64 {
        return None;
    }
    let center = a.inverse() * b;
    let mut distances: Vec<f64> = cameras
        .iter()
        .map(|c| (c.centre() - center).length())
        .collect();
    distances.sort_by(f64::total_cmp);
    let half_fov = cameras
        .iter()
        .map(|c| {
            let k = &c.intrinsics;
            (0.5 * f64::from(k.width) / k.fx)
                .atan()
                .min((0.5 * f64::from(k.height) / k.fy).atan())
        })
        .fold(f64::INFINITY, f64::min);
    let radius = distances[distances.len() / 2] * (LOOK_AT_FILL * half_fov).sin();
    (radius.is_finite() && radius > 0.0).then_some(Sphere { center, radius })
}

/// The mean of the camera centres and their root-mean-square distance from it.
pub fn centre_spread(cameras: &[Camera]) -> (DVec3, f64) {
    let n = cameras.len().max(1) as f64;
    let mean = cameras.iter().map(Camera::centre).sum::<DVec3>() / n;
    let variance = cameras
        .iter()
        .map(|c| (c.centre() - mean).length_squared())
        .sum::<f64>()
        / n;
    (mean, variance.sqrt())
}

/// True when some of the sphere falls inside the camera's image (always, from inside the sphere).
pub fn sees_any(camera: &Camera, sphere: Sphere) -> bool {
    silhouette_circle(camera, sphere).is_none()
        || camera.sees(sphere.center)
        || disc_in_view(camera, sphere) > 0.0
}

/// Warnings about an ROI: cameras that see none of it or not its centre, and an ROI that reaches past most image
/// borders.
pub fn roi_warnings(names: &[&str], cameras: &[Camera], roi: Sphere) -> Vec<String> {
    let mut warnings = Vec::new();
    let blind: Vec<&str> = names
        .iter()
        .zip(cameras)
        .filter(|(_, c)| !sees_any(c, roi))
        .map(|(n, _)| *n)
        .collect();
    if !blind.is_empty() {
        warnings.push(format!(
            "{} of {} cameras see nothing of the region of interest (it lies wholly outside their image): {}",
            blind.len(),
            cameras.len(),
            blind.join(", ")
        ));
    }
    let away: Vec<&str> = names
        .iter()
        .zip(cameras)
        .filter(|(_, c)| !c.sees(roi.center))
        .map(|(n, _)| *n)
        .collect();
    if !away.is_empty() {
        warnings.push(format!(
            "{} of {} cameras look away from the region of interest (its centre is outside their image): {}",
            away.len(),
            cameras.len(),
            away.join(", ")
        ));
    }
    let clipped = cameras
        .iter()
        .filter(|c| disc_in_view(c, roi) < MIN_DISC_IN_VIEW)
        .count();
    if clipped as f64 > CLIPPED_FRACTION * cameras.len() as f64 {
        warnings.push(format!(
            "the region of interest leaves the image (less than half of it is in view) in {clipped} of {} frames; \
             pass --roi to move or tighten it",
            cameras.len()
        ));
    }
    warnings
}

/// The circle where the cone from the camera touches the sphere: (centre, radius, two axes spanning its plane);
/// `None` when the camera is inside the sphere.
fn silhouette_circle(camera: &Camera, sphere: Sphere) -> Option<(DVec3, f64, DVec3, DVec3)> {
    let to_center = sphere.center - camera.centre();
    let d2 = to_center.length_squared();
    let r2 = sphere.radius * sphere.radius;
    if d2 <= r2 {
        return None;
    }
    let axis = to_center / d2.sqrt();
    let u = axis.any_orthonormal_vector();
    let centre = camera.centre() + to_center * (1.0 - r2 / d2);
    Some((
        centre,
        sphere.radius * (d2 - r2).sqrt() / d2.sqrt(),
        u,
        axis.cross(u),
    ))
}

/// Points of the sphere's silhouette circle as seen from `camera` (empty when the camera is inside the sphere).
pub fn silhouette(camera: &Camera, sphere: Sphere, samples: usize) -> Vec<DVec3> {
    let Some((centre, radius, u, v)) = silhouette_circle(camera, sphere) else {
        return Vec::new();
    };
    (0..samples)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / samples as f64;
            centre + radius * (a.cos() * u + a.sin() * v)
        })
        .collect()
}

/// Fraction of the sphere's image (the projected silhouette disc) that falls inside the image; 0 from inside it.
fn disc_in_view(camera: &Camera, roi: Sphere) -> f64 {
    let Some((centre, radius, u, v)) = silhouette_circle(camera, roi) else {
        return 0.0;
    };
    let mut inside = 0;
    for ring in 0..DISC_RINGS {
        // sqrt spacing makes the samples uniform in area.
        let r = radius * ((ring as f64 + 0.5) / DISC_RINGS as f64).sqrt();
        for spoke in 0..DISC_SPOKES {
            let a = std::f64::consts::TAU * (spoke as f64 + 0.5 * (ring % 2) as f64)
                / DISC_SPOKES as f64;
            inside += usize::from(camera.sees(centre + r * (a.cos() * u + a.sin() * v)));
        }
    }
    inside as f64 / (DISC_RINGS * DISC_SPOKES) as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Intrinsics, look_at_pose};

    fn ring(n: usize, target: DVec3) -> Vec<Camera> {
        (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                let eye = target + DVec3::new(4.0 * a.cos(), 4.0 * a.sin(), 1.5);
                Camera {
                    intrinsics: Intrinsics {
                        fx: 80.0,
                        fy: 80.0,
                        cx: 39.5,
                        cy: 29.5,
                        width: 80,
                        height: 60,
                    },
                    distortion: None,
                    camera_to_world: look_at_pose(eye, target, DVec3::Z),
                }
            })
            .collect()
    }

    /// The exact silhouette mask of a sphere.
    fn sphere_mask(camera: &Camera, s: Sphere) -> Mask {
        let k = camera.intrinsics;
        let mut m = Mask::filled(k.width, k.height, 0.0);
        for y in 0..k.height {
            for x in 0..k.width {
                let ray = camera.ray(glam::DVec2::new(x as f64, y as f64));
                let oc = ray.origin - s.center;
                let b = oc.dot(ray.direction);
                if b * b - (oc.length_squared() - s.radius * s.radius) >= 0.0 {
                    m.data[(y * k.width + x) as usize] = 1.0;
                }
            }
        }
        m
    }

    #[test]
    fn visual_hull_of_a_sphere_recovers_it() {
        let truth = Sphere {
            center: DVec3::new(0.3, -0.2, 0.1),
            radius: 0.6,
        };
        let cameras = ring(12, truth.center);
        let masks: Vec<Mask> = cameras.iter().map(|c| sphere_mask(c, truth)).collect();
        let refs: Vec<&Mask> = masks.iter().collect();
        let s = visual_hull_sphere(
            &cameras,
            &refs,
            Sphere {
                center: DVec3::ZERO,
                radius: 2.0,
            },
        )
        .unwrap();
        assert!((s.center - truth.center).length() < 0.08, "{s:?}");
        let r = s.radius / HULL_MARGIN;
        // A 12-view hull is a little larger than the sphere, never smaller.
        assert!(r > truth.radius * 0.97 && r < truth.radius * 1.25, "{s:?}");
    }

    #[test]
    fn look_at_point_and_sparse_sphere_find_the_target() {
        let target = DVec3::new(1.0, 2.0, -0.5);
        let s = look_at_sphere(&ring(8, target)).unwrap();
        assert!((s.center - target).length() < 1e-9, "{s:?}");
        assert!(roi_warnings(&["a"; 8], &ring(8, target), s).is_empty());
        let mut points: Vec<DVec3> = (0..100)
            .map(|i| target + DVec3::new((i % 10) as f64, (i / 10) as f64, 0.0) * 0.01)
            .collect();
        points.push(DVec3::splat(1e6));
        let sp = sparse_points_sphere(&points).unwrap();
        assert!(
            (sp.center - target).length() < 0.1 && sp.radius < 0.2,
            "{sp:?}"
        );
    }

    #[test]
    fn cameras_looking_away_are_reported() {
        let cameras = ring(4, DVec3::ZERO);
        let far = Sphere {
            center: DVec3::new(0.0, 0.0, 50.0),
            radius: 0.1,
        };
        let w = roi_warnings(&["a", "b", "c", "d"], &cameras, far);
        assert!(
            w.iter()
                .any(|w| w.contains("4 of 4 cameras look away") && w.contains("a, b, c, d")),
            "{w:?}"
        );
        let huge = Sphere {
            center: DVec3::ZERO,
            radius: 3.0,
        };
        assert!(
            roi_warnings(&["a"; 4], &cameras, huge)
                .iter()
                .any(|w| w.contains("leaves the image") && w.contains("in 4 of 4"))
        );
    }
}
