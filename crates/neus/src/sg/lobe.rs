//! The spherical Gaussian G(ω; ξ, λ, μ) = μ·exp(λ(ω·ξ − 1)) (METHOD.md §3.1) and its evaluation.

use nn::Real;

use super::vec3::V3;

/// One RGB spherical Gaussian: unit axis ξ, sharpness λ > 0 and RGB amplitude μ.
///
/// The same struct carries the adjoint of a lobe in backward passes (each field then holds ∂L/∂field). Its seven
/// numbers flatten in the order of the raw light parameters of METHOD.md §3.2: axis (3), sharpness (1), amplitude (3).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sg<T> {
    /// Lobe direction ξ (unit for a lobe; unconstrained for an adjoint).
    pub axis: V3<T>,
    /// Sharpness λ.
    pub sharpness: T,
    /// RGB amplitude μ.
    pub amplitude: V3<T>,
}

/// Number of scalars in one lobe (axis 3, sharpness 1, amplitude 3).
pub const LOBE_LEN: usize = 7;

impl<T: Real> Sg<T> {
    /// The all-zero lobe, the starting value of an accumulated adjoint.
    pub const ZERO: Self = Self {
        axis: V3::ZERO,
        sharpness: T::ZERO,
        amplitude: V3::ZERO,
    };

    /// Builds a lobe.
    #[inline]
    pub const fn new(axis: V3<T>, sharpness: T, amplitude: V3<T>) -> Self {
        Self {
            axis,
            sharpness,
            amplitude,
        }
    }

    /// The seven numbers in raw-parameter order.
    #[inline]
    pub fn to_array(&self) -> [T; LOBE_LEN] {
        let (a, m) = (self.axis, self.amplitude);
        [a.x, a.y, a.z, self.sharpness, m.x, m.y, m.z]
    }

    /// Inverse of [`Sg::to_array`].
    #[inline]
    pub fn from_array(p: [T; LOBE_LEN]) -> Self {
        Self::new(V3::new(p[0], p[1], p[2]), p[3], V3::new(p[4], p[5], p[6]))
    }

    /// Field-wise sum, for accumulating adjoints.
    #[inline]
    pub fn accumulate(&mut self, o: &Self) {
        self.axis += o.axis;
        self.sharpness += o.sharpness;
        self.amplitude += o.amplitude;
    }

    /// G(ω) = μ·exp(λ(ω·ξ − 1)) for a unit direction ω.
    #[inline]
    pub fn eval(&self, omega: V3<T>) -> V3<T> {
        self.amplitude * (self.sharpness * (omega.dot(self.axis) - T::ONE)).exp()
    }

    /// Backward of [`Sg::eval`]: the adjoint of (ξ, λ, μ) given `d_out` = ∂L/∂G(ω).
    #[inline]
    pub fn eval_backward(&self, omega: V3<T>, d_out: V3<T>) -> Self {
        let cos_minus_one = omega.dot(self.axis) - T::ONE;
        let falloff = (self.sharpness * cos_minus_one).exp();
        let d_exponent = d_out.dot(self.amplitude) * falloff;
        Self::new(
            omega * (d_exponent * self.sharpness),
            d_exponent * cos_minus_one,
            d_out * falloff,
        )
    }
}

/// Σ_k G_k(ω): the radiance of a lobe set in direction ω.
#[inline]
pub fn eval_sum<T: Real>(lobes: &[Sg<T>], omega: V3<T>) -> V3<T> {
    lobes.iter().fold(V3::ZERO, |acc, l| acc + l.eval(omega))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};

    #[test]
    fn eval_peaks_at_the_axis_and_falls_off() {
        let g = Sg::new(V3::new(0.0f32, 0.0, 1.0), 10.0, V3::new(1.0, 2.0, 3.0));
        assert_eq!(g.eval(V3::new(0.0, 0.0, 1.0)), V3::new(1.0, 2.0, 3.0));
        let side = g.eval(V3::new(1.0, 0.0, 0.0));
        assert!((side.x - (-10.0f32).exp()).abs() < 1e-9);
    }

    #[test]
    fn eval_backward_matches_finite_differences() {
        let g = Sg::new(V3::new(0.2, 0.5, 0.84), 7.5, V3::new(0.3, 1.1, 0.6));
        let omega = V3::new(0.6, 0.0, 0.8);
        let w = V3::new(0.7, -0.4, 1.3);
        let analytic = g.eval_backward(omega, w).to_array();
        let numeric = central_diff(&g.to_array(), |p| {
            Sg::from_array(p.try_into().expect("seven parameters"))
                .eval(omega)
                .dot(w)
        });
        assert_grad_close(&analytic, &numeric, 1e-7, "eval");
    }
}
