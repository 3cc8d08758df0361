//! Camera poses against reference poses: the similarity (Umeyama 1991: least-squares rotation, uniform scale and
//! translation) that best maps the estimated camera centres onto the reference ones, then each camera's rotation
//! error and centre error after that map. Structure from motion fixes poses only up to such a similarity, so this
//! is how two reconstructions of one capture are compared.

use glam::{DMat3, DVec3};
use serde::Serialize;

/// `y = scale · rotation · x + translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Similarity {
    /// Proper rotation (determinant +1).
    pub rotation: DMat3,
    /// Uniform scale.
    pub scale: f64,
    /// Translation.
    pub translation: DVec3,
}

impl Similarity {
    /// Maps a point.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        self.scale * (self.rotation * p) + self.translation
    }
}

/// The least-squares similarity mapping `from[i]` onto `to[i]` (Umeyama's closed form through the SVD of the
/// cross-covariance, with the reflection case corrected). `None` for fewer than 3 pairs, mismatched lengths or
/// points all at one place.
pub fn umeyama(from: &[DVec3], to: &[DVec3]) -> Option<Similarity> {
    if from.len() != to.len() || from.len() < 3 {
        return None;
    }
    let n = from.len() as f64;
    let mean_from = from.iter().sum::<DVec3>() / n;
    let mean_to = to.iter().sum::<DVec3>() / n;
    let variance = from
        .iter()
        .map(|p| (*p - mean_from).length_squared())
        .sum::<f64>()
        / n;
    if variance <= 0.0 {
        return None;
    }
    let mut covariance = [[0.0; 3]; 3];
    for (x, y) in from.iter().zip(to) {
        let (dx, dy) = ((*x - mean_from).to_array(), (*y - mean_to).to_array());
        for (i, row) in covariance.iter_mut().enumerate() {
            for (j, c) in row.iter_mut().enumerate() {
                *c += dy[i] * dx[j] / n;
            }
        }
    }
    let svd = faer::Mat::<f64>::from_fn(3, 3, |i, j| covariance[i][j])
        .svd()
        .ok()?;
    let (u, v, d) = (svd.U(), svd.V(), svd.S().column_vector());
    let mat = |m: faer::MatRef<'_, f64>| {
        DMat3::from_cols_array_2d(&[
            [m[(0, 0)], m[(1, 0)], m[(2, 0)]],
            [m[(0, 1)], m[(1, 1)], m[(2, 1)]],
            [m[(0, 2)], m[(1, 2)], m[(2, 2)]],
        ])
    };
    let (u, v) = (mat(u), mat(v));
    // A reflection is the best orthogonal fit only for degenerate or mirrored data; flip the weakest axis.
    let sign = if u.determinant() * v.determinant() < 0.0 {
        -1.0
    } else {
        1.0
    };
    let s = DMat3::from_diagonal(DVec3::new(1.0, 1.0, sign));
    let rotation = u * s * v.transpose();
    let scale = (d[0] + d[1] + sign * d[2]) / variance;
    Some(Similarity {
        rotation,
        scale,
        translation: mean_to - scale * (rotation * mean_from),
    })
}

/// A camera as the comparison needs it: camera-to-world rotation and centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Camera-to-world rotation (any fixed camera-axis convention, the same for both sets).
    pub rotation: DMat3,
    /// Camera centre.
    pub centre: DVec3,
}

/// How far estimated poses are from reference poses after the best similarity.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PoseComparison {
    /// Cameras compared.
    pub cameras: usize,
    /// Median and largest angle of R_refᵀ · R · R_est, degrees.
    pub median_rotation_error_deg: f64,
    /// See `median_rotation_error_deg`.
    pub max_rotation_error_deg: f64,
    /// Median distance between aligned and reference centres, in units of `orbit_radius`.
    pub median_centre_error_fraction: f64,
    /// Largest such distance, in the same units.
    pub max_centre_error_fraction: f64,
    /// Mean distance of the reference centres from their mean (reference units).
    pub orbit_radius: f64,
    /// Scale of the similarity (reference units per estimated unit).
    pub scale: f64,
    /// Angle between the estimate's +z mapped by the similarity and the reference's +z, degrees: how far the two
    /// disagree on "up" when both put it on +z, as the project's datasets do.
    pub up_error_deg: f64,
}

