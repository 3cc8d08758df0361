//! PSNR (full and masked), mask IoU, and the per-view metric bundle with SSIM.
//!
//! Images are row-major `[f32; 3]` pixels. Metrics compare the values as given, with a peak of 1 (PSNR on [0, 1]
//! data): hand them sRGB-encoded values to score display images, linear values to score radiance. The
//! [`ColourSpace`] passed along is recorded in the result so that reports state which one was used.

use serde::Serialize;

use crate::error::{EvalError, check_length};
use crate::ssim::ssim;

/// The colour encoding of the values a metric was computed on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ColourSpace {
    /// Linear radiance or reflectance.
    Linear,
    /// sRGB-encoded (display) values.
    Srgb,
}

/// A borrowed RGB image, row-major: pixel (x, y) is `pixels[y * width + x]`.
#[derive(Clone, Copy, Debug)]
pub struct RgbImage<'a> {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `width × height` pixels.
    pub pixels: &'a [[f32; 3]],
}

impl<'a> RgbImage<'a> {
    /// Wraps pixels, checking that there are `width × height` of them.
    pub fn new(width: usize, height: usize, pixels: &'a [[f32; 3]]) -> Result<Self, EvalError> {
        check_length("image pixels", width * height, pixels.len())?;
        Ok(Self {
            width,
            height,
            pixels,
        })
    }
}

/// Fails unless the two images have the same size.
pub(crate) fn check_same_size(a: RgbImage<'_>, b: RgbImage<'_>) -> Result<(), EvalError> {
    check_length("image width", a.width, b.width)?;
    check_length("image height", a.height, b.height)?;
    check_length("image pixels", a.width * a.height, a.pixels.len())?;
    check_length("image pixels", b.width * b.height, b.pixels.len())
}

/// Mean squared error over all channels of the pixels selected by `mask` (all pixels when `None`).
pub fn mse(
    prediction: &[[f32; 3]],
    truth: &[[f32; 3]],
    mask: Option<&[bool]>,
) -> Result<f64, EvalError> {
    check_length("pixels", prediction.len(), truth.len())?;
    if let Some(m) = mask {
        check_length("mask", prediction.len(), m.len())?;
    }
    let mut sum = 0.0;
    let mut count = 0usize;
    for (i, (p, t)) in prediction.iter().zip(truth).enumerate() {
        if mask.is_none_or(|m| m[i]) {
            sum += (0..3)
                .map(|c| (f64::from(p[c]) - f64::from(t[c])).powi(2))
                .sum::<f64>();
            count += 1;
        }
    }
    if count == 0 {
        return Err(EvalError::Empty("mean squared error"));
    }
    Ok(sum / (3 * count) as f64)
}

/// PSNR in dB for data with peak 1: −10·log10(MSE); +∞ for identical data (serde_json writes it as `null`).
pub fn psnr_from_mse(mse: f64) -> f64 {
    -10.0 * mse.log10()
}

/// PSNR over the pixels selected by `mask` (all when `None`), peak 1.
pub fn psnr(
    prediction: &[[f32; 3]],
    truth: &[[f32; 3]],
    mask: Option<&[bool]>,
) -> Result<f64, EvalError> {
    mse(prediction, truth, mask).map(psnr_from_mse)
}

/// Intersection over union of two masks; 1 when both are empty (they agree perfectly).
pub fn mask_iou(prediction: &[bool], truth: &[bool]) -> Result<f64, EvalError> {
    check_length("mask", truth.len(), prediction.len())?;
    let (mut intersection, mut union) = (0usize, 0usize);
    for (&p, &t) in prediction.iter().zip(truth) {
        intersection += usize::from(p && t);
        union += usize::from(p || t);
    }
    Ok(if union == 0 {
        1.0
    } else {
        intersection as f64 / union as f64
    })
}

