//! The stage-3 materials in glTF 2.0 terms (METHOD.md §3.3): the core metallic–roughness material with
//! `KHR_materials_specular`, and back.
//!
//! glTF (core Appendix B and the extension's implementation section): the diffuse colour is
//! c_diff = baseColor·(1 − metallic); the dielectric Fresnel is Schlick's from
//! f0 = min(0.04·specularColorFactor, 1)·specularFactor to f90 = specularFactor (0.04 being the default IOR 1.5);
//! the Fresnel at normal incidence F₀ = lerp(f0, baseColor, metallic); α = roughness². Ours:
//!
//! * roughness is perceptual with α = r² as well: the SG lobe's sharpness 2/r⁴ is 2/α² ([`crate::sg::ggx`]), the
//!   real GGX it approximates is [`crate::sg::ggx::ggx_ndf`] with α² = r⁴, and `synth`'s path tracer takes α = r²;
//! * metallic–roughness: a = b(1 − m) and F₀ = (1 − m)·s_d + m·b with f90 = 1 (Schlick's rise to 1 at grazing
//!   angles), so baseColorFactor = b, metallicFactor = m, roughnessFactor = r, specularFactor = 1 and
//!   specularColorFactor = s_d/0.04 (white; below 2 for s_d < 0.08, and the extension allows factors above 1);
//! * grey: metallic 0 and baseColor = a. With s setting F₀ (F = F₀s + (1 − F₀s)φ) the dielectric f0 is F₀·s with
//!   f90 = 1, so specularFactor = 1 and specularColorFactor = F₀·s/0.04; with s scaling the paper's lobe
//!   (F = s·(F₀ + (1 − F₀)φ)) f0 = s·F₀ and f90 = s, which is specularFactor = s, specularColorFactor = F₀/0.04.
//!
//! The lobe's NDF amplitude is carried as well. The released code's 2/(π r⁴) is twice the normalised GGX's
//! (METHOD.md §5.4), so a material fitted under it renders as a physical one whose reflectance is k = 2 times its own
//! ([`LobeModel::reflectance_scale`]; k = 1 with the textbook amplitude). The glTF material is that physical one:
//!
//! * grey: f0 = k·F₀·s;
//! * metallic–roughness: with g = 1 + (k − 1)m, metallicFactor = k·m/g, baseColorFactor = g·b and dielectric
//!   f0 = k·g·s_d, which keeps c_diff = b(1 − m) and makes glTF's F₀ = k·((1 − m)·s_d + m·b). For k = 1 all
//!   three are the model's own.
//!
//! This is exact in the reflectance parameters except where a value leaves glTF's range: a base colour above 1 (a
//! metal brighter than 1/k), an f0 or f90 above 1 (clipped). The diffuse term, which glTF does not weight by
//! (1 − F) either, is the model's.

use serde_json::json;

use super::material::MaterialSamples;
use super::model::Stage3Model;
use super::pixels::SurfacePixel;
use crate::config::MaterialParameterisation;
use crate::sg::ggx::LobeModel;

/// glTF's dielectric reflectance at normal incidence, that of its default IOR 1.5.
pub const GLTF_DIELECTRIC_F0: f32 = 0.04;
/// The extension the mapping writes.
pub const SPECULAR_EXTENSION: &str = "KHR_materials_specular";

/// The material of one point (or the mean over points) in the model's own parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ModelMaterial {
    /// The grey parameterisation.
    Grey {
        /// Diffuse albedo a.
        albedo: [f32; 3],
        /// Roughness r.
        roughness: f32,
        /// Grey specular albedo s.
        specular_albedo: f32,
    },
    /// The metallic–roughness parameterisation.
    MetallicRoughness {
        /// Base colour b.
        base_color: [f32; 3],
        /// Roughness r.
        roughness: f32,
        /// Metallic m.
        metallic: f32,
        /// Dielectric reflectance at normal incidence s_d.
        dielectric_f0: f32,
    },
}

