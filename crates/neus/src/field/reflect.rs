//! The reflection direction the specular head sees (METHOD.md §1.4): n̂ = g/|g|, v = −d, ω_r = 2(v·n̂)n̂ − v.

/// Guards |g| in n̂ = g/|g| against a zero gradient.
const NORM_EPS: f32 = 1e-12;

/// ω_r for ray direction `d` and SDF gradient `g` (unnormalised).
#[inline]
pub fn reflect_forward(d: [f32; 3], g: [f32; 3]) -> [f32; 3] {
    let len = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2])
        .sqrt()
        .max(NORM_EPS);
    let n = g.map(|c| c / len);
    let v = d.map(|c| -c);
    let vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
    [0, 1, 2].map(|a| 2.0 * vn * n[a] - v[a])
}

/// ∂L/∂g from ∂L/∂ω_r (d is a constant of the ray).
#[inline]
pub fn reflect_backward(d: [f32; 3], g: [f32; 3], d_omega: [f32; 3]) -> [f32; 3] {
    let len = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2])
        .sqrt()
        .max(NORM_EPS);
    let n = g.map(|c| c / len);
    let v = d.map(|c| -c);
    let vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
    let un = d_omega[0] * n[0] + d_omega[1] * n[1] + d_omega[2] * n[2];
    // ∂ω_r/∂n̂ applied to u: 2[(v·n̂)u + (u·n̂)v]; then through n̂ = g/|g|: (I − n̂n̂ᵀ)/|g|.
    let d_n = [0, 1, 2].map(|a| 2.0 * (vn * d_omega[a] + un * v[a]));
    let dn_n = d_n[0] * n[0] + d_n[1] * n[1] + d_n[2] * n[2];
    [0, 1, 2].map(|a| (d_n[a] - n[a] * dn_n) / len)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflects_about_the_normal_and_backward_matches_finite_differences() {
        let d = [0.0, 0.0, -1.0];
        let r = reflect_forward(d, [0.0, 0.0, 2.0]);
        assert!(
            (r[2] - 1.0).abs() < 1e-6 && r[0].abs() < 1e-6,
            "head-on reflection returns to the viewer: {r:?}"
        );

        let d = [0.36f32, -0.48, -0.8];
        let g = [0.3f32, 0.9, 1.4];
        let u = [0.7f32, -0.2, 0.45];
        let loss = |g: [f64; 3]| {
            let r = reflect_forward(d, g.map(|c| c as f32));
            (0..3).map(|a| r[a] as f64 * u[a] as f64).sum::<f64>()
        };
        let analytic = reflect_backward(d, g, u);
        for axis in 0..3 {
            let h = 1e-3;
            let mut plus = g.map(|c| c as f64);
            let mut minus = plus;
            plus[axis] += h;
            minus[axis] -= h;
            let numeric = (loss(plus) - loss(minus)) / (2.0 * h);
            assert!(
                (numeric - analytic[axis] as f64).abs() < 1e-3,
                "axis {axis}: {numeric} vs {}",
                analytic[axis]
            );
        }
    }
}
