//! The specular GGX BRDF as a spherical Gaussian (PhySG/IndiSG approximation, METHOD.md §3.4): NDF lobe, spherical
//! warp into light space, Schlick–SG Fresnel, Smith–Schlick shadowing and the specular-albedo modulation.
//!
//! The view direction is detached (as in the code) and the normal comes from the frozen SDF, so the lobe's axis and
//! the Schlick weight 2^{…} are constants: only roughness r and specular albedo s receive gradients.
//!
//! Two ways for s to enter the lobe ([`LobeModel::specular_albedo_sets_f0`]):
//! * the paper's: μ_w' = s ⊙ μ_D·F(F₀)·G/(4(n·ξ_w)(n·v)), a scale on the whole lobe below a fixed white F₀;
//! * s as the reflectance at normal incidence: the same lobe with F = F₀s + (1 − F₀s)·2^{…}, i.e. Schlick's Fresnel
//!   with F₀ replaced by F₀·s, so the reflectance still rises to 1 at grazing angles whatever s is.

use nn::Real;

use super::lobe::Sg;
use super::vec3::{V3, normalize};

/// Fresnel reflectance at normal incidence of the paper, fixed and white (METHOD.md §3.3).
pub const FRESNEL_F0: f64 = 0.02;
/// Spherical-Gaussian Schlick exponent 2^{(−A·(v·h) − B)·(v·h)} (METHOD.md §3.4).
const FRESNEL_EXP_A: f64 = 5.55473;
/// See [`FRESNEL_EXP_A`].
const FRESNEL_EXP_B: f64 = 6.8316;
/// Guard in the warp sharpness λ_D/(4(v·n) + ε), in G₁ and in M_o (`TINY_NUMBER` of the code).
const TINY: f64 = 1e-6;
/// NDF lobe sharpness λ_D = NDF_SHARPNESS/r⁴ (METHOD.md §3.4).
const NDF_SHARPNESS: f64 = 2.0;

/// Which amplitude the NDF lobe gets (METHOD.md §5 item 4).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NdfAmplitude {
    /// μ_D = 2/(π r⁴), the value of the released code (parity; the factor 2 is absorbed by light and s).
    #[default]
    Code,
    /// μ_D = 1/(π r⁴) = 1/(π α²), the textbook SG fit of GGX with α = r², normalised like the real NDF.
    Textbook,
}

impl NdfAmplitude {
    /// The numerator c of μ_D = c/(π r⁴).
    fn numerator(self) -> f64 {
        match self {
            Self::Code => 2.0,
            Self::Textbook => 1.0,
        }
    }
}

/// The fixed parts of the specular lobe: NDF amplitude convention, the white Fresnel F₀ and how s enters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LobeModel {
    /// NDF amplitude convention (METHOD.md §5 item 4).
    pub ndf: NdfAmplitude,
    /// Fresnel reflectance at normal incidence (the paper: [`FRESNEL_F0`]).
    pub fresnel_f0: f64,
    /// s sets Schlick's F₀ (F₀·s) instead of scaling the lobe (the paper: false; see the module comment).
    pub specular_albedo_sets_f0: bool,
}

impl Default for LobeModel {
    /// The released code's lobe: μ_D = 2/(π r⁴), F₀ = 0.02 and s scaling the lobe.
    fn default() -> Self {
        Self {
            ndf: NdfAmplitude::Code,
            fresnel_f0: FRESNEL_F0,
            specular_albedo_sets_f0: false,
        }
    }
}

impl LobeModel {
    /// How many times the reflectance of the normalised GGX (glTF's, Blender's, Mitsuba's) with the same F₀ this
    /// lobe reflects: 2 with the code's NDF amplitude, 1 with the textbook's. A material fitted under this lobe
    /// renders as the physical material whose F₀ is this many times its own (exactly at normal incidence; towards
    /// grazing angles Schlick's rise to 1 is scaled too, which a physical F₀ cannot hold).
    pub fn reflectance_scale(&self) -> f64 {
        self.ndf.numerator()
    }
}

