//! Secondary directions about a surface normal (METHOD.md §2.2, IndiSG's sampler): θ ~ U[0, 2π), z ~ U[0, 0.95),
//! φ = asin z, ω = U cosθ sinφ + V sinθ sinφ + n cosφ. sin φ is uniform, so the polar angle stays below
//! asin 0.95 ≈ 71.8°.
//!
//! The tangent frame uses the helper axis e_x, or e_z when |n_x| > [`HELPER_SWITCH`] (METHOD.md §5 item 8: the
//! reference's e_x frame degenerates for n ∥ e_x; elsewhere the frames agree).

use rand::RngExt;

/// Secondary directions per surface point (METHOD.md §2.2).
pub const DIRECTIONS_PER_POINT: usize = 4;
/// Upper bound of z = sin φ.
pub const MAX_SIN_POLAR: f32 = 0.95;
/// |n_x| above which the helper axis switches from e_x to e_z.
pub const HELPER_SWITCH: f32 = 0.9;
/// Added to the norms of the frame vectors (METHOD.md §2.2).
const FRAME_EPS: f32 = 1e-6;

/// Unit tangents (U, V) with U = normalise(h × n), V = normalise(n × U) for the helper axis h.
pub fn tangent_frame(n: [f32; 3]) -> ([f32; 3], [f32; 3]) {
    let helper = if n[0].abs() > HELPER_SWITCH {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    let u = normalise(cross(helper, n));
    let v = normalise(cross(n, u));
    (u, v)
}

/// The direction for the uniform numbers (u_θ, u_z) ∈ [0, 1)² about the unit normal `n`.
pub fn hemisphere_direction(n: [f32; 3], u_theta: f32, u_z: f32) -> [f32; 3] {
    let (u, v) = tangent_frame(n);
    let theta = std::f32::consts::TAU * u_theta;
    let sin_phi = MAX_SIN_POLAR * u_z;
    let cos_phi = (1.0 - sin_phi * sin_phi).sqrt();
    let (a, b) = (theta.cos() * sin_phi, theta.sin() * sin_phi);
    [0, 1, 2].map(|i| u[i] * a + v[i] * b + n[i] * cos_phi)
}

/// Appends `count` random directions about `n` to `out`.
pub fn sample_directions(
    n: [f32; 3],
    count: usize,
    rng: &mut impl rand::Rng,
    out: &mut Vec<[f32; 3]>,
) {
    for _ in 0..count {
        let (a, b) = (rng.random::<f32>(), rng.random::<f32>());
        out.push(hemisphere_direction(n, a, b));
    }
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalise(a: [f32; 3]) -> [f32; 3] {
    let norm = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt() + FRAME_EPS;
    a.map(|c| c / norm)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    #[test]
    fn frames_are_orthonormal_even_along_the_helper_axis() {
        for n in [
            [1.0f32, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.6, 0.0, -0.8],
            [0.48, 0.6, 0.64],
        ] {
            let (u, v) = tangent_frame(n);
            for (a, b, want) in [
                (u, u, 1.0),
                (v, v, 1.0),
                (u, v, 0.0),
                (u, n, 0.0),
                (v, n, 0.0),
            ] {
                assert!((dot(a, b) - want).abs() < 1e-5, "n={n:?} u={u:?} v={v:?}");
            }
        }
    }

    #[test]
    fn sin_of_the_polar_angle_is_uniform_below_0_95() {
        let n = [0.0f32, 0.6, 0.8];
        let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
        let mut dirs = Vec::new();
        sample_directions(n, 20_000, &mut rng, &mut dirs);
        let mut below_half = 0;
        for d in &dirs {
            assert!((dot(*d, *d) - 1.0).abs() < 1e-5);
            let cos = dot(*d, n);
            let sin = (1.0 - cos * cos).max(0.0).sqrt();
            assert!(cos > 0.0 && sin <= MAX_SIN_POLAR + 1e-4, "{d:?}");
            below_half += usize::from(sin < 0.5);
        }
        // P(sin φ < 0.5) = 0.5/0.95.
        let fraction = below_half as f32 / dirs.len() as f32;
        assert!((fraction - 0.5 / 0.95).abs() < 0.015, "{fraction}");
        // The azimuth is uniform: the mean tangential component vanishes.
        let mean: [f32; 3] =
            [0, 1, 2].map(|a| dirs.iter().map(|d| d[a]).sum::<f32>() / dirs.len() as f32);
        let tangential = [0, 1, 2].map(|a| mean[a] - dot(mean, n) * n[a]);
        assert!(dot(tangential, tangential).sqrt() < 0.02, "{tangential:?}");
    }
}
