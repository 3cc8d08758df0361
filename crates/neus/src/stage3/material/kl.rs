//! The KL sparsity loss on the BRDF auto-encoder's sigmoid latent (METHOD.md §3.6) and its backward.

use nn::Real;

/// ρ̂ is kept inside [KL_RATE_GUARD, 1 − KL_RATE_GUARD] so a saturated f32 latent cannot give log(0).
const KL_RATE_GUARD: f64 = 1e-6;

/// ρ̂_d = batch mean of latent channel d, guarded away from 0 and 1.
fn mean_rates<T: Real>(latent: &[T], dim: usize) -> Vec<f64> {
    let n = (latent.len() / dim).max(1) as f64;
    let mut rates = vec![0.0; dim];
    for row in latent.chunks_exact(dim) {
        for (r, v) in rates.iter_mut().zip(row) {
            *r += v.to_f64();
        }
    }
    rates
        .iter()
        .map(|r| (r / n).clamp(KL_RATE_GUARD, 1.0 - KL_RATE_GUARD))
        .collect()
}

/// KL = mean_d [ρ log(ρ/ρ̂_d) + (1 − ρ) log((1 − ρ)/(1 − ρ̂_d))] with ρ̂ the batch mean of the sigmoid latent
/// (`latent`: points × `dim`, METHOD.md §3.6).
pub fn kl_sparsity_loss<T: Real>(latent: &[T], dim: usize, rho: f64) -> f64 {
    let rates = mean_rates(latent, dim);
    rates
        .iter()
        .map(|&q| rho * (rho / q).ln() + (1.0 - rho) * ((1.0 - rho) / (1.0 - q)).ln())
        .sum::<f64>()
        / dim as f64
}

/// Backward of [`kl_sparsity_loss`] times `scale`, added into `d_latent` (points × `dim`).
pub fn kl_sparsity_backward<T: Real>(
    latent: &[T],
    dim: usize,
    rho: f64,
    scale: f64,
    d_latent: &mut [T],
) {
    let n = (latent.len() / dim).max(1) as f64;
    let d_rates: Vec<T> = mean_rates(latent, dim)
        .iter()
        .map(|&q| T::from_f64(scale * (-rho / q + (1.0 - rho) / (1.0 - q)) / (dim as f64 * n)))
        .collect();
    for row in d_latent.chunks_exact_mut(dim) {
        for (d, g) in row.iter_mut().zip(&d_rates) {
            *d += *g;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};

    #[test]
    fn kl_backward_matches_finite_differences() {
        let latent: Vec<f64> = (0..4 * 3)
            .map(|i| 0.05 + 0.07 * ((i * 5) % 11) as f64)
            .collect();
        let mut analytic = vec![0.0; latent.len()];
        kl_sparsity_backward(&latent, 3, 0.05, 0.7, &mut analytic);
        let numeric = central_diff(&latent, |z| 0.7 * kl_sparsity_loss(z, 3, 0.05));
        assert_grad_close(&analytic, &numeric, 1e-7, "kl");
        assert!(kl_sparsity_loss(&[0.05f64; 6], 3, 0.05).abs() < 1e-12);
    }
}