/// The NDF lobe about the normal: λ_D = 2/r⁴, μ_D = c/(π r⁴) (grey).
#[inline]
pub fn ndf_lobe<T: Real>(normal: V3<T>, roughness: T, ndf: NdfAmplitude) -> Sg<T> {
    let r2 = roughness * roughness;
    let inv_r4 = T::ONE / (r2 * r2);
    let amplitude = T::from_f64(ndf.numerator() / std::f64::consts::PI) * inv_r4;
    Sg::new(
        normal,
        T::from_f64(NDF_SHARPNESS) * inv_r4,
        V3::splat(amplitude),
    )
}

/// The Schlick weight with the spherical-Gaussian exponent, φ = 2^{(−5.55473(v·h) − 6.8316)(v·h)}: 1 at grazing
/// incidence, ≈ 0 at normal incidence.
#[inline]
fn schlick_weight<T: Real>(v_dot_h: T) -> T {
    ((-T::from_f64(FRESNEL_EXP_A) * v_dot_h - T::from_f64(FRESNEL_EXP_B)) * v_dot_h).exp2()
}

/// Schlick's blend F = F₀ + (1 − F₀)·φ of the reflectance at normal incidence towards 1.
#[inline]
fn schlick_blend<T: Real>(f0: T, phi: T) -> T {
    f0 + (T::ONE - f0) * phi
}

/// Schlick Fresnel with the spherical-Gaussian exponent: F = F₀ + (1 − F₀)·φ, φ = [`schlick_weight`].
#[inline]
pub fn fresnel_schlick_sg<T: Real>(v_dot_h: T, fresnel_f0: f64) -> T {
    schlick_blend(T::from_f64(fresnel_f0), schlick_weight(v_dot_h))
}

/// The Smith–Schlick (UE4) constant k = (r + 1)²/8.
#[inline]
pub fn smith_schlick_k<T: Real>(roughness: T) -> T {
    let rp1 = roughness + T::ONE;
    rp1 * rp1 / T::from_f64(8.0)
}

/// Smith–Schlick G₁(c) = c/(c(1 − k) + k + 1e-6) for a cosine c clamped ≥ 0 by the caller.
#[inline]
pub fn smith_schlick_g1<T: Real>(cos: T, k: T) -> T {
    cos / (cos * (T::ONE - k) + k + T::from_f64(TINY))
}

/// ∂G₁/∂k of [`smith_schlick_g1`].
#[inline]
fn smith_schlick_g1_dk<T: Real>(cos: T, k: T) -> T {
    let den = cos * (T::ONE - k) + k + T::from_f64(TINY);
    -cos * (T::ONE - cos) / (den * den)
}

/// The real GGX normal distribution D(h) = α²/(π((n·h)²(α² − 1) + 1)²) with α = r², which the SG lobe approximates.
#[inline]
pub fn ggx_ndf<T: Real>(n_dot_h: T, roughness: T) -> T {
    let a2 = roughness * roughness * roughness * roughness;
    let d = n_dot_h * n_dot_h * (a2 - T::ONE) + T::ONE;
    a2 / (T::from_f64(std::f64::consts::PI) * d * d)
}

/// The reference microfacet specular BRDF D·F·G/(4(n·l)(n·v)) with the real GGX D and the same Fresnel and
/// shadowing as the SG lobe (specular albedo not applied); zero below either horizon.
#[inline]
pub fn microfacet_specular<T: Real>(
    normal: V3<T>,
    view: V3<T>,
    light: V3<T>,
    roughness: T,
    fresnel_f0: f64,
) -> T {
    let (nl, nv) = (normal.dot(light), normal.dot(view));
    if nl <= T::ZERO || nv <= T::ZERO {
        return T::ZERO;
    }
    let h = normalize(light + view);
    let k = smith_schlick_k(roughness);
    let g = smith_schlick_g1(nl, k) * smith_schlick_g1(nv, k);
    let f = fresnel_schlick_sg(view.dot(h).max(T::ZERO), fresnel_f0);
    ggx_ndf(normal.dot(h).max(T::ZERO), roughness) * f * g / (T::from_f64(4.0) * nl * nv)
}

