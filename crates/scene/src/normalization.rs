//! The world ↔ normalised similarity: the region of interest becomes the unit sphere (NeuS's `scale_mat`).
//!
//! `world = scale · normalised + center`. Rotations are untouched, so a camera keeps its orientation and only its
//! centre moves; a ray keeps its unit direction and its parameter t scales by `scale`.

use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

use crate::camera::{Camera, Ray};

/// Uniform scale plus translation from normalised space (ROI = unit sphere) to the input's world units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Normalization {
    /// World length of one normalised unit (the ROI radius in world units).
    pub scale: f64,
    /// World position of the normalised origin (the ROI centre).
    pub center: DVec3,
}

impl Normalization {
    /// The identity map (world and normalised space coincide).
    pub const IDENTITY: Self = Self {
        scale: 1.0,
        center: DVec3::ZERO,
    };

    /// The similarity that maps the unit sphere onto the sphere of `radius` around `center`.
    pub fn from_sphere(center: DVec3, radius: f64) -> Self {
        Self {
            scale: radius,
            center,
        }
    }

    /// The 4×4 normalised→world matrix (NeuS's `scale_mat`: diag(s,s,s,1) with the centre as translation).
    pub fn to_world_matrix(&self) -> DMat4 {
        DMat4::from_cols(
            DVec3::X.extend(0.0) * self.scale,
            DVec3::Y.extend(0.0) * self.scale,
            DVec3::Z.extend(0.0) * self.scale,
            self.center.extend(1.0),
        )
    }

    /// Normalised point → world point.
    pub fn to_world_point(&self, p: DVec3) -> DVec3 {
        self.scale * p + self.center
    }

    /// World point → normalised point.
    pub fn to_normalized_point(&self, p: DVec3) -> DVec3 {
        (p - self.center) / self.scale
    }

    /// A camera posed in normalised space → the same camera in world space (only the centre changes).
    pub fn to_world_camera(&self, camera: &Camera) -> Camera {
        self.map_camera_centre(camera, |c| self.to_world_point(c))
    }

    /// A camera posed in world space → the same camera in normalised space.
    pub fn to_normalized_camera(&self, camera: &Camera) -> Camera {
        self.map_camera_centre(camera, |c| self.to_normalized_point(c))
    }

    /// A normalised ray → world ray; the direction is unchanged, so world t = scale · normalised t.
    pub fn to_world_ray(&self, ray: &Ray) -> Ray {
        Ray {
            origin: self.to_world_point(ray.origin),
            direction: ray.direction,
        }
    }

    /// A world ray → normalised ray; the direction is unchanged, so normalised t = world t / scale.
    pub fn to_normalized_ray(&self, ray: &Ray) -> Ray {
        Ray {
            origin: self.to_normalized_point(ray.origin),
            direction: ray.direction,
        }
    }

    fn map_camera_centre(&self, camera: &Camera, map: impl Fn(DVec3) -> DVec3) -> Camera {
        let mut out = *camera;
        out.camera_to_world.w_axis = map(camera.centre()).extend(1.0);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{Intrinsics, look_at_pose};

    #[test]
    fn points_cameras_and_rays_round_trip_and_match_the_matrix() {
        let n = Normalization::from_sphere(DVec3::new(1.0, -2.0, 3.0), 2.5);
        let p = DVec3::new(0.3, 0.4, -0.7);
        let w = n.to_world_point(p);
        assert!((n.to_world_matrix().transform_point3(p) - w).length() < 1e-12);
        assert!((n.to_normalized_point(w) - p).length() < 1e-12);
        let intrinsics = Intrinsics {
            fx: 100.0,
            fy: 100.0,
            cx: 49.5,
            cy: 39.5,
            width: 100,
            height: 80,
        };
        let cam = Camera {
            intrinsics,
            distortion: None,
            camera_to_world: look_at_pose(DVec3::new(4.0, 1.0, 2.0), DVec3::ZERO, DVec3::Z),
        };
        let world_cam = n.to_world_camera(&cam);
        // A normalised point projects to the same pixel as its world image through the world camera.
        let pn = cam.project(p).unwrap();
        let pw = world_cam.project(w).unwrap();
        assert!((pn - pw).length() < 1e-9);
        assert!(
            n.to_normalized_camera(&world_cam)
                .camera_to_world
                .abs_diff_eq(cam.camera_to_world, 1e-12)
        );
        let ray = cam.ray(glam::DVec2::new(10.0, 20.0));
        let back = n.to_normalized_ray(&n.to_world_ray(&ray));
        assert!(
            (back.origin - ray.origin).length() < 1e-12
                && (back.direction - ray.direction).length() < 1e-15
        );
        // A point at normalised t lies at world t·scale along the world ray.
        let t = 0.8;
        let wr = n.to_world_ray(&ray);
        assert!((n.to_world_point(ray.at(t)) - wr.at(t * n.scale)).length() < 1e-12);
    }
}
