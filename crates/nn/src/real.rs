//! The scalar type of every kernel: `f32` for training, `f64` for finite-difference gradient tests.
//!
//! Kernels are written once, generic over [`Real`]. The `f32` implementation of the transcendental functions is a
//! branch-free polynomial, so loops over activations vectorise (libm calls would not, and would dominate the
//! Softplus layers of the paper's SDF network); `f64` uses the standard library so tests check the mathematics.

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A floating-point scalar the kernels are generic over.
pub trait Real:
    Copy
    + Send
    + Sync
    + Default
    + Debug
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// Conversion from f64 (rounding for f32).
    fn from_f64(x: f64) -> Self;
    /// Conversion to f64.
    fn to_f64(self) -> f64;
    /// `self * a + b`; fused when `FUSED` (only pass true where the FMA instruction is enabled: otherwise it is a
    /// library call), plain multiply-add otherwise.
    fn mul_add_opt<const FUSED: bool>(self, a: Self, b: Self) -> Self;
    /// e^self.
    fn exp(self) -> Self;
    /// ln(1 + e^self), without overflow; its polynomials use fused multiply-adds when `FUSED` (the rule of
    /// [`Real::mul_add_opt`]).
    fn softplus<const FUSED: bool>(self) -> Self;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Largest integer not above self.
    fn floor(self) -> Self;
    /// The larger of two values.
    fn max(self, other: Self) -> Self;
    /// The smaller of two values.
    fn min(self, other: Self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// 2^self.
    fn exp2(self) -> Self;
    /// d|x|/dx with the value 0 at 0 (the subgradient autograd frameworks use for |x| at 0).
    #[inline(always)]
    fn abs_derivative(self) -> Self {
        if self > Self::ZERO {
            Self::ONE
        } else if self < Self::ZERO {
            -Self::ONE
        } else {
            Self::ZERO
        }
    }
}

/// Largest argument of the f32 exponential before it would overflow.
const F32_EXP_MAX: f32 = 88.0;
/// Smallest argument of the f32 exponential before its result would be denormal.
const F32_EXP_MIN: f32 = -87.0;
/// 1.5 · 2^23: adding it rounds an f32 of magnitude below 2^22 to an integer held in the low mantissa bits.
const ROUND_MAGIC: f32 = 12_582_912.0;
/// ln 2 split in a part exact in f32 and a remainder (Cody–Waite range reduction).
const LN2_HI: f32 = 0.693_145_75;
const LN2_LO: f32 = 1.428_606_8e-6;

/// e^x for f32 by range reduction x = n·ln2 + r, |r| ≤ ln2/2, and a degree-6 Taylor polynomial (relative error
/// below 2e-7). Branch-free so that a loop over it vectorises; `FUSED` as in [`Real::mul_add_opt`].
#[inline(always)]
pub fn exp_f32<const FUSED: bool>(x: f32) -> f32 {
    const TAYLOR: [f32; 7] = [
        1.0,
        1.0,
        1.0 / 2.0,
        1.0 / 6.0,
        1.0 / 24.0,
        1.0 / 120.0,
        1.0 / 720.0,
    ];
    let x = x.clamp(F32_EXP_MIN, F32_EXP_MAX);
    let t = x.mul_add_opt::<FUSED>(std::f32::consts::LOG2_E, ROUND_MAGIC);
    let n_int = t.to_bits() as i32 - ROUND_MAGIC.to_bits() as i32;
    let n = t - ROUND_MAGIC;
    let r = (-n).mul_add_opt::<FUSED>(LN2_LO, (-n).mul_add_opt::<FUSED>(LN2_HI, x));
    let p = horner::<FUSED>(&TAYLOR, r);
    let scale = f32::from_bits(((n_int + 127) as u32) << 23);
    p * scale
}

