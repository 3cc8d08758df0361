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

use glam::{DMat3, DMat4, DVec2, DVec3};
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

impl Distortion {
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
}
