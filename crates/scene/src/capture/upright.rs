//! The frame of a prepared dataset: COLMAP's model has an arbitrary rotation, origin and scale, so `prepare` maps
//! it by one similarity, `dataset = scale · R · model + translation`, into the project's frame: +z up (the
//! direction the cameras' up vectors agree on), the object at the origin inside the unit sphere (the robust sphere
//! of the sparse points the cameras look at). Poses, points and every later output share that frame, and the
//! similarity is recorded so it can be undone.

use glam::{DMat3, DMat4, DQuat, DVec3};
use serde::Serialize;

use crate::camera::Camera;
use crate::formats::colmap::SparseModel;
use crate::roi;

/// Points seen by fewer images than this are left out of the region: two-view points are the least reliable.
pub const MIN_TRACK: usize = 3;
/// A point belongs to the region the cameras look at when at least this fraction of the cameras has it in view;
/// background behind the object is seen from one side only.
pub const MIN_VIEWING_FRACTION: f64 = 0.5;
/// The cameras' up vectors "agree" when their mean is at least this long (1 = all identical).
const MIN_UP_AGREEMENT: f64 = 0.3;

/// `dataset = scale · rotation · model + translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Similarity {
    /// Rotation part.
    pub rotation: DMat3,
    /// Uniform scale (positive).
    pub scale: f64,
    /// Translation, in dataset units.
    pub translation: DVec3,
}

impl Similarity {
    /// Maps a model point into the dataset frame.
    pub fn point(&self, p: DVec3) -> DVec3 {
        self.scale * (self.rotation * p) + self.translation
    }

    /// Maps a camera: its axes turn with the rotation, its centre moves as a point; intrinsics are unchanged.
    pub fn camera(&self, camera: &Camera) -> Camera {
        let r = self.rotation * camera.rotation();
        let c = self.point(camera.centre());
        Camera {
            camera_to_world: DMat4::from_cols(
                r.x_axis.extend(0.0),
                r.y_axis.extend(0.0),
                r.z_axis.extend(0.0),
                c.extend(1.0),
            ),
            ..*camera
        }
    }

    /// The 4 × 4 matrix of the map (column vectors).
    pub fn matrix(&self) -> DMat4 {
        DMat4::from_scale_rotation_translation(
            DVec3::splat(self.scale),
            DQuat::from_mat3(&self.rotation),
            self.translation,
        )
    }
}

/// Where the up direction came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum UpSource {
    /// The mean of the cameras' up vectors.
    Cameras,
    /// Given by the user (`--up`).
    User,
}

/// The mean up vector of the cameras (OpenCV: up is −y), normalised; `None` when they do not agree (the mean is
/// shorter than [`MIN_UP_AGREEMENT`], e.g. a camera turned every way).
pub fn cameras_up(cameras: &[Camera]) -> Option<DVec3> {
    let sum: DVec3 = cameras.iter().map(|c| -c.rotation().y_axis).sum();
    let mean = sum / cameras.len().max(1) as f64;
    (mean.length() >= MIN_UP_AGREEMENT).then(|| mean.normalize())
}

/// The points the cameras look at: seen by at least [`MIN_TRACK`] images and in the view of at least
/// [`MIN_VIEWING_FRACTION`] of the cameras. Falls back to every point when that leaves too few to trust.
pub fn region_points(model: &SparseModel) -> Vec<DVec3> {
    let cameras: Vec<&Camera> = model.images.iter().map(|i| &i.camera).collect();
    let needed = (MIN_VIEWING_FRACTION * cameras.len() as f64).ceil() as usize;
    let kept: Vec<DVec3> = model
        .points
        .iter()
        .filter(|p| p.track.len() >= MIN_TRACK)
        .filter(|p| cameras.iter().filter(|c| c.sees(p.position)).count() >= needed)
        .map(|p| p.position)
        .collect();
    if kept.len() >= MIN_REGION_POINTS {
        kept
    } else {
        model.points.iter().map(|p| p.position).collect()
    }
}

