//! Full-sphere integral ("energy") of a spherical Gaussian and the SG inner product (METHOD.md §3.1 item 2).

use nn::Real;

use super::lobe::Sg;
use super::product::{product, product_backward};
use super::vec3::V3;

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// ∫_{S²} G dω = 2πμ/λ·(1 − e^{−2λ}), per RGB channel. The light initialisation normalises with it.
#[inline]
pub fn sphere_integral<T: Real>(g: &Sg<T>) -> V3<T> {
    let lambda = g.sharpness;
    g.amplitude * (T::from_f64(TWO_PI) / lambda * (T::ONE - (-T::from_f64(2.0) * lambda).exp()))
}

/// Backward of [`sphere_integral`] (the axis gets no gradient: the integral does not depend on it).
#[inline]
pub fn sphere_integral_backward<T: Real>(g: &Sg<T>, d_out: V3<T>) -> Sg<T> {
    let lambda = g.sharpness;
    let two = T::from_f64(2.0);
    let decay = (-two * lambda).exp();
    let two_pi = T::from_f64(TWO_PI);
    let per_amplitude = two_pi / lambda * (T::ONE - decay);
    // d/dλ [(1 − e^{−2λ})/λ] = 2e^{−2λ}/λ − (1 − e^{−2λ})/λ²
    let d_per_amplitude = two_pi * (two * decay / lambda - (T::ONE - decay) / (lambda * lambda));
    Sg::new(
        V3::ZERO,
        d_out.dot(g.amplitude) * d_per_amplitude,
        d_out * per_amplitude,
    )
}

/// ⟨G₁, G₂⟩ = ∫ G₁G₂ dω = 2πμ₃/λ₃·(1 − e^{−2λ₃}) with (ξ₃, λ₃, μ₃) = [`product`]`(a, b)`.
#[inline]
pub fn inner_product<T: Real>(a: &Sg<T>, b: &Sg<T>) -> V3<T> {
    sphere_integral(&product(a, b))
}

/// Backward of [`inner_product`]: the adjoints of `a` and `b`.
#[inline]
pub fn inner_product_backward<T: Real>(a: &Sg<T>, b: &Sg<T>, d_out: V3<T>) -> (Sg<T>, Sg<T>) {
    let d_product = sphere_integral_backward(&product(a, b), d_out);
    product_backward(a, b, &d_product)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};
    use crate::sg::vec3::normalize;

    fn lobe(p: &[f64]) -> Sg<f64> {
        Sg::from_array(p.try_into().expect("seven parameters"))
    }

    /// Midpoint quadrature in (cos θ, φ) about +z, exact enough to check the closed forms.
    fn quadrature(f: impl Fn(V3<f64>) -> V3<f64>) -> V3<f64> {
        let (nu, nphi) = (2000, 400);
        let mut sum = V3::ZERO;
        for i in 0..nu {
            let z = -1.0 + (i as f64 + 0.5) * 2.0 / nu as f64;
            let r = (1.0 - z * z).sqrt();
            for j in 0..nphi {
                let (s, c) = ((j as f64 + 0.5) * TWO_PI / nphi as f64).sin_cos();
                sum += f(V3::new(r * c, r * s, z));
            }
        }
        sum * (2.0 / nu as f64 * TWO_PI / nphi as f64)
    }

    #[test]
    fn sphere_integral_matches_quadrature() {
        let g = Sg::new(
            normalize(V3::new(0.2, -0.4, 0.9)),
            6.0,
            V3::new(1.0, 0.5, 2.0),
        );
        let closed = sphere_integral(&g);
        let numeric = quadrature(|w| g.eval(w));
        assert!(
            (closed.x - numeric.x).abs() < 1e-4 * closed.x,
            "{closed:?} vs {numeric:?}"
        );
        assert!((closed.z - numeric.z).abs() < 1e-4 * closed.z);
    }

    #[test]
    fn inner_product_matches_quadrature() {
        let a = Sg::new(
            normalize(V3::new(0.2, -0.4, 0.9)),
            3.0,
            V3::new(1.0, 0.5, 2.0),
        );
        let b = Sg::new(
            normalize(V3::new(-0.3, 0.1, 0.8)),
            9.0,
            V3::new(0.4, 1.5, 0.2),
        );
        let closed = inner_product(&a, &b);
        let numeric = quadrature(|w| a.eval(w).mul_elem(b.eval(w)));
        for (c, n) in closed.to_array().iter().zip(numeric.to_array()) {
            assert!((c - n).abs() < 1e-4 * c, "{c} vs {n}");
        }
    }

    #[test]
    fn sphere_integral_backward_matches_finite_differences() {
        let p = [0.1, 0.2, 0.97, 2.5, 0.7, 1.3, 0.4];
        let w = V3::new(0.3, -0.8, 0.5);
        let analytic = sphere_integral_backward(&lobe(&p), w).to_array();
        let numeric = central_diff(&p, |q| sphere_integral(&lobe(q)).dot(w));
        assert_grad_close(&analytic, &numeric, 1e-7, "sphere_integral");
    }

    #[test]
    fn inner_product_backward_matches_finite_differences() {
        let pa = [0.3, 0.2, 1.1, 3.0, 1.0, 0.5, 2.0];
        let pb = [-0.2, 0.9, 0.7, 15.0, 0.3, 0.7, 0.2];
        let w = V3::new(0.3, -0.8, 0.5);
        let (da, db) = inner_product_backward(&lobe(&pa), &lobe(&pb), w);
        let na = central_diff(&pa, |q| inner_product(&lobe(q), &lobe(&pb)).dot(w));
        let nb = central_diff(&pb, |q| inner_product(&lobe(&pa), &lobe(q)).dot(w));
        assert_grad_close(&da.to_array(), &na, 1e-6, "inner_product d/da");
        assert_grad_close(&db.to_array(), &nb, 1e-6, "inner_product d/db");
    }
}
