//! Angular error of predicted surface normals against ground-truth normal maps.
//!
//! The angle between unit vectors is measured as atan2(|p × t|, p · t), which keeps its precision near 0° where
//! acos(p · t) loses it. A masked pixel without a usable prediction (zero or non-finite vector: the learned surface
//! missed it) counts as 180°, so missing surface raises the median instead of vanishing from it.

use serde::Serialize;

use crate::error::{EvalError, check_length};

/// Below this length a predicted or true normal is treated as absent.
const MIN_LENGTH: f32 = 1e-6;

/// Normal-error figures over the masked pixels of every view given.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct NormalReport {
    /// Median angular error, degrees.
    pub median_deg: f64,
    /// Mean angular error, degrees.
    pub mean_deg: f64,
    /// Fraction of pixels within 5°.
    pub within_5_deg: f64,
    /// Fraction of masked pixels with no predicted normal (counted as 180°).
    pub missed: f64,
    /// Pixels measured.
    pub pixels: usize,
}

/// Angular errors of `prediction` against `truth` over the pixels where `mask` holds and the truth is a usable
/// vector; neither needs to be unit length.
pub fn normal_errors(
    prediction: &[[f32; 3]],
    truth: &[[f32; 3]],
    mask: &[bool],
) -> Result<NormalReport, EvalError> {
    check_length("predicted normals", truth.len(), prediction.len())?;
    check_length("normal mask", truth.len(), mask.len())?;
    let mut errors = Vec::new();
    let mut missed = 0usize;
    for ((p, t), _) in prediction.iter().zip(truth).zip(mask).filter(|(_, m)| **m) {
        let Some(t) = unit(t) else { continue };
        match unit(p) {
            Some(p) => errors.push(angle_deg(p, t)),
            None => {
                missed += 1;
                errors.push(180.0);
            }
        }
    }
    if errors.is_empty() {
        return Err(EvalError::Empty("normal error"));
    }
    let n = errors.len();
    let mean_deg = errors.iter().sum::<f64>() / n as f64;
    let within_5_deg = errors.iter().filter(|&&e| e <= 5.0).count() as f64 / n as f64;
    errors.sort_by(f64::total_cmp);
    let median_deg = if n % 2 == 1 {
        errors[n / 2]
    } else {
        0.5 * (errors[n / 2 - 1] + errors[n / 2])
    };
    Ok(NormalReport {
        median_deg,
        mean_deg,
        within_5_deg,
        missed: missed as f64 / n as f64,
        pixels: n,
    })
}

fn unit(v: &[f32; 3]) -> Option<[f64; 3]> {
    let v = v.map(f64::from);
    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    (len.is_finite() && len > f64::from(MIN_LENGTH)).then(|| v.map(|c| c / len))
}

fn angle_deg(a: [f64; 3], b: [f64; 3]) -> f64 {
    let cross = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let sin = (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]).sqrt();
    let cos = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    sin.atan2(cos).to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_angles_give_their_median_and_mean() {
        let t = [[0.0, 0.0, 1.0]; 3];
        let r = |deg: f32| [deg.to_radians().sin(), 0.0, deg.to_radians().cos()];
        // Lengths other than one do not matter.
        let p = [r(2.0), r(4.0).map(|c| 3.0 * c), r(30.0)];
        let report = normal_errors(&p, &t, &[true; 3]).unwrap();
        assert!((report.median_deg - 4.0).abs() < 1e-4, "{report:?}");
        assert!((report.mean_deg - 12.0).abs() < 1e-4, "{report:?}");
        assert!((report.within_5_deg - 2.0 / 3.0).abs() < 1e-12);
        assert_eq!(report.missed, 0.0);
    }

    #[test]
    fn a_missed_pixel_counts_as_180_degrees_and_unmasked_ones_not_at_all() {
        let t = [[0.0, 1.0, 0.0]; 4];
        let p = [[0.0, 1.0, 0.0], [0.0; 3], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]];
        let report = normal_errors(&p, &t, &[true, true, false, true]).unwrap();
        assert_eq!(report.pixels, 3);
        assert!((report.missed - 1.0 / 3.0).abs() < 1e-12);
        assert!((report.median_deg - 90.0).abs() < 1e-9, "{report:?}");
        assert!((report.mean_deg - 90.0).abs() < 1e-9, "{report:?}");
    }

    #[test]
    fn an_empty_mask_and_mismatched_lengths_are_errors() {
        let t = [[0.0, 0.0, 1.0]; 2];
        assert_eq!(
            normal_errors(&t, &t, &[false, false]),
            Err(EvalError::Empty("normal error"))
        );
        assert!(normal_errors(&t[..1], &t, &[true, true]).is_err());
    }
}
