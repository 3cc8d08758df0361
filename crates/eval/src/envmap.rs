//! Environment-map error after per-channel scale alignment, on lat-long images weighted by solid angle.
//!
//! Row j of an H-row lat-long map covers polar angles around φ_j = π (j + ½) / H from the up axis (whichever axis
//! the map's convention calls up; the weight does not depend on it), so its pixels subtend a solid angle
//! proportional to sin φ_j. Every pixel is weighted by that, which keeps the stretched polar rows from dominating.
//! Light is recovered up to a per-channel scale (it trades against albedo), so the prediction is aligned with the
//! weighted least-squares scale s_c = Σ w·gt·pred / Σ w·pred² first. MSE is the weighted mean over pixels and
//! channels; PSNR uses the ground truth's largest value as the peak (HDR data have no fixed peak of 1).

use serde::Serialize;

use crate::error::EvalError;
use crate::image_metrics::{RgbImage, check_same_size};

/// Env-map scores, aligned and unaligned.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct EnvmapReport {
    /// The fitted per-channel scales (R, G, B).
    pub scale: [f64; 3],
    /// Solid-angle-weighted MSE after alignment.
    pub mse_aligned: f64,
    /// PSNR after alignment, dB, peak = max ground-truth value.
    pub psnr_aligned: f64,
    /// Solid-angle-weighted MSE of the raw prediction.
    pub mse_unaligned: f64,
    /// PSNR of the raw prediction, dB.
    pub psnr_unaligned: f64,
    /// The PSNR peak: the largest ground-truth value.
    pub peak: f64,
}

/// The relative solid angle sin φ of each row of a lat-long map with `height` rows.
pub fn solid_angle_weights(height: usize) -> Vec<f64> {
    (0..height)
        .map(|j| (std::f64::consts::PI * (j as f64 + 0.5) / height as f64).sin())
        .collect()
}

/// Scale-aligned, solid-angle-weighted error of a predicted lat-long map against the ground truth (same size).
pub fn envmap_error(
    prediction: RgbImage<'_>,
    truth: RgbImage<'_>,
) -> Result<EnvmapReport, EvalError> {
    check_same_size(prediction, truth)?;
    if prediction.pixels.is_empty() {
        return Err(EvalError::Empty("env map"));
    }
    let weights = solid_angle_weights(prediction.height);
    let weight = |i: usize| weights[i / prediction.width];
    let mut scale = [0.0; 3];
    for (c, s) in scale.iter_mut().enumerate() {
        let (mut cross, mut energy) = (0.0, 0.0);
        for (i, (p, t)) in prediction.pixels.iter().zip(truth.pixels).enumerate() {
            cross += weight(i) * f64::from(t[c]) * f64::from(p[c]);
            energy += weight(i) * f64::from(p[c]).powi(2);
        }
        if energy <= 0.0 {
            return Err(EvalError::Degenerate(
                "env-map scale: a predicted channel is all zero",
            ));
        }
        *s = cross / energy;
    }
    let total_weight: f64 = (0..prediction.pixels.len()).map(weight).sum::<f64>() * 3.0;
    let weighted_mse = |scale: [f64; 3]| {
        let mut sum = 0.0;
        for (i, (p, t)) in prediction.pixels.iter().zip(truth.pixels).enumerate() {
            sum += weight(i)
                * (0..3)
                    .map(|c| (scale[c] * f64::from(p[c]) - f64::from(t[c])).powi(2))
                    .sum::<f64>();
        }
        sum / total_weight
    };
    let peak = truth
        .pixels
        .iter()
        .flatten()
        .fold(0.0f64, |m, &v| m.max(f64::from(v)));
    if peak <= 0.0 {
        return Err(EvalError::Degenerate(
            "env-map PSNR: the ground truth is black",
        ));
    }
    let psnr = |mse: f64| 10.0 * (peak * peak / mse).log10();
    let (mse_aligned, mse_unaligned) = (weighted_mse(scale), weighted_mse([1.0; 3]));
    Ok(EnvmapReport {
        scale,
        mse_aligned,
        psnr_aligned: psnr(mse_aligned),
        mse_unaligned,
        psnr_unaligned: psnr(mse_unaligned),
        peak,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sky(width: usize, height: usize) -> Vec<[f32; 3]> {
        (0..width * height)
            .map(|i| {
                [
                    1.0 + (i % width) as f32 * 0.1,
                    2.0 + (i / width) as f32,
                    0.5,
                ]
            })
            .collect()
    }

    #[test]
    fn weights_integrate_to_the_sphere() {
        // Σ sin φ_j · (π / H) · 2π ≈ 4π (midpoint rule).
        let h = 64;
        let total: f64 = solid_angle_weights(h).iter().sum::<f64>() * std::f64::consts::PI
            / h as f64
            * 2.0
            * std::f64::consts::PI;
        assert!(
            (total / (4.0 * std::f64::consts::PI) - 1.0).abs() < 1e-3,
            "{total}"
        );
    }

    #[test]
    fn scaled_map_aligns_exactly() {
        let (w, h) = (8, 4);
        let truth = sky(w, h);
        let prediction: Vec<[f32; 3]> = truth
            .iter()
            .map(|p| [p[0] * 0.5, p[1] * 4.0, p[2]])
            .collect();
        let r = envmap_error(
            RgbImage::new(w, h, &prediction).unwrap(),
            RgbImage::new(w, h, &truth).unwrap(),
        )
        .unwrap();
        for (s, want) in r.scale.iter().zip([2.0, 0.25, 1.0]) {
            assert!((s - want).abs() < 1e-6, "{:?}", r.scale);
        }
        assert!(r.mse_aligned < 1e-10 && r.mse_unaligned > 1.0, "{r:?}");
        assert_eq!(r.peak, 2.0 + 3.0);
    }

    #[test]
    fn errors_near_the_poles_weigh_less() {
        let (w, h) = (4, 8);
        let truth = sky(w, h);
        let mut polar = truth.clone();
        let mut equatorial = truth.clone();
        // Same perturbation of the blue channel (which the green and red scales cannot absorb) in row 0 vs row 3.
        for x in 0..w {
            polar[x][2] += if x % 2 == 0 { 0.3 } else { -0.3 };
            equatorial[3 * w + x][2] += if x % 2 == 0 { 0.3 } else { -0.3 };
        }
        let t = RgbImage::new(w, h, &truth).unwrap();
        let at_pole = envmap_error(RgbImage::new(w, h, &polar).unwrap(), t).unwrap();
        let at_equator = envmap_error(RgbImage::new(w, h, &equatorial).unwrap(), t).unwrap();
        let ratio = at_pole.mse_unaligned / at_equator.mse_unaligned;
        let weights = solid_angle_weights(h);
        assert!((ratio - weights[0] / weights[3]).abs() < 1e-9, "{ratio}");
        assert!(at_pole.psnr_unaligned > at_equator.psnr_unaligned);
    }
}
