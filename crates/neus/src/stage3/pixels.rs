//! The training data of stage 3: one record per camera ray that hits the stage-1 surface.

/// A camera ray's surface point with what stage 3 needs to shade it and to compare against the photo. Built by the
/// caller from the frozen stage-1 model (interpolated zero crossing, METHOD.md §1.8), in the normalised frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePixel {
    /// Surface point x*.
    pub point: [f32; 3],
    /// Unit normal n = ∇f/|∇f|.
    pub normal: [f32; 3],
    /// Unit view direction v = −d (point → camera).
    pub view_dir: [f32; 3],
    /// The pixel's colour in the training colour space (sRGB values for sRGB photos, linear for EXR).
    pub target_rgb: [f32; 3],
    /// Mask weight M of the pixel in the L1 loss (1 for a hit ray without masks; coverage with masks).
    pub weight: f32,
}

/// Below this length an SDF gradient gives no usable normal.
const MIN_GRADIENT_NORM: f32 = 1e-8;

impl SurfacePixel {
    /// The pixel of a camera ray with direction `ray_dir` (camera → point) hitting the surface at `point`, where the
    /// SDF gradient is `sdf_gradient` (unnormalised): n = ∇f/|∇f|, v = −d/|d|. `None` when the gradient or the
    /// direction is zero or not finite.
    pub fn from_ray(
        point: [f32; 3],
        sdf_gradient: [f32; 3],
        ray_dir: [f32; 3],
        target_rgb: [f32; 3],
        weight: f32,
    ) -> Option<Self> {
        let unit = |v: [f32; 3]| {
            let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            (len.is_finite() && len > MIN_GRADIENT_NORM).then(|| v.map(|c| c / len))
        };
        Some(Self {
            point,
            normal: unit(sdf_gradient)?,
            view_dir: unit(ray_dir.map(|c| -c))?,
            target_rgb,
            weight,
        })
    }
}

/// ω_r = 2(v·n)n − v, the reflection direction the specular-albedo network sees (METHOD.md §0, §3.3).
#[inline]
pub fn reflect(view: [f32; 3], normal: [f32; 3]) -> [f32; 3] {
    let vn = view[0] * normal[0] + view[1] * normal[1] + view[2] * normal[2];
    [0, 1, 2].map(|a| 2.0 * vn * normal[a] - view[a])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_ray_normalises_and_rejects_a_zero_gradient() {
        let p = SurfacePixel::from_ray([0.0; 3], [0.0, 0.0, 2.0], [0.0, 0.6, -0.8], [0.5; 3], 1.0)
            .unwrap();
        assert_eq!(p.normal, [0.0, 0.0, 1.0]);
        assert!((p.view_dir[1] + 0.6).abs() < 1e-6 && (p.view_dir[2] - 0.8).abs() < 1e-6);
        assert!(
            SurfacePixel::from_ray([0.0; 3], [0.0; 3], [0.0, 0.0, -1.0], [0.5; 3], 1.0).is_none()
        );
        assert!(
            SurfacePixel::from_ray(
                [0.0; 3],
                [f32::NAN, 0.0, 1.0],
                [0.0, 0.0, -1.0],
                [0.5; 3],
                1.0
            )
            .is_none()
        );
    }

    #[test]
    fn reflection_mirrors_about_the_normal() {
        let r = reflect([0.6, 0.0, 0.8], [0.0, 0.0, 1.0]);
        assert!((r[0] + 0.6).abs() < 1e-6 && r[1].abs() < 1e-6 && (r[2] - 0.8).abs() < 1e-6);
    }
}
