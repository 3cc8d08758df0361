//! NeuS unbiased alpha with cos annealing (METHOD.md §1.2, §1.7); forward and backward.
//!
//! Per sample: ĉ = −[ReLU(−cos/2 + 1/2)(1 − r) + ReLU(−cos)·r], f_prev/next = f ∓ ĉδ/2,
//! α = clip((Φ_s(f_prev) − Φ_s(f_next) + 1e-5)/(Φ_s(f_prev) + 1e-5), 0, 1), Φ_s(x) = sigmoid(inv_s·x).

use nn::Real;

use super::math::{dot3, sigmoid};

/// Added to numerator and denominator of the alpha ratio (METHOD.md §1.6, §1.7).
pub const ALPHA_EPS: f64 = 1e-5;
/// inv_s = exp(10·v) (METHOD.md §1.2).
pub const VARIANCE_SCALE: f64 = 10.0;
/// Lower clip of inv_s (METHOD.md §1.2).
pub const INV_S_MIN: f64 = 1e-6;
/// Upper clip of inv_s (METHOD.md §1.2).
pub const INV_S_MAX: f64 = 1e6;

/// The sharpness inv_s of the logistic CDF and its derivative with respect to the variance parameter v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InvS<R> {
    /// inv_s = clip(exp(10·v), 1e-6, 1e6).
    pub value: R,
    /// d inv_s / dv: 10·inv_s inside the clip range, 0 where the clip is active.
    pub d_dv: R,
}

impl<R: Real> InvS<R> {
    /// inv_s of the learned variance parameter v (METHOD.md §1.2; initial v = 0.3).
    pub fn from_variance(v: R) -> Self {
        let raw = (R::from_f64(VARIANCE_SCALE) * v).exp();
        let (lo, hi) = (R::from_f64(INV_S_MIN), R::from_f64(INV_S_MAX));
        let inside = raw >= lo && raw <= hi;
        Self {
            value: raw.max(lo).min(hi),
            d_dv: if inside {
                R::from_f64(VARIANCE_SCALE) * raw
            } else {
                R::ZERO
            },
        }
    }
}

/// Cos-annealing ratio r = min(1, iter/anneal_end), or 1 when anneal_end = 0 (METHOD.md §1.7).
pub fn cos_anneal_ratio(iter: u64, anneal_end: u64) -> f32 {
    if anneal_end == 0 {
        1.0
    } else {
        (iter as f64 / anneal_end as f64).min(1.0) as f32
    }
}

/// true_cos = d·g of every sample, with d the ray direction and g = ∇f at the sample (`n` samples per ray).
pub fn true_cos_forward<R: Real>(
    n: usize,
    dirs: &[[R; 3]],
    gradients: &[[R; 3]],
    true_cos: &mut [R],
) {
    for (ray, (g_ray, c_ray)) in gradients
        .chunks_exact(n)
        .zip(true_cos.chunks_exact_mut(n))
        .enumerate()
    {
        let d = dirs[ray];
        for (c, &g) in c_ray.iter_mut().zip(g_ray) {
            *c = dot3(d, g);
        }
    }
}

/// Backward of [`true_cos_forward`]: dL/dg += dL/d(true_cos)·d.
pub fn true_cos_backward<R: Real>(
    n: usize,
    dirs: &[[R; 3]],
    d_true_cos: &[R],
    d_gradients: &mut [[R; 3]],
) {
    for (ray, (dc_ray, dg_ray)) in d_true_cos
        .chunks_exact(n)
        .zip(d_gradients.chunks_exact_mut(n))
        .enumerate()
    {
        let d = dirs[ray];
        for (dg, &dc) in dg_ray.iter_mut().zip(dc_ray) {
            dg[0] += dc * d[0];
            dg[1] += dc * d[1];
            dg[2] += dc * d[2];
        }
    }
}

/// The intermediate values of one sample's alpha that both passes need.
struct AlphaTerms<R> {
    /// Unclipped ratio.
    raw: R,
    /// Φ_s(f_prev), Φ_s(f_next).
    cdf_prev: R,
    cdf_next: R,
    /// f_prev, f_next.
    sdf_prev: R,
    sdf_next: R,
    /// dĉ/d(true_cos), piecewise constant between the ReLU kinks.
    d_cos_d_true_cos: R,
}

