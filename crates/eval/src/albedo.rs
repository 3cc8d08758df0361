//! Albedo up to a per-channel scale, and roughness error.
//!
//! Inverse rendering recovers albedo only up to a per-channel scale (light intensity trades against it), so the
//! prediction is aligned to the ground truth before scoring, with one scale per channel fitted over **all** masked
//! pixels given (concatenate every test view's pixels and masks to fit one scale for the whole test set):
//! * least squares: s_c = Σ gt_c·pred_c / Σ pred_c², minimising Σ (s_c·pred_c − gt_c)²;
//! * median ratio: s_c = median(gt_c) / median(pred_c).
//!
//! Fit on **linear** albedo (ground truth rendered by Blender is linear); a scale fitted on sRGB-encoded values is a
//! different quantity. PSNR uses peak 1 on the values as given; the report records their [`ColourSpace`].

use serde::Serialize;

use crate::error::{EvalError, check_length};
use crate::image_metrics::{ColourSpace, mse, psnr, psnr_from_mse};

/// Albedo scores: unaligned and after each alignment, with the fitted scales.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct AlbedoReport {
    /// The encoding of the compared values.
    pub colour_space: ColourSpace,
    /// PSNR of the raw prediction over the mask, dB.
    pub psnr_unaligned: f64,
    /// PSNR after least-squares per-channel scaling, dB.
    pub psnr_least_squares: f64,
    /// PSNR after median-ratio per-channel scaling, dB.
    pub psnr_median_ratio: f64,
    /// The least-squares scales (R, G, B); apply these to the albedo before relighting evaluation.
    pub least_squares_scale: [f64; 3],
    /// The median-ratio scales (R, G, B).
    pub median_ratio_scale: [f64; 3],
}

/// Least-squares per-channel scale over the masked pixels (all when `None`).
pub fn least_squares_scale(
    prediction: &[[f32; 3]],
    truth: &[[f32; 3]],
    mask: Option<&[bool]>,
) -> Result<[f64; 3], EvalError> {
    let selected = masked_pairs(prediction, truth, mask)?;
    let mut scale = [0.0; 3];
    for (c, s) in scale.iter_mut().enumerate() {
        let (mut cross, mut energy) = (0.0, 0.0);
        for (p, t) in &selected {
            cross += f64::from(t[c]) * f64::from(p[c]);
            energy += f64::from(p[c]).powi(2);
        }
        if energy <= 0.0 {
            return Err(EvalError::Degenerate(
                "least-squares albedo scale: a predicted channel is all zero",
            ));
        }
        *s = cross / energy;
    }
    Ok(scale)
}

/// Median-ratio per-channel scale over the masked pixels (all when `None`); an even count takes the mean of the two
/// middle values, as numpy does.
pub fn median_ratio_scale(
    prediction: &[[f32; 3]],
    truth: &[[f32; 3]],
    mask: Option<&[bool]>,
) -> Result<[f64; 3], EvalError> {
    let selected = masked_pairs(prediction, truth, mask)?;
    let mut scale = [0.0; 3];
    for (c, s) in scale.iter_mut().enumerate() {
        let predicted = median(selected.iter().map(|(p, _)| f64::from(p[c])).collect());
        if predicted <= 0.0 {
            return Err(EvalError::Degenerate(
                "median-ratio albedo scale: a predicted channel's median is not positive",
            ));
        }
        *s = median(selected.iter().map(|(_, t)| f64::from(t[c])).collect()) / predicted;
    }
    Ok(scale)
}

/// The pixels multiplied channel-wise by `scale`.
pub fn apply_scale(pixels: &[[f32; 3]], scale: [f64; 3]) -> Vec<[f32; 3]> {
    pixels
        .iter()
        .map(|p| [0, 1, 2].map(|c| (f64::from(p[c]) * scale[c]) as f32))
        .collect()
}

/// Masked albedo PSNR unaligned, after least-squares and after median-ratio alignment.
pub fn albedo_metrics(
    prediction: &[[f32; 3]],
    truth: &[[f32; 3]],
    mask: Option<&[bool]>,
    colour_space: ColourSpace,
) -> Result<AlbedoReport, EvalError> {
    let least_squares = least_squares_scale(prediction, truth, mask)?;
    let median_ratio = median_ratio_scale(prediction, truth, mask)?;
    let aligned = |scale| psnr(&apply_scale(prediction, scale), truth, mask);
    Ok(AlbedoReport {
        colour_space,
        psnr_unaligned: psnr_from_mse(mse(prediction, truth, mask)?),
        psnr_least_squares: aligned(least_squares)?,
        psnr_median_ratio: aligned(median_ratio)?,
        least_squares_scale: least_squares,
        median_ratio_scale: median_ratio,
    })
}

