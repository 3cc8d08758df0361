//! Structural similarity (Wang et al. 2004) with the conventions of `skimage.metrics.structural_similarity(...,
//! gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=1)`: an 11 × 11 Gaussian window
//! (σ = 1.5, truncated at 3.5σ), K1 = 0.01, K2 = 0.03, on [0, 1] data, averaged over the positions whose window lies
//! inside the image (skimage's crop of the reflect-padded borders) and then over the three channels. This equals
//! the "valid"-convolution SSIM that NeRF-family evaluation code uses.

use rayon::prelude::*;

use crate::error::{EvalError, check_length};
use crate::image_metrics::{RgbImage, check_same_size};

/// Half-width of the window: int(3.5 σ + 0.5) for σ = 1.5.
const RADIUS: usize = 5;
/// Window side.
const WINDOW: usize = 2 * RADIUS + 1;
/// Gaussian standard deviation of the window, pixels.
const SIGMA: f64 = 1.5;
/// Luminance stabiliser constant.
const K1: f64 = 0.01;
/// Contrast stabiliser constant.
const K2: f64 = 0.03;
/// Value range of the data.
const DATA_RANGE: f64 = 1.0;
/// Windowed moments per position: E[x], E[y], E[x²], E[y²], E[xy].
const MOMENTS: usize = 5;

/// Mean SSIM over the channels; with a mask, over the windows whose centre pixel is in the mask.
pub fn ssim(
    prediction: RgbImage<'_>,
    truth: RgbImage<'_>,
    mask: Option<&[bool]>,
) -> Result<f64, EvalError> {
    check_same_size(prediction, truth)?;
    let (w, h) = (prediction.width, prediction.height);
    if w < WINDOW || h < WINDOW {
        return Err(EvalError::TooSmall {
            what: "SSIM",
            min: WINDOW,
            width: w,
            height: h,
        });
    }
    if let Some(m) = mask {
        check_length("SSIM mask", w * h, m.len())?;
    }
    let (ow, oh) = (w - 2 * RADIUS, h - 2 * RADIUS);
    let centred_in_mask =
        |i: usize| mask.is_none_or(|m| m[(i / ow + RADIUS) * w + i % ow + RADIUS]);
    let count = (0..ow * oh).filter(|&i| centred_in_mask(i)).count();
    if count == 0 {
        return Err(EvalError::Empty("SSIM mask"));
    }
    let kernel = gaussian_window();
    let mut horizontal = vec![[0.0f64; MOMENTS]; h * ow];
    let mut map = vec![0.0f64; ow * oh];
    let mut total = 0.0;
    for channel in 0..3 {
        windowed_rows(prediction, truth, channel, &kernel, &mut horizontal);
        ssim_map(&horizontal, ow, &kernel, &mut map);
        total += map
            .iter()
            .enumerate()
            .filter(|&(i, _)| centred_in_mask(i))
            .map(|(_, v)| v)
            .sum::<f64>();
    }
    Ok(total / (3 * count) as f64)
}

/// The normalised 1-D Gaussian window.
fn gaussian_window() -> [f64; WINDOW] {
    let mut k = [0.0; WINDOW];
    for (i, v) in k.iter_mut().enumerate() {
        let d = i as f64 - RADIUS as f64;
        *v = (-0.5 * d * d / (SIGMA * SIGMA)).exp();
    }
    let sum: f64 = k.iter().sum();
    k.map(|v| v / sum)
}

/// Horizontal pass: the five moments of `channel` over each row's valid windows.
fn windowed_rows(
    prediction: RgbImage<'_>,
    truth: RgbImage<'_>,
    channel: usize,
    kernel: &[f64; WINDOW],
    out: &mut [[f64; MOMENTS]],
) {
    let w = prediction.width;
    let ow = w - 2 * RADIUS;
    out.par_chunks_mut(ow).enumerate().for_each(|(y, row)| {
        let (p, t) = (
            &prediction.pixels[y * w..(y + 1) * w],
            &truth.pixels[y * w..(y + 1) * w],
        );
        for (x, moments) in row.iter_mut().enumerate() {
            let mut acc = [0.0; MOMENTS];
            for (k, &g) in kernel.iter().enumerate() {
                let (a, b) = (f64::from(p[x + k][channel]), f64::from(t[x + k][channel]));
                acc[0] += g * a;
                acc[1] += g * b;
                acc[2] += g * a * a;
                acc[3] += g * b * b;
                acc[4] += g * a * b;
            }
            *moments = acc;
        }
    });
}