#[inline(always)]
fn alpha_terms<R: Real>(sdf: R, true_cos: R, delta: R, inv_s: R, anneal: R) -> AlphaTerms<R> {
    let half = R::from_f64(0.5);
    let keep = R::ONE - anneal;
    let soft = half - half * true_cos;
    let hard = -true_cos;
    let iter_cos = -(soft.max(R::ZERO) * keep + hard.max(R::ZERO) * anneal);
    let d_cos_d_true_cos = (if soft > R::ZERO { half * keep } else { R::ZERO })
        + if hard > R::ZERO { anneal } else { R::ZERO };
    let half_step = iter_cos * delta * half;
    let (sdf_prev, sdf_next) = (sdf - half_step, sdf + half_step);
    let cdf_prev = sigmoid(sdf_prev * inv_s);
    let cdf_next = sigmoid(sdf_next * inv_s);
    let eps = R::from_f64(ALPHA_EPS);
    let raw = (cdf_prev - cdf_next + eps) / (cdf_prev + eps);
    AlphaTerms {
        raw,
        cdf_prev,
        cdf_next,
        sdf_prev,
        sdf_next,
        d_cos_d_true_cos,
    }
}

/// α of every sample from its SDF value, true_cos, section length δ, the current inv_s and anneal ratio r.
pub fn neus_alpha_forward<R: Real>(
    sdf: &[R],
    true_cos: &[R],
    delta: &[R],
    inv_s: R,
    anneal: R,
    alpha: &mut [R],
) {
    for (((a, &f), &c), &d) in alpha.iter_mut().zip(sdf).zip(true_cos).zip(delta) {
        *a = alpha_terms(f, c, d, inv_s, anneal)
            .raw
            .max(R::ZERO)
            .min(R::ONE);
    }
}

