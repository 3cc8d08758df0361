//! Check of the closed-form SG shading against brute-force Monte Carlo integration of the same BRDF (the real GGX
//! D with the same Schlick–SG Fresnel and Smith–Schlick G) under the same SG light, as issue 7 requires.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use rayon::prelude::*;

use super::ggx::{
    FRESNEL_F0, LobeModel, NdfAmplitude, ggx_ndf, microfacet_specular, specular_lobe,
};
use super::hemisphere::HorizonCosine;
use super::light::{NUM_LIGHT_LOBES, decode_lobes, init_light_raw};
use super::lobe::{Sg, eval_sum};
use super::shade::{ShadeOptions, SurfacePoint, shade};
use super::vec3::{V3, normalize};

use std::f64::consts::PI;

/// Strata per axis of the jittered sampling grid (STRATA² samples per estimate).
const STRATA: usize = 192;

/// An orthonormal tangent frame (t, b) completing the unit normal n.
fn tangent_frame(n: V3<f64>) -> (V3<f64>, V3<f64>) {
    let helper = if n.x.abs() > 0.9 {
        V3::new(0.0, 1.0, 0.0)
    } else {
        V3::new(1.0, 0.0, 0.0)
    };
    let t = normalize(helper - n * helper.dot(n));
    let b = V3::new(
        n.y * t.z - n.z * t.y,
        n.z * t.x - n.x * t.z,
        n.x * t.y - n.y * t.x,
    );
    (t, b)
}

/// Mean of `estimate(u1, u2)` over a jittered STRATA × STRATA grid on [0, 1)², one seeded stream per row.
fn jittered_mean(seed: u64, estimate: impl Fn(f64, f64) -> V3<f64> + Sync) -> V3<f64> {
    let sum = (0..STRATA)
        .into_par_iter()
        .map(|i| {
            let mut rng = Pcg64::seed_from_u64(seed ^ ((i as u64) << 20));
            let mut acc = V3::ZERO;
            for j in 0..STRATA {
                let u1 = (i as f64 + rng.random::<f64>()) / STRATA as f64;
                let u2 = (j as f64 + rng.random::<f64>()) / STRATA as f64;
                acc += estimate(u1, u2);
            }
            acc
        })
        .reduce(|| V3::ZERO, |a, b| a + b);
    sum * (1.0 / (STRATA * STRATA) as f64)
}

/// ∫ f_spec(ω, v)·s·L(ω)·max(n·ω, 0) dω with GGX importance sampling of the half vector (pdf D(h)(n·h)/(4 v·h)).
fn specular_reference(p: &SurfacePoint<f64>, lights: &[Sg<f64>], seed: u64) -> V3<f64> {
    let (t, b) = tangent_frame(p.normal);
    let a2 = p.roughness.powi(4);
    jittered_mean(seed, |u1, u2| {
        let cos2 = (1.0 - u1) / (1.0 + (a2 - 1.0) * u1);
        let (cos_h, sin_h) = (cos2.sqrt(), (1.0 - cos2).max(0.0).sqrt());
        let (sp, cp) = (2.0 * PI * u2).sin_cos();
        let h = t * (sin_h * cp) + b * (sin_h * sp) + p.normal * cos_h;
        let v_dot_h = p.view.dot(h);
        let l = h * (2.0 * v_dot_h) - p.view;
        let n_dot_l = p.normal.dot(l);
        if n_dot_l <= 0.0 || v_dot_h <= 0.0 {
            return V3::ZERO;
        }
        let pdf = ggx_ndf(cos_h, p.roughness) * cos_h / (4.0 * v_dot_h);
        let f = microfacet_specular(p.normal, p.view, l, p.roughness, FRESNEL_F0);
        eval_sum(lights, l).mul_elem(p.specular_albedo) * (f * n_dot_l / pdf)
    })
}

/// ∫ (a/π)·L(ω)·max(n·ω, 0) dω with cosine-weighted sampling.
fn diffuse_reference(p: &SurfacePoint<f64>, lights: &[Sg<f64>], seed: u64) -> V3<f64> {
    let (t, b) = tangent_frame(p.normal);
    jittered_mean(seed, |u1, u2| {
        let (r, (sp, cp)) = (u1.sqrt(), (2.0 * PI * u2).sin_cos());
        let l = t * (r * cp) + b * (r * sp) + p.normal * (1.0 - u1).max(0.0).sqrt();
        eval_sum(lights, l).mul_elem(p.albedo)
    })
}

/// ∫ B(ω)·L(ω)·max(n·ω, 0) dω for the SG BRDF lobe B itself, sampling B's own distribution: this isolates the
/// closed-form algebra (product, clamped-cosine SG, H) from the SG approximation of GGX.
fn sg_lobe_reference(
    p: &SurfacePoint<f64>,
    brdf: &Sg<f64>,
    lights: &[Sg<f64>],
    seed: u64,
) -> V3<f64> {
    let (t, b) = tangent_frame(brdf.axis);
    let lambda = brdf.sharpness;
    let mass = 2.0 * PI / lambda * (1.0 - (-2.0 * lambda).exp());
    jittered_mean(seed, |u1, u2| {
        let cos = (1.0 + (1.0 - u1 * (1.0 - (-2.0 * lambda).exp())).ln() / lambda).clamp(-1.0, 1.0);
        let sin = (1.0 - cos * cos).max(0.0).sqrt();
        let (sp, cp) = (2.0 * PI * u2).sin_cos();
        let l = t * (sin * cp) + b * (sin * sp) + brdf.axis * cos;
        eval_sum(lights, l).mul_elem(brdf.amplitude) * (mass * p.normal.dot(l).max(0.0))
    })
}