/// ln(1 + u) for u in [0, 1] as u·q(u), q of degree 8 fitted to ln(1 + u)/u for relative error (3e-8 in exact
/// arithmetic, below 2e-7 evaluated in f32). No division: the atanh series in s = u/(2 + u) it replaces stalled on
/// one, and that made Softplus the largest single cost of a stage-1 step.
#[inline(always)]
fn ln_1p_unit_f32<const FUSED: bool>(u: f32) -> f32 {
    const Q: [f32; 9] = [
        0.999_999_94,
        -0.499_994_9,
        0.333_190_77,
        -0.248_428_75,
        0.191_056_9,
        -0.136_627_3,
        0.078_221_27,
        -0.029_503_066,
        0.005_232_301,
    ];
    u * horner::<FUSED>(&Q, u)
}

/// Σ c_k x^k by Horner's rule (`coefficients` from the constant term up).
#[inline(always)]
fn horner<const FUSED: bool>(coefficients: &[f32], x: f32) -> f32 {
    let (&top, rest) = coefficients
        .split_last()
        .expect("a polynomial has a coefficient");
    rest.iter()
        .rev()
        .fold(top, |acc, &c| acc.mul_add_opt::<FUSED>(x, c))
}

impl Real for f32 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    #[inline(always)]
    fn from_f64(x: f64) -> Self {
        x as f32
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self as f64
    }
    #[inline(always)]
    fn mul_add_opt<const FUSED: bool>(self, a: Self, b: Self) -> Self {
        if FUSED {
            self.mul_add(a, b)
        } else {
            self * a + b
        }
    }
    #[inline(always)]
    fn exp(self) -> Self {
        exp_f32::<false>(self)
    }
    #[inline(always)]
    fn softplus<const FUSED: bool>(self) -> Self {
        self.max(0.0) + ln_1p_unit_f32::<FUSED>(exp_f32::<FUSED>(-self.abs()))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn sin(self) -> Self {
        f32::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        f32::cos(self)
    }
    #[inline(always)]
    fn floor(self) -> Self {
        f32::floor(self)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        if self > other { self } else { other }
    }
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        if self < other { self } else { other }
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f32::abs(self)
    }
    #[inline(always)]
    fn ln(self) -> Self {
        f32::ln(self)
    }
    #[inline(always)]
    fn exp2(self) -> Self {
        f32::exp2(self)
    }
}

impl Real for f64 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    #[inline(always)]
    fn from_f64(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline(always)]
    fn mul_add_opt<const FUSED: bool>(self, a: Self, b: Self) -> Self {
        self * a + b
    }
    fn exp(self) -> Self {
        f64::exp(self)
    }
    fn softplus<const FUSED: bool>(self) -> Self {
        self.max(0.0) + (-self.abs()).exp().ln_1p()
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn floor(self) -> Self {
        f64::floor(self)
    }
    fn max(self, other: Self) -> Self {
        f64::max(self, other)
    }
    fn min(self, other: Self) -> Self {
        f64::min(self, other)
    }
    fn abs(self) -> Self {
        f64::abs(self)
    }
    fn ln(self) -> Self {
        f64::ln(self)
    }
    fn exp2(self) -> Self {
        f64::exp2(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f32_exp_and_softplus_match_f64() {
        fn worst_errors<const FUSED: bool>() -> (f64, f64) {
            let mut worst_exp = 0.0f64;
            let mut worst_sp = 0.0f64;
            for i in -8000..=8000 {
                let x = i as f32 * 0.01;
                let e = (x as f64).exp();
                worst_exp = worst_exp.max(((exp_f32::<FUSED>(x) as f64) - e).abs() / e);
                let sp = (x as f64).softplus::<false>();
                let got = x.softplus::<FUSED>() as f64;
                worst_sp = worst_sp.max((got - sp).abs() / sp.max(1e-30));
            }
            (worst_exp, worst_sp)
        }
        for (fused, (worst_exp, worst_sp)) in [
            (false, worst_errors::<false>()),
            (true, worst_errors::<true>()),
        ] {
            assert!(
                worst_exp < 4e-7,
                "exp relative error {worst_exp} (fused {fused})"
            );
            assert!(
                worst_sp < 4e-7,
                "softplus relative error {worst_sp} (fused {fused})"
            );
        }
    }
}
