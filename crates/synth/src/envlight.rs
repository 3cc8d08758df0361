//! Importance sampling of a lat-long environment map with a 2D CDF (marginal over rows, conditional per row).
//!
//! Pixel (col, row) is chosen with probability ∝ luminance·sin φ (plus a small floor so that every direction
//! stays reachable), then a point uniform in (u, v) inside it; the solid-angle pdf is p_pixel·W·H / (2π² sin φ).

use std::f32::consts::PI;

use glam::{Vec2, Vec3};
use scene::envmap::{EnvMap, direction_to_uv, uv_to_direction};

/// Fraction of the mean pixel weight added to every pixel, so dark regions keep a non-zero pdf.
const WEIGHT_FLOOR: f32 = 1e-3;

/// An environment light: the map plus its sampling tables.
#[derive(Clone, Debug)]
pub struct EnvLight {
    /// The map (world frame).
    pub map: EnvMap,
    /// Row CDF, `height + 1` entries from 0 to 1.
    marginal: Vec<f32>,
    /// Per-row column CDFs, `height × (width + 1)`.
    conditional: Vec<f32>,
    /// Probability of each pixel.
    pixel_probability: Vec<f32>,
}

/// A sampled light direction.
#[derive(Clone, Copy, Debug)]
pub struct LightSample {
    /// Unit world direction towards the environment.
    pub direction: Vec3,
    /// Radiance arriving from it.
    pub radiance: Vec3,
    /// Solid-angle pdf.
    pub pdf: f32,
}

#[inline]
fn luminance(c: [f32; 3]) -> f32 {
    0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
}

/// Index i with cdf[i] ≤ u < cdf[i+1].
#[inline]
fn find_interval(cdf: &[f32], u: f32) -> usize {
    let i = cdf.partition_point(|&c| c <= u);
    i.saturating_sub(1).min(cdf.len() - 2)
}

impl EnvLight {
    /// Builds the sampling tables for `map`.
    pub fn new(map: EnvMap) -> EnvLight {
        let (w, h) = (map.width as usize, map.height as usize);
        let mut weights: Vec<f64> = Vec::with_capacity(w * h);
        for row in 0..h {
            let sin_phi = (PI * (row as f32 + 0.5) / h as f32).sin();
            for col in 0..w {
                weights.push(f64::from(
                    luminance(map.pixels[row * w + col]).max(0.0) * sin_phi,
                ));
            }
        }
        let mean = weights.iter().sum::<f64>() / weights.len() as f64;
        let floor = if mean > 0.0 {
            mean * f64::from(WEIGHT_FLOOR)
        } else {
            1.0
        };
        for (i, weight) in weights.iter_mut().enumerate() {
            let sin_phi = f64::from((PI * ((i / w) as f32 + 0.5) / h as f32).sin());
            *weight += floor * sin_phi;
        }
        let total: f64 = weights.iter().sum();
        let pixel_probability: Vec<f32> = weights.iter().map(|x| (x / total) as f32).collect();
        let mut marginal = vec![0.0f32; h + 1];
        let mut conditional = vec![0.0f32; h * (w + 1)];
        let mut acc = 0.0f64;
        for row in 0..h {
            let row_weights = &weights[row * w..(row + 1) * w];
            let row_total: f64 = row_weights.iter().sum();
            let mut racc = 0.0f64;
            for col in 0..w {
                racc += row_weights[col];
                conditional[row * (w + 1) + col + 1] = (racc / row_total) as f32;
            }
            conditional[row * (w + 1) + w] = 1.0;
            acc += row_total;
            marginal[row + 1] = (acc / total) as f32;
        }
        marginal[h] = 1.0;
        EnvLight {
            map,
            marginal,
            conditional,
            pixel_probability,
        }
    }

