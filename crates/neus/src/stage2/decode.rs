//! The indirect-illumination output decoding (METHOD.md §2.1): 144 raw numbers = 24 lobes × (θ, φ, sharpness, RGB),
//! θ = 2π·sigmoid(o₀), φ = 2π·sigmoid(o₁), ξ = (cosθ sinφ, sinθ sinφ, cosφ), λ = 30·sigmoid(o₂) + 0.1,
//! μ = ReLU(o₃..₅); L_ind(ω) = Σ_k μ_k exp(λ_k(ω·ξ_k − 1)). Forward and backward, generic over the scalar.
//!
//! Initialisation (not in METHOD.md): with near-zero raw outputs every lobe decodes to θ = φ = π, the axis −z, so
//! every upward-facing point starts with radiance ≈ e⁻³⁰ in all sampled directions and a vanishing gradient; the
//! indirect field then never learns there. [`initial_output_bias`] sets the last layer's bias so the 24 axes start on
//! a Fibonacci sphere (as the stage-3 light does) with a small positive amplitude.

use nn::Real;

use crate::render::math::sigmoid;
use crate::sg::{Sg, V3};

/// Lobes per point.
pub const INDIRECT_LOBES: usize = 24;
/// Raw outputs per lobe.
pub const RAW_PER_LOBE: usize = 6;
/// Raw outputs of the indirect field.
pub const INDIRECT_RAW: usize = INDIRECT_LOBES * RAW_PER_LOBE;
/// λ = SHARPNESS_SCALE·sigmoid(o₂) + SHARPNESS_MIN.
const SHARPNESS_SCALE: f64 = 30.0;
/// Smallest sharpness.
const SHARPNESS_MIN: f64 = 0.1;
/// θ and φ span [0, 2π].
const ANGLE_SCALE: f64 = std::f64::consts::TAU;

/// Amplitude of every lobe at initialisation (the ReLU passes it, so the amplitude gradient is live).
const INITIAL_AMPLITUDE: f64 = 0.05;
/// Keeps the initial sigmoid targets inside (0, 1) so their logits are finite.
const LOGIT_MARGIN: f64 = 1e-3;

/// The raw outputs whose lobes have Fibonacci-sphere axes, the middle sharpness (sigmoid(0)) and amplitude
/// [`INITIAL_AMPLITUDE`]: the indirect MLP's last-layer bias at initialisation (module docs).
pub fn initial_output_bias() -> Vec<f32> {
    let logit = |p: f64| {
        let p = p.clamp(LOGIT_MARGIN, 1.0 - LOGIT_MARGIN);
        (p / (1.0 - p)).ln()
    };
    crate::sg::light::fibonacci_sphere(INDIRECT_LOBES)
        .into_iter()
        .flat_map(|axis| {
            let theta = axis.y.atan2(axis.x).rem_euclid(ANGLE_SCALE);
            let phi = axis.z.clamp(-1.0, 1.0).acos();
            [
                logit(theta / ANGLE_SCALE),
                logit(phi / ANGLE_SCALE),
                0.0,
                INITIAL_AMPLITUDE,
                INITIAL_AMPLITUDE,
                INITIAL_AMPLITUDE,
            ]
            .map(|v| v as f32)
        })
        .collect()
}

/// One lobe from its six raw outputs.
#[inline]
pub fn decode_lobe<T: Real>(raw: &[T]) -> Sg<T> {
    let theta = T::from_f64(ANGLE_SCALE) * sigmoid(raw[0]);
    let phi = T::from_f64(ANGLE_SCALE) * sigmoid(raw[1]);
    let axis = V3::new(theta.cos() * phi.sin(), theta.sin() * phi.sin(), phi.cos());
    let sharpness = T::from_f64(SHARPNESS_SCALE) * sigmoid(raw[2]) + T::from_f64(SHARPNESS_MIN);
    let relu = |x: T| x.max(T::ZERO);
    Sg::new(
        axis,
        sharpness,
        V3::new(relu(raw[3]), relu(raw[4]), relu(raw[5])),
    )
}

/// Backward of [`decode_lobe`]: ∂L/∂raw from the lobe adjoint `d`.
#[inline]
pub fn decode_lobe_backward<T: Real>(raw: &[T], d: &Sg<T>) -> [T; RAW_PER_LOBE] {
    let (s0, s1, s2) = (sigmoid(raw[0]), sigmoid(raw[1]), sigmoid(raw[2]));
    let scale = T::from_f64(ANGLE_SCALE);
    let (theta, phi) = (scale * s0, scale * s1);
    let (ct, st, cp, sp) = (theta.cos(), theta.sin(), phi.cos(), phi.sin());
    let d_theta = d.axis.dot(V3::new(-st * sp, ct * sp, T::ZERO));
    let d_phi = d.axis.dot(V3::new(ct * cp, st * cp, -sp));
    let pass = |x: T, g: T| if x > T::ZERO { g } else { T::ZERO };
    [
        d_theta * scale * s0 * (T::ONE - s0),
        d_phi * scale * s1 * (T::ONE - s1),
        d.sharpness * T::from_f64(SHARPNESS_SCALE) * s2 * (T::ONE - s2),
        pass(raw[3], d.amplitude.x),
        pass(raw[4], d.amplitude.y),
        pass(raw[5], d.amplitude.z),
    ]
}

