//! The product of two spherical Gaussians in the numerically stable "λ-trick" form of METHOD.md §3.1 item 1.

use nn::Real;

use super::lobe::Sg;
use super::vec3::{V3, normalize, normalize_backward};

/// Guard on the sharpness ratio ρ = λ₁/(λ₂ + ε) (METHOD.md §3.1 item 1).
const RATIO_EPS: f64 = 1e-6;
/// Guard inside the square root of τ (METHOD.md §3.1 item 1).
const TAU_EPS: f64 = 1e-6;

/// The quantities of the forward pass that the backward pass reuses.
struct ProductParts<T> {
    xi1: V3<T>,
    xi2: V3<T>,
    rho: T,
    cos: T,
    root: T,
    tau: T,
    tau_is_root: bool,
    gap: T,
    excess: T,
    scale: T,
}

/// The forward pass. τ − ρ − 1 is evaluated as gap/(√q + ρ + 1) with gap = q − (ρ + 1)² = 2ρ(ξ₁·ξ₂ − 1) + ε, which
/// is the same number without the cancellation: when λ₁ ≪ λ₂ (the clamped cosine against a sharp BRDF lobe) the
/// direct difference loses all f32 digits and λ₂·(τ − ρ − 1) is then off by ~λ₂·1e-7.
#[inline]
fn parts<T: Real>(a: &Sg<T>, b: &Sg<T>) -> ProductParts<T> {
    let xi1 = normalize(a.axis);
    let xi2 = normalize(b.axis);
    let two = T::from_f64(2.0);
    let rho = a.sharpness / (b.sharpness + T::from_f64(RATIO_EPS));
    let cos = xi1.dot(xi2);
    let root = (rho * rho + T::ONE + two * rho * cos + T::from_f64(TAU_EPS)).sqrt();
    let cap = rho + T::ONE;
    let gap = two * rho * (cos - T::ONE) + T::from_f64(TAU_EPS);
    // √q < ρ + 1 ⇔ gap < 0; on the cap branch τ − ρ − 1 = 0.
    let tau_is_root = gap < T::ZERO;
    let (tau, excess) = if tau_is_root {
        (root, gap / (root + cap))
    } else {
        (cap, T::ZERO)
    };
    let scale = (b.sharpness * excess).exp();
    ProductParts {
        xi1,
        xi2,
        rho,
        cos,
        root,
        tau,
        tau_is_root,
        gap,
        excess,
        scale,
    }
}

/// G(ω; a)·G(ω; b) as one lobe: with ρ = λ₁/(λ₂ + 1e-6) and τ = min(√(ρ² + 1 + 2ρ ξ₁·ξ₂ + 1e-6), ρ + 1),
/// λ₃ = λ₂τ, ξ₃ = (ρ/τ)ξ₁ + (1/τ)ξ₂ and μ₃ = μ₁μ₂·exp(λ₂(τ − ρ − 1)). Both input axes are renormalised first.
///
/// Written in ratios so that no difference of quantities of the size of λ is formed (λ₃ − λ₁ − λ₂ cancels
/// catastrophically for the sharp BRDF lobes of low roughness); ξ₃ is unit up to the guards.
#[inline]
pub fn product<T: Real>(a: &Sg<T>, b: &Sg<T>) -> Sg<T> {
    let p = parts(a, b);
    let inv_tau = T::ONE / p.tau;
    Sg::new(
        p.xi1 * (p.rho * inv_tau) + p.xi2 * inv_tau,
        b.sharpness * p.tau,
        a.amplitude.mul_elem(b.amplitude) * p.scale,
    )
}

