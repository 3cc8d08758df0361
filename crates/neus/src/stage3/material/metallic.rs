//! The metallic–roughness mapping (METHOD.md §3.3): from base colour b, metallic m and dielectric reflectance s_d
//! to the diffuse albedo and the reflectance at normal incidence the shading takes, and its backward.

use nn::Real;

/// The metallic–roughness mapping of one point (METHOD.md §3.3): from base colour b, metallic m and dielectric
/// reflectance s_d, the diffuse albedo a = b(1 − m) and the reflectance at normal incidence F₀ = (1 − m)·s_d + m·b,
/// per channel; returns (a, F₀).
#[inline]
pub fn metallic_forward<T: Real>(base: [T; 3], metallic: T, dielectric_f0: T) -> ([T; 3], [T; 3]) {
    let dielectric = T::ONE - metallic;
    (
        base.map(|b| b * dielectric),
        base.map(|b| dielectric * dielectric_f0 + metallic * b),
    )
}

/// Backward of [`metallic_forward`]: (∂L/∂b, ∂L/∂m, ∂L/∂s_d) from ∂L/∂a and ∂L/∂F₀.
#[inline]
pub fn metallic_backward<T: Real>(
    base: [T; 3],
    metallic: T,
    dielectric_f0: T,
    d_albedo: [T; 3],
    d_f0: [T; 3],
) -> ([T; 3], T, T) {
    let dielectric = T::ONE - metallic;
    let d_base = [0, 1, 2].map(|c| dielectric * d_albedo[c] + metallic * d_f0[c]);
    let (mut d_metallic, mut d_f0_sum) = (T::ZERO, T::ZERO);
    for c in 0..3 {
        d_metallic += (base[c] - dielectric_f0) * d_f0[c] - base[c] * d_albedo[c];
        d_f0_sum += d_f0[c];
    }
    (d_base, d_metallic, dielectric * d_f0_sum)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};

    #[test]
    fn metallic_backward_matches_finite_differences_in_f64() {
        // (b, m, s_d) and the weights on (a, F₀); a metal, a dielectric and a mixture.
        let w = [0.7, -0.4, 0.9, 0.3, 1.1, -0.6];
        for x in [
            [0.9, 0.6, 0.2, 0.95, 0.04],
            [0.3, 0.5, 0.7, 0.05, 0.07],
            [0.5, 0.1, 0.4, 0.5, 0.01],
        ] {
            let loss = |x: &[f64]| {
                let (a, f0) = metallic_forward([x[0], x[1], x[2]], x[3], x[4]);
                (0..3).map(|c| w[c] * a[c] + w[3 + c] * f0[c]).sum::<f64>()
            };
            let (d_b, d_m, d_s) = metallic_backward(
                [x[0], x[1], x[2]],
                x[3],
                x[4],
                [w[0], w[1], w[2]],
                [w[3], w[4], w[5]],
            );
            let analytic = [d_b[0], d_b[1], d_b[2], d_m, d_s];
            assert_grad_close(&analytic, &central_diff(&x, loss), 1e-8, "metallic");
            let (a, f0) = metallic_forward([x[0], x[1], x[2]], x[3], x[4]);
            for c in 0..3 {
                assert!((a[c] - x[c] * (1.0 - x[3])).abs() < 1e-15);
                assert!((f0[c] - (x[4] + x[3] * (x[c] - x[4]))).abs() < 1e-15);
            }
        }
    }
}