/// The metrics of one rendered view against its ground truth.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ImageMetrics {
    /// The encoding of the compared values.
    pub colour_space: ColourSpace,
    /// PSNR over the whole image, dB.
    pub psnr: f64,
    /// PSNR over the mask, dB, when a mask was given.
    pub masked_psnr: Option<f64>,
    /// SSIM over the whole image.
    pub ssim: f64,
    /// SSIM averaged over windows centred in the mask, when a mask was given.
    pub masked_ssim: Option<f64>,
}

/// PSNR and SSIM of a view, full and (with a mask) masked.
pub fn image_metrics(
    prediction: RgbImage<'_>,
    truth: RgbImage<'_>,
    mask: Option<&[bool]>,
    colour_space: ColourSpace,
) -> Result<ImageMetrics, EvalError> {
    check_same_size(prediction, truth)?;
    Ok(ImageMetrics {
        colour_space,
        psnr: psnr(prediction.pixels, truth.pixels, None)?,
        masked_psnr: mask
            .map(|m| psnr(prediction.pixels, truth.pixels, Some(m)))
            .transpose()?,
        ssim: ssim(prediction, truth, None)?,
        masked_ssim: mask.map(|m| ssim(prediction, truth, Some(m))).transpose()?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn psnr_of_a_known_mse() {
        let truth = vec![[0.5f32; 3]; 100];
        // Every value off by 0.1: MSE = 0.01, PSNR = 20 dB.
        let off: Vec<[f32; 3]> = truth.iter().map(|p| p.map(|v| v + 0.1)).collect();
        let db = psnr(&off, &truth, None).unwrap();
        assert!((db - 20.0).abs() < 1e-4, "{db}");
        // Only the masked half is wrong by 0.1; the other half is exact: full MSE 0.005, masked 0.01.
        let mask: Vec<bool> = (0..100).map(|i| i < 50).collect();
        let half: Vec<[f32; 3]> = (0..100)
            .map(|i| if i < 50 { off[i] } else { truth[i] })
            .collect();
        assert!((psnr(&half, &truth, Some(&mask)).unwrap() - 20.0).abs() < 1e-4);
        assert!((psnr(&half, &truth, None).unwrap() - (-10.0 * 0.005f64.log10())).abs() < 1e-4);
        assert_eq!(psnr(&truth, &truth, None).unwrap(), f64::INFINITY);
        assert_eq!(
            psnr(&truth, &truth, Some(&[false; 100])).unwrap_err(),
            EvalError::Empty("mean squared error")
        );
        assert!(matches!(
            psnr(&truth[1..], &truth, None),
            Err(EvalError::Length { .. })
        ));
    }

    #[test]
    fn iou_counts_overlap() {
        let a = [true, true, false, false, true];
        let b = [true, false, true, false, true];
        assert_eq!(mask_iou(&a, &b).unwrap(), 0.5);
        assert_eq!(mask_iou(&[false; 3], &[false; 3]).unwrap(), 1.0);
        assert!(mask_iou(&a, &b[..4]).is_err());
    }

    #[test]
    fn bundle_reports_masked_values_and_colour_space() {
        let (w, h) = (16, 12);
        let truth: Vec<[f32; 3]> = (0..w * h)
            .map(|i| [(i % 7) as f32 / 7.0, 0.3, (i % 5) as f32 / 5.0])
            .collect();
        let mut prediction = truth.clone();
        prediction[0] = [1.0, 1.0, 1.0];
        let mask: Vec<bool> = (0..w * h).map(|i| i >= w).collect();
        let m = image_metrics(
            RgbImage::new(w, h, &prediction).unwrap(),
            RgbImage::new(w, h, &truth).unwrap(),
            Some(&mask),
            ColourSpace::Srgb,
        )
        .unwrap();
        assert_eq!(m.colour_space, ColourSpace::Srgb);
        assert_eq!(
            m.masked_psnr,
            Some(f64::INFINITY),
            "the only wrong pixel is outside the mask"
        );
        assert!(m.psnr.is_finite() && m.psnr > 20.0);
        assert!(m.ssim < 1.0);
        assert!(RgbImage::new(w, h + 1, &truth).is_err());
    }
}
