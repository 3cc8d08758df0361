//! Hemispherical integrals: the fitted SG hemisphere integral H(λ, cos β), the clamped cosine as an SG and the
//! "integrate_rgb" of SG × clamped cosine (METHOD.md §3.1 items 3–5).

use nn::Real;

use super::lobe::Sg;
use super::product::{product, product_backward};
use super::vec3::V3;

/// Amplitude μ_c of the clamped-cosine SG fit max(n·ω, 0) ≈ μ_c·exp(λ_c(n·ω − 1)) − α_c (METHOD.md §3.1 item 3).
pub const COSINE_AMPLITUDE: f64 = 32.7080;
/// Sharpness λ_c of the clamped-cosine SG fit (METHOD.md §3.1 item 3).
pub const COSINE_SHARPNESS: f64 = 0.0315;
/// Offset α_c subtracted in the clamped-cosine SG fit (METHOD.md §3.1 item 3).
pub const COSINE_OFFSET: f64 = 31.7003;

/// Lower clamp on λ in H (METHOD.md §3.1 item 4).
const MIN_SHARPNESS: f64 = 1e-6;
/// Guard added in the divisions of t(λ) and of the blend factor s (METHOD.md §3.1 item 4, as in the code).
const BLEND_EPS: f64 = 1e-6;
/// Coefficients of the fitted t(λ) = √λ·(T_A + T_B/λ)/(1 + T_C/λ + T_D/λ²) (METHOD.md §3.1 item 4).
const T_A: f64 = 1.6988;
const T_B: f64 = 10.8438;
const T_C: f64 = 6.2201;
const T_D: f64 = 10.2415;
const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// How [`cosine_lobe_integral`] treats the cosines ξ'·n and ξ·n that select the hemispherical integral.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum HorizonCosine {
    /// Clamp both cosines to ≥ 0 (the Factored-NeuS code, METHOD.md §3.1 item 5). A lobe below the horizon is then
    /// integrated as if it sat on the horizon and contributes about −μ·H(λ, 0) instead of ≈ 0; in the pipeline the
    /// per-lobe visibility (zero below the horizon) hides most of this.
    #[default]
    Clamped,
    /// Pass the signed cosines (IndiSG): lobes below the horizon contribute ≈ 0, as the true integral does.
    Signed,
}

impl HorizonCosine {
    /// The cosine handed to H, and whether its derivative passes.
    #[inline]
    fn apply<T: Real>(self, cos: T) -> (T, bool) {
        match self {
            Self::Clamped if cos <= T::ZERO => (T::ZERO, false),
            _ => (cos, true),
        }
    }
}

/// The clamped cosine about `normal` as an SG, without its −α_c offset (white amplitude μ_c, sharpness λ_c).
#[inline]
pub fn clamped_cosine_lobe<T: Real>(normal: V3<T>) -> Sg<T> {
    Sg::new(
        normal,
        T::from_f64(COSINE_SHARPNESS),
        V3::splat(T::from_f64(COSINE_AMPLITUDE)),
    )
}

/// The fitted t(λ) and dt/dλ, with the code's 1e-6 guards in 1/λ, √λ and the denominator.
#[inline]
fn fitted_t<T: Real>(lambda: T) -> (T, T) {
    let eps = T::from_f64(BLEND_EPS);
    let u = T::ONE / (lambda + eps);
    let root = (lambda + eps).sqrt();
    let num = T::from_f64(T_A) + T::from_f64(T_B) * u;
    let den = T::ONE + T::from_f64(T_C) * u + T::from_f64(T_D) * u * u + eps;
    let d_num_du = T::from_f64(T_B);
    let d_den_du = T::from_f64(T_C) + T::from_f64(2.0 * T_D) * u;
    let t = root * num / den;
    let dt = num / (T::from_f64(2.0) * root * den)
        - root * (d_num_du * den - num * d_den_du) / (den * den) * u * u;
    (t, dt)
}

/// The blend factor s(t, cos β) and its partials (∂s/∂t, ∂s/∂cos β).
#[inline]
fn blend<T: Real>(t: T, cos_beta: T) -> (T, T, T) {
    let eps = T::from_f64(BLEND_EPS);
    let a = (-t).exp();
    if cos_beta >= T::ZERO {
        let b = (-t * cos_beta).exp();
        let num = T::ONE - a * b;
        let den = T::ONE - a + b - a * b + eps;
        let inv_den2 = T::ONE / (den * den);
        let ds_da = (num * (T::ONE + b) - b * den) * inv_den2;
        let ds_db = (-a * den - num * (T::ONE - a)) * inv_den2;
        (num / den, -ds_da * a - ds_db * cos_beta * b, -ds_db * t * b)
    } else {
        let b = (t * cos_beta).exp();
        let num = b - a;
        let den = (T::ONE - a) * (b + T::ONE) + eps;
        let inv_den2 = T::ONE / (den * den);
        let ds_da = (num * (b + T::ONE) - den) * inv_den2;
        let ds_db = (den - num * (T::ONE - a)) * inv_den2;
        (num / den, -ds_da * a + ds_db * cos_beta * b, ds_db * t * b)
    }
}

