//! Between COLMAP's camera models and poses and the project's cameras (OpenCV axes, pixel centres at 0,
//! camera-to-world).

use glam::{DMat3, DMat4, DQuat, DVec3};

use super::ColmapCamera;
use crate::camera::{Camera, Distortion, Intrinsics};

/// COLMAP's pixel centres are at +½; the internal convention puts them at 0.
const PIXEL_CENTRE_SHIFT: f64 = 0.5;

/// The supported camera models: (COLMAP model id, name, parameter count).
pub(super) const MODELS: [(i32, &str, usize); 5] = [
    (0, "SIMPLE_PINHOLE", 3),
    (1, "PINHOLE", 4),
    (2, "SIMPLE_RADIAL", 4),
    (3, "RADIAL", 5),
    (4, "OPENCV", 8),
];

/// A camera from a model's name, image size and parameters, in the project's pixel-centre convention.
pub(super) fn camera_from_params(
    model: &str,
    width: u64,
    height: u64,
    p: &[f64],
) -> std::result::Result<ColmapCamera, String> {
    let (fx, fy, cx, cy, d) = match model {
        "SIMPLE_PINHOLE" => (p[0], p[0], p[1], p[2], Distortion::default()),
        "PINHOLE" => (p[0], p[1], p[2], p[3], Distortion::default()),
        "SIMPLE_RADIAL" => (
            p[0],
            p[0],
            p[1],
            p[2],
            Distortion {
                k1: p[3],
                ..Distortion::default()
            },
        ),
        "RADIAL" => (
            p[0],
            p[0],
            p[1],
            p[2],
            Distortion {
                k1: p[3],
                k2: p[4],
                ..Distortion::default()
            },
        ),
        "OPENCV" => (
            p[0],
            p[1],
            p[2],
            p[3],
            Distortion {
                k1: p[4],
                k2: p[5],
                p1: p[6],
                p2: p[7],
                k3: 0.0,
            },
        ),
        other => return Err(format!("camera model {other} is not supported")),
    };
    // Focal lengths and the principal point are checked with every format's once the image size is known.
    if p.iter().any(|v| !v.is_finite()) {
        return Err(format!("camera parameters {p:?} are not all finite"));
    }
    let (width, height) = (
        u32::try_from(width).map_err(|_| "width too large")?,
        u32::try_from(height).map_err(|_| "height too large")?,
    );
    let intrinsics = Intrinsics {
        fx,
        fy,
        cx: cx - PIXEL_CENTRE_SHIFT,
        cy: cy - PIXEL_CENTRE_SHIFT,
        width,
        height,
    };
    Ok(ColmapCamera {
        intrinsics,
        distortion: (!d.is_identity()).then_some(d),
    })
}

/// World→camera (q, t) → camera-to-world pose.
pub(super) fn pose_from_colmap(q: [f64; 4], t: [f64; 3]) -> std::result::Result<DMat4, String> {
    let quat = DQuat::from_xyzw(q[1], q[2], q[3], q[0]);
    if !quat.is_finite() || !DVec3::from_array(t).is_finite() || quat.length() < 1e-9 {
        return Err(format!("pose q = {q:?}, t = {t:?} is not finite"));
    }
    let world_to_camera = DMat3::from_quat(quat.normalize());
    let centre = -(world_to_camera.transpose() * DVec3::from_array(t));
    let r = world_to_camera.transpose();
    Ok(DMat4::from_cols(
        r.x_axis.extend(0.0),
        r.y_axis.extend(0.0),
        r.z_axis.extend(0.0),
        centre.extend(1.0),
    ))
}

/// The COLMAP model and parameter list of a camera.
pub(super) fn model_of(camera: &Camera) -> (i32, &'static str, Vec<f64>) {
    let k = &camera.intrinsics;
    let (cx, cy) = (k.cx + PIXEL_CENTRE_SHIFT, k.cy + PIXEL_CENTRE_SHIFT);
    match &camera.distortion {
        None => (1, "PINHOLE", vec![k.fx, k.fy, cx, cy]),
        Some(d) => (
            4,
            "OPENCV",
            vec![k.fx, k.fy, cx, cy, d.k1, d.k2, d.p1, d.p2],
        ),
    }
}

/// World→camera quaternion (w, x, y, z) and translation of a camera.
pub(super) fn colmap_pose(camera: &Camera) -> ([f64; 4], [f64; 3]) {
    let world_to_camera = camera.rotation().transpose();
    let q = DQuat::from_mat3(&world_to_camera).normalize();
    let t = -(world_to_camera * camera.centre());
    ([q.w, q.x, q.y, q.z], t.to_array())
}