/// The roughness-independent part of the warped lobe: its axis, v·n, n·ξ_w (both clamped ≥ 0) and the Schlick
/// weight φ at the lobe centre.
struct Warp<T> {
    axis: V3<T>,
    n_dot_v: T,
    n_dot_axis: T,
    schlick: T,
}

#[inline]
fn warp<T: Real>(normal: V3<T>, view: V3<T>) -> Warp<T> {
    let n_dot_v = view.dot(normal).max(T::ZERO);
    let axis = normalize(normal * (T::from_f64(2.0) * n_dot_v) - view);
    let half = normalize(axis + view);
    Warp {
        axis,
        n_dot_v,
        n_dot_axis: normal.dot(axis).max(T::ZERO),
        schlick: schlick_weight(view.dot(half).max(T::ZERO)),
    }
}

impl<T: Real> Warp<T> {
    /// The lobe's reflectance per channel with specular albedo s, and its derivative with respect to s:
    /// s·F(F₀) and F(F₀) (s scales the lobe), or F(F₀s) and F₀(1 − φ) (s sets F₀).
    #[inline]
    fn reflectance(&self, specular_albedo: V3<T>, lobe: LobeModel) -> (V3<T>, V3<T>) {
        let f0 = T::from_f64(lobe.fresnel_f0);
        let phi = self.schlick;
        if lobe.specular_albedo_sets_f0 {
            let f = specular_albedo
                .to_array()
                .map(|s| schlick_blend(f0 * s, phi));
            (V3::from_array(f), V3::splat(f0 * (T::ONE - phi)))
        } else {
            let fresnel = schlick_blend(f0, phi);
            (specular_albedo * fresnel, V3::splat(fresnel))
        }
    }
}

/// The specular BRDF lobe in light space for view direction `view` (point → camera, unit):
/// ξ_w = normalise(2(v·n)n − v), λ_w = λ_D/(4(v·n) + 1e-6), μ_w' = s ⊙ μ_D·M_o with M_o = F·G/(4(n·ξ_w)(n·v) + 1e-6)
/// (or F(F₀s) in place of s·F with [`LobeModel::specular_albedo_sets_f0`]).
///
/// Pass `specular_albedo` = 1 to leave s out of the lobe (`sai_on_direct = false` for the direct term).
#[inline]
pub fn specular_lobe<T: Real>(
    normal: V3<T>,
    view: V3<T>,
    roughness: T,
    specular_albedo: V3<T>,
    lobe: LobeModel,
) -> Sg<T> {
    let w = warp(normal, view);
    let d = ndf_lobe(normal, roughness, lobe.ndf);
    let k = smith_schlick_k(roughness);
    let g = smith_schlick_g1(w.n_dot_axis, k) * smith_schlick_g1(w.n_dot_v, k);
    // μ_D·G/(4(n·ξ_w)(n·v)): the lobe without its reflectance
    let base =
        d.amplitude.x * g / (T::from_f64(4.0) * w.n_dot_axis * w.n_dot_v + T::from_f64(TINY));
    let sharpness = d.sharpness / (T::from_f64(4.0) * w.n_dot_v + T::from_f64(TINY));
    let (reflectance, _) = w.reflectance(specular_albedo, lobe);
    Sg::new(w.axis, sharpness, reflectance * base)
}