impl ModelMaterial {
    /// Point `i` of `samples` (decoded network outputs) in `parameterisation`.
    pub fn of_point(
        samples: &MaterialSamples,
        i: usize,
        parameterisation: MaterialParameterisation,
    ) -> Self {
        match parameterisation {
            MaterialParameterisation::Grey => Self::Grey {
                albedo: samples.base_color[i],
                roughness: samples.roughness[i],
                specular_albedo: samples.specular[i],
            },
            MaterialParameterisation::MetallicRoughness => Self::MetallicRoughness {
                base_color: samples.base_color[i],
                roughness: samples.roughness[i],
                metallic: samples.metallic[i],
                dielectric_f0: samples.specular[i],
            },
        }
    }
}

/// A glTF 2.0 metallic–roughness material with `KHR_materials_specular`, its factors only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GltfMaterial {
    /// `pbrMetallicRoughness.baseColorFactor` (linear RGB; alpha is 1).
    pub base_color_factor: [f32; 3],
    /// `pbrMetallicRoughness.metallicFactor`.
    pub metallic_factor: f32,
    /// `pbrMetallicRoughness.roughnessFactor` (perceptual, α = roughness²).
    pub roughness_factor: f32,
    /// `KHR_materials_specular.specularFactor`: scales the dielectric f0 and f90.
    pub specular_factor: f32,
    /// `KHR_materials_specular.specularColorFactor`: scales the dielectric f0.
    pub specular_color_factor: [f32; 3],
}

impl GltfMaterial {
    /// glTF's dielectric reflectance at normal incidence, min(0.04·specularColorFactor, 1)·specularFactor.
    pub fn dielectric_f0(&self) -> [f32; 3] {
        self.specular_color_factor
            .map(|c| (GLTF_DIELECTRIC_F0 * c).min(1.0) * self.specular_factor)
    }

    /// glTF's dielectric reflectance at grazing incidence, specularFactor.
    pub fn dielectric_f90(&self) -> f32 {
        self.specular_factor
    }

    /// glTF's reflectance at normal incidence, lerp(dielectric f0, baseColor, metallic).
    pub fn f0(&self) -> [f32; 3] {
        let m = self.metallic_factor;
        let f0 = self.dielectric_f0();
        [0, 1, 2].map(|c| f0[c] * (1.0 - m) + self.base_color_factor[c] * m)
    }

    /// glTF's diffuse colour c_diff = baseColor·(1 − metallic).
    pub fn diffuse_color(&self) -> [f32; 3] {
        self.base_color_factor
            .map(|b| b * (1.0 - self.metallic_factor))
    }

    /// The glTF `material` object named `name`.
    pub fn to_json(&self, name: &str) -> serde_json::Value {
        let [r, g, b] = self.base_color_factor;
        json!({
            "name": name,
            "pbrMetallicRoughness": {
                "baseColorFactor": [r, g, b, 1.0],
                "metallicFactor": self.metallic_factor,
                "roughnessFactor": self.roughness_factor,
            },
            "extensions": {
                SPECULAR_EXTENSION: {
                    "specularFactor": self.specular_factor,
                    "specularColorFactor": self.specular_color_factor,
                }
            }
        })
    }
}

/// `material` as glTF (module docs): the physical material that renders as `material` does under `lobe`, which
/// also says how the grey model's s enters the lobe and its F₀ (metallic–roughness's lobe is F₀ = 1 with s setting it).
pub fn to_gltf(material: &ModelMaterial, lobe: &LobeModel) -> GltfMaterial {
    let k = lobe.reflectance_scale() as f32;
    match *material {
        ModelMaterial::Grey {
            albedo,
            roughness,
            specular_albedo,
        } => {
            let f0 = (k * lobe.fresnel_f0 as f32 * specular_albedo).min(1.0);
            // s scaling the lobe scales its reflectance at grazing incidence too; s setting F₀ leaves it at k·1.
            let specular_factor = if lobe.specular_albedo_sets_f0 {
                1.0
            } else {
                (k * specular_albedo).min(1.0)
            };
            let colour = if specular_factor > 0.0 {
                f0 / (GLTF_DIELECTRIC_F0 * specular_factor)
            } else {
                0.0
            };
            GltfMaterial {
                base_color_factor: albedo,
                metallic_factor: 0.0,
                roughness_factor: roughness,
                specular_factor,
                specular_color_factor: [colour; 3],
            }
        }
        ModelMaterial::MetallicRoughness {
            base_color,
            roughness,
            metallic,
            dielectric_f0,
        } => {
            let g = 1.0 + (k - 1.0) * metallic;
            GltfMaterial {
                base_color_factor: base_color.map(|b| (g * b).min(1.0)),
                metallic_factor: k * metallic / g,
                roughness_factor: roughness,
                specular_factor: 1.0,
                specular_color_factor: [(k * g * dielectric_f0).min(1.0) / GLTF_DIELECTRIC_F0; 3],
            }
        }
    }
}

