//! Scalar helpers of the differentiable render kernels, generic over [`nn::Real`].
//!
//! Training runs the kernels in `f32`; the gradient tests run the very same code in `f64`, so their central finite
//! differences measure the hand-written backward passes and not float round-off.

use nn::Real;

/// The logistic function 1/(1 + e⁻ˣ), written so that neither tail overflows.
#[inline(always)]
pub fn sigmoid<R: Real>(x: R) -> R {
    let e = (-x.abs()).exp();
    let s = R::ONE / (R::ONE + e);
    if x >= R::ZERO { s } else { R::ONE - s }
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
