//! Equirectangular ("lat-long") images of an SG light: their pixel solid angles and the rendering of a lobe set.
//!
//! The direction ↔ pixel mapping is the project's one, [`scene::envmap`] (METHOD.md §3.2, z-up, Blender convention,
//! pixel (col, row) centred at ((col + 0.5)/W, (row + 0.5)/H)): [`pixel_direction`] gives the direction through a
//! pixel centre. The reference code draws its preview with `linspace` end points instead of pixel centres; this
//! half-pixel difference is deliberate so that the mapping is invertible and each pixel covers equal azimuth.

use rayon::prelude::*;
use scene::envmap::pixel_direction;

use super::SgError;
use super::lobe::{Sg, eval_sum};
use super::vec3::V3;

/// Exact solid angle of one pixel of row `row`: (2π/W)·(cos φ_top − cos φ_bottom).
#[inline]
pub fn pixel_solid_angle(row: usize, width: usize, height: usize) -> f64 {
    let step = std::f64::consts::PI / height as f64;
    2.0 * std::f64::consts::PI / width as f64
        * ((row as f64 * step).cos() - ((row + 1) as f64 * step).cos())
}

/// A linear-RGB lat-long image, row-major from the top row, 3 floats per pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct LatLongImage {
    /// Width W (pixels per row, the azimuth).
    pub width: usize,
    /// Height H (rows, the polar angle).
    pub height: usize,
    /// W·H·3 linear RGB values.
    pub rgb: Vec<f32>,
}

impl LatLongImage {
    /// Wraps pixel data, checking that it holds width·height RGB pixels and that both sizes are non-zero.
    pub fn new(width: usize, height: usize, rgb: Vec<f32>) -> Result<Self, SgError> {
        if width == 0 || height == 0 || rgb.len() != width * height * 3 {
            return Err(SgError::ImageSize {
                width,
                height,
                values: rgb.len(),
            });
        }
        Ok(Self { width, height, rgb })
    }

    /// Renders Σ_k G_k(ω) of a lobe set at every pixel centre (the env-map export and its preview).
    pub fn from_lobes(lobes: &[Sg<f32>], width: usize, height: usize) -> Result<Self, SgError> {
        let mut rgb = vec![0.0; width * height * 3];
        rgb.par_chunks_mut((width * 3).max(1))
            .enumerate()
            .for_each(|(row, line)| {
                for (col, px) in line.chunks_exact_mut(3).enumerate() {
                    let radiance =
                        eval_sum(lobes, V3::from(pixel_direction(col, row, width, height)));
                    px.copy_from_slice(&radiance.to_array());
                }
            });
        Self::new(width, height, rgb)
    }

    /// RGB of pixel (col, row).
    #[inline]
    pub fn pixel(&self, col: usize, row: usize) -> [f32; 3] {
        let i = (row * self.width + col) * 3;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_solid_angles_sum_to_the_sphere() {
        let total: f64 = (0..37).map(|r| 53.0 * pixel_solid_angle(r, 53, 37)).sum();
        assert!((total - 4.0 * std::f64::consts::PI).abs() < 1e-9);
    }

    #[test]
    fn rendered_lobe_peaks_at_its_axis_pixel() {
        let axis = pixel_direction(5, 3, 16, 8);
        let lobe = Sg::new(V3::from(axis), 50.0, V3::new(2.0, 1.0, 0.5));
        let img = LatLongImage::from_lobes(&[lobe], 16, 8).expect("valid size");
        let brightest = (0..16 * 8)
            .max_by(|&a, &b| img.rgb[a * 3].total_cmp(&img.rgb[b * 3]))
            .expect("pixels");
        assert_eq!(brightest, 3 * 16 + 5);
        assert!((img.pixel(5, 3)[1] - 1.0).abs() < 1e-5);
    }

    #[test]
    fn new_rejects_wrong_sizes() {
        let err = LatLongImage::new(4, 2, vec![0.0; 10]).expect_err("short buffer");
        assert!(err.to_string().contains("4×2"), "{err}");
        assert!(LatLongImage::new(0, 2, vec![]).is_err());
    }
}