/// The inverse of [`to_gltf`] into `parameterisation` under `lobe`: exact on what [`to_gltf`] writes within glTF's
/// range. Elsewhere it keeps what the model can hold: the channel mean of the dielectric f0 (s_d within [0, 1], to
/// be bounded by `dielectric_f0_max` where a network is to hold it) and, in grey, the diffuse colour as a, since
/// grey has no metal, and s from f0 (f90 is then implied).
pub fn from_gltf(
    gltf: &GltfMaterial,
    parameterisation: MaterialParameterisation,
    lobe: &LobeModel,
) -> ModelMaterial {
    let k = lobe.reflectance_scale() as f32;
    let f0 = gltf.dielectric_f0();
    let mean_f0 = (f0[0] + f0[1] + f0[2]) / 3.0;
    match parameterisation {
        MaterialParameterisation::Grey => ModelMaterial::Grey {
            albedo: gltf.diffuse_color(),
            roughness: gltf.roughness_factor,
            specular_albedo: (mean_f0 / (k * lobe.fresnel_f0 as f32)).clamp(0.0, 1.0),
        },
        MaterialParameterisation::MetallicRoughness => {
            // m' = k·m/(1 + (k − 1)m) solved for m.
            let metallic = gltf.metallic_factor / (k - (k - 1.0) * gltf.metallic_factor);
            let g = 1.0 + (k - 1.0) * metallic;
            ModelMaterial::MetallicRoughness {
                base_color: gltf.base_color_factor.map(|b| b / g),
                roughness: gltf.roughness_factor,
                metallic,
                dielectric_f0: (mean_f0 / (k * g)).clamp(0.0, 1.0),
            }
        }
    }
}

/// Every point of `samples` (decoded outputs of `model`'s material field) as glTF under `model`'s lobe: the
/// per-point material the asset bakes and `render` shows. A grey model without a specular albedo has s ≡ 1.
pub fn point_materials(model: &Stage3Model, samples: &MaterialSamples) -> Vec<GltfMaterial> {
    let parameterisation = model.material.parameterisation();
    let lobe = model.shading_model().lobe;
    (0..samples.roughness.len())
        .map(|i| {
            let mut material = ModelMaterial::of_point(samples, i, parameterisation);
            if let ModelMaterial::Grey {
                specular_albedo, ..
            } = &mut material
                && !model.config.specular_albedo
            {
                *specular_albedo = 1.0;
            }
            to_gltf(&material, &lobe)
        })
        .collect()
}

/// The weighted mean of `samples`' decoded outputs (weights `weights`, one per point) as one material: the factors
/// of a glTF material for the whole object. None without points or weight.
pub fn mean_material(
    samples: &MaterialSamples,
    weights: &[f32],
    parameterisation: MaterialParameterisation,
) -> Option<ModelMaterial> {
    let total: f64 = weights.iter().map(|&w| f64::from(w)).sum();
    if total <= 0.0 {
        return None;
    }
    let mean = |v: &mut dyn Iterator<Item = f32>| -> f32 {
        (v.zip(weights)
            .map(|(x, &w)| f64::from(x) * f64::from(w))
            .sum::<f64>()
            / total) as f32
    };
    let means = MaterialSamples {
        base_color: vec![[0, 1, 2].map(|c| mean(&mut samples.base_color.iter().map(|b| b[c])))],
        roughness: vec![mean(&mut samples.roughness.iter().copied())],
        metallic: vec![mean(&mut samples.metallic.iter().copied())],
        specular: vec![mean(&mut samples.specular.iter().copied())],
        ..MaterialSamples::default()
    };
    Some(ModelMaterial::of_point(&means, 0, parameterisation))
}