/// H(λ, cos β) ≈ ∫_{n·ω>0} exp(λ(ω·ξ − 1)) dω with cos β = ξ·n: the fitted hemispherical integral of a unit-amplitude
/// SG, H = A_b(1 − s) + A_u·s, exactly as METHOD.md §3.1 item 4 (λ clamped ≥ 1e-6).
#[inline]
pub fn hemisphere_integral<T: Real>(lambda: T, cos_beta: T) -> T {
    let lambda = lambda.max(T::from_f64(MIN_SHARPNESS));
    let (t, _) = fitted_t(lambda);
    let (s, _, _) = blend(t, cos_beta);
    let e1 = (-lambda).exp();
    let e2 = e1 * e1;
    let two_pi_over_lambda = T::from_f64(TWO_PI) / lambda;
    let upper = two_pi_over_lambda * (T::ONE - e1);
    let lower = two_pi_over_lambda * (e1 - e2);
    lower * (T::ONE - s) + upper * s
}

/// Backward of [`hemisphere_integral`]: (H, ∂H/∂λ, ∂H/∂cos β). H comes along because every caller needs it and it
/// shares all of its exponentials with the derivatives.
#[inline]
pub fn hemisphere_integral_backward<T: Real>(lambda: T, cos_beta: T) -> (T, T, T) {
    let clamped = lambda < T::from_f64(MIN_SHARPNESS);
    let lambda = lambda.max(T::from_f64(MIN_SHARPNESS));
    let (t, dt) = fitted_t(lambda);
    let (s, ds_dt, ds_dc) = blend(t, cos_beta);
    let e1 = (-lambda).exp();
    let e2 = e1 * e1;
    let two_pi = T::from_f64(TWO_PI);
    let inv = T::ONE / lambda;
    let upper = two_pi * inv * (T::ONE - e1);
    let lower = two_pi * inv * (e1 - e2);
    let d_upper = two_pi * (e1 * inv - (T::ONE - e1) * inv * inv);
    let d_lower = two_pi * ((T::from_f64(2.0) * e2 - e1) * inv - (e1 - e2) * inv * inv);
    let spread = upper - lower;
    let d_lambda = d_lower * (T::ONE - s) + d_upper * s + spread * ds_dt * dt;
    (
        lower * (T::ONE - s) + upper * s,
        if clamped { T::ZERO } else { d_lambda },
        spread * ds_dc,
    )
}

/// ∫_{hemisphere about n} G(ω)·max(n·ω, 0) dω for one lobe in the closed form of METHOD.md §3.1 item 5:
/// E = μ'·H(λ', ξ'·n) − α_c·μ·H(λ, ξ·n) with (ξ', λ', μ') the product of the clamped-cosine SG and the lobe, the
/// cosines treated as `horizon` says. Not clamped; [`integrate_rgb`] sums and clamps.
#[inline]
pub fn cosine_lobe_integral<T: Real>(normal: V3<T>, lobe: &Sg<T>, horizon: HorizonCosine) -> V3<T> {
    let p = product(&clamped_cosine_lobe(normal), lobe);
    let h_prime = hemisphere_integral(p.sharpness, horizon.apply(p.axis.dot(normal)).0);
    let h = hemisphere_integral(lobe.sharpness, horizon.apply(lobe.axis.dot(normal)).0);
    p.amplitude * h_prime - lobe.amplitude * (T::from_f64(COSINE_OFFSET) * h)
}

