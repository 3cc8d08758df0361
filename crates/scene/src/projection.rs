//! 3×4 projection matrices P = K·[R|t] (world → pixel, OpenCV camera): composition and RQ decomposition, as
//! OpenCV's `decomposeProjectionMatrix` and IDR's `load_K_Rt_from_P` do it.

use glam::{DMat3, DMat4, DVec3, DVec4};

use crate::camera::{Camera, Intrinsics};

/// Relative size below which a row of P's left 3×3 block counts as degenerate.
const SINGULAR_TOLERANCE: f64 = 1e-12;

/// A 3×4 projection matrix, rows first.
pub type Projection = [[f64; 4]; 3];

/// The decomposition P ∝ K·[R | −R·c]: upper-triangular K with K[2][2] = 1, world→camera rotation R, centre c.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DecomposedProjection {
    /// Intrinsic matrix, normalised so K[2][2] = 1 and its diagonal is positive.
    pub k: DMat3,
    /// World→camera rotation (det +1).
    pub world_to_camera: DMat3,
    /// Camera centre.
    pub centre: DVec3,
}

impl DecomposedProjection {
    /// The camera-to-world pose (OpenCV axes): its rotation columns are the rows of R.
    pub fn camera_to_world(&self) -> DMat4 {
        DMat4::from_cols(
            self.world_to_camera.row(0).extend(0.0),
            self.world_to_camera.row(1).extend(0.0),
            self.world_to_camera.row(2).extend(0.0),
            self.centre.extend(1.0),
        )
    }

    /// The skew K[0][1] relative to fx (the internal camera has none).
    pub fn relative_skew(&self) -> f64 {
        self.k.y_axis.x / self.k.x_axis.x
    }
}

/// Decomposes P by RQ (Gram–Schmidt from the last row up); fails on non-finite or rank-deficient input.
pub fn decompose(p: &Projection) -> Result<DecomposedProjection, String> {
    if p.iter().flatten().any(|v| !v.is_finite()) {
        return Err("projection matrix has non-finite entries".into());
    }
    let mut m = DMat3::from_cols_array_2d(&[
        [p[0][0], p[1][0], p[2][0]],
        [p[0][1], p[1][1], p[2][1]],
        [p[0][2], p[1][2], p[2][2]],
    ]);
    let mut last = DVec3::new(p[0][3], p[1][3], p[2][3]);
    let size = m
        .row(0)
        .length()
        .max(m.row(1).length())
        .max(m.row(2).length());
    // P and −P are the same projection; pick the sign that makes R a rotation.
    if m.determinant() < 0.0 {
        m = -m;
        last = -last;
    }
    let (m0, m1, m2) = (m.row(0), m.row(1), m.row(2));
    let k22 = m2.length();
    if k22 <= SINGULAR_TOLERANCE * size || size == 0.0 {
        return Err("projection matrix is singular (its 3×3 block has rank < 3)".into());
    }
    let r2 = m2 / k22;
    let k12 = m1.dot(r2);
    let v1 = m1 - k12 * r2;
    let k11 = v1.length();
    if k11 <= SINGULAR_TOLERANCE * size {
        return Err("projection matrix is singular (its 3×3 block has rank < 3)".into());
    }
    let r1 = v1 / k11;
    let (k01, k02) = (m0.dot(r1), m0.dot(r2));
    let v0 = m0 - k01 * r1 - k02 * r2;
    let k00 = v0.length();
    if k00 <= SINGULAR_TOLERANCE * size {
        return Err("projection matrix is singular (its 3×3 block has rank < 3)".into());
    }
    let r0 = v0 / k00;
    let k = DMat3::from_cols(
        DVec3::new(k00, 0.0, 0.0),
        DVec3::new(k01, k11, 0.0),
        DVec3::new(k02, k12, k22),
    ) / k22;
    let world_to_camera = DMat3::from_cols(r0, r1, r2).transpose();
    // t = K⁻¹·p₄ (in the unnormalised K), c = −Rᵀt.
    let t = (k * k22).inverse() * last;
    let centre = -(world_to_camera.transpose() * t);
    if !centre.is_finite() {
        return Err("projection matrix gives a non-finite camera centre".into());
    }
    Ok(DecomposedProjection {
        k,
        world_to_camera,
        centre,
    })
}

/// P = K·[R | −R·c] for a pinhole camera (distortion is not part of P).
pub fn compose(camera: &Camera) -> Projection {
    let r = camera.rotation().transpose();
    let t = -(r * camera.centre());
    let krt = camera.intrinsics.matrix() * r;
    let kt = camera.intrinsics.matrix() * t;
    let mut p = [[0.0; 4]; 3];
    for (i, row) in p.iter_mut().enumerate() {
        let kr_row = krt.row(i);
        *row = [kr_row.x, kr_row.y, kr_row.z, kt[i]];
    }
    p
}

/// The camera a decomposition describes, for an image of `width`×`height` (skew dropped).
pub fn to_camera(d: &DecomposedProjection, width: u32, height: u32) -> Camera {
    Camera {
        intrinsics: Intrinsics {
            fx: d.k.x_axis.x,
            fy: d.k.y_axis.y,
            cx: d.k.z_axis.x,
            cy: d.k.z_axis.y,
            width,
            height,
        },
        distortion: None,
        camera_to_world: d.camera_to_world(),
    }
}

/// P as a 4×4 matrix with a `[0, 0, 0, 1]` last row (NeuS's `world_mat`), rows first.
pub fn to_world_mat(p: &Projection) -> [[f64; 4]; 4] {
    [p[0], p[1], p[2], [0.0, 0.0, 0.0, 1.0]]
}

/// Multiplies the 3×4 P by a 4×4 matrix (row-major arrays), e.g. `world_mat · scale_mat`.
pub fn times(p: &Projection, m: &DMat4) -> Projection {
    let mut out = [[0.0; 4]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        let pr = DVec4::from_array(p[i]);
        for (j, v) in row.iter_mut().enumerate() {
            *v = pr.dot(m.col(j));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::look_at_pose;

    #[test]
    fn decomposition_inverts_composition_up_to_scale_and_sign() {
        let camera = Camera {
            intrinsics: Intrinsics {
                fx: 2892.3,
                fy: 2883.2,
                cx: 823.2,
                cy: 619.1,
                width: 1600,
                height: 1200,
            },
            distortion: None,
            camera_to_world: look_at_pose(
                DVec3::new(300.0, -120.0, 500.0),
                DVec3::new(10.0, 5.0, 20.0),
                DVec3::NEG_Y,
            ),
        };
        let mut p = compose(&camera);
        p.iter_mut().flatten().for_each(|v| *v *= -3.7);
        let d = decompose(&p).unwrap();
        let back = to_camera(&d, 1600, 1200);
        assert!(
            back.camera_to_world
                .abs_diff_eq(camera.camera_to_world, 1e-9),
            "{back:?}"
        );
        assert!(
            (back.intrinsics.fx - 2892.3).abs() < 1e-9 && (back.intrinsics.cy - 619.1).abs() < 1e-9
        );
        assert!(d.relative_skew().abs() < 1e-12);
    }

    #[test]
    fn singular_and_non_finite_matrices_are_rejected() {
        let singular = [
            [1.0, 2.0, 3.0, 4.0],
            [2.0, 4.0, 6.0, 8.0],
            [0.0, 0.0, 1.0, 1.0],
        ];
        assert!(decompose(&singular).unwrap_err().contains("singular"));
        let nan = [
            [f64::NAN, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ];
        assert!(decompose(&nan).unwrap_err().contains("non-finite"));
    }
}
