//! The one internal camera model.
//!
//! Axes follow OpenCV: x right, y down, z forward (the camera looks along +z). The pose is camera-to-world.
//! Pixel coordinates follow OpenCV too: the *centre* of the top-left pixel is at (0, 0), so pixel (i, j) spans
//! [i − ½, i + ½] × [j − ½, j + ½]. Loaders convert each format's convention into this one:
//!
//! | format | its convention | conversion |
//! |---|---|---|
//! | NeuS/IDR (`world_mat`) | OpenCV, centre of pixel (0,0) at 0 | none |
//! | NeRF-synthetic, instant-ngp, nerfstudio | pixel corner at 0, centres at +½ | cx − ½, cy − ½ |
//! | COLMAP | pixel corner at 0, centres at +½ | cx − ½, cy − ½ |
//!
//! Distortion is the OpenCV/COLMAP `OPENCV` model (k1, k2, p1, p2) plus k3, applied in normalised image coordinates.
//!
//! Rays: the ray through pixel (i, j)'s centre is the ray at pixel coordinates (i, j) — no half-pixel offset, exactly
//! NeuS's `linspace(0, W−1)` grid. A distorted pixel is first undistorted iteratively (Newton), then `K⁻¹` applies.

use glam::{DMat2, DMat3, DMat4, DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// Pinhole intrinsics in pixels, OpenCV pixel-centre convention (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Intrinsics {
    /// Focal length along x, pixels.
    pub fx: f64,
    /// Focal length along y, pixels.
    pub fy: f64,
    /// Principal point x, pixels (pixel (0,0) centre at 0).
    pub cx: f64,
    /// Principal point y, pixels (pixel (0,0) centre at 0).
    pub cy: f64,
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
}

/// OpenCV radial-tangential lens distortion (`OPENCV` in COLMAP and nerfstudio, plus k3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Distortion {
    /// Radial coefficient of r².
    pub k1: f64,
    /// Radial coefficient of r⁴.
    pub k2: f64,
    /// Tangential coefficient p1.
    pub p1: f64,
    /// Tangential coefficient p2.
    pub p2: f64,
    /// Radial coefficient of r⁶.
    pub k3: f64,
}

/// Newton iterations allowed when undistorting; the fox intrinsics converge in fewer than six.
const UNDISTORT_MAX_ITERATIONS: usize = 30;
/// Stop undistorting once the residual in normalised coordinates is below this (≈1e-9 px at f = 1000).
const UNDISTORT_TOLERANCE: f64 = 1e-12;

impl Distortion {
    /// True when every coefficient is zero (the camera is an ideal pinhole).
    pub fn is_identity(&self) -> bool {
        *self == Self::default()
    }

    /// Maps undistorted normalised coordinates (x/z, y/z) to distorted ones.
    pub fn distort(&self, p: DVec2) -> DVec2 {
        let (x, y) = (p.x, p.y);
        let r2 = x * x + y * y;
        let radial = 1.0 + r2 * (self.k1 + r2 * (self.k2 + r2 * self.k3));
        DVec2::new(
            x * radial + 2.0 * self.p1 * x * y + self.p2 * (r2 + 2.0 * x * x),
            y * radial + self.p1 * (r2 + 2.0 * y * y) + 2.0 * self.p2 * x * y,
        )
    }

    /// ∂distort/∂p, the 2×2 Jacobian of [`Distortion::distort`] (columns are ∂/∂x and ∂/∂y).
    pub fn jacobian(&self, p: DVec2) -> DMat2 {
        let (x, y) = (p.x, p.y);
        let r2 = x * x + y * y;
        let radial = 1.0 + r2 * (self.k1 + r2 * (self.k2 + r2 * self.k3));
        let d_radial = self.k1 + r2 * (2.0 * self.k2 + 3.0 * r2 * self.k3);
        let dxd_dx = radial + 2.0 * x * x * d_radial + 2.0 * self.p1 * y + 6.0 * self.p2 * x;
        let dxd_dy = 2.0 * x * y * d_radial + 2.0 * self.p1 * x + 2.0 * self.p2 * y;
        let dyd_dx = 2.0 * x * y * d_radial + 2.0 * self.p1 * x + 2.0 * self.p2 * y;
        let dyd_dy = radial + 2.0 * y * y * d_radial + 6.0 * self.p1 * y + 2.0 * self.p2 * x;
        DMat2::from_cols(DVec2::new(dxd_dx, dyd_dx), DVec2::new(dxd_dy, dyd_dy))
    }

