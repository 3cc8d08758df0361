//! Image sharpness as the variance of the Laplacian of the luminance (Pech-Pacheco et al. 2000): motion blur and
//! defocus remove the high frequencies the Laplacian responds to, so a blurred frame scores lower than its
//! neighbours in the same video.

use std::path::Path;

use crate::error::{Result, SceneError};

/// Variance of the 4-neighbour Laplacian of an 8-bit luminance image (row-major, `width` × `height`), over the
/// interior pixels; 0 for images under 3 × 3.
pub fn laplacian_variance(luma: &[u8], width: usize, height: usize) -> f64 {
    if width < 3 || height < 3 {
        return 0.0;
    }
    let at = |x: usize, y: usize| f64::from(luma[y * width + x]);
    let (mut sum, mut sum_sq) = (0.0, 0.0);
    for y in 1..height - 1 {
        for x in 1..width - 1 {
            let l = at(x - 1, y) + at(x + 1, y) + at(x, y - 1) + at(x, y + 1) - 4.0 * at(x, y);
            sum += l;
            sum_sq += l * l;
        }
    }
    let n = ((width - 2) * (height - 2)) as f64;
    let mean = sum / n;
    sum_sq / n - mean * mean
}

/// The sharpness of an image file (see [`laplacian_variance`]).
pub fn file_sharpness(path: &Path) -> Result<f64> {
    let luma = image::open(path)
        .map_err(|e| SceneError::new(path, format!("cannot read image: {e}")))?
        .to_luma8();
    let (w, h) = (luma.width() as usize, luma.height() as usize);
    Ok(laplacian_variance(luma.as_raw(), w, h))
}

/// Frames whose sharpness is below this fraction of the median of their neighbourhood are dropped as blurred.
pub const BLUR_RATIO: f64 = 0.6;
/// Frames on each side of a frame that make up its neighbourhood.
pub const NEIGHBOURHOOD: usize = 3;

/// Indices of the frames (in video order) that are blurred relative to their neighbourhood: sharpness below
/// [`BLUR_RATIO`] × the median over the [`NEIGHBOURHOOD`] frames on each side and itself. Relative, because the
/// absolute score depends on the scene's texture, which changes along a video.
pub fn blurred(sharpness: &[f64]) -> Vec<usize> {
    (0..sharpness.len())
        .filter(|&i| sharpness[i] < BLUR_RATIO * neighbourhood_median(sharpness, i))
        .collect()
}

/// The median sharpness over frame `i` and the [`NEIGHBOURHOOD`] frames on each side of it.
pub fn neighbourhood_median(sharpness: &[f64], i: usize) -> f64 {
    let lo = i.saturating_sub(NEIGHBOURHOOD);
    let hi = (i + NEIGHBOURHOOD + 1).min(sharpness.len());
    let mut window = sharpness[lo..hi].to_vec();
    window.sort_by(f64::total_cmp);
    window[window.len() / 2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_checkerboard_is_sharper_than_its_blur_and_flat_images_score_zero() {
        let (w, h): (usize, usize) = (16, 16);
        let checker: Vec<u8> = (0..w * h)
            .map(|i| {
                if ((i % w) / 2 + (i / w) / 2) % 2 == 0 {
                    0
                } else {
                    255
                }
            })
            .collect();
        // A 3-tap horizontal box blur of the same board.
        let blur: Vec<u8> = (0..w * h)
            .map(|i| {
                let (x, y) = (i % w, i / w);
                let s: u32 = [x.saturating_sub(1), x, (x + 1).min(w - 1)]
                    .iter()
                    .map(|&xx| u32::from(checker[y * w + xx]))
                    .sum();
                (s / 3) as u8
            })
            .collect();
        let sharp = laplacian_variance(&checker, w, h);
        assert!(sharp > 2.0 * laplacian_variance(&blur, w, h), "{sharp}");
        assert_eq!(laplacian_variance(&vec![128; w * h], w, h), 0.0);
    }

    #[test]
    fn only_the_frame_far_below_its_neighbours_is_blurred() {
        let scores = [100.0, 95.0, 105.0, 30.0, 98.0, 102.0, 99.0, 70.0];
        assert_eq!(blurred(&scores), vec![3]);
    }
}
