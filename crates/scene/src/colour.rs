//! The sRGB transfer curve (METHOD.md §0, "Eq. 6") and its inverse and derivative.
//!
//! Linear RGB is used everywhere inside the program; sRGB appears only at image I/O and where the method applies
//! the curve to a rendered colour.

/// Below this linear value the curve is the straight segment 12.92·x.
const LINEAR_KNEE: f32 = 0.003_130_8;
/// Below this encoded value the inverse curve is the straight segment y/12.92.
const ENCODED_KNEE: f32 = 0.040_45;

/// Linear → sRGB, not clipped: γ(x) = 12.92x for x ≤ 0.0031308, else 1.055·max(x, ε)^(1/2.4) − 0.055.
#[inline]
pub fn linear_to_srgb(x: f32) -> f32 {
    if x <= LINEAR_KNEE {
        12.92 * x
    } else {
        1.055 * x.max(f32::EPSILON).powf(1.0 / 2.4) - 0.055
    }
}

/// dγ/dx of [`linear_to_srgb`].
#[inline]
pub fn linear_to_srgb_derivative(x: f32) -> f32 {
    if x <= LINEAR_KNEE {
        12.92
    } else {
        1.055 / 2.4 * x.max(f32::EPSILON).powf(1.0 / 2.4 - 1.0)
    }
}

/// sRGB → linear: y/12.92 for y ≤ 0.04045, else ((y + 0.055)/1.055)^2.4.
#[inline]
pub fn srgb_to_linear(y: f32) -> f32 {
    if y <= ENCODED_KNEE {
        y / 12.92
    } else {
        ((y + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_round_trips_and_derivative_matches_finite_differences() {
        for i in 0..=1000 {
            let x = i as f32 / 1000.0;
            assert!(
                (srgb_to_linear(linear_to_srgb(x)) - x).abs() < 2e-6,
                "round trip at {x}"
            );
        }
        for &x in &[0.001_f64, 0.01, 0.2, 0.5, 0.9] {
            let h = 1e-4;
            let f = |v: f64| linear_to_srgb(v as f32) as f64;
            let numeric = (f(x + h) - f(x - h)) / (2.0 * h);
            let analytic = linear_to_srgb_derivative(x as f32) as f64;
            assert!(
                (numeric - analytic).abs() < 1e-2 * analytic.abs(),
                "x={x}: {numeric} vs {analytic}"
            );
        }
    }
}
