//! The `transforms*.json` schema shared by NeRF-synthetic and instant-ngp/nerfstudio: intrinsics at the top level
//! or per frame (`fl_x fl_y cx cy w h`, `camera_angle_x/y`, `k1 k2 k3 p1 p2`), camera-to-world in OpenGL axes.
//!
//! These formats put pixel centres at +½, so cx, cy are shifted by −½ into the internal OpenCV convention; the
//! pose's y and z axes are negated (OpenGL looks down −z with y up).

use std::path::{Path, PathBuf};

use glam::{DMat3, DMat4};
use serde::Deserialize;

use super::RawFrame;
use crate::camera::{Camera, Distortion, Intrinsics};
use crate::dataset::Split;
use crate::error::{Result, SceneError};

/// Largest deviation of RᵀR from I accepted in a `transform_matrix`.
const RIGID_TOLERANCE: f64 = 1e-4;
/// Shift from the +½ pixel-centre convention of these formats to OpenCV's.
const PIXEL_CENTRE_SHIFT: f64 = 0.5;

/// Intrinsic fields, any of which may be absent at either level.
#[derive(Clone, Debug, Default, Deserialize)]
pub(crate) struct JsonIntrinsics {
    camera_angle_x: Option<f64>,
    camera_angle_y: Option<f64>,
    fl_x: Option<f64>,
    fl_y: Option<f64>,
    cx: Option<f64>,
    cy: Option<f64>,
    w: Option<f64>,
    h: Option<f64>,
    k1: Option<f64>,
    k2: Option<f64>,
    k3: Option<f64>,
    k4: Option<f64>,
    p1: Option<f64>,
    p2: Option<f64>,
    camera_model: Option<String>,
}

#[derive(Debug, Deserialize)]
struct JsonFrame {
    file_path: String,
    transform_matrix: [[f64; 4]; 4],
    mask_path: Option<String>,
    #[serde(flatten)]
    intrinsics: JsonIntrinsics,
}

#[derive(Debug, Deserialize)]
struct TransformsFile {
    #[serde(flatten)]
    intrinsics: JsonIntrinsics,
    frames: Vec<JsonFrame>,
}

impl JsonIntrinsics {
    /// Per-frame values override the file's.
    fn over(&self, base: &Self) -> Self {
        Self {
            camera_angle_x: self.camera_angle_x.or(base.camera_angle_x),
            camera_angle_y: self.camera_angle_y.or(base.camera_angle_y),
            fl_x: self.fl_x.or(base.fl_x),
            fl_y: self.fl_y.or(base.fl_y),
            cx: self.cx.or(base.cx),
            cy: self.cy.or(base.cy),
            w: self.w.or(base.w),
            h: self.h.or(base.h),
            k1: self.k1.or(base.k1),
            k2: self.k2.or(base.k2),
            k3: self.k3.or(base.k3),
            k4: self.k4.or(base.k4),
            p1: self.p1.or(base.p1),
            p2: self.p2.or(base.p2),
            camera_model: self
                .camera_model
                .clone()
                .or_else(|| base.camera_model.clone()),
        }
    }

    /// Resolves to the internal intrinsics; `image_size` is read when `w`/`h` are absent. Focal lengths and the
    /// principal point are checked once the image is known to exist ([`Intrinsics::check`]).
    fn resolve(
        &self,
        image_size: impl FnOnce() -> Option<(u32, u32)>,
    ) -> std::result::Result<(Intrinsics, Option<Distortion>), String> {
        let (width, height) = match (self.w, self.h) {
            (Some(w), Some(h)) if w >= 1.0 && h >= 1.0 && w.fract() == 0.0 && h.fract() == 0.0 => {
                (w as u32, h as u32)
            }
            (Some(w), Some(h)) => {
                return Err(format!("w = {w}, h = {h} are not positive whole numbers"));
            }
            _ => image_size().unwrap_or((0, 0)),
        };
        for (key, angle) in [
            ("camera_angle_x", self.camera_angle_x),
            ("camera_angle_y", self.camera_angle_y),
        ] {
            if let Some(a) = angle.filter(|a| !(*a > 0.0 && *a < std::f64::consts::PI)) {
                return Err(format!(
                    "{key} = {a} is not a field of view (radians, between 0 and π)"
                ));
            }
        }
        let (w, h) = (f64::from(width), f64::from(height));
        let from_angle = |size: f64, angle: f64| 0.5 * size / (0.5 * angle).tan();
        let fx = self.fl_x.or(self.camera_angle_x.map(|a| from_angle(w, a)));
        let fy = self.fl_y.or(self.camera_angle_y.map(|a| from_angle(h, a)));
        let (fx, fy) = match (fx, fy) {
            (Some(x), Some(y)) => (x, y),
            (Some(f), None) | (None, Some(f)) => (f, f),
            (None, None) => {
                return Err(
                    "no focal length (fl_x, fl_y, camera_angle_x or camera_angle_y)".into(),
                );
            }
        };
        let intrinsics = Intrinsics {
            fx,
            fy,
            cx: self.cx.unwrap_or(0.5 * w) - PIXEL_CENTRE_SHIFT,
            cy: self.cy.unwrap_or(0.5 * h) - PIXEL_CENTRE_SHIFT,
            width,
            height,
        };
        if let Some(model) = self
            .camera_model
            .as_deref()
            .filter(|m| !matches!(*m, "OPENCV" | "PINHOLE" | "SIMPLE_PINHOLE"))
        {
            return Err(format!(
                "camera_model {model} is not supported (OPENCV or PINHOLE)"
            ));
        }
        if self.k4.is_some_and(|k| k != 0.0) {
            return Err("k4 (fisheye distortion) is not supported".into());
        }
        let distortion = Distortion {
            k1: self.k1.unwrap_or(0.0),
            k2: self.k2.unwrap_or(0.0),
            p1: self.p1.unwrap_or(0.0),
            p2: self.p2.unwrap_or(0.0),
            k3: self.k3.unwrap_or(0.0),
        };
        Ok((
            intrinsics,
            (!distortion.is_identity()).then_some(distortion),
        ))
    }
}