/// Vertical pass and the SSIM formula at each valid position.
fn ssim_map(horizontal: &[[f64; MOMENTS]], ow: usize, kernel: &[f64; WINDOW], map: &mut [f64]) {
    let c1 = (K1 * DATA_RANGE).powi(2);
    let c2 = (K2 * DATA_RANGE).powi(2);
    map.par_chunks_mut(ow).enumerate().for_each(|(y, row)| {
        for (x, value) in row.iter_mut().enumerate() {
            let mut m = [0.0; MOMENTS];
            for (k, &g) in kernel.iter().enumerate() {
                let h = &horizontal[(y + k) * ow + x];
                for (acc, v) in m.iter_mut().zip(h) {
                    *acc += g * v;
                }
            }
            let [mx, my, exx, eyy, exy] = m;
            let (vx, vy, cov) = (exx - mx * mx, eyy - my * my, exy - mx * my);
            *value = ((2.0 * mx * my + c1) * (2.0 * cov + c2))
                / ((mx * mx + my * my + c1) * (vx + vy + c2));
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn noise(w: usize, h: usize, seed: u64) -> Vec<[f32; 3]> {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
        (0..w * h)
            .map(|_| [rng.random(), rng.random(), rng.random()])
            .collect()
    }

    #[test]
    fn identical_images_score_one() {
        let img = noise(20, 15, 1);
        let view = RgbImage::new(20, 15, &img).unwrap();
        assert!((ssim(view, view, None).unwrap() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn constant_images_have_the_closed_form() {
        let (a, b) = (0.5f32, 0.25f32);
        let (pa, pb) = (vec![[a; 3]; 16 * 16], vec![[b; 3]; 16 * 16]);
        let s = ssim(
            RgbImage::new(16, 16, &pa).unwrap(),
            RgbImage::new(16, 16, &pb).unwrap(),
            None,
        )
        .unwrap();
        let c1 = (K1 * DATA_RANGE).powi(2);
        let (a, b) = (f64::from(a), f64::from(b));
        let expected = (2.0 * a * b + c1) / (a * a + b * b + c1);
        assert!((s - expected).abs() < 1e-9, "{s} vs {expected}");
        assert!((expected - 0.800_063_979_526_551).abs() < 1e-12);
    }

    #[test]
    fn matches_a_direct_two_dimensional_window() {
        let (w, h) = (17, 13);
        let (p, t) = (noise(w, h, 2), noise(w, h, 3));
        let g = gaussian_window();
        let c1 = (K1 * DATA_RANGE).powi(2);
        let c2 = (K2 * DATA_RANGE).powi(2);
        let mask: Vec<bool> = (0..w * h).map(|i| (i % w + i / w) % 3 == 0).collect();
        let (mut sum, mut count) = (0.0, 0);
        for c in 0..3 {
            for cy in RADIUS..h - RADIUS {
                for cx in RADIUS..w - RADIUS {
                    if !mask[cy * w + cx] {
                        continue;
                    }
                    let mut m = [0.0; MOMENTS];
                    for dy in 0..WINDOW {
                        for dx in 0..WINDOW {
                            let i = (cy + dy - RADIUS) * w + cx + dx - RADIUS;
                            let (a, b) = (f64::from(p[i][c]), f64::from(t[i][c]));
                            let weight = g[dy] * g[dx];
                            for (acc, v) in m.iter_mut().zip([a, b, a * a, b * b, a * b]) {
                                *acc += weight * v;
                            }
                        }
                    }
                    let [mx, my, exx, eyy, exy] = m;
                    sum += ((2.0 * mx * my + c1) * (2.0 * (exy - mx * my) + c2))
                        / ((mx * mx + my * my + c1) * (exx - mx * mx + eyy - my * my + c2));
                    count += 1;
                }
            }
        }
        let (pv, tv) = (
            RgbImage::new(w, h, &p).unwrap(),
            RgbImage::new(w, h, &t).unwrap(),
        );
        let s = ssim(pv, tv, Some(&mask)).unwrap();
        assert!(
            (s - sum / count as f64).abs() < 1e-12,
            "{s} vs {}",
            sum / count as f64
        );
        assert!(s < 0.2, "independent noise should be dissimilar: {s}");
    }

    #[test]
    fn small_images_and_empty_masks_are_rejected() {
        let img = noise(10, 30, 4);
        let v = RgbImage::new(10, 30, &img).unwrap();
        assert_eq!(
            ssim(v, v, None).unwrap_err(),
            EvalError::TooSmall {
                what: "SSIM",
                min: 11,
                width: 10,
                height: 30
            }
        );
        let img = noise(12, 12, 5);
        let v = RgbImage::new(12, 12, &img).unwrap();
        assert_eq!(
            ssim(v, v, Some(&[false; 144])).unwrap_err(),
            EvalError::Empty("SSIM mask")
        );
    }
}