/// The object's material as glTF: the mean of `model`'s materials over `pixels`, weighted by their coverage
/// ([`mean_material`]); None without pixels. One set of factors for the whole object: textures would need the
/// mesh's UV atlas.
pub fn object_material(model: &Stage3Model, pixels: &[SurfacePixel]) -> Option<GltfMaterial> {
    let weights: Vec<f32> = pixels.iter().map(|p| p.weight).collect();
    let mean = mean_material(
        &model.materials(pixels),
        &weights,
        model.material.parameterisation(),
    )?;
    Some(to_gltf(&mean, &model.shading_model().lobe))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::ggx::{FRESNEL_F0, NdfAmplitude, ggx_ndf};
    use crate::stage3::material::metallic_forward;

    /// The lobes of the presets, each with the code's and the textbook NDF amplitude: the paper's grey (F₀ =
    /// 0.02, s scaling) and s setting F₀ = 1 (metallic–roughness's, and the grey variant of it).
    fn lobes() -> impl Iterator<Item = LobeModel> {
        [NdfAmplitude::Code, NdfAmplitude::Textbook]
            .into_iter()
            .flat_map(|ndf| {
                [
                    LobeModel {
                        ndf,
                        ..LobeModel::default()
                    },
                    LobeModel {
                        ndf,
                        fresnel_f0: 1.0,
                        specular_albedo_sets_f0: true,
                    },
                ]
            })
    }

    /// Materials that stay inside glTF's range under either amplitude (a metal's base colour at most 1/2, a grey s
    /// at most 1/2).
    fn grid() -> impl Iterator<Item = ([f32; 3], f32, f32, f32)> {
        let colours = [
            [0.0, 0.0, 0.0],
            [0.5, 0.385, 0.17],
            [0.15, 0.45, 0.025],
            [0.5; 3],
        ];
        colours.into_iter().flat_map(|b| {
            [0.09f32, 0.3, 0.99].into_iter().flat_map(move |r| {
                [0.0f32, 0.1, 0.5, 0.93, 1.0]
                    .into_iter()
                    .flat_map(move |m| {
                        [0.0f32, 0.02, 0.04, 0.0799]
                            .into_iter()
                            .map(move |s| (b, r, m, s))
                    })
            })
        })
    }

    fn close(a: &[f32], b: &[f32], tol: f32, what: &str) {
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= tol, "{what}: {a:?} vs {b:?}");
        }
    }

    fn parts(m: &ModelMaterial) -> Vec<f32> {
        match *m {
            ModelMaterial::Grey {
                albedo,
                roughness,
                specular_albedo,
            } => [albedo.as_slice(), &[roughness, specular_albedo]].concat(),
            ModelMaterial::MetallicRoughness {
                base_color,
                roughness,
                metallic,
                dielectric_f0,
            } => [base_color.as_slice(), &[roughness, metallic, dielectric_f0]].concat(),
        }
    }

    #[test]
    fn the_model_round_trips_through_gltf() {
        for lobe in lobes() {
            for (b, r, m, s) in grid() {
                if lobe.specular_albedo_sets_f0 && lobe.fresnel_f0 == 1.0 {
                    let model = ModelMaterial::MetallicRoughness {
                        base_color: b,
                        roughness: r,
                        metallic: m,
                        dielectric_f0: s,
                    };
                    let back = from_gltf(
                        &to_gltf(&model, &lobe),
                        MaterialParameterisation::MetallicRoughness,
                        &lobe,
                    );
                    close(&parts(&model), &parts(&back), 1e-6, "metallic–roughness");
                }
                // the grid's metallic, halved, doubles as a grey s
                let model = ModelMaterial::Grey {
                    albedo: b,
                    roughness: r,
                    specular_albedo: 0.5 * m,
                };
                let back = from_gltf(
                    &to_gltf(&model, &lobe),
                    MaterialParameterisation::Grey,
                    &lobe,
                );
                close(&parts(&model), &parts(&back), 1e-6, "grey");
            }
        }
    }

    #[test]
    fn gltf_formulas_reproduce_the_model_albedo_and_scaled_f0() {
        for lobe in lobes() {
            let k = lobe.reflectance_scale() as f32;
            for (b, r, m, s) in grid() {
                if lobe.specular_albedo_sets_f0 && lobe.fresnel_f0 == 1.0 {
                    let gltf = to_gltf(
                        &ModelMaterial::MetallicRoughness {
                            base_color: b,
                            roughness: r,
                            metallic: m,
                            dielectric_f0: s,
                        },
                        &lobe,
                    );
                    let (albedo, f0) = metallic_forward(b, m, s);
                    close(&gltf.diffuse_color(), &albedo, 1e-6, "c_diff = a");
                    close(&gltf.f0(), &f0.map(|f| k * f), 1e-6, "glTF F0 = k × ours");
                    assert_eq!(gltf.dielectric_f90(), 1.0, "Schlick rises to 1");
                    assert_eq!(gltf.roughness_factor, r);
                }
                let s = 0.5 * m;
                let gltf = to_gltf(
                    &ModelMaterial::Grey {
                        albedo: b,
                        roughness: r,
                        specular_albedo: s,
                    },
                    &lobe,
                );
                close(&gltf.diffuse_color(), &b, 0.0, "grey c_diff = a");
                // k·F₀·s at normal incidence; at grazing incidence 1 when s sets F₀, k·s when it scales the lobe.
                close(
                    &gltf.f0(),
                    &[k * lobe.fresnel_f0 as f32 * s; 3],
                    1e-6,
                    "grey F0",
                );
                let f90 = if lobe.specular_albedo_sets_f0 {
                    1.0
                } else {
                    k * s
                };
                assert!((gltf.dielectric_f90() - f90).abs() < 1e-7);
            }
        }
        assert_eq!(LobeModel::default().fresnel_f0, FRESNEL_F0);
    }

    #[test]
    fn roughness_is_perceptual_as_in_gltf() {
        // glTF's GGX D(h = n) = α²/(π(α² − 1 + 1)²) = 1/(π α²) with α = roughness².
        for r in [0.09f64, 0.3, 0.7, 0.99] {
            let alpha = r * r;
            let gltf = 1.0 / (std::f64::consts::PI * alpha * alpha);
            assert!((ggx_ndf(1.0, r) - gltf).abs() < 1e-9 * gltf, "r = {r}");
        }
    }

    #[test]
    fn the_mean_material_weights_points_and_writes_gltf_json() {
        let samples = MaterialSamples {
            albedo: vec![[0.0; 3]; 2],
            roughness: vec![0.2, 0.4],
            specular_albedo: vec![[0.0; 3]; 2],
            base_color: vec![[1.0, 0.5, 0.0], [0.0, 0.5, 1.0]],
            metallic: vec![1.0, 0.0],
            specular: vec![0.08, 0.02],
        };
        let mean = mean_material(
            &samples,
            &[3.0, 1.0],
            MaterialParameterisation::MetallicRoughness,
        )
        .unwrap();
        close(
            &parts(&mean),
            &[0.75, 0.5, 0.25, 0.25, 0.75, 0.065],
            1e-6,
            "weighted mean",
        );
        // Under the code's lobe (k = 2, g = 1 + m = 1.75): m' = 2·0.75/1.75, b' = 1.75·b with red clipped at 1,
        // f0 = 2·1.75·0.065 = 0.2275, i.e. a colour factor of 0.2275/0.04.
        let lobe = lobes().nth(1).unwrap();
        let json = to_gltf(&mean, &lobe).to_json("object");
        let pbr = &json["pbrMetallicRoughness"];
        let factor = |v: &serde_json::Value| v.as_f64().unwrap();
        assert_eq!(pbr["baseColorFactor"][3], 1.0);
        assert!((factor(&pbr["baseColorFactor"][0]) - 1.0).abs() < 1e-6);
        assert!((factor(&pbr["baseColorFactor"][1]) - 0.875).abs() < 1e-6);
        assert!((factor(&pbr["metallicFactor"]) - 1.5 / 1.75).abs() < 1e-6);
        let spec = &json["extensions"][SPECULAR_EXTENSION];
        assert!((factor(&spec["specularColorFactor"][1]) - 0.2275 / 0.04).abs() < 1e-4);
        assert!(mean_material(&samples, &[0.0, 0.0], MaterialParameterisation::Grey).is_none());
    }
}
