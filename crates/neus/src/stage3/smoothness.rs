//! Material smoothness prior: the materials at a surface point and at a nearby jittered point should agree.
//!
//! L_smooth = (1/n) Σ_i [ (1/3) Σ_c |a_i,c − a'_i,c| + |r_i − r'_i| + |s_i − s'_i| ], where a', r', s' are the
//! materials at x_i + ε_i, ε_i ~ N(0, σ²I) (the jitter of nvdiffrec and NeRFactor). The paper's configuration
//! has no such term (IndiSG's latent smoothness is disabled in Factored-NeuS, METHOD.md §3.6); the `fast` preset
//! uses it because a hash-grid material field fits pixel noise and shading errors of the frozen geometry as
//! high-frequency albedo and roughness speckle that the paper's smooth γ₁₀ MLP cannot represent.
//! The gradient of |u| is sign(u) (0 at u = 0).

use super::material::MaterialSamples;

/// Gradients of [`smoothness_loss`] with respect to the materials of both passes (already weighted).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SmoothnessGrad {
    /// ∂L/∂a at the surface points.
    pub albedo: Vec<[f32; 3]>,
    /// ∂L/∂r at the surface points.
    pub roughness: Vec<f32>,
    /// ∂L/∂s at the surface points.
    pub specular: Vec<f32>,
    /// ∂L/∂a' at the jittered points.
    pub albedo_jittered: Vec<[f32; 3]>,
    /// ∂L/∂r' at the jittered points.
    pub roughness_jittered: Vec<f32>,
    /// ∂L/∂s' at the jittered points.
    pub specular_jittered: Vec<f32>,
}

/// L_smooth of `at` (the surface points) against `jittered` (their jittered copies, same order), and into
/// `grad` the gradients of `weight`·L_smooth. Returns the unweighted loss (0 for an empty batch).
pub fn smoothness_loss(
    at: &MaterialSamples,
    jittered: &MaterialSamples,
    weight: f32,
    grad: &mut SmoothnessGrad,
) -> f64 {
    let n = at.roughness.len();
    debug_assert_eq!(jittered.roughness.len(), n);
    grad.albedo.clear();
    grad.roughness.clear();
    grad.specular.clear();
    grad.albedo_jittered.clear();
    grad.roughness_jittered.clear();
    grad.specular_jittered.clear();
    if n == 0 {
        return 0.0;
    }
    let scale = weight / n as f32;
    let sign = |u: f32| {
        if u > 0.0 {
            1.0
        } else if u < 0.0 {
            -1.0
        } else {
            0.0
        }
    };
    let mut loss = 0.0f64;
    for i in 0..n {
        let da: [f32; 3] = [0, 1, 2].map(|c| at.albedo[i][c] - jittered.albedo[i][c]);
        let dr = at.roughness[i] - jittered.roughness[i];
        let ds = at.specular_albedo[i] - jittered.specular_albedo[i];
        loss += da.iter().map(|d| f64::from(d.abs())).sum::<f64>() / 3.0
            + f64::from(dr.abs())
            + f64::from(ds.abs());
        let ga = da.map(|d| scale * sign(d) / 3.0);
        grad.albedo.push(ga);
        grad.albedo_jittered.push(ga.map(|g| -g));
        grad.roughness.push(scale * sign(dr));
        grad.roughness_jittered.push(-scale * sign(dr));
        grad.specular.push(scale * sign(ds));
        grad.specular_jittered.push(-scale * sign(ds));
    }
    loss / n as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    fn samples(offset: f32) -> MaterialSamples {
        MaterialSamples {
            albedo: vec![[0.2 + offset, 0.5, 0.7 - offset], [0.1, 0.9 - offset, 0.3]],
            roughness: vec![0.4 + offset, 0.2],
            specular_albedo: vec![0.6, 0.3 + 2.0 * offset],
        }
    }

    #[test]
    fn smoothness_gradient_matches_central_differences() {
        let (at, jittered) = (samples(0.0), samples(0.05));
        let weight = 0.3;
        let mut grad = SmoothnessGrad::default();
        let loss = smoothness_loss(&at, &jittered, weight, &mut grad);
        // (0.05 + 0.05)/3 + 0.05 for point 0, 0.05/3 + 0.1 for point 1, halved
        assert!(
            (loss - (0.1 / 3.0 + 0.05 + 0.05 / 3.0 + 0.1) / 2.0).abs() < 1e-6,
            "{loss}"
        );
        let h = 1e-3f32;
        let weighted = |a: &MaterialSamples, j: &MaterialSamples| {
            f64::from(weight) * smoothness_loss(a, j, weight, &mut SmoothnessGrad::default())
        };
        let check = |analytic: f32, plus: f64, minus: f64, what: &str| {
            let numeric = (plus - minus) / (2.0 * f64::from(h));
            assert!(
                (f64::from(analytic) - numeric).abs() < 1e-4,
                "{what}: {analytic} vs {numeric}"
            );
        };
        for i in 0..2 {
            for c in 0..3 {
                let (mut p, mut m) = (at.clone(), at.clone());
                p.albedo[i][c] += h;
                m.albedo[i][c] -= h;
                check(
                    grad.albedo[i][c],
                    weighted(&p, &jittered),
                    weighted(&m, &jittered),
                    "a",
                );
                let (mut p, mut m) = (jittered.clone(), jittered.clone());
                p.albedo[i][c] += h;
                m.albedo[i][c] -= h;
                check(
                    grad.albedo_jittered[i][c],
                    weighted(&at, &p),
                    weighted(&at, &m),
                    "a'",
                );
            }
            let (mut p, mut m) = (at.clone(), at.clone());
            p.roughness[i] += h;
            m.roughness[i] -= h;
            check(
                grad.roughness[i],
                weighted(&p, &jittered),
                weighted(&m, &jittered),
                "r",
            );
            let (mut p, mut m) = (jittered.clone(), jittered.clone());
            p.specular_albedo[i] += h;
            m.specular_albedo[i] -= h;
            check(
                grad.specular_jittered[i],
                weighted(&at, &p),
                weighted(&at, &m),
                "s'",
            );
        }
        assert_eq!(smoothness_loss(&at, &at, weight, &mut grad), 0.0);
        assert!(grad.roughness.iter().all(|&g| g == 0.0));
    }
}