/// Backward of [`product`]: the adjoints of `a` and `b` (axes as given, before renormalisation) from `d_out`.
#[inline]
pub fn product_backward<T: Real>(a: &Sg<T>, b: &Sg<T>, d_out: &Sg<T>) -> (Sg<T>, Sg<T>) {
    let p = parts(a, b);
    let two = T::from_f64(2.0);
    let (lambda2, tau, rho) = (b.sharpness, p.tau, p.rho);
    let mu12 = a.amplitude.mul_elem(b.amplitude);

    // μ₃ = μ₁⊙μ₂·scale, scale = exp(λ₂·excess), excess = τ − ρ − 1
    let d_mu1 = d_out.amplitude.mul_elem(b.amplitude) * p.scale;
    let d_mu2 = d_out.amplitude.mul_elem(a.amplitude) * p.scale;
    let d_exponent = d_out.amplitude.dot(mu12) * p.scale;
    let mut d_lambda2 = d_exponent * p.excess;
    let d_excess = d_exponent * lambda2;

    // λ₃ = λ₂τ
    d_lambda2 += d_out.sharpness * tau;
    let mut d_tau = d_out.sharpness * lambda2;

    // ξ₃ = (ρ ξ₁ + ξ₂)/τ
    let inv_tau = T::ONE / tau;
    let g_xi1 = d_out.axis.dot(p.xi1);
    let g_xi2 = d_out.axis.dot(p.xi2);
    let mut d_xi1 = d_out.axis * (rho * inv_tau);
    let mut d_xi2 = d_out.axis * inv_tau;
    let mut d_rho = g_xi1 * inv_tau;
    d_tau -= (rho * g_xi1 + g_xi2) * inv_tau * inv_tau;

    // Root branch: τ = √q, excess = gap/(√q + ρ + 1), q = ρ² + 1 + 2ρc + ε, gap = 2ρ(c − 1) + ε.
    // Cap branch: τ = ρ + 1 and excess = 0.
    let mut d_cos = T::ZERO;
    if p.tau_is_root {
        let sum = p.root + rho + T::ONE;
        let d_gap = d_excess / sum;
        let d_sum = -d_excess * p.gap / (sum * sum);
        d_rho += d_gap * two * (p.cos - T::ONE) + d_sum;
        d_cos += d_gap * two * rho;
        let d_q = (d_tau + d_sum) / (two * p.root);
        d_rho += d_q * (two * rho + two * p.cos);
        d_cos += d_q * two * rho;
    } else {
        d_rho += d_tau;
    }
    d_xi1 += p.xi2 * d_cos;
    d_xi2 += p.xi1 * d_cos;

    // ρ = λ₁/(λ₂ + ε)
    let inv_denom = T::ONE / (lambda2 + T::from_f64(RATIO_EPS));
    let d_lambda1 = d_rho * inv_denom;
    d_lambda2 -= d_rho * rho * inv_denom;

    (
        Sg::new(normalize_backward(a.axis, d_xi1), d_lambda1, d_mu1),
        Sg::new(normalize_backward(b.axis, d_xi2), d_lambda2, d_mu2),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};

    fn lobe(p: &[f64]) -> Sg<f64> {
        Sg::from_array(p.try_into().expect("seven parameters"))
    }

    #[test]
    fn product_equals_pointwise_product_of_the_lobes() {
        let a = Sg::new(
            normalize(V3::new(0.3, 0.2, 0.9)),
            4.0,
            V3::new(1.0, 0.5, 2.0),
        );
        let b = Sg::new(
            normalize(V3::new(-0.1, 0.6, 0.7)),
            25.0,
            V3::new(0.3, 0.7, 0.2),
        );
        let c = product(&a, &b);
        for omega in [
            V3::new(0.0, 0.0, 1.0),
            normalize(V3::new(0.1, 0.5, 0.8)),
            V3::new(1.0, 0.0, 0.0),
        ] {
            let exact = a.eval(omega).mul_elem(b.eval(omega));
            let got = c.eval(omega);
            for (e, g) in exact.to_array().iter().zip(got.to_array()) {
                assert!((e - g).abs() <= 1e-5 * e.abs() + 1e-12, "{e} vs {g}");
            }
        }
    }

    #[test]
    fn product_backward_matches_finite_differences() {
        // Un-normalised input axes exercise the renormalisation; two pairs cover λ₁ < λ₂ and λ₁ > λ₂.
        let pairs = [
            (
                [0.3, 0.2, 1.1, 3.0, 1.0, 0.5, 2.0],
                [-0.2, 0.9, 0.7, 40.0, 0.3, 0.7, 0.2],
            ),
            (
                [0.0, 0.8, 0.6, 12.0, 0.4, 0.1, 0.9],
                [0.5, 0.5, -0.7, 2.5, 1.5, 0.2, 0.6],
            ),
        ];
        let w = Sg::new(V3::new(0.4, -0.3, 0.8), 0.05, V3::new(0.9, -0.6, 0.3));
        let loss = |c: Sg<f64>| {
            c.axis.dot(w.axis) + c.sharpness * w.sharpness + c.amplitude.dot(w.amplitude)
        };
        for (pa, pb) in pairs {
            let (da, db) = product_backward(&lobe(&pa), &lobe(&pb), &w);
            let na = central_diff(&pa, |p| loss(product(&lobe(p), &lobe(&pb))));
            let nb = central_diff(&pb, |p| loss(product(&lobe(&pa), &lobe(p))));
            assert_grad_close(&da.to_array(), &na, 1e-6, "product d/da");
            assert_grad_close(&db.to_array(), &nb, 1e-6, "product d/db");
        }
    }

    #[test]
    fn product_of_parallel_lobes_takes_the_capped_branch() {
        let a = Sg::new(V3::new(0.0, 0.0, 1.0), 3.0, V3::splat(1.0));
        let b = Sg::new(V3::new(0.0, 0.0, 2.0), 5.0, V3::splat(2.0));
        let c = product(&a, &b);
        assert!((c.sharpness - 8.0).abs() < 1e-4, "λ₃ = {}", c.sharpness);
        assert!((c.amplitude.x - 2.0).abs() < 1e-4);
        let w = Sg::new(V3::ZERO, 1.0, V3::ZERO);
        let pa = a.to_array();
        let (da, _) = product_backward(&a, &b, &w);
        let na = central_diff(&pa, |p| product(&lobe(p), &b).sharpness);
        // On the cap branch only ∂λ₃/∂λ₁ = λ₂/(λ₂ + ε) ≈ 1 survives.
        assert!((da.sharpness - na[3]).abs() < 1e-6 && (da.sharpness - 1.0).abs() < 1e-6);
    }
}
