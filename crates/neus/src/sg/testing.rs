//! Central finite differences in f64 for the gradient tests of the SG kernels.

/// Relative step of the central difference: small enough that the O(h²) truncation error is ~1e-12, large enough
/// that f64 round-off (~1e-16/h) stays near 1e-10.
const RELATIVE_STEP: f64 = 1e-6;

/// ∂f/∂x_i for every i by central differences with a step scaled to |x_i|.
pub fn central_diff(x: &[f64], f: impl Fn(&[f64]) -> f64) -> Vec<f64> {
    let mut p = x.to_vec();
    (0..x.len())
        .map(|i| {
            let h = RELATIVE_STEP * x[i].abs().max(1.0);
            p[i] = x[i] + h;
            let plus = f(&p);
            p[i] = x[i] - h;
            let minus = f(&p);
            p[i] = x[i];
            (plus - minus) / (2.0 * h)
        })
        .collect()
}

/// Asserts |analytic − numeric| ≤ tol·(1 + |numeric|) component-wise, naming the kernel and index on failure.
pub fn assert_grad_close(analytic: &[f64], numeric: &[f64], tol: f64, what: &str) {
    assert_eq!(
        analytic.len(),
        numeric.len(),
        "{what}: gradient lengths differ"
    );
    for (i, (a, n)) in analytic.iter().zip(numeric).enumerate() {
        assert!(
            (a - n).abs() <= tol * (1.0 + n.abs()),
            "{what}: d/dx[{i}] analytic {a:e} vs numeric {n:e}\nanalytic {analytic:?}\nnumeric  {numeric:?}"
        );
    }
}