/// Backward of [`neus_alpha_forward`]: accumulates dL/df and dL/d(true_cos) per sample and returns dL/dv of the
/// variance parameter (summed over the slice, in f64). Zero gradient where the clip of α to [0, 1] is active.
#[allow(clippy::too_many_arguments)]
pub fn neus_alpha_backward<R: Real>(
    sdf: &[R],
    true_cos: &[R],
    delta: &[R],
    inv_s: InvS<R>,
    anneal: R,
    d_alpha: &[R],
    d_sdf: &mut [R],
    d_true_cos: &mut [R],
) -> f64 {
    let eps = R::from_f64(ALPHA_EPS);
    let s = inv_s.value;
    let mut d_inv_s = 0.0f64;
    for i in 0..sdf.len() {
        let t = alpha_terms(sdf[i], true_cos[i], delta[i], s, anneal);
        let pass = t.raw >= R::ZERO && t.raw <= R::ONE;
        let g = if pass { d_alpha[i] } else { R::ZERO };
        let denom = R::ONE / (t.cdf_prev + eps);
        let d_cdf_prev = t.cdf_next * denom * denom;
        let d_cdf_next = -denom;
        let slope_prev = d_cdf_prev * t.cdf_prev * (R::ONE - t.cdf_prev);
        let slope_next = d_cdf_next * t.cdf_next * (R::ONE - t.cdf_next);
        // f_prev = f − ĉδ/2 and f_next = f + ĉδ/2.
        d_sdf[i] += g * s * (slope_prev + slope_next);
        let d_iter_cos = g * s * (slope_next - slope_prev) * delta[i] * R::from_f64(0.5);
        // ĉ = −[…], so dĉ/d(true_cos) = +d_cos_d_true_cos.
        d_true_cos[i] += d_iter_cos * t.d_cos_d_true_cos;
        d_inv_s += (g * (slope_prev * t.sdf_prev + slope_next * t.sdf_next)).to_f64();
    }
    d_inv_s * inv_s.d_dv.to_f64()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::math::testing::{Uniform, assert_close, central_difference};

    const N: usize = 40;

    struct Case {
        sdf: Vec<f64>,
        cos: Vec<f64>,
        delta: Vec<f64>,
        upstream: Vec<f64>,
    }

    /// Samples kept away from the ReLU kinks (cos = 0, 1) and from the clip of α.
    fn case() -> Case {
        let mut u = Uniform::new(3);
        let cos = (0..N)
            .map(|i| match i % 3 {
                0 => u.next(-0.95, -0.05),
                1 => u.next(0.05, 0.95),
                _ => u.next(1.05, 1.5),
            })
            .collect();
        Case {
            sdf: (0..N).map(|_| u.next(-0.05, 0.05)).collect(),
            cos,
            delta: (0..N).map(|_| u.next(0.005, 0.04)).collect(),
            upstream: (0..N).map(|_| u.next(-1.0, 1.0)).collect(),
        }
    }

    fn loss(c: &Case, sdf: &[f64], cos: &[f64], v: f64, anneal: f64) -> f64 {
        let mut alpha = vec![0.0; N];
        neus_alpha_forward(
            sdf,
            cos,
            &c.delta,
            InvS::from_variance(v).value,
            anneal,
            &mut alpha,
        );
        alpha.iter().zip(&c.upstream).map(|(a, g)| a * g).sum()
    }

    #[test]
    fn alpha_backward_matches_finite_differences_in_sdf_cos_and_variance() {
        let c = case();
        for &(v, anneal) in &[(0.3, 0.4), (0.45, 1.0), (0.2, 0.0)] {
            let inv_s = InvS::from_variance(v);
            let mut alpha = vec![0.0; N];
            neus_alpha_forward(&c.sdf, &c.cos, &c.delta, inv_s.value, anneal, &mut alpha);
            assert!(
                alpha.iter().any(|&a| a > 0.01),
                "test inputs should give non-trivial alpha"
            );
            let (mut d_sdf, mut d_cos) = (vec![0.0; N], vec![0.0; N]);
            let d_v = neus_alpha_backward(
                &c.sdf,
                &c.cos,
                &c.delta,
                inv_s,
                anneal,
                &c.upstream,
                &mut d_sdf,
                &mut d_cos,
            );
            for i in 0..N {
                let numeric = central_difference(
                    |x| {
                        let mut s = c.sdf.clone();
                        s[i] = x;
                        loss(&c, &s, &c.cos, v, anneal)
                    },
                    c.sdf[i],
                    1e-7,
                );
                assert_close(
                    d_sdf[i],
                    numeric,
                    1e-5,
                    &format!("dL/df[{i}] (v {v}, r {anneal})"),
                );
                let numeric = central_difference(
                    |x| {
                        let mut s = c.cos.clone();
                        s[i] = x;
                        loss(&c, &c.sdf, &s, v, anneal)
                    },
                    c.cos[i],
                    1e-7,
                );
                assert_close(
                    d_cos[i],
                    numeric,
                    1e-5,
                    &format!("dL/dcos[{i}] (v {v}, r {anneal})"),
                );
            }
            let numeric = central_difference(|x| loss(&c, &c.sdf, &c.cos, x, anneal), v, 1e-7);
            assert_close(d_v, numeric, 1e-5, &format!("dL/dv (v {v}, r {anneal})"));
        }
    }

    #[test]
    fn alpha_is_unbiased_at_the_zero_crossing_and_clipped_outside() {
        // A plane crossed head-on (cos = −1) with r = 1: f_prev = f + δ/2, f_next = f − δ/2.
        let (f, d, s) = (0.0f64, 0.02, 64.0);
        let mut a = [0.0];
        neus_alpha_forward(&[f], &[-1.0], &[d], s, 1.0, &mut a);
        let p = 1.0 / (1.0 + (-s * d / 2.0).exp());
        let n = 1.0 / (1.0 + (s * d / 2.0).exp());
        assert!((a[0] - (p - n + 1e-5) / (p + 1e-5)).abs() < 1e-12);
        // Leaving the surface (cos > 1 is not physical, but cos ≥ 0 gives ĉ = 0 at r = 1): α ≈ 1e-5 / Φ.
        neus_alpha_forward(&[0.3], &[0.5], &[d], s, 1.0, &mut a);
        assert!(
            a[0] > 0.0 && a[0] < 1e-4,
            "alpha leaving the surface {}",
            a[0]
        );
        assert_eq!(
            InvS::from_variance(5.0f64).d_dv,
            0.0,
            "clip range reached at exp(50)"
        );
        assert_eq!(cos_anneal_ratio(10, 0), 1.0);
        assert_eq!(cos_anneal_ratio(25_000, 50_000), 0.5);
        assert_eq!(cos_anneal_ratio(90_000, 50_000), 1.0);
    }

    #[test]
    fn true_cos_backward_is_the_transpose_of_forward() {
        let dirs = [[0.5, 0.0, 0.75], [0.0, 1.0, 0.0]];
        let grads = [
            [1.0, 2.0, 3.0],
            [0.5, -1.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let mut c = [0.0; 4];
        true_cos_forward(2, &dirs, &grads, &mut c);
        assert_eq!(c, [0.5 + 2.25, 0.25, 0.0, 0.0]);
        let mut dg = [[0.0; 3]; 4];
        true_cos_backward(2, &dirs, &[1.0, 2.0, 3.0, -1.0], &mut dg);
        assert_eq!(dg[1], [1.0, 0.0, 1.5]);
        assert_eq!(dg[3], [0.0, -1.0, 0.0]);
    }
}
