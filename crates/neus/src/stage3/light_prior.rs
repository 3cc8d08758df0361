//! A prior on the colour of the light: its total energy per channel kept near grey (METHOD.md §3.6).
//!
//! An image of a diffuse surface shows only the product ρ_c·E_c of albedo and irradiance per channel, so a colour
//! can move between the two without changing a pixel. The highlights of a dielectric, whose F₀ is grey, pin the
//! light's colour where the object has them; on a rough object they are too weak to, and the fit is free to paint
//! the albedo's colour into the light (docs/RESULTS.md, the rough blob). The prior breaks that tie toward a neutral
//! light, the grey-world assumption of colour constancy. Both presets keep it off: under Adam even a weight of 0.01
//! greys the blue skies that a glossy object's highlights had found (docs/RESULTS.md, the Mitsuba set).
//!
//! With E_c = Σ_k ∫ G_k,c dω (the lobes' sphere integrals, `sg::integral::sphere_integral`) and
//! Ē = (E_r + E_g + E_b)/3, the loss is L = Σ_c (E_c/Ē − 1)². It does not change with the light's brightness,
//! which stays the data's to set. Its gradient, with r_c = E_c/Ē:
//!
//!   ∂L/∂E_j = 2(r_j − 1)/Ē − (2/(3Ē)) Σ_c (r_c − 1)·r_c.

use nn::Real;

use crate::sg::integral::{sphere_integral, sphere_integral_backward};
use crate::sg::{Sg, V3};

/// L = Σ_c (E_c/Ē − 1)² of the decoded `lights`; adds weight·∂L/∂(lobe) into `grads` (one per lobe). A light
/// without energy has no colour to judge: it gives 0 and no gradient.
pub fn neutral_light_loss<T: Real>(lights: &[Sg<T>], weight: T, grads: &mut [Sg<T>]) -> f64 {
    debug_assert_eq!(lights.len(), grads.len());
    let energy = lights
        .iter()
        .fold(V3::ZERO, |sum, g| sum + sphere_integral(g));
    let e = [energy.x, energy.y, energy.z].map(Real::to_f64);
    let mean = (e[0] + e[1] + e[2]) / 3.0;
    if mean.is_nan() || mean <= 0.0 {
        return 0.0;
    }
    let ratio = e.map(|c| c / mean);
    let loss: f64 = ratio.iter().map(|r| (r - 1.0) * (r - 1.0)).sum();
    let shared: f64 = ratio.iter().map(|r| (r - 1.0) * r).sum::<f64>() * 2.0 / (3.0 * mean);
    let d_energy = ratio.map(|r| T::from_f64(2.0 * (r - 1.0) / mean - shared) * weight);
    let d_energy = V3::new(d_energy[0], d_energy[1], d_energy[2]);
    for (g, grad) in lights.iter().zip(grads.iter_mut()) {
        let d = sphere_integral_backward(g, d_energy);
        grad.accumulate(&d);
    }
    loss
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lobes() -> Vec<Sg<f64>> {
        vec![
            Sg::new(V3::new(0.0, 0.0, 1.0), 3.0, V3::new(1.2, 0.9, 0.7)),
            Sg::new(V3::new(1.0, 0.0, 0.0), 40.0, V3::new(5.0, 4.0, 2.5)),
            Sg::new(V3::new(0.0, 1.0, 0.0), 0.7, V3::new(0.2, 0.3, 0.6)),
        ]
    }

    #[test]
    fn a_grey_light_costs_nothing_at_any_brightness_and_a_tint_costs_its_spread() {
        let grey = vec![Sg::new(V3::new(0.0, 0.0, 1.0), 5.0, V3::splat(2.0))];
        let mut grads = vec![Sg::ZERO; 1];
        assert!(neutral_light_loss(&grey, 1.0, &mut grads).abs() < 1e-12);
        assert!(grads[0].amplitude.x.abs() < 1e-12 && grads[0].sharpness.abs() < 1e-12);
        // Energies in the ratio 1.2 : 1 : 0.8 around their mean: (0.2² + 0 + 0.2²) = 0.08 at any scale.
        for scale in [0.1, 1.0, 30.0] {
            let tinted = vec![Sg::new(
                V3::new(0.0, 0.0, 1.0),
                5.0,
                V3::new(1.2, 1.0, 0.8) * scale,
            )];
            let loss = neutral_light_loss(&tinted, 1.0, &mut [Sg::ZERO]);
            assert!((loss - 0.08).abs() < 1e-9, "{loss}");
        }
        let dark = vec![Sg::new(V3::new(0.0, 0.0, 1.0), 5.0, V3::ZERO)];
        assert_eq!(neutral_light_loss(&dark, 1.0, &mut [Sg::ZERO]), 0.0);
    }

    #[test]
    fn gradient_matches_finite_differences() {
        let lights = lobes();
        let weight = 0.7;
        let mut grads = vec![Sg::ZERO; lights.len()];
        neutral_light_loss(&lights, weight, &mut grads);
        let loss =
            |l: &[Sg<f64>]| weight * neutral_light_loss(l, 1.0, &mut vec![Sg::ZERO; l.len()]);
        let h = 1e-6;
        for k in 0..lights.len() {
            let mut plus = lights.clone();
            let mut minus = lights.clone();
            plus[k].sharpness += h;
            minus[k].sharpness -= h;
            let numeric = (loss(&plus) - loss(&minus)) / (2.0 * h);
            assert!(
                (numeric - grads[k].sharpness).abs() < 1e-6,
                "lobe {k} λ: {numeric} vs {}",
                grads[k].sharpness
            );
            for c in 0..3 {
                let (mut plus, mut minus) = (lights.clone(), lights.clone());
                let bump = |g: &mut Sg<f64>, by: f64| match c {
                    0 => g.amplitude.x += by,
                    1 => g.amplitude.y += by,
                    _ => g.amplitude.z += by,
                };
                bump(&mut plus[k], h);
                bump(&mut minus[k], -h);
                let numeric = (loss(&plus) - loss(&minus)) / (2.0 * h);
                let analytic = [
                    grads[k].amplitude.x,
                    grads[k].amplitude.y,
                    grads[k].amplitude.z,
                ][c];
                assert!(
                    (numeric - analytic).abs() < 1e-6,
                    "lobe {k} channel {c}: {numeric} vs {analytic}"
                );
            }
        }
        // The axis carries no energy, so no gradient.
        assert!(
            grads
                .iter()
                .all(|g| g.axis.x == 0.0 && g.axis.y == 0.0 && g.axis.z == 0.0)
        );
    }

    #[test]
    fn a_descent_step_turns_the_light_toward_grey() {
        let mut lights = lobes();
        let before = neutral_light_loss(&lights, 1.0, &mut [Sg::ZERO; 3]);
        for _ in 0..50 {
            let mut grads = vec![Sg::ZERO; lights.len()];
            neutral_light_loss(&lights, 1.0, &mut grads);
            for (g, d) in lights.iter_mut().zip(&grads) {
                g.amplitude += d.amplitude * -0.5;
            }
        }
        let after = neutral_light_loss(&lights, 1.0, &mut [Sg::ZERO; 3]);
        assert!(after < 0.1 * before, "{before} → {after}");
    }
}