    /// Inverts [`Distortion::distort`] by Newton's method, starting from the distorted point itself.
    pub fn undistort(&self, distorted: DVec2) -> DVec2 {
        let mut p = distorted;
        for _ in 0..UNDISTORT_MAX_ITERATIONS {
            let residual = self.distort(p) - distorted;
            if residual.length() < UNDISTORT_TOLERANCE {
                break;
            }
            let jacobian = self.jacobian(p);
            if jacobian.determinant().abs() < f64::EPSILON {
                break;
            }
            p -= jacobian.inverse() * residual;
        }
        p
    }
}

/// A ray: origin plus unit direction; points are `origin + t·direction`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Start of the ray (the camera centre for camera rays).
    pub origin: DVec3,
    /// Unit direction (camera → scene).
    pub direction: DVec3,
}

impl Ray {
    /// The point at parameter `t`.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + t * self.direction
    }

    /// NeuS's near/far for a NORMALISED ray (METHOD.md §0): a chord of length 2 centred on the point closest to the
    /// origin, t_mid = −(o·d)/(d·d), near = t_mid − 1, far = t_mid + 1, not clamped.
    pub fn unit_sphere_near_far(&self) -> (f64, f64) {
        let mid = -self.origin.dot(self.direction) / self.direction.length_squared();
        (mid - 1.0, mid + 1.0)
    }
}

impl Intrinsics {
    /// Intrinsics of the image box-filtered down by an integer factor `k` (OpenCV centre convention:
    /// cx' = (cx + ½)/k − ½, fx' = fx/k; the size is floored, dropping the right/bottom remainder).
    pub fn downscaled(&self, k: u32) -> Self {
        let kf = f64::from(k);
        Self {
            fx: self.fx / kf,
            fy: self.fy / kf,
            cx: (self.cx + 0.5) / kf - 0.5,
            cy: (self.cy + 0.5) / kf - 0.5,
            width: self.width / k,
            height: self.height / k,
        }
    }

    /// The intrinsics of the same camera with its image resampled to `width` × `height` (each axis scaled by its
    /// own ratio; the image corners stay the image corners, so pixel centres map through the +½ shift).
    pub fn resized(&self, width: u32, height: u32) -> Self {
        let sx = f64::from(width) / f64::from(self.width);
        let sy = f64::from(height) / f64::from(self.height);
        Self {
            fx: self.fx * sx,
            fy: self.fy * sy,
            cx: (self.cx + 0.5) * sx - 0.5,
            cy: (self.cy + 0.5) * sy - 0.5,
            width,
            height,
        }
    }

    /// True when pixel coordinates `p` fall on the image.
    pub fn contains(&self, p: DVec2) -> bool {
        p.x >= -0.5
            && p.y >= -0.5
            && p.x < f64::from(self.width) - 0.5
            && p.y < f64::from(self.height) - 0.5
    }

    /// Checks that an image can come from these intrinsics: finite positive focal lengths and a principal point no
    /// more than one image size beyond an edge. No lens puts it further out; such values are a unit or resolution
    /// slip, and every ray of the image would leave at a grazing angle.
    pub fn check(&self) -> std::result::Result<(), String> {
        if !(self.fx.is_finite() && self.fy.is_finite() && self.fx > 0.0 && self.fy > 0.0) {
            return Err(format!(
                "focal length fx = {}, fy = {} px is not positive",
                self.fx, self.fy
            ));
        }
        // The image's edges lie half a pixel beyond the first and last pixel centres.
        let far = |c: f64, size: u32| {
            let size = f64::from(size);
            !(c >= -0.5 - size && c <= 2.0 * size - 0.5)
        };
        if far(self.cx, self.width) || far(self.cy, self.height) {
            return Err(format!(
                "principal point cx = {}, cy = {} px (OpenCV pixel centres) lies more than one image size outside \
                 the {}×{} image",
                self.cx, self.cy, self.width, self.height
            ));
        }
        Ok(())
    }

    /// True when the principal point lies more than a quarter of the image from its centre: a shifted crop can
    /// put it there, but so can cx, cy given for another resolution or as fractions of the image.
    pub fn principal_point_off_centre(&self) -> bool {
        let off = |c: f64, size: u32| {
            let size = f64::from(size);
            (c - 0.5 * (size - 1.0)).abs() > 0.25 * size
        };
        off(self.cx, self.width) || off(self.cy, self.height)
    }

    /// The 3×3 matrix K (no skew).
    pub fn matrix(&self) -> DMat3 {
        DMat3::from_cols(
            DVec3::new(self.fx, 0.0, 0.0),
            DVec3::new(0.0, self.fy, 0.0),
            DVec3::new(self.cx, self.cy, 1.0),
        )
    }
}