    /// Radiance arriving from world direction `d`.
    #[inline]
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        Vec3::from_array(self.map.radiance(d))
    }

    /// Samples a direction from two uniform numbers.
    #[inline]
    pub fn sample(&self, u1: f32, u2: f32) -> LightSample {
        let (w, h) = (self.map.width as usize, self.map.height as usize);
        let row = find_interval(&self.marginal, u1);
        let row_cdf = &self.conditional[row * (w + 1)..(row + 1) * (w + 1)];
        let col = find_interval(row_cdf, u2);
        // Reuse the remainder of each uniform number for the position inside the pixel.
        let fy = remap(u1, self.marginal[row], self.marginal[row + 1]);
        let fx = remap(u2, row_cdf[col], row_cdf[col + 1]);
        let uv = Vec2::new((col as f32 + fx) / w as f32, (row as f32 + fy) / h as f32);
        let direction = uv_to_direction(uv);
        LightSample {
            direction,
            radiance: self.radiance(direction),
            pdf: self.pdf_at(uv),
        }
    }

    /// Solid-angle pdf with which [`EnvLight::sample`] returns direction `d`.
    #[inline]
    pub fn pdf(&self, d: Vec3) -> f32 {
        self.pdf_at(direction_to_uv(d))
    }

    #[inline]
    fn pdf_at(&self, uv: Vec2) -> f32 {
        let (w, h) = (self.map.width as usize, self.map.height as usize);
        let col = ((uv.x * w as f32) as usize).min(w - 1);
        let row = ((uv.y * h as f32) as usize).min(h - 1);
        let sin_phi = (PI * uv.y).sin();
        if sin_phi <= 0.0 {
            return 0.0;
        }
        self.pixel_probability[row * w + col] * (w * h) as f32 / (2.0 * PI * PI * sin_phi)
    }
}

#[inline]
fn remap(u: f32, lo: f32, hi: f32) -> f32 {
    if hi > lo {
        ((u - lo) / (hi - lo)).clamp(0.0, 0.999_999)
    } else {
        0.5
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn sunny() -> EnvMap {
        let sun = Vec3::new(0.3, 0.4, 0.8).normalize();
        EnvMap::from_fn(64, 32, |d| {
            let s = 50.0 * (20.0 * (d.dot(sun) - 1.0)).exp();
            [0.2 + s, 0.3 + s, 0.5 + 0.1 * d.z + s]
        })
    }

    #[test]
    fn sampled_pdf_integrates_to_one_and_estimates_the_mean() {
        let light = EnvLight::new(sunny());
        let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
        let n = 100_000;
        let mut estimate = 0.0f64;
        let mut mismatches = 0;
        for _ in 0..n {
            let s = light.sample(rng.random(), rng.random());
            // Round-off can move a sample on a pixel border into the neighbour: allow a few of those.
            if (s.pdf - light.pdf(s.direction)).abs() > 1e-3 * s.pdf {
                mismatches += 1;
            }
            estimate += f64::from(s.radiance.x / s.pdf);
        }
        assert!(
            mismatches < n / 500,
            "{mismatches} samples whose pdf disagrees with pdf(direction)"
        );
        estimate /= n as f64 * 4.0 * std::f64::consts::PI;
        let mean = f64::from(light.map.mean_radiance()[0]);
        assert!(
            (estimate - mean).abs() < 0.02 * mean,
            "{estimate} vs {mean}"
        );
        // ∫ pdf dω = 1, by midpoint quadrature over the sphere.
        let m = 400;
        let mut total = 0.0f64;
        for i in 0..m {
            let z = -1.0 + 2.0 * (i as f32 + 0.5) / m as f32;
            for j in 0..2 * m {
                let phi = 2.0 * PI * (j as f32 + 0.5) / (2 * m) as f32;
                let r = (1.0 - z * z).sqrt();
                total += f64::from(light.pdf(Vec3::new(r * phi.cos(), r * phi.sin(), z)));
            }
        }
        total *= 4.0 * std::f64::consts::PI / (2 * m * m) as f64;
        assert!((total - 1.0).abs() < 0.01, "∫pdf = {total}");
    }
}
