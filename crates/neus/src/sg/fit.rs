//! Least-squares fit of an SG lobe set to a lat-long HDR image, for relighting under a user's environment map.
//!
//! The axes are fixed on a Fibonacci sphere and all lobes share one sharpness, so the fit is linear in the RGB
//! amplitudes: minimise ∫_{S²} |Σ_k μ_k G_k(ω) − L(ω)|² dω subject to μ ≥ 0, per channel. The Gram matrix
//! ⟨G_j, G_k⟩ is exact ([`inner_product`]); the projections ∫ G_j L dω use the exact pixel solid angles. The
//! non-negative least squares is solved by projected Gauss–Seidel (coordinate descent), which is monotone and
//! converges for a positive-definite Gram matrix.

use rayon::prelude::*;
use scene::envmap::pixel_direction;

use super::SgError;
use super::integral::inner_product;
use super::latlong::{LatLongImage, pixel_solid_angle};
use super::light::fibonacci_sphere;
use super::lobe::Sg;
use super::vec3::V3;

/// Upper bound on Gauss–Seidel sweeps; the tolerance usually stops the solver after a few hundred.
const MAX_SWEEPS: usize = 5000;
/// Stop when no amplitude moved by more than this fraction of the largest amplitude in a sweep.
const RELATIVE_TOLERANCE: f64 = 1e-7;
/// exp(λ(c − 1)) below this is skipped in the projections (it cannot change an f32 result).
const NEGLIGIBLE_FALLOFF: f64 = 1e-12;

/// Settings of [`fit_lobes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FitOptions {
    /// Number of lobes N (≥ 2), with axes on an N-point Fibonacci sphere.
    pub num_lobes: usize,
    /// Shared sharpness λ of all lobes.
    pub sharpness: f64,
}

impl FitOptions {
    /// N lobes with the sharpness [`default_sharpness`]`(N)`.
    pub fn with_lobes(num_lobes: usize) -> Self {
        Self {
            num_lobes,
            sharpness: default_sharpness(num_lobes),
        }
    }
}

impl Default for FitOptions {
    /// 128 lobes, as many as the learned light (METHOD.md §3.2).
    fn default() -> Self {
        Self::with_lobes(super::light::NUM_LIGHT_LOBES)
    }
}

/// λ = N/(2π): N lobes cover 4π sr, about 4π/N each, i.e. a spacing ≈ √(4π/N); a lobe with
/// exp(−λ·spacing²/2) = 1/e at its neighbours overlaps them enough for smooth maps but no more.
pub fn default_sharpness(num_lobes: usize) -> f64 {
    num_lobes as f64 / (2.0 * std::f64::consts::PI)
}

/// Fits non-negative RGB amplitudes of `opts.num_lobes` fixed lobes to `image` (linear RGB lat-long, mapping of
/// [`latlong`](super::latlong)). Fails on a non-finite pixel or an impossible setup.
pub fn fit_lobes(image: &LatLongImage, opts: &FitOptions) -> Result<Vec<Sg<f32>>, SgError> {
    if opts.num_lobes < 2 || !(opts.sharpness.is_finite() && opts.sharpness > 0.0) {
        return Err(SgError::FitSetup {
            lobes: opts.num_lobes,
            sharpness: opts.sharpness,
        });
    }
    if let Some(i) = image.rgb.iter().position(|v| !v.is_finite()) {
        let pixel = i / 3;
        return Err(SgError::NonFinitePixel {
            col: pixel % image.width,
            row: pixel / image.width,
        });
    }
    let lambda = opts.sharpness;
    let lobes: Vec<Sg<f64>> = fibonacci_sphere(opts.num_lobes)
        .into_iter()
        .map(|axis| Sg::new(axis, lambda, V3::splat(1.0)))
        .collect();
    let n = lobes.len();
    let gram: Vec<f64> = (0..n * n)
        .map(|i| inner_product(&lobes[i / n], &lobes[i % n]).x)
        .collect();
    let projections = project(image, &lobes);
    let amplitudes: Vec<[f64; 3]> = {
        let per_channel: Vec<Vec<f64>> = (0..3)
            .into_par_iter()
            .map(|c| {
                let b: Vec<f64> = projections.iter().map(|p| p[c]).collect();
                nonnegative_least_squares(&gram, &b)
            })
            .collect();
        (0..n)
            .map(|k| [per_channel[0][k], per_channel[1][k], per_channel[2][k]])
            .collect()
    };
    Ok(lobes
        .iter()
        .zip(amplitudes)
        .map(|(l, mu)| {
            let axis = V3::new(l.axis.x as f32, l.axis.y as f32, l.axis.z as f32);
            Sg::new(
                axis,
                lambda as f32,
                V3::new(mu[0] as f32, mu[1] as f32, mu[2] as f32),
            )
        })
        .collect())
}

/// b_k = ∫ G_k(ω) L(ω) dω by the pixel quadrature, per channel.
fn project(image: &LatLongImage, lobes: &[Sg<f64>]) -> Vec<[f64; 3]> {
    let (w, h) = (image.width, image.height);
    let directions: Vec<V3<f64>> = (0..w * h)
        .map(|i| {
            let d = pixel_direction(i % w, i / w, w, h);
            V3::new(d.x as f64, d.y as f64, d.z as f64)
        })
        .collect();
    let solid_angles: Vec<f64> = (0..h).map(|row| pixel_solid_angle(row, w, h)).collect();
    // Beyond this cosine the falloff is negligible: exp(λ(c − 1)) < NEGLIGIBLE_FALLOFF ⇔ c < 1 + ln(ε)/λ.
    let min_cos = |l: &Sg<f64>| 1.0 + NEGLIGIBLE_FALLOFF.ln() / l.sharpness;
    lobes
        .par_iter()
        .map(|lobe| {
            let cutoff = min_cos(lobe);
            let mut acc = [0.0; 3];
            for (i, d) in directions.iter().enumerate() {
                let c = d.dot(lobe.axis);
                if c < cutoff {
                    continue;
                }
                let weight = (lobe.sharpness * (c - 1.0)).exp() * solid_angles[i / w];
                for (a, v) in acc.iter_mut().zip(&image.rgb[i * 3..i * 3 + 3]) {
                    *a += weight * f64::from(*v);
                }
            }
            acc
        })
        .collect()
}

