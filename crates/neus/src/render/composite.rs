//! Alpha compositing along a ray (METHOD.md §1.7): T_k = Π_{j<k}(1 − α_j + 1e-7), w_k = α_k·T_k, C = Σ w_k c_k,
//! opacity = Σ w_k; forward and backward.
//!
//! All backward functions in `render` accumulate (`+=`) into their gradient outputs; the caller zeroes them.

use nn::Real;

/// Added to every transmittance factor, 1 − α + 1e-7, as the reference does (METHOD.md §1.6, §1.7).
pub const TRANSMITTANCE_EPS: f64 = 1e-7;

/// Transmittance T_k (written to `transmittance`, which backward needs) and weights w_k = α_k·T_k of every sample.
pub fn weights_forward<R: Real>(n: usize, alpha: &[R], transmittance: &mut [R], weights: &mut [R]) {
    let eps = R::from_f64(TRANSMITTANCE_EPS);
    for ((a_ray, t_ray), w_ray) in alpha
        .chunks_exact(n)
        .zip(transmittance.chunks_exact_mut(n))
        .zip(weights.chunks_exact_mut(n))
    {
        let mut trans = R::ONE;
        for k in 0..n {
            t_ray[k] = trans;
            w_ray[k] = a_ray[k] * trans;
            trans *= R::ONE - a_ray[k] + eps;
        }
    }
}

/// dL/dα of one ray of `len` samples with alphas `alpha(k)`, given dL/dw_k = `d_weight(k)`; each dL/dα_k is handed
/// to `emit(k, value)`.
///
/// dL/dα_k = T_k·(g_k − R_k) with R_k = Σ_{m>k} g_m α_m Π_{k<j<m}(1 − α_j + ε), built back to front by
/// R_{k−1} = g_k α_k + (1 − α_k + ε)·R_k; this never divides by 1 − α_k + ε, which may be tiny.
#[inline(always)]
pub(crate) fn weights_backward_ray<R: Real>(
    len: usize,
    alpha: impl Fn(usize) -> R,
    transmittance: &[R],
    d_weight: impl Fn(usize) -> R,
    mut emit: impl FnMut(usize, R),
) {
    let eps = R::from_f64(TRANSMITTANCE_EPS);
    let mut rest = R::ZERO;
    for k in (0..len).rev() {
        let (g, a) = (d_weight(k), alpha(k));
        emit(k, transmittance[k] * (g - rest));
        rest = g * a + (R::ONE - a + eps) * rest;
    }
}

/// Backward of [`weights_forward`]: dL/dα from dL/dw (accumulated into `d_alpha`).
pub fn weights_backward<R: Real>(
    n: usize,
    alpha: &[R],
    transmittance: &[R],
    d_weights: &[R],
    d_alpha: &mut [R],
) {
    for (((a_ray, t_ray), dw_ray), da_ray) in alpha
        .chunks_exact(n)
        .zip(transmittance.chunks_exact(n))
        .zip(d_weights.chunks_exact(n))
        .zip(d_alpha.chunks_exact_mut(n))
    {
        weights_backward_ray(n, |k| a_ray[k], t_ray, |k| dw_ray[k], |k, g| da_ray[k] += g);
    }
}

/// Composited colour C = Σ w_k c_k and opacity Σ w_k of each ray; writes `transmittance` and `weights` per sample.
pub fn composite_forward<R: Real>(
    n: usize,
    alpha: &[R],
    colour: &[[R; 3]],
    transmittance: &mut [R],
    weights: &mut [R],
    out_colour: &mut [[R; 3]],
    opacity: &mut [R],
) {
    weights_forward(n, alpha, transmittance, weights);
    weighted_sum_forward(n, weights, colour, out_colour, opacity);
}

/// C = Σ w_k c_k and opacity Σ w_k of each ray from given weights: the second half of [`composite_forward`], for a
/// caller that computes the weights first and evaluates colours only where they matter (the skipped samples' colours
/// are zero, here and in [`composite_backward`]).
pub fn weighted_sum_forward<R: Real>(
    n: usize,
    weights: &[R],
    colour: &[[R; 3]],
    out_colour: &mut [[R; 3]],
    opacity: &mut [R],
) {
    for (((w_ray, c_ray), out), op) in weights
        .chunks_exact(n)
        .zip(colour.chunks_exact(n))
        .zip(out_colour.iter_mut())
        .zip(opacity.iter_mut())
    {
        let mut sum = [R::ZERO; 3];
        let mut w_sum = R::ZERO;
        for (&w, c) in w_ray.iter().zip(c_ray) {
            sum[0] += w * c[0];
            sum[1] += w * c[1];
            sum[2] += w * c[2];
            w_sum += w;
        }
        *out = sum;
        *op = w_sum;
    }
}