/// Mean squared roughness error over the masked pixels (all when `None`).
pub fn roughness_mse(
    prediction: &[f32],
    truth: &[f32],
    mask: Option<&[bool]>,
) -> Result<f64, EvalError> {
    check_length("roughness values", prediction.len(), truth.len())?;
    if let Some(m) = mask {
        check_length("roughness mask", prediction.len(), m.len())?;
    }
    let (mut sum, mut count) = (0.0, 0usize);
    for (i, (&p, &t)) in prediction.iter().zip(truth).enumerate() {
        if mask.is_none_or(|m| m[i]) {
            sum += (f64::from(p) - f64::from(t)).powi(2);
            count += 1;
        }
    }
    if count == 0 {
        return Err(EvalError::Empty("roughness MSE"));
    }
    Ok(sum / count as f64)
}

/// A predicted pixel and its ground truth.
type PixelPair<'a> = (&'a [f32; 3], &'a [f32; 3]);

fn masked_pairs<'a>(
    prediction: &'a [[f32; 3]],
    truth: &'a [[f32; 3]],
    mask: Option<&[bool]>,
) -> Result<Vec<PixelPair<'a>>, EvalError> {
    check_length("albedo pixels", prediction.len(), truth.len())?;
    if let Some(m) = mask {
        check_length("albedo mask", prediction.len(), m.len())?;
    }
    let pairs: Vec<_> = prediction
        .iter()
        .zip(truth)
        .enumerate()
        .filter(|&(i, _)| mask.is_none_or(|m| m[i]))
        .map(|(_, pt)| pt)
        .collect();
    if pairs.is_empty() {
        return Err(EvalError::Empty("albedo mask"));
    }
    Ok(pairs)
}

fn median(mut values: Vec<f64>) -> f64 {
    let n = values.len();
    let (_, upper, _) = values.select_nth_unstable_by(n / 2, f64::total_cmp);
    let upper = *upper;
    if n % 2 == 1 {
        return upper;
    }
    let lower = values[..n / 2]
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    (lower + upper) / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn albedo(n: usize, seed: u64) -> Vec<[f32; 3]> {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
        (0..n)
            .map(|_| {
                [
                    rng.random_range(0.05..0.9),
                    rng.random_range(0.05..0.9),
                    rng.random_range(0.05..0.9),
                ]
            })
            .collect()
    }

    #[test]
    fn alignment_recovers_a_known_per_channel_scale() {
        let truth = albedo(500, 1);
        let true_scale = [0.5, 2.0, 1.25];
        // prediction = truth / scale, so aligning multiplies it back.
        let prediction: Vec<[f32; 3]> = truth
            .iter()
            .map(|p| [0, 1, 2].map(|c| p[c] / true_scale[c] as f32))
            .collect();
        let mask: Vec<bool> = (0..500).map(|i| i % 4 != 0).collect();
        let ls = least_squares_scale(&prediction, &truth, Some(&mask)).unwrap();
        let med = median_ratio_scale(&prediction, &truth, Some(&mask)).unwrap();
        for c in 0..3 {
            assert!((ls[c] - true_scale[c]).abs() < 1e-6, "least squares {ls:?}");
            assert!(
                (med[c] - true_scale[c]).abs() < 1e-6,
                "median ratio {med:?}"
            );
        }
        let report = albedo_metrics(&prediction, &truth, Some(&mask), ColourSpace::Linear).unwrap();
        assert!(
            report.psnr_least_squares > 100.0 && report.psnr_median_ratio > 100.0,
            "{report:?}"
        );
        assert!(report.psnr_unaligned < 20.0, "{report:?}");
    }

    #[test]
    fn least_squares_minimises_the_residual() {
        let (truth, prediction) = (albedo(200, 2), albedo(200, 3));
        let s = least_squares_scale(&prediction, &truth, None).unwrap();
        let err = |scale| mse(&apply_scale(&prediction, scale), &truth, None).unwrap();
        let best = err(s);
        for c in 0..3 {
            for d in [-1e-3, 1e-3] {
                let mut nudged = s;
                nudged[c] += d;
                assert!(
                    err(nudged) > best,
                    "moving channel {c} by {d} lowered the error"
                );
            }
        }
    }

    #[test]
    fn median_follows_numpy_for_even_and_odd_counts() {
        assert_eq!(median(vec![3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(vec![4.0, 1.0, 3.0, 2.0]), 2.5);
    }

    #[test]
    fn roughness_error_and_degenerate_inputs() {
        let truth = [0.2f32, 0.4, 0.6, 0.8];
        let prediction = [0.3f32, 0.4, 0.6, 0.0];
        let mse = roughness_mse(&prediction, &truth, Some(&[true, true, true, false])).unwrap();
        assert!((mse - 0.01 / 3.0).abs() < 1e-8, "{mse}");
        assert!(roughness_mse(&prediction, &truth, Some(&[false; 4])).is_err());
        let black = vec![[0.0f32, 0.5, 0.5]; 4];
        assert!(matches!(
            least_squares_scale(&black, &black, None),
            Err(EvalError::Degenerate(_))
        ));
        assert!(matches!(
            median_ratio_scale(&black, &black, None),
            Err(EvalError::Degenerate(_))
        ));
        assert_eq!(
            least_squares_scale(&black, &black, Some(&[false; 4])).unwrap_err(),
            EvalError::Empty("albedo mask")
        );
    }
}