/// argmin_{x ≥ 0} ½xᵀAx − bᵀx for a symmetric positive-definite row-major A, by projected Gauss–Seidel.
fn nonnegative_least_squares(gram: &[f64], b: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut x = vec![0.0; n];
    // gradient g = Ax − b, kept up to date as coordinates move
    let mut g: Vec<f64> = b.iter().map(|v| -v).collect();
    for _ in 0..MAX_SWEEPS {
        let mut largest_step: f64 = 0.0;
        for j in 0..n {
            let row = &gram[j * n..(j + 1) * n];
            let new = (x[j] - g[j] / row[j]).max(0.0);
            let step = new - x[j];
            if step != 0.0 {
                x[j] = new;
                for (gi, a) in g.iter_mut().zip(row) {
                    *gi += step * a;
                }
                largest_step = largest_step.max(step.abs());
            }
        }
        let scale = x.iter().fold(0.0f64, |m, v| m.max(*v));
        if largest_step <= RELATIVE_TOLERANCE * scale.max(f64::MIN_POSITIVE) {
            break;
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_pcg::Pcg64;

    /// Solid-angle-weighted relative L2 error of `fit` against `target` over all channels.
    fn relative_error(fit: &LatLongImage, target: &LatLongImage) -> f64 {
        let (mut err, mut norm) = (0.0, 0.0);
        for (i, (f, t)) in fit.rgb.iter().zip(&target.rgb).enumerate() {
            let w = pixel_solid_angle(i / 3 / fit.width, fit.width, fit.height);
            err += w * f64::from(f - t).powi(2);
            norm += w * f64::from(*t).powi(2);
        }
        (err / norm).sqrt()
    }

    #[test]
    fn fit_recovers_lobes_from_its_own_family() {
        let opts = FitOptions::with_lobes(64);
        let mut rng = Pcg64::seed_from_u64(11);
        let truth: Vec<Sg<f32>> = fibonacci_sphere(64)
            .into_iter()
            .map(|a| {
                let mut mu = || {
                    if rng.random::<f64>() < 0.3 {
                        0.0
                    } else {
                        rng.random::<f32>() * 2.0
                    }
                };
                let amplitude = V3::new(mu(), mu(), mu());
                Sg::new(
                    V3::new(a.x as f32, a.y as f32, a.z as f32),
                    opts.sharpness as f32,
                    amplitude,
                )
            })
            .collect();
        let target = LatLongImage::from_lobes(&truth, 128, 64).expect("size");
        let fitted = fit_lobes(&target, &opts).expect("fit");
        let image = LatLongImage::from_lobes(&fitted, 128, 64).expect("size");
        let err = relative_error(&image, &target);
        assert!(err < 0.01, "relative error {err}");
        assert!(
            fitted
                .iter()
                .all(|l| l.amplitude.to_array().iter().all(|&m| m >= 0.0))
        );
    }

    #[test]
    fn fit_reproduces_a_map_of_foreign_lobes_within_a_few_percent() {
        let mut rng = Pcg64::seed_from_u64(5);
        let truth: Vec<Sg<f32>> = (0..12)
            .map(|_| {
                let z = rng.random::<f32>() * 2.0 - 1.0;
                let phi = rng.random::<f32>() * std::f32::consts::TAU;
                let r = (1.0 - z * z).sqrt();
                let axis = V3::new(r * phi.cos(), r * phi.sin(), z);
                let sharpness = 2.0 + rng.random::<f32>() * 8.0;
                Sg::new(
                    axis,
                    sharpness,
                    V3::new(rng.random(), rng.random(), rng.random()) * 3.0,
                )
            })
            .collect();
        let target = LatLongImage::from_lobes(&truth, 128, 64).expect("size");
        let fitted = fit_lobes(&target, &FitOptions::default()).expect("fit");
        let image = LatLongImage::from_lobes(&fitted, 128, 64).expect("size");
        let err = relative_error(&image, &target);
        assert!(err < 0.03, "relative error {err}");
    }

    #[test]
    fn fit_rejects_bad_input() {
        let mut rgb = vec![1.0; 8 * 4 * 3];
        rgb[(2 * 8 + 3) * 3 + 1] = f32::NAN;
        let image = LatLongImage::new(8, 4, rgb).expect("size");
        let err = fit_lobes(&image, &FitOptions::default()).expect_err("NaN pixel");
        assert_eq!(err, SgError::NonFinitePixel { col: 3, row: 2 });
        let ok = LatLongImage::new(8, 4, vec![1.0; 96]).expect("size");
        assert!(
            fit_lobes(
                &ok,
                &FitOptions {
                    num_lobes: 1,
                    sharpness: 3.0
                }
            )
            .is_err()
        );
        assert!(
            fit_lobes(
                &ok,
                &FitOptions {
                    num_lobes: 8,
                    sharpness: -1.0
                }
            )
            .is_err()
        );
    }
}
