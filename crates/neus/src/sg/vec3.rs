//! The 3-vector type the SG kernels are written in, generic over the scalar [`nn::Real`].
//!
//! Every kernel is generic over the scalar so that the hot path runs in `f32` while the gradient tests run the very
//! same code in `f64` (central finite differences need the extra precision). Monomorphisation makes the abstraction
//! free.

use std::ops::{Add, AddAssign, Mul, Neg, Sub};

use nn::Real;

/// A 3-vector: a direction, or an RGB triple (then `x, y, z` = R, G, B).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct V3<T> {
    /// First component (R for colours).
    pub x: T,
    /// Second component (G for colours).
    pub y: T,
    /// Third component (B for colours).
    pub z: T,
}

impl<T: Real> V3<T> {
    /// The zero vector.
    pub const ZERO: Self = Self {
        x: T::ZERO,
        y: T::ZERO,
        z: T::ZERO,
    };

    /// Builds a vector from its components.
    #[inline]
    pub const fn new(x: T, y: T, z: T) -> Self {
        Self { x, y, z }
    }

    /// All three components equal to `v` (a grey colour).
    #[inline]
    pub const fn splat(v: T) -> Self {
        Self { x: v, y: v, z: v }
    }

    /// Dot product.
    #[inline]
    pub fn dot(self, o: Self) -> T {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// Component-wise product (for RGB amplitudes).
    #[inline]
    pub fn mul_elem(self, o: Self) -> Self {
        Self::new(self.x * o.x, self.y * o.y, self.z * o.z)
    }

    /// Euclidean length.
    #[inline]
    pub fn length(self) -> T {
        self.dot(self).sqrt()
    }

    /// Applies `f` to every component.
    #[inline]
    pub fn map(self, f: impl Fn(T) -> T) -> Self {
        Self::new(f(self.x), f(self.y), f(self.z))
    }

    /// Components as an array.
    #[inline]
    pub fn to_array(self) -> [T; 3] {
        [self.x, self.y, self.z]
    }

    /// Builds a vector from an array.
    #[inline]
    pub fn from_array(a: [T; 3]) -> Self {
        Self::new(a[0], a[1], a[2])
    }

    /// Every component clamped to [0, 1] (the renderer's clamp of a summed radiance).
    #[inline]
    pub fn clamp_unit(self) -> Self {
        self.map(|c| c.max(T::ZERO).min(T::ONE))
    }

    /// Backward of [`V3::clamp_unit`] given its output `self`: `d_out` passes where the output lies strictly inside
    /// (0, 1) and is stopped where the clamp was active.
    #[inline]
    pub fn clamp_unit_backward(self, d_out: Self) -> Self {
        let pass = |o: T, d: T| {
            if o > T::ZERO && o < T::ONE {
                d
            } else {
                T::ZERO
            }
        };
        Self::new(
            pass(self.x, d_out.x),
            pass(self.y, d_out.y),
            pass(self.z, d_out.z),
        )
    }
}

impl<T: Real> Add for V3<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl<T: Real> Sub for V3<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl<T: Real> Neg for V3<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y, -self.z)
    }
}

impl<T: Real> Mul<T> for V3<T> {
    type Output = Self;
    #[inline]
    fn mul(self, s: T) -> Self {
        Self::new(self.x * s, self.y * s, self.z * s)
    }
}

impl<T: Real> AddAssign for V3<T> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        self.x += o.x;
        self.y += o.y;
        self.z += o.z;
    }
}

impl From<glam::Vec3> for V3<f32> {
    #[inline]
    fn from(v: glam::Vec3) -> Self {
        Self::new(v.x, v.y, v.z)
    }
}

impl From<V3<f32>> for glam::Vec3 {
    #[inline]
    fn from(v: V3<f32>) -> Self {
        glam::Vec3::new(v.x, v.y, v.z)
    }
}

impl From<glam::DVec3> for V3<f64> {
    #[inline]
    fn from(v: glam::DVec3) -> Self {
        Self::new(v.x, v.y, v.z)
    }
}

/// Guard added to a norm before dividing by it, as the reference code does (`TINY_NUMBER`), so a zero raw axis
/// gives a zero direction instead of NaN.
pub const NORMALIZE_EPS: f64 = 1e-6;

/// x/(|x| + ε) with ε = [`NORMALIZE_EPS`]: the one normalisation used for every axis in the SG code.
#[inline]
pub fn normalize<T: Real>(x: V3<T>) -> V3<T> {
    x * (T::ONE / (x.length() + T::from_f64(NORMALIZE_EPS)))
}

/// Backward of [`normalize`]: the gradient w.r.t. `x` given `d_out`, the gradient w.r.t. x/(|x| + ε).
#[inline]
pub fn normalize_backward<T: Real>(x: V3<T>, d_out: V3<T>) -> V3<T> {
    let m = x.length();
    let denom = m + T::from_f64(NORMALIZE_EPS);
    if m == T::ZERO {
        return d_out * (T::ONE / denom);
    }
    // d/dx [x/(m+ε)] = I/(m+ε) − x xᵀ/(m (m+ε)²)
    d_out * (T::ONE / denom) - x * (x.dot(d_out) / (m * denom * denom))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};

    #[test]
    fn normalize_backward_matches_finite_differences() {
        let x = V3::new(0.3, -1.2, 0.7);
        let w = V3::new(0.5, 0.25, -0.8);
        let analytic = normalize_backward(x, w).to_array();
        let numeric = central_diff(&x.to_array(), |p| {
            normalize(V3::from_array([p[0], p[1], p[2]])).dot(w)
        });
        assert_grad_close(&analytic, &numeric, 1e-7, "normalize");
    }

    #[test]
    fn normalize_gives_unit_length_and_handles_zero() {
        let n = normalize(V3::new(3.0f32, 4.0, 0.0));
        assert!((n.length() - 1.0).abs() < 1e-5);
        assert_eq!(normalize(V3::<f32>::ZERO), V3::ZERO);
    }
}