/// A camera-to-world pose (OpenCV axes) at `eye` looking at `target`, with world `up` appearing up in the image.
pub fn look_at_pose(eye: DVec3, target: DVec3, up: DVec3) -> DMat4 {
    let forward = (target - eye).normalize();
    let right = forward.cross(up).normalize();
    let down = forward.cross(right);
    DMat4::from_cols(
        right.extend(0.0),
        down.extend(0.0),
        forward.extend(0.0),
        eye.extend(1.0),
    )
}

/// `count` camera-to-world poses evenly spaced on a circle about the z axis (the normalised frame's up), at
/// distance `radius` from the origin and `elevation` radians above the xy plane, each looking at the origin with z
/// up in the image: a turntable. The first looks from +x.
pub fn orbit_poses(radius: f64, elevation: f64, count: usize) -> Vec<DMat4> {
    (0..count)
        .map(|i| {
            let azimuth = i as f64 / count as f64 * std::f64::consts::TAU;
            let eye = radius
                * DVec3::new(
                    elevation.cos() * azimuth.cos(),
                    elevation.cos() * azimuth.sin(),
                    elevation.sin(),
                );
            look_at_pose(eye, DVec3::ZERO, DVec3::Z)
        })
        .collect()
}

/// A camera: intrinsics, optional distortion and a camera-to-world pose in OpenCV axes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// Pinhole intrinsics.
    pub intrinsics: Intrinsics,
    /// Lens distortion, `None` for an ideal pinhole.
    pub distortion: Option<Distortion>,
    /// Camera-to-world rigid transform (rotation columns are the camera's x, y, z axes in world space).
    pub camera_to_world: DMat4,
}

impl Camera {
    /// The camera centre in world space.
    pub fn centre(&self) -> DVec3 {
        self.camera_to_world.w_axis.truncate()
    }

    /// The camera-to-world rotation.
    pub fn rotation(&self) -> DMat3 {
        DMat3::from_mat4(self.camera_to_world)
    }

    /// Projects a world point to pixel coordinates; `None` when it lies behind the camera.
    pub fn project(&self, world: DVec3) -> Option<DVec2> {
        let cam = self.rotation().transpose() * (world - self.centre());
        if cam.z <= 0.0 {
            return None;
        }
        let mut n = DVec2::new(cam.x / cam.z, cam.y / cam.z);
        if let Some(d) = &self.distortion {
            n = d.distort(n);
        }
        let k = &self.intrinsics;
        Some(DVec2::new(k.fx * n.x + k.cx, k.fy * n.y + k.cy))
    }

    /// Unit direction in CAMERA space of the ray through pixel coordinates `pixel` (undistorted first).
    pub fn camera_direction(&self, pixel: DVec2) -> DVec3 {
        let k = &self.intrinsics;
        let mut n = DVec2::new((pixel.x - k.cx) / k.fx, (pixel.y - k.cy) / k.fy);
        if let Some(d) = &self.distortion {
            n = d.undistort(n);
        }
        n.extend(1.0).normalize()
    }

    /// The world-space ray through pixel coordinates `pixel` (pixel (i, j)'s centre is at (i, j)).
    pub fn ray(&self, pixel: DVec2) -> Ray {
        Ray {
            origin: self.centre(),
            direction: self.rotation() * self.camera_direction(pixel),
        }
    }

    /// The same camera for an image box-filtered down by `k` (see [`Intrinsics::downscaled`]).
    pub fn downscaled(&self, k: u32) -> Self {
        Self {
            intrinsics: self.intrinsics.downscaled(k),
            ..*self
        }
    }

