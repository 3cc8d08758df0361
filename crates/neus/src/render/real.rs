//! The scalar type the differentiable render kernels are generic over.
//!
//! Training runs them in `f32`; the gradient tests run the very same code in `f64`, so their central finite
//! differences measure the hand-written backward passes and not float round-off.

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

/// A floating-point scalar (`f32` or `f64`) with the few functions the render kernels need.
pub trait Real:
    Copy
    + Debug
    + Default
    + PartialOrd
    + Send
    + Sync
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// Converts a constant (rounding to the nearest value of `Self`).
    fn lit(x: f64) -> Self;
    /// Widens to `f64` (used for loss sums).
    fn to_f64(self) -> f64;
    /// eˣ.
    fn exp(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// Square root.
    fn sqrt(self) -> Self;
    /// |x|.
    fn abs(self) -> Self;
    /// The larger of two values.
    fn max(self, other: Self) -> Self;
    /// The smaller of two values.
    fn min(self, other: Self) -> Self;
}

macro_rules! impl_real {
    ($t:ty) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            #[inline(always)]
            fn lit(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn exp(self) -> Self {
                <$t>::exp(self)
            }
            #[inline(always)]
            fn ln(self) -> Self {
                <$t>::ln(self)
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                <$t>::max(self, other)
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                <$t>::min(self, other)
            }
        }
    };
}

impl_real!(f32);
impl_real!(f64);

/// The logistic function 1/(1 + e⁻ˣ), written so that neither tail overflows.
#[inline(always)]
pub fn sigmoid<R: Real>(x: R) -> R {
    let e = (-x.abs()).exp();
    let s = R::ONE / (R::ONE + e);
    if x >= R::ZERO { s } else { R::ONE - s }
}

/// ln(1 + eˣ), written so that large |x| neither overflows nor loses precision.
#[inline(always)]
pub fn softplus<R: Real>(x: R) -> R {
    x.max(R::ZERO) + (R::ONE + (-x.abs()).exp()).ln()
}

/// The sign with sign(0) = 0, which is the subgradient PyTorch uses for |x| at 0.
#[inline(always)]
pub fn sign<R: Real>(x: R) -> R {
    if x > R::ZERO {
        R::ONE
    } else if x < R::ZERO {
        -R::ONE
    } else {
        R::ZERO
    }
}

/// A 3-vector dot product.
#[inline(always)]
pub fn dot3<R: Real>(a: [R; 3], b: [R; 3]) -> R {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
pub(crate) mod testing {
    //! Helpers shared by the gradient tests of the render kernels.

    /// Central difference (f(x + h) − f(x − h)) / 2h of a scalar function of one variable in `f64`.
    pub fn central_difference(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    /// Asserts |a − b| ≤ tol·max(1, |a|, |b|) with a message naming what is compared.
    pub fn assert_close(analytic: f64, numeric: f64, tol: f64, what: &str) {
        let scale = 1.0_f64.max(analytic.abs()).max(numeric.abs());
        assert!(
            (analytic - numeric).abs() <= tol * scale,
            "{what}: analytic {analytic} vs finite difference {numeric}"
        );
    }

    /// A small deterministic generator of uniform numbers in [lo, hi) for test inputs.
    pub struct Uniform(rand_pcg::Pcg64);

    impl Uniform {
        /// Seeded generator.
        pub fn new(seed: u64) -> Self {
            use rand::SeedableRng;
            Self(rand_pcg::Pcg64::seed_from_u64(seed))
        }
        /// One draw in [lo, hi).
        pub fn next(&mut self, lo: f64, hi: f64) -> f64 {
            use rand::RngExt;
            lo + (hi - lo) * self.0.random::<f64>()
        }
    }
}