/// Largest per-channel |closed − reference|/reference.
fn relative_error(closed: V3<f64>, reference: V3<f64>) -> f64 {
    closed
        .to_array()
        .iter()
        .zip(reference.to_array())
        .map(|(c, r)| (c - r).abs() / r)
        .fold(0.0, f64::max)
}

/// Roughness values of the error curve; the bound is asserted from [`ASSERTED_FROM`] up.
const ROUGHNESSES: [f64; 7] = [0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 0.9];
/// Issue 7: within 5 % relative for roughness ≥ 0.3.
const ASSERTED_FROM: f64 = 0.3;
/// Issue 7's bound.
const BOUND: f64 = 0.05;

/// For r ≥ 0.3 the full closed form (diffuse + specular, signed horizon cosines) agrees with Monte Carlo of the same
/// diffuse + real-GGX BRDF under the §3.2 light within 5 %, and the specular closed form agrees with Monte Carlo of
/// its own SG lobe within 5 %. Prints the error curves (run with `--nocapture`), including lower roughness, the
/// code's clamped horizon cosines and the specular term alone against real GGX.
///
/// Known, printed, not asserted: below r ≈ 0.2 at oblique views the 1e-6 inside τ's square root (METHOD.md §3.1
/// item 1, kept for parity) shifts μ' of the clamped-cosine product by λ₂·5e-7, which the μ_c − α_c cancellation
/// amplifies ~40×.
#[test]
fn closed_form_shading_matches_monte_carlo() {
    let lights: Vec<Sg<f64>> = decode_lobes(
        &init_light_raw(
            NUM_LIGHT_LOBES,
            2024,
            crate::sg::light::LightEncoding::Absolute,
        )
        .expect("valid count"),
        crate::sg::light::LightEncoding::Absolute,
    )
    .iter()
    .map(|l| Sg::from_array(l.to_array().map(f64::from)))
    .collect();
    let visibility = vec![1.0; lights.len()];
    let normal = normalize(V3::new(0.3, -0.2, 0.93));
    let (t, _) = tangent_frame(normal);
    // The textbook amplitude 1/(πr⁴) is the SG fit of the normalised GGX D; the code value is exactly twice it.
    let signed = ShadeOptions {
        apply_specular_albedo: true,
        lobe: LobeModel {
            ndf: NdfAmplitude::Textbook,
            fresnel_f0: FRESNEL_F0,
            specular_albedo_sets_f0: false,
        },
        horizon: HorizonCosine::Signed,
    };
    let clamped = ShadeOptions {
        horizon: HorizonCosine::Clamped,
        ..signed
    };
    eprintln!(
        "relative error vs Monte Carlo (max over RGB); signed = IndiSG cosines, clamped = Factored-NeuS code"
    );
    eprintln!(
        "view°     r  total/signed  spec/signed  spec-vs-SG-lobe  total/clamped  diffuse/clamped"
    );
    let mut failures = Vec::new();
    for (vi, view_deg) in [0.0f64, 30.0, 60.0].into_iter().enumerate() {
        let (s, c) = view_deg.to_radians().sin_cos();
        let view = normalize(normal * c + t * s);
        for (ri, &roughness) in ROUGHNESSES.iter().enumerate() {
            let p = SurfacePoint {
                normal,
                view,
                albedo: V3::new(0.5, 0.4, 0.3),
                roughness,
                specular_albedo: V3::splat(1.0),
            };
            let closed_signed = shade(&p, &lights, &visibility, &signed);
            let closed_clamped = shade(&p, &lights, &visibility, &clamped);
            assert!(
                closed_signed.total.to_array().iter().all(|&x| x < 1.0),
                "clamp active: {closed_signed:?}"
            );
            let seed = 1000 + 3 * (vi * ROUGHNESSES.len() + ri) as u64;
            let spec_ref = specular_reference(&p, &lights, seed);
            let diff_ref = diffuse_reference(&p, &lights, seed + 1);
            let brdf = specular_lobe(normal, view, roughness, p.specular_albedo, signed.lobe);
            let lobe_ref = sg_lobe_reference(&p, &brdf, &lights, seed + 2);
            let total = relative_error(closed_signed.total, spec_ref + diff_ref);
            let spec = relative_error(closed_signed.specular, spec_ref);
            let lobe = relative_error(closed_signed.specular, lobe_ref);
            let total_clamped = relative_error(closed_clamped.total, spec_ref + diff_ref);
            let diffuse_clamped = relative_error(closed_clamped.diffuse, diff_ref);
            eprintln!(
                "{view_deg:5.0}  {roughness:4.2}  {total:12.4}  {spec:11.4}  {lobe:15.4}  {total_clamped:13.4}  {diffuse_clamped:15.4}"
            );
            if roughness >= ASSERTED_FROM && (total > BOUND || lobe > BOUND) {
                failures.push(format!(
                    "view {view_deg}°, r {roughness}: total {total:.4}, SG lobe {lobe:.4}"
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "closed form off Monte Carlo by more than {BOUND}: {failures:?}"
    );
}