/// Backward of [`cosine_lobe_integral`]: the adjoint of the lobe (the normal is not differentiated).
#[inline]
pub fn cosine_lobe_integral_backward<T: Real>(
    normal: V3<T>,
    lobe: &Sg<T>,
    horizon: HorizonCosine,
    d_out: V3<T>,
) -> Sg<T> {
    let cosine = clamped_cosine_lobe(normal);
    let p = product(&cosine, lobe);
    let offset = T::from_f64(COSINE_OFFSET);

    let (cos_prime, pass_prime) = horizon.apply(p.axis.dot(normal));
    let (h_prime, dh_prime_dl, dh_prime_dc) = hemisphere_integral_backward(p.sharpness, cos_prime);
    let g_prime = d_out.dot(p.amplitude);
    let d_cos_prime = if pass_prime {
        g_prime * dh_prime_dc
    } else {
        T::ZERO
    };
    let d_p = Sg::new(normal * d_cos_prime, g_prime * dh_prime_dl, d_out * h_prime);
    let (_, mut d_lobe) = product_backward(&cosine, lobe, &d_p);

    let (cos, pass) = horizon.apply(lobe.axis.dot(normal));
    let (h, dh_dl, dh_dc) = hemisphere_integral_backward(lobe.sharpness, cos);
    let g = -offset * d_out.dot(lobe.amplitude);
    if pass {
        d_lobe.axis += normal * (g * dh_dc);
    }
    d_lobe.sharpness += g * dh_dl;
    d_lobe.amplitude += d_out * (-offset * h);
    d_lobe
}

/// "integrate_rgb": Σ_k [`cosine_lobe_integral`] over the lobes, clamped to [0, 1] per channel (the Factored-NeuS
/// variant with [`HorizonCosine::Clamped`]: cosines clamped ≥ 0 and the sum clamped to [0, 1]).
#[inline]
pub fn integrate_rgb<T: Real>(normal: V3<T>, lobes: &[Sg<T>], horizon: HorizonCosine) -> V3<T> {
    lobes
        .iter()
        .fold(V3::ZERO, |acc, l| {
            acc + cosine_lobe_integral(normal, l, horizon)
        })
        .clamp_unit()
}