/// Backward of [`composite_forward`]: from dL/dC and dL/d(opacity) per ray to dL/dα and dL/dc per sample
/// (accumulated).
#[allow(clippy::too_many_arguments)]
pub fn composite_backward<R: Real>(
    n: usize,
    alpha: &[R],
    colour: &[[R; 3]],
    transmittance: &[R],
    d_colour: &[[R; 3]],
    d_opacity: &[R],
    d_alpha: &mut [R],
    d_sample_colour: &mut [[R; 3]],
) {
    for (ray, ((((a_ray, c_ray), t_ray), da_ray), dc_ray)) in alpha
        .chunks_exact(n)
        .zip(colour.chunks_exact(n))
        .zip(transmittance.chunks_exact(n))
        .zip(d_alpha.chunks_exact_mut(n))
        .zip(d_sample_colour.chunks_exact_mut(n))
        .enumerate()
    {
        let (dc, dop) = (d_colour[ray], d_opacity[ray]);
        for k in 0..n {
            let w = a_ray[k] * t_ray[k];
            dc_ray[k][0] += w * dc[0];
            dc_ray[k][1] += w * dc[1];
            dc_ray[k][2] += w * dc[2];
        }
        let d_weight =
            |k: usize| dc[0] * c_ray[k][0] + dc[1] * c_ray[k][1] + dc[2] * c_ray[k][2] + dop;
        weights_backward_ray(n, |k| a_ray[k], t_ray, d_weight, |k, g| da_ray[k] += g);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::math::testing::{Uniform, assert_close, central_difference};

    const N: usize = 7;
    const RAYS: usize = 2;

    struct Inputs {
        alpha: Vec<f64>,
        colour: Vec<[f64; 3]>,
        d_colour: Vec<[f64; 3]>,
        d_opacity: Vec<f64>,
    }

    fn inputs() -> Inputs {
        let mut u = Uniform::new(7);
        Inputs {
            alpha: (0..N * RAYS).map(|_| u.next(0.0, 0.9)).collect(),
            colour: (0..N * RAYS)
                .map(|_| [u.next(0.0, 1.0), u.next(0.0, 1.0), u.next(0.0, 1.0)])
                .collect(),
            d_colour: (0..RAYS)
                .map(|_| [u.next(-1.0, 1.0), u.next(-1.0, 1.0), u.next(-1.0, 1.0)])
                .collect(),
            d_opacity: (0..RAYS).map(|_| u.next(-1.0, 1.0)).collect(),
        }
    }

    /// L = Σ_rays dC·C + dO·opacity, whose gradient is what backward returns for these upstream gradients.
    fn loss(x: &Inputs, alpha: &[f64], colour: &[[f64; 3]]) -> f64 {
        let (mut t, mut w) = (vec![0.0; N * RAYS], vec![0.0; N * RAYS]);
        let (mut c, mut o) = (vec![[0.0; 3]; RAYS], vec![0.0; RAYS]);
        composite_forward(N, alpha, colour, &mut t, &mut w, &mut c, &mut o);
        (0..RAYS)
            .map(|r| {
                (0..3).map(|i| x.d_colour[r][i] * c[r][i]).sum::<f64>() + x.d_opacity[r] * o[r]
            })
            .sum()
    }

    #[test]
    fn composite_backward_matches_finite_differences() {
        let x = inputs();
        let (mut t, mut w) = (vec![0.0; N * RAYS], vec![0.0; N * RAYS]);
        let (mut c, mut o) = (vec![[0.0; 3]; RAYS], vec![0.0; RAYS]);
        composite_forward(N, &x.alpha, &x.colour, &mut t, &mut w, &mut c, &mut o);
        let (mut da, mut dc) = (vec![0.0; N * RAYS], vec![[0.0; 3]; N * RAYS]);
        composite_backward(
            N,
            &x.alpha,
            &x.colour,
            &t,
            &x.d_colour,
            &x.d_opacity,
            &mut da,
            &mut dc,
        );
        for i in 0..N * RAYS {
            let numeric = central_difference(
                |v| {
                    let mut a = x.alpha.clone();
                    a[i] = v;
                    loss(&x, &a, &x.colour)
                },
                x.alpha[i],
                1e-6,
            );
            assert_close(da[i], numeric, 1e-7, &format!("dL/dalpha[{i}]"));
            for ch in 0..3 {
                let numeric = central_difference(
                    |v| {
                        let mut col = x.colour.clone();
                        col[i][ch] = v;
                        loss(&x, &x.alpha, &col)
                    },
                    x.colour[i][ch],
                    1e-6,
                );
                assert_close(dc[i][ch], numeric, 1e-7, &format!("dL/dc[{i}][{ch}]"));
            }
        }
    }

    #[test]
    fn weights_backward_matches_finite_differences_and_an_opaque_sample_blocks_the_rest() {
        let x = inputs();
        let mut alpha = x.alpha.clone();
        alpha[3] = 1.0;
        let (mut t, mut w) = (vec![0.0; N * RAYS], vec![0.0; N * RAYS]);
        weights_forward(N, &alpha, &mut t, &mut w);
        assert!(
            w[4..N].iter().all(|&w| w < 1e-6),
            "weights behind an opaque sample: {:?}",
            &w[4..N]
        );
        let d_w: Vec<f64> = (0..N * RAYS).map(|k| (k as f64 * 0.37).sin()).collect();
        let mut da = vec![0.0; N * RAYS];
        weights_backward(N, &alpha, &t, &d_w, &mut da);
        for i in 0..N * RAYS {
            let numeric = central_difference(
                |v| {
                    let mut a = alpha.clone();
                    a[i] = v;
                    let (mut t, mut w) = (vec![0.0; N * RAYS], vec![0.0; N * RAYS]);
                    weights_forward(N, &a, &mut t, &mut w);
                    w.iter().zip(&d_w).map(|(w, g)| w * g).sum()
                },
                alpha[i],
                1e-6,
            );
            assert_close(da[i], numeric, 1e-7, &format!("dL/dalpha[{i}]"));
        }
    }
}
