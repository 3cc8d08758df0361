//! Normals by finite differences on a tetrahedral stencil (as Neuralangelo and instant-nsr-pl do).
//!
//! The SDF is evaluated at the four points x + ε·vᵢ, where vᵢ are the vertices of a regular tetrahedron inscribed in
//! the cube [−1, 1]³. Because Σ vᵢ = 0 and Σ vᵢ vᵢᵀ = 4I,
//!
//! * value  f(x)  ≈ ¼ Σ fᵢ            (exact for affine f, error O(ε²) otherwise),
//! * gradient ∇f(x) ≈ (1/4ε) Σ vᵢ fᵢ  (exact for affine f plus pure squares; the mixed second derivatives leave an
//!   error of ε·(f_yz, f_xz, f_xy), so the step must shrink with the field's finest feature size).
//!
//! Four evaluations give both, and only first-order back-propagation through the field is needed: the backward pass
//! below turns gradients of the loss with respect to (value, gradient) into gradients with respect to the four
//! stencil values, which the caller pushes through the field's ordinary backward.

/// The tetrahedron vertices vᵢ: the corners of [−1, 1]³ with an even number of −1 coordinates.
pub const TETRAHEDRON: [[f32; 3]; 4] = [
    [1.0, -1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [-1.0, 1.0, -1.0],
    [1.0, 1.0, 1.0],
];

/// The four stencil points around `x` for step `eps`.
#[inline]
pub fn stencil_points(x: [f32; 3], eps: f32) -> [[f32; 3]; 4] {
    TETRAHEDRON.map(|v| [x[0] + eps * v[0], x[1] + eps * v[1], x[2] + eps * v[2]])
}

/// Combines the four stencil values into (value, gradient).
#[inline]
pub fn stencil_forward(values: [f32; 4], eps: f32) -> (f32, [f32; 3]) {
    let value = 0.25 * (values[0] + values[1] + values[2] + values[3]);
    let scale = 0.25 / eps;
    let mut gradient = [0.0; 3];
    for (v, f) in TETRAHEDRON.iter().zip(values) {
        for axis in 0..3 {
            gradient[axis] += scale * v[axis] * f;
        }
    }
    (value, gradient)
}

/// Backward of [`stencil_forward`]: from ∂L/∂value and ∂L/∂gradient to ∂L/∂fᵢ.
#[inline]
pub fn stencil_backward(d_value: f32, d_gradient: [f32; 3], eps: f32) -> [f32; 4] {
    let scale = 0.25 / eps;
    TETRAHEDRON.map(|v| {
        0.25 * d_value
            + scale * (v[0] * d_gradient[0] + v[1] * d_gradient[1] + v[2] * d_gradient[2])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quadratic(p: [f32; 3]) -> f64 {
        let (x, y, z) = (p[0] as f64, p[1] as f64, p[2] as f64);
        0.3 * x * x - 0.7 * y * z + 1.1 * z + 0.2 * x * y - 0.5
    }

    #[test]
    fn gradient_error_is_the_mixed_second_derivatives_times_the_step() {
        let x = [0.2_f32, -0.4, 0.35];
        let eps = 1e-2;
        let values = stencil_points(x, eps).map(|p| quadratic(p) as f32);
        let (_, g) = stencil_forward(values, eps);
        let (px, py, pz) = (x[0] as f64, x[1] as f64, x[2] as f64);
        let exact = [0.6 * px + 0.2 * py, -0.7 * pz + 0.2 * px, -0.7 * py + 1.1];
        // Mixed derivatives of `quadratic`: f_yz = −0.7, f_xz = 0, f_xy = 0.2.
        let mixed = [-0.7, 0.0, 0.2];
        let expected: Vec<f64> = (0..3).map(|a| exact[a] + eps as f64 * mixed[a]).collect();
        for axis in 0..3 {
            assert!(
                (g[axis] as f64 - expected[axis]).abs() < 2e-3,
                "axis {axis}: {} vs {}",
                g[axis],
                expected[axis]
            );
        }
    }

    #[test]
    fn backward_matches_finite_differences() {
        let eps = 0.05;
        let values = [0.3_f32, -0.2, 0.1, 0.45];
        let d_value = 0.7;
        let d_gradient = [0.2, -1.3, 0.5];
        let loss = |vals: [f32; 4]| {
            let (v, g) = stencil_forward(vals, eps);
            d_value as f64 * v as f64
                + (0..3)
                    .map(|a| d_gradient[a] as f64 * g[a] as f64)
                    .sum::<f64>()
        };
        let analytic = stencil_backward(d_value, d_gradient, eps);
        for i in 0..4 {
            let h = 1e-3;
            let (mut plus, mut minus) = (values, values);
            plus[i] += h;
            minus[i] -= h;
            let numeric = (loss(plus) - loss(minus)) / (2.0 * h as f64);
            assert!(
                (numeric - analytic[i] as f64).abs() < 1e-3 * (1.0 + numeric.abs()),
                "i={i}"
            );
        }
    }
}