/// Backward of [`integrate_rgb`] given its output `out`: adds each lobe's adjoint into `grads[k]`.
#[inline]
pub fn integrate_rgb_backward<T: Real>(
    normal: V3<T>,
    lobes: &[Sg<T>],
    horizon: HorizonCosine,
    out: V3<T>,
    d_out: V3<T>,
    grads: &mut [Sg<T>],
) {
    debug_assert_eq!(lobes.len(), grads.len());
    let d_sum = out.clamp_unit_backward(d_out);
    for (lobe, grad) in lobes.iter().zip(grads.iter_mut()) {
        grad.accumulate(&cosine_lobe_integral_backward(normal, lobe, horizon, d_sum));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};
    use crate::sg::vec3::normalize;

    /// Midpoint quadrature of f over the hemisphere about +z.
    fn hemisphere_quadrature(f: impl Fn(V3<f64>) -> f64) -> f64 {
        let (nu, nphi) = (1500, 600);
        let mut sum = 0.0;
        for i in 0..nu {
            let z = (i as f64 + 0.5) / nu as f64;
            let r = (1.0 - z * z).sqrt();
            for j in 0..nphi {
                let (s, c) = ((j as f64 + 0.5) * TWO_PI / nphi as f64).sin_cos();
                sum += f(V3::new(r * c, r * s, z));
            }
        }
        sum * (1.0 / nu as f64) * (TWO_PI / nphi as f64)
    }

    #[test]
    fn clamped_cosine_lobe_approximates_the_cosine() {
        let n = V3::new(0.0, 0.0, 1.0);
        let lobe = clamped_cosine_lobe(n);
        for cos in [1.0, 0.7, 0.3] {
            let omega = V3::new((1.0f64 - cos * cos).sqrt(), 0.0, cos);
            let approx = lobe.eval(omega).x - COSINE_OFFSET;
            assert!((approx - cos).abs() < 0.02, "cos {cos}: {approx}");
        }
    }

    #[test]
    fn hemisphere_integral_matches_quadrature_within_the_fit_error() {
        for lambda in [0.5, 2.0, 8.0, 30.0, 200.0] {
            for cos_beta in [0.9, 0.4, 0.0, -0.3] {
                let axis = V3::new((1.0f64 - cos_beta * cos_beta).sqrt(), 0.0, cos_beta);
                let exact = hemisphere_quadrature(|w| (lambda * (w.dot(axis) - 1.0)).exp());
                let fitted = hemisphere_integral(lambda, cos_beta);
                let full = TWO_PI / lambda * (1.0 - (-2.0 * lambda).exp());
                // The fit's error is a few percent of the full-sphere integral.
                assert!(
                    (fitted - exact).abs() < 0.03 * full,
                    "λ {lambda} cos {cos_beta}: {fitted} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn hemisphere_integral_backward_matches_finite_differences() {
        for (lambda, cos_beta) in [
            (0.7, 0.4),
            (5.0, 0.9),
            (40.0, 0.1),
            (3.0, -0.5),
            (0.2, -0.1),
        ] {
            let (h, dl, dc) = hemisphere_integral_backward(lambda, cos_beta);
            let value = hemisphere_integral(lambda, cos_beta);
            assert!(
                (h - value).abs() <= 1e-12 * value,
                "the value it returns: {h} vs {value}"
            );
            let numeric = central_diff(&[lambda, cos_beta], |p| hemisphere_integral(p[0], p[1]));
            assert_grad_close(&[dl, dc], &numeric, 1e-6, "hemisphere_integral");
        }
    }

    #[test]
    fn cosine_lobe_integral_matches_quadrature() {
        let n = V3::new(0.0, 0.0, 1.0);
        for (axis, lambda) in [
            (V3::new(0.2, 0.1, 0.97), 10.0),
            (V3::new(0.6, 0.0, 0.8), 30.0),
            (V3::new(0.0, 0.0, 1.0), 2.0),
        ] {
            let lobe = Sg::new(normalize(axis), lambda, V3::splat(1.0));
            let exact = hemisphere_quadrature(|w| lobe.eval(w).x * w.z);
            let closed = cosine_lobe_integral(n, &lobe, HorizonCosine::Clamped).x;
            assert!(
                (closed - exact).abs() < 0.05 * exact,
                "λ {lambda}: {closed} vs {exact}"
            );
        }
    }

    #[test]
    fn integrate_rgb_backward_matches_finite_differences() {
        let n = normalize(V3::new(0.1, -0.2, 0.95));
        // The third lobe lies below the horizon, where the two cosine modes differ.
        let lobes = [
            Sg::new(
                normalize(V3::new(0.3, 0.1, 0.9)),
                12.0,
                V3::new(0.010, 0.014, 0.008),
            ),
            Sg::new(
                normalize(V3::new(-0.5, 0.4, 0.6)),
                25.0,
                V3::new(0.020, 0.006, 0.012),
            ),
            Sg::new(
                normalize(V3::new(0.0, 0.9, -0.3)),
                4.0,
                V3::new(0.001, 0.0008, 0.0015),
            ),
        ];
        let w = V3::new(0.8, -0.5, 1.2);
        for horizon in [HorizonCosine::Clamped, HorizonCosine::Signed] {
            let out = integrate_rgb(n, &lobes, horizon);
            assert!(
                out.to_array().iter().all(|&c| c > 0.0 && c < 1.0),
                "test point must be unclamped: {out:?}"
            );
            let mut grads = [Sg::ZERO; 3];
            integrate_rgb_backward(n, &lobes, horizon, out, w, &mut grads);
            let flat: Vec<f64> = lobes.iter().flat_map(|l| l.to_array()).collect();
            let numeric = central_diff(&flat, |p| {
                let ls: Vec<Sg<f64>> = p
                    .chunks_exact(7)
                    .map(|c| Sg::from_array(c.try_into().expect("7")))
                    .collect();
                integrate_rgb(n, &ls, horizon).dot(w)
            });
            let analytic: Vec<f64> = grads.iter().flat_map(|g| g.to_array()).collect();
            assert_grad_close(&analytic, &numeric, 1e-6, "integrate_rgb");
        }
    }

    #[test]
    fn lobe_below_the_horizon_is_negative_when_clamped_and_near_zero_when_signed() {
        let n = V3::new(0.0, 0.0, 1.0);
        let lobe = Sg::new(V3::new(0.0, 0.0, -1.0), 10.0, V3::splat(1.0));
        let clamped = cosine_lobe_integral(n, &lobe, HorizonCosine::Clamped).x;
        let signed = cosine_lobe_integral(n, &lobe, HorizonCosine::Signed).x;
        let half = hemisphere_integral(10.0, 0.0);
        assert!(clamped < -0.5 * half, "clamped {clamped}, H(λ, 0) {half}");
        assert!(signed.abs() < 0.02 * half, "signed {signed}");
    }

    #[test]
    fn integrate_rgb_clamps_the_sum_and_stops_its_gradient() {
        let n = V3::new(0.0, 0.0, 1.0);
        let bright = [Sg::new(n, 5.0, V3::splat(100.0))];
        let out = integrate_rgb(n, &bright, HorizonCosine::Clamped);
        assert_eq!(out, V3::splat(1.0));
        let mut grads = [Sg::ZERO];
        integrate_rgb_backward(
            n,
            &bright,
            HorizonCosine::Clamped,
            out,
            V3::splat(1.0),
            &mut grads,
        );
        assert_eq!(grads[0], Sg::ZERO);
    }
}