/// Backward of [`specular_lobe`]: (∂L/∂r, ∂L/∂s) from the lobe's adjoint (its axis adjoint is ignored: the axis
/// depends only on the detached view and the frozen normal).
#[inline]
pub fn specular_lobe_backward<T: Real>(
    normal: V3<T>,
    view: V3<T>,
    roughness: T,
    specular_albedo: V3<T>,
    lobe: LobeModel,
    d_lobe: &Sg<T>,
) -> (T, V3<T>) {
    let w = warp(normal, view);
    let d = ndf_lobe(normal, roughness, lobe.ndf);
    let mu_d = d.amplitude.x;
    let k = smith_schlick_k(roughness);
    let (g1_l, g1_v) = (
        smith_schlick_g1(w.n_dot_axis, k),
        smith_schlick_g1(w.n_dot_v, k),
    );
    let inv_den = T::ONE / (T::from_f64(4.0) * w.n_dot_axis * w.n_dot_v + T::from_f64(TINY));
    let base = mu_d * g1_l * g1_v * inv_den;
    let (reflectance, d_reflectance_ds) = w.reflectance(specular_albedo, lobe);

    // λ_D = 2/r⁴ and μ_D = c/(πr⁴) both scale as r⁻⁴: d/dr = −4/r·(value)
    let minus_four_over_r = -T::from_f64(4.0) / roughness;
    let d_sharpness_dr =
        minus_four_over_r * d.sharpness / (T::from_f64(4.0) * w.n_dot_v + T::from_f64(TINY));
    let dk_dr = (roughness + T::ONE) / T::from_f64(4.0);
    let dg_dr = (smith_schlick_g1_dk(w.n_dot_axis, k) * g1_v
        + g1_l * smith_schlick_g1_dk(w.n_dot_v, k))
        * dk_dr;
    let d_base_dr = minus_four_over_r * base + mu_d * dg_dr * inv_den;

    let d_r = d_lobe.sharpness * d_sharpness_dr + d_lobe.amplitude.dot(reflectance) * d_base_dr;
    (d_r, d_lobe.amplitude.mul_elem(d_reflectance_ds) * base)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};

    fn setup() -> (V3<f64>, V3<f64>) {
        (
            normalize(V3::new(0.1, -0.2, 0.95)),
            normalize(V3::new(0.5, 0.3, 0.8)),
        )
    }

    #[test]
    fn specular_lobe_backward_matches_finite_differences() {
        let (n, v) = setup();
        let w = Sg::new(V3::ZERO, 0.01, V3::new(0.6, -0.3, 0.9));
        let loss = |l: Sg<f64>| l.sharpness * w.sharpness + l.amplitude.dot(w.amplitude);
        for (ndf, fresnel_f0, specular_albedo_sets_f0) in [
            (NdfAmplitude::Code, FRESNEL_F0, false),
            (NdfAmplitude::Textbook, FRESNEL_F0, false),
            (NdfAmplitude::Code, 0.6, false),
            (NdfAmplitude::Code, 1.0, true),
            (NdfAmplitude::Textbook, 0.6, true),
        ] {
            let lobe = LobeModel {
                ndf,
                fresnel_f0,
                specular_albedo_sets_f0,
            };
            for r in [0.09, 0.3, 0.7, 0.99] {
                let s = V3::new(0.4, 0.5, 0.6);
                let (dr, ds) = specular_lobe_backward(n, v, r, s, lobe, &w);
                let mut x = vec![r];
                x.extend(s.to_array());
                let numeric = central_diff(&x, |p| {
                    loss(specular_lobe(n, v, p[0], V3::new(p[1], p[2], p[3]), lobe))
                });
                let analytic = [dr, ds.x, ds.y, ds.z];
                assert_grad_close(&analytic, &numeric, 1e-6, "specular_lobe");
            }
        }
    }

    #[test]
    fn warped_axis_is_the_mirror_direction() {
        let (n, v) = setup();
        let lobe = specular_lobe(n, v, 0.5, V3::splat(1.0), LobeModel::default());
        let mirror = normalize(n * (2.0 * n.dot(v)) - v);
        assert!((lobe.axis - mirror).length() < 1e-6);
        assert!((lobe.sharpness - 2.0 / 0.0625 / (4.0 * n.dot(v) + 1e-6)).abs() < 1e-9);
    }

    #[test]
    fn code_amplitude_is_twice_the_textbook_one() {
        let n = V3::new(0.0, 0.0, 1.0);
        let code = ndf_lobe(n, 0.4, NdfAmplitude::Code).amplitude.x;
        let textbook = ndf_lobe(n, 0.4, NdfAmplitude::Textbook).amplitude.x;
        assert!((code / textbook - 2.0).abs() < 1e-12);
        assert!((textbook - 1.0 / (std::f64::consts::PI * 0.4f64.powi(4))).abs() < 1e-9);
    }

    #[test]
    fn the_code_lobe_reflects_as_the_textbook_lobe_at_the_scaled_f0() {
        // Within 0.5 % at normal incidence (Schlick's term is 2e-4 there). Its rise, which the code's factor scales
        // too, parts them towards grazing angles: at 60° a dielectric's code lobe is about 1.5 × the textbook one.
        let n = V3::new(0.0, 0.0, 1.0);
        let model = |ndf| LobeModel {
            ndf,
            fresnel_f0: 1.0,
            specular_albedo_sets_f0: true,
        };
        let (code, textbook) = (model(NdfAmplitude::Code), model(NdfAmplitude::Textbook));
        assert_eq!(code.reflectance_scale(), 2.0);
        assert_eq!(textbook.reflectance_scale(), 1.0);
        for (view_deg, tolerance) in [(0.0f64, 0.01), (30.0, 0.05)] {
            let (s, c) = view_deg.to_radians().sin_cos();
            let v = V3::new(s, 0.0, c);
            for roughness in [0.2, 0.5, 0.9] {
                for f0 in [0.02, 0.04, 0.45] {
                    let scaled = V3::splat(f0 * code.reflectance_scale());
                    let a = specular_lobe(n, v, roughness, V3::splat(f0), code)
                        .amplitude
                        .x;
                    let b = specular_lobe(n, v, roughness, scaled, textbook).amplitude.x;
                    assert!(
                        (a / b - 1.0).abs() < tolerance,
                        "view {view_deg}°, r {roughness}, F0 {f0}: {a} vs {b}"
                    );
                }
            }
        }
    }

    #[test]
    fn fresnel_goes_from_f0_to_one() {
        for f0 in [FRESNEL_F0, 0.6] {
            let at_normal = f0 + (1.0 - f0) * 2f64.powf(-12.38633);
            assert!((fresnel_schlick_sg(1.0f64, f0) - at_normal).abs() < 1e-12);
            assert!((fresnel_schlick_sg(0.0f64, f0) - 1.0).abs() < 1e-12);
        }
        // F₀ = 1 is a constant mirror reflectance.
        assert!((fresnel_schlick_sg(0.3f64, 1.0) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn with_s_setting_f0_the_lobe_reflects_s_at_normal_incidence_and_all_at_grazing() {
        let n = V3::new(0.0, 0.0, 1.0);
        let lobe = LobeModel {
            fresnel_f0: 1.0,
            specular_albedo_sets_f0: true,
            ..LobeModel::default()
        };
        let scaled = LobeModel {
            fresnel_f0: 1.0,
            ..LobeModel::default()
        };
        let s = V3::new(0.04, 0.25, 0.9);
        // At normal incidence F(F₀s) ≈ s, which is what s·F(1) gives too.
        let head_on = specular_lobe(n, n, 0.3, s, lobe).amplitude;
        let head_on_scaled = specular_lobe(n, n, 0.3, s, scaled).amplitude;
        assert!((head_on - head_on_scaled).length() < 1e-3 * head_on.length());
        // Towards grazing incidence the reflectance rises to 1 whatever s is, so the channels converge.
        let grazing = normalize(V3::new(0.999, 0.0, 0.02));
        let w = warp(n, grazing);
        let (f, _) = w.reflectance(s, lobe);
        assert!(w.schlick > 0.8, "{}", w.schlick);
        assert!(f.x > 0.8 && f.z - f.x < 0.2 * (s.z - s.x), "{f:?}");
    }

    #[test]
    fn ggx_ndf_is_normalised() {
        // ∫ D(h)(n·h) dω_h = 1 for every roughness.
        for r in [0.3, 0.6, 0.9] {
            let steps = 200_000;
            let integral: f64 = (0..steps)
                .map(|i| {
                    let c = (i as f64 + 0.5) / steps as f64;
                    ggx_ndf(c, r) * c
                })
                .sum::<f64>()
                * 2.0
                * std::f64::consts::PI
                / steps as f64;
            assert!((integral - 1.0).abs() < 1e-4, "r {r}: {integral}");
        }
    }
}