/// L_ind(ω) of one point from its `INDIRECT_RAW` raw outputs.
#[inline]
pub fn indirect_radiance<T: Real>(raw: &[T], omega: V3<T>) -> V3<T> {
    raw.chunks_exact(RAW_PER_LOBE)
        .fold(V3::ZERO, |acc, r| acc + decode_lobe(r).eval(omega))
}

/// Backward of [`indirect_radiance`]: adds ∂L/∂raw into `d_raw` given ∂L/∂L_ind = `d_out`.
#[inline]
pub fn indirect_radiance_backward<T: Real>(raw: &[T], omega: V3<T>, d_out: V3<T>, d_raw: &mut [T]) {
    for (r, dr) in raw
        .chunks_exact(RAW_PER_LOBE)
        .zip(d_raw.chunks_exact_mut(RAW_PER_LOBE))
    {
        let lobe = decode_lobe(r);
        let d_lobe = lobe.eval_backward(omega, d_out);
        for (a, b) in dr.iter_mut().zip(decode_lobe_backward(r, &d_lobe)) {
            *a += b;
        }
    }
}

/// The decoded lobes of one point (for shading and images).
pub fn decode_lobes<T: Real>(raw: &[T]) -> Vec<Sg<T>> {
    raw.chunks_exact(RAW_PER_LOBE).map(decode_lobe).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};

    fn raw_inputs() -> Vec<f64> {
        // Amplitude logits kept away from the ReLU kink so the central difference is smooth.
        (0..INDIRECT_RAW)
            .map(|i| {
                let x = ((i * 37 % 101) as f64 / 101.0 - 0.5) * 3.0;
                if i % RAW_PER_LOBE >= 3 && x.abs() < 0.05 {
                    x + 0.2
                } else {
                    x
                }
            })
            .collect()
    }

    #[test]
    fn decoded_lobes_have_unit_axes_and_the_documented_ranges() {
        let raw = raw_inputs();
        for lobe in decode_lobes(&raw) {
            assert!((lobe.axis.length() - 1.0).abs() < 1e-12);
            assert!(lobe.sharpness > 0.1 && lobe.sharpness < 30.1);
            assert!(lobe.amplitude.x >= 0.0 && lobe.amplitude.y >= 0.0 && lobe.amplitude.z >= 0.0);
        }
        // sigmoid(0) = 1/2: θ = π, φ = π gives the axis (0, 0, −1); λ = 15.1.
        let lobe = decode_lobe(&[0.0f64, 0.0, 0.0, 1.0, -1.0, 2.0]);
        assert!((lobe.axis.z + 1.0).abs() < 1e-12 && lobe.axis.x.abs() < 1e-12);
        assert!((lobe.sharpness - 15.1).abs() < 1e-12);
        assert_eq!(lobe.amplitude, V3::new(1.0, 0.0, 2.0));
    }

    #[test]
    fn the_initial_bias_spreads_the_axes_over_the_sphere() {
        let bias: Vec<f64> = initial_output_bias().iter().map(|&v| v as f64).collect();
        let lobes = decode_lobes(&bias);
        let fibonacci = crate::sg::light::fibonacci_sphere(INDIRECT_LOBES);
        for (lobe, axis) in lobes.iter().zip(&fibonacci) {
            // The logit margin moves the two polar lobes by at most ~2π·1e-3.
            assert!(lobe.axis.dot(*axis) > 0.9999, "{lobe:?} vs {axis:?}");
            assert!((lobe.amplitude.x - INITIAL_AMPLITUDE).abs() < 1e-7);
        }
        // Every direction now sees some radiance: the closest axis is never far.
        for omega in crate::sg::light::fibonacci_sphere(500) {
            assert!(indirect_radiance(&bias, omega).x > 1e-3, "{omega:?}");
        }
    }

    #[test]
    fn radiance_backward_matches_central_differences() {
        let raw = raw_inputs();
        let omega = V3::new(0.36f64, -0.48, 0.8);
        let weights = V3::new(0.7, -1.3, 0.4);
        let loss = |r: &[f64]| indirect_radiance(r, omega).dot(weights);
        let mut analytic = vec![0.0; INDIRECT_RAW];
        indirect_radiance_backward(&raw, omega, weights, &mut analytic);
        let numeric = central_diff(&raw, loss);
        assert_grad_close(&analytic, &numeric, 1e-6, "indirect radiance");
    }
}