/// Negates the y and z axes of a pose: OpenGL ↔ OpenCV camera (its own inverse).
pub(crate) fn flip_gl_cv(pose: DMat4) -> DMat4 {
    // Rebuilt from the 3-vectors so the bottom row stays 0 0 0 1 rather than 0 −0 −0 1.
    DMat4::from_cols(
        pose.x_axis,
        (-pose.y_axis.truncate()).extend(0.0),
        (-pose.z_axis.truncate()).extend(0.0),
        pose.w_axis,
    )
}

/// Checks a camera-to-world matrix is finite and rigid (orthonormal rotation, last row 0 0 0 1).
pub(crate) fn check_rigid(pose: &DMat4) -> std::result::Result<(), String> {
    if !pose.is_finite() {
        return Err("has non-finite entries".into());
    }
    let r = DMat3::from_mat4(*pose);
    let error = (r.transpose() * r - DMat3::IDENTITY)
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    let last_row = pose.row(3);
    if error > RIGID_TOLERANCE || (last_row - glam::DVec4::W).length() > RIGID_TOLERANCE {
        return Err(format!(
            "is not a rigid camera-to-world transform (|RᵀR − I| = {error:.2e})"
        ));
    }
    Ok(())
}

/// Reads one transforms file; `default_extension` is appended to extension-less `file_path`s (NeRF-synthetic).
pub(crate) fn read_file(
    path: &Path,
    split: Split,
    default_extensions: &[&str],
) -> Result<Vec<RawFrame>> {
    let file: TransformsFile = super::read_json(path)?;
    let base = path.parent().unwrap_or(Path::new("."));
    let mut frames = Vec::with_capacity(file.frames.len());
    for (i, frame) in file.frames.iter().enumerate() {
        let image_path = resolve_image(base, &frame.file_path, default_extensions);
        let intrinsics = frame.intrinsics.over(&file.intrinsics);
        let (intrinsics, distortion) = intrinsics
            .resolve(|| image::image_dimensions(&image_path).ok())
            .map_err(|e| SceneError::new(path, format!("frame {i} ({}): {e}", frame.file_path)))?;
        let pose = DMat4::from_cols_array_2d(&frame.transform_matrix).transpose();
        check_rigid(&pose).map_err(|e| {
            SceneError::new(
                path,
                format!("frame {i} ({}): transform_matrix {e}", frame.file_path),
            )
        })?;
        frames.push(RawFrame {
            name: super::neus::stem(&image_path),
            split,
            camera: Camera {
                intrinsics,
                distortion,
                camera_to_world: flip_gl_cv(pose),
            },
            image_path,
            mask_path: frame.mask_path.as_ref().map(|m| base.join(m)),
            intrinsics_file: path.to_path_buf(),
        });
    }
    Ok(frames)
}

/// Joins a `file_path` to the file's folder, trying each default extension when it has none.
fn resolve_image(base: &Path, file_path: &str, default_extensions: &[&str]) -> PathBuf {
    let joined = base.join(file_path);
    if joined.extension().is_some() || default_extensions.is_empty() {
        return joined;
    }
    let with = |ext: &str| PathBuf::from(format!("{}.{ext}", joined.display()));
    default_extensions
        .iter()
        .map(|e| with(e))
        .find(|p| p.is_file())
        .unwrap_or_else(|| with(default_extensions[0]))
}

/// The JSON of one frame: pose in OpenGL axes and its own intrinsics (corner pixel convention).
pub(crate) fn frame_json(
    camera: &Camera,
    file_path: &str,
    mask_path: Option<&str>,
) -> serde_json::Value {
    let k = &camera.intrinsics;
    let pose = flip_gl_cv(camera.camera_to_world)
        .transpose()
        .to_cols_array_2d();
    let mut value = serde_json::json!({
        "file_path": file_path,
        "transform_matrix": pose,
        "fl_x": k.fx, "fl_y": k.fy,
        "cx": k.cx + PIXEL_CENTRE_SHIFT, "cy": k.cy + PIXEL_CENTRE_SHIFT,
        "w": k.width, "h": k.height,
    });
    if let Some(d) = &camera.distortion {
        for (key, v) in [
            ("k1", d.k1),
            ("k2", d.k2),
            ("k3", d.k3),
            ("p1", d.p1),
            ("p2", d.p2),
        ] {
            value[key] = v.into();
        }
    }
    if let Some(m) = mask_path {
        value["mask_path"] = m.into();
    }
    value
}

/// Horizontal field of view of a camera, radians (NeRF-synthetic's `camera_angle_x`).
pub(crate) fn camera_angle_x(camera: &Camera) -> f64 {
    2.0 * (0.5 * f64::from(camera.intrinsics.width) / camera.intrinsics.fx).atan()
}