    /// True when the point projects inside the image (pixel centres span [−½, W−½] × [−½, H−½]).
    pub fn sees(&self, world: DVec3) -> bool {
        self.project(world)
            .is_some_and(|p| self.intrinsics.contains(p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orbit_cameras_look_at_the_centre_from_the_radius_and_elevation() {
        let intrinsics = Intrinsics {
            fx: 50.0,
            fy: 50.0,
            cx: 31.5,
            cy: 23.5,
            width: 64,
            height: 48,
        };
        let poses = orbit_poses(3.0, 25f64.to_radians(), 8);
        assert_eq!(poses.len(), 8);
        for (i, &camera_to_world) in poses.iter().enumerate() {
            let camera = Camera {
                intrinsics,
                distortion: None,
                camera_to_world,
            };
            let c = camera.centre();
            assert!((c.length() - 3.0).abs() < 1e-12);
            assert!(((c.z / 3.0).asin().to_degrees() - 25.0).abs() < 1e-9);
            let azimuth = c.y.atan2(c.x).rem_euclid(std::f64::consts::TAU);
            assert!((azimuth - i as f64 * std::f64::consts::TAU / 8.0).abs() < 1e-9);
            // The centre projects onto the principal point; up (+z) is up in the image.
            let p = camera.project(DVec3::ZERO).unwrap();
            assert!((p - DVec2::new(31.5, 23.5)).length() < 1e-9, "{p}");
            let above = camera.project(DVec3::new(0.0, 0.0, 0.2)).unwrap();
            assert!(above.y < p.y && (above.x - p.x).abs() < 1e-9);
        }
    }

    /// The fox's intrinsics from its transforms.json (cx, cy shifted to the OpenCV centre convention).
    fn fox_camera() -> Camera {
        Camera {
            intrinsics: Intrinsics {
                fx: 1375.52,
                fy: 1374.49,
                cx: 554.058,
                cy: 964.768,
                width: 1080,
                height: 1920,
            },
            distortion: Some(Distortion {
                k1: 0.0578421,
                k2: -0.0805099,
                p1: -0.000980296,
                p2: 0.00015575,
                k3: 0.0,
            }),
            camera_to_world: look_at_pose(DVec3::new(0.0, -3.0, 1.0), DVec3::ZERO, DVec3::Z),
        }
    }

    #[test]
    fn undistortion_converges_below_a_micro_pixel_on_the_fox_intrinsics() {
        let cam = fox_camera();
        let mut worst = 0.0_f64;
        for j in (0..=1920).step_by(64) {
            for i in (0..=1080).step_by(36) {
                let pixel = DVec2::new(f64::from(i) - 0.5, f64::from(j) - 0.5);
                let ray = cam.ray(pixel);
                let back = cam.project(ray.at(2.0)).unwrap();
                worst = worst.max((back - pixel).length());
            }
        }
        assert!(worst < 1e-6, "worst reprojection error {worst} px");
    }

    #[test]
    fn distortion_jacobian_matches_central_differences() {
        let d = Distortion {
            k1: 0.1,
            k2: -0.05,
            p1: 0.01,
            p2: -0.02,
            k3: 0.003,
        };
        let h = 1e-6;
        for p in [
            DVec2::new(0.3, -0.2),
            DVec2::new(-0.5, 0.4),
            DVec2::new(0.05, 0.6),
        ] {
            let j = d.jacobian(p);
            let dx = (d.distort(p + DVec2::X * h) - d.distort(p - DVec2::X * h)) / (2.0 * h);
            let dy = (d.distort(p + DVec2::Y * h) - d.distort(p - DVec2::Y * h)) / (2.0 * h);
            assert!(
                (j.x_axis - dx).length() < 1e-8 && (j.y_axis - dy).length() < 1e-8,
                "at {p}: {j} vs {dx} {dy}"
            );
        }
    }

    #[test]
    fn pixel_centre_ray_projects_back_to_the_pixel_and_downscaling_keeps_geometry() {
        let mut cam = fox_camera();
        cam.distortion = None;
        let pixel = DVec2::new(3.0, 7.0);
        let point = cam.ray(pixel).at(1.5);
        assert!((cam.project(point).unwrap() - pixel).length() < 1e-9);
        // Pixel (i, j) of the image downscaled by k covers full-resolution pixels k·i .. k·i+k−1, whose mean
        // centre is k·i + (k−1)/2: both must see the same world point.
        let k = 4;
        let small = cam.downscaled(k);
        let (i, j) = (10.0, 20.0);
        let full = DVec2::new(4.0 * i + 1.5, 4.0 * j + 1.5);
        let p = cam.ray(full).at(3.0);
        assert!((small.project(p).unwrap() - DVec2::new(i, j)).length() < 1e-9);
        assert_eq!(
            (small.intrinsics.width, small.intrinsics.height),
            (270, 480)
        );
    }

    #[test]
    fn near_far_is_a_chord_of_length_two_around_the_closest_point() {
        let ray = Ray {
            origin: DVec3::new(0.0, 0.5, -3.0),
            direction: DVec3::Z,
        };
        assert_eq!(ray.unit_sphere_near_far(), (2.0, 4.0));
    }

    #[test]
    fn look_at_pose_is_a_right_handed_opencv_frame_facing_the_target() {
        let pose = look_at_pose(DVec3::new(2.0, 0.0, 0.0), DVec3::ZERO, DVec3::Z);
        let r = DMat3::from_mat4(pose);
        assert!((r.determinant() - 1.0).abs() < 1e-12);
        assert!((r.z_axis - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-12);
        // Image "down" (+y) points to world −z when world up is +z.
        assert!(r.y_axis.z < -0.99);
    }
}