/// Compares `estimated[i]` with `reference[i]` (see the module docs); `None` as for [`umeyama`].
pub fn compare_poses(estimated: &[Pose], reference: &[Pose]) -> Option<PoseComparison> {
    let from: Vec<DVec3> = estimated.iter().map(|p| p.centre).collect();
    let to: Vec<DVec3> = reference.iter().map(|p| p.centre).collect();
    let similarity = umeyama(&from, &to)?;
    let mean = to.iter().sum::<DVec3>() / to.len() as f64;
    let orbit_radius = to.iter().map(|c| (*c - mean).length()).sum::<f64>() / to.len() as f64;
    let mut rotation: Vec<f64> = estimated
        .iter()
        .zip(reference)
        .map(|(e, r)| {
            rotation_angle(r.rotation.transpose() * similarity.rotation * e.rotation).to_degrees()
        })
        .collect();
    let mut centre: Vec<f64> = from
        .iter()
        .zip(&to)
        .map(|(e, r)| (similarity.apply(*e) - *r).length() / orbit_radius)
        .collect();
    rotation.sort_by(f64::total_cmp);
    centre.sort_by(f64::total_cmp);
    let median = |v: &[f64]| {
        let n = v.len();
        if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        }
    };
    Some(PoseComparison {
        cameras: estimated.len(),
        median_rotation_error_deg: median(&rotation),
        max_rotation_error_deg: *rotation.last()?,
        median_centre_error_fraction: median(&centre),
        max_centre_error_fraction: *centre.last()?,
        orbit_radius,
        scale: similarity.scale,
        up_error_deg: (similarity.rotation * DVec3::Z)
            .angle_between(DVec3::Z)
            .to_degrees(),
    })
}

/// The angle of a rotation matrix, radians (from its trace, clamped against rounding).
fn rotation_angle(r: DMat3) -> f64 {
    let trace = r.x_axis.x + r.y_axis.y + r.z_axis.z;
    (0.5 * (trace - 1.0)).clamp(-1.0, 1.0).acos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DQuat;

    #[test]
    fn a_known_similarity_is_recovered_and_errors_are_measured_after_it() {
        let rotation = DMat3::from_quat(DQuat::from_axis_angle(
            DVec3::new(1.0, 2.0, -0.5).normalize(),
            1.1,
        ));
        let truth = Similarity {
            rotation,
            scale: 2.5,
            translation: DVec3::new(3.0, -1.0, 0.5),
        };
        let reference: Vec<Pose> = (0..10)
            .map(|i| {
                let t = i as f64 * 0.6;
                Pose {
                    rotation: DMat3::from_quat(DQuat::from_rotation_z(t)),
                    centre: DVec3::new(4.0 * t.cos(), 4.0 * t.sin(), (i % 3) as f64),
                }
            })
            .collect();
        // The estimate lives in the inverse frame; camera 0 also turned by 2° and moved by 1 % of the radius.
        let inverse = |p: DVec3| rotation.transpose() * (p - truth.translation) / truth.scale;
        let mut estimated: Vec<Pose> = reference
            .iter()
            .map(|r| Pose {
                rotation: rotation.transpose() * r.rotation,
                centre: inverse(r.centre),
            })
            .collect();
        let fitted = umeyama(
            &estimated.iter().map(|p| p.centre).collect::<Vec<_>>(),
            &reference.iter().map(|p| p.centre).collect::<Vec<_>>(),
        )
        .unwrap();
        assert!((fitted.scale - 2.5).abs() < 1e-9);
        assert!(fitted.rotation.abs_diff_eq(rotation, 1e-9));
        assert!((fitted.translation - truth.translation).length() < 1e-9);
        estimated[0].rotation *= DMat3::from_rotation_x(2f64.to_radians());
        let c = compare_poses(&estimated, &reference).unwrap();
        assert!(c.median_rotation_error_deg < 1e-6, "{c:?}");
        assert!((c.max_rotation_error_deg - 2.0).abs() < 1e-6, "{c:?}");
        assert!(c.median_centre_error_fraction < 1e-9, "{c:?}");
        assert!(umeyama(&[DVec3::ZERO; 3], &[DVec3::X; 3]).is_none());
    }
}