/// Fewer region points than this and the filter is not trusted.
const MIN_REGION_POINTS: usize = 20;

/// The similarity into the dataset frame: `up` (or the cameras' agreed up) turned onto +z by the smallest
/// rotation, then the robust sphere of the turned `points` ([`roi::sparse_points_sphere`], the loader's own
/// estimate, so that loading the written points gives back the unit sphere) moved to the origin with radius 1.
/// Errors say why no frame could be found.
pub fn estimate(
    cameras: &[Camera],
    points: &[DVec3],
    up: Option<DVec3>,
) -> Result<(Similarity, DVec3, UpSource), String> {
    let (up, source) = match up {
        Some(u) if u.length() > 0.0 && u.is_finite() => (u.normalize(), UpSource::User),
        Some(u) => return Err(format!("--up {u} is not a direction")),
        None => (
            cameras_up(cameras).ok_or(
                "the cameras' up vectors do not agree on a direction; pass --up x,y,z (in COLMAP's frame)",
            )?,
            UpSource::Cameras,
        ),
    };
    let rotation = DMat3::from_quat(DQuat::from_rotation_arc(up, DVec3::Z));
    let turned: Vec<DVec3> = points.iter().map(|p| rotation * *p).collect();
    let sphere = roi::sparse_points_sphere(&turned)
        .ok_or("the model has no sparse points to place the object by")?;
    let scale = 1.0 / sphere.radius;
    Ok((
        Similarity {
            rotation,
            scale,
            translation: -scale * sphere.center,
        },
        up,
        source,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Intrinsics, look_at_pose};

    #[test]
    fn a_tilted_ring_of_cameras_comes_out_upright_around_a_unit_sphere() {
        let intrinsics = Intrinsics {
            fx: 100.0,
            fy: 100.0,
            cx: 49.5,
            cy: 49.5,
            width: 100,
            height: 100,
        };
        // A ring about a tilted up axis around a point cloud of radius 2 at (5, −1, 3).
        let up = DVec3::new(0.3, -0.2, 1.0).normalize();
        let centre = DVec3::new(5.0, -1.0, 3.0);
        let a = up.any_orthonormal_vector();
        let b = up.cross(a);
        let cameras: Vec<Camera> = (0..12)
            .map(|i| {
                let t = i as f64 / 12.0 * std::f64::consts::TAU;
                let eye = centre + 8.0 * (t.cos() * a + t.sin() * b) + 3.0 * up;
                Camera {
                    intrinsics,
                    distortion: None,
                    camera_to_world: look_at_pose(eye, centre, up),
                }
            })
            .collect();
        let points: Vec<DVec3> = (0..1000)
            .map(|i| {
                let f = i as f64;
                let d = DVec3::new((f * 0.7).sin(), (f * 1.3).cos(), (f * 0.37).sin()).normalize();
                centre + 2.0 * d * ((i % 10) as f64 + 1.0) / 10.0
            })
            .collect();
        let (s, found_up, source) = estimate(&cameras, &points, None).unwrap();
        assert_eq!(source, UpSource::Cameras);
        assert!(found_up.angle_between(up) < 1e-9, "{found_up}");
        assert!((s.rotation * up - DVec3::Z).length() < 1e-9);
        let mapped: Vec<DVec3> = points.iter().map(|p| s.point(*p)).collect();
        let sphere = roi::sparse_points_sphere(&mapped).unwrap();
        assert!(sphere.center.length() < 1e-9 && (sphere.radius - 1.0).abs() < 1e-9);
        // Every camera still looks at the cloud's centre after the map, and its up is +z-ward.
        for c in &cameras {
            let m = s.camera(c);
            let to_centre = (s.point(centre) - m.centre()).normalize();
            assert!(m.rotation().z_axis.angle_between(to_centre) < 1e-6);
            assert!((-m.rotation().y_axis).z > 0.0);
            assert!((s.matrix().transform_point3(c.centre()) - m.centre()).length() < 1e-9);
        }
    }
}
