//! Material smoothness prior: the materials at a surface point and at a nearby jittered point should agree.
//!
//! L_smooth = (1/n) Σ_i [ (1/3) Σ_c |b_i,c − b'_i,c| + |r_i − r'_i| + |m_i − m'_i| + |s_i − s'_i| ] over the decoded
//! network outputs: the colour b (the diffuse albedo a in grey), roughness r, metallic m (metallic–roughness only)
//! and the specular output s (the grey s, or s_d), with b', r', m', s' those at x_i + ε_i, ε_i ~ N(0, σ²I) (the
//! jitter of nvdiffrec and NeRFactor). The paper's configuration has no such term (IndiSG's latent smoothness is
//! disabled in Factored-NeuS, METHOD.md §3.6); the `fast` preset uses it because a hash-grid material field fits
//! pixel noise and shading errors of the frozen geometry as high-frequency albedo and roughness speckle that the
//! paper's smooth γ₁₀ MLP cannot represent. The gradient of |u| is sign(u) (0 at u = 0).

use super::material::{MaterialSamples, OutputGrads};

/// Gradients of [`smoothness_loss`] with respect to the decoded outputs of both passes (already weighted).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SmoothnessGrad {
    /// At the surface points.
    pub at: OutputGrads,
    /// At the jittered points.
    pub jittered: OutputGrads,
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
    grad.at = OutputGrads::default();
    grad.jittered = OutputGrads::default();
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
    let (g, gj) = (&mut grad.at, &mut grad.jittered);
    let mut loss = 0.0f64;
    for i in 0..n {
        let db: [f32; 3] = [0, 1, 2].map(|c| at.base_color[i][c] - jittered.base_color[i][c]);
        let dr = at.roughness[i] - jittered.roughness[i];
        let ds = at.specular[i] - jittered.specular[i];
        loss += db.iter().map(|d| f64::from(d.abs())).sum::<f64>() / 3.0
            + f64::from(dr.abs())
            + f64::from(ds.abs());
        let gb = db.map(|d| scale * sign(d) / 3.0);
        g.colour.push(gb);
        gj.colour.push(gb.map(|g| -g));
        g.roughness.push(scale * sign(dr));
        gj.roughness.push(-scale * sign(dr));
        g.specular.push(scale * sign(ds));
        gj.specular.push(-scale * sign(ds));
    }
    for (m, mj) in at.metallic.iter().zip(&jittered.metallic) {
        let dm = m - mj;
        loss += f64::from(dm.abs());
        g.metallic.push(scale * sign(dm));
        gj.metallic.push(-scale * sign(dm));
    }
    loss / n as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two points; with `metallic` the metallic–roughness outputs, else grey (no metallic, b = a).
    fn samples(offset: f32, metallic: bool) -> MaterialSamples {
        let colour = vec![[0.2 + offset, 0.5, 0.7 - offset], [0.1, 0.9 - offset, 0.3]];
        let specular = vec![0.6, 0.3 + 2.0 * offset];
        MaterialSamples {
            albedo: colour.clone(),
            roughness: vec![0.4 + offset, 0.2],
            specular_albedo: specular.iter().map(|&s| [s; 3]).collect(),
            base_color: colour,
            metallic: if metallic {
                vec![0.1, 0.7 - 3.0 * offset]
            } else {
                Vec::new()
            },
            specular,
        }
    }

    #[test]
    fn smoothness_gradient_matches_central_differences() {
        for metallic in [false, true] {
            let (at, jittered) = (samples(0.0, metallic), samples(0.05, metallic));
            let weight = 0.3;
            let mut grad = SmoothnessGrad::default();
            let loss = smoothness_loss(&at, &jittered, weight, &mut grad);
            // (0.05 + 0.05)/3 + 0.05 for point 0, 0.05/3 + 0.1 (+ 0.15 for the metallic) for point 1, halved
            let expected =
                (0.1 / 3.0 + 0.05 + 0.05 / 3.0 + 0.1 + if metallic { 0.15 } else { 0.0 }) / 2.0;
            assert!((loss - expected).abs() < 1e-6, "{loss}");
            let h = 1e-3f32;
            let weighted = |a: &MaterialSamples, j: &MaterialSamples| {
                f64::from(weight) * smoothness_loss(a, j, weight, &mut SmoothnessGrad::default())
            };
            // Each decoded output of either pass, moved by ±h, against its analytic gradient.
            type Slot = fn(&mut MaterialSamples, usize, usize) -> Option<&mut f32>;
            let slots: [(&str, Slot); 4] = [
                ("b", |m, i, c| Some(&mut m.base_color[i][c])),
                ("r", |m, i, c| (c == 0).then(|| &mut m.roughness[i])),
                ("m", |m, i, c| {
                    (c == 0).then(|| m.metallic.get_mut(i)).flatten()
                }),
                ("s", |m, i, c| (c == 0).then(|| &mut m.specular[i])),
            ];
            for (what, slot) in slots {
                for i in 0..2 {
                    for c in 0..3 {
                        for (pass, analytic) in [(0, &grad.at), (1, &grad.jittered)] {
                            let moved = |delta: f32| {
                                let (mut a, mut j) = (at.clone(), jittered.clone());
                                let target = if pass == 0 { &mut a } else { &mut j };
                                let v = slot(target, i, c)?;
                                *v += delta;
                                Some(weighted(&a, &j))
                            };
                            let (Some(plus), Some(minus)) = (moved(h), moved(-h)) else {
                                continue;
                            };
                            let numeric = (plus - minus) / (2.0 * f64::from(h));
                            let g = match what {
                                "b" => analytic.colour[i][c],
                                "r" => analytic.roughness[i],
                                "m" => analytic.metallic[i],
                                _ => analytic.specular[i],
                            };
                            assert!(
                                (f64::from(g) - numeric).abs() < 1e-4,
                                "{what}[{i}][{c}] pass {pass}: {g} vs {numeric}"
                            );
                        }
                    }
                }
            }
            assert_eq!(grad.at.metallic.len(), if metallic { 2 } else { 0 });
            assert_eq!(smoothness_loss(&at, &at, weight, &mut grad), 0.0);
            assert!(grad.at.roughness.iter().all(|&g| g == 0.0));
        }
    }
}
