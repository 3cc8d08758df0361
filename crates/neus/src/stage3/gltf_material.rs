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
//! Both are exact in the reflectance parameters. Two parts of the shading are not glTF's and are not carried: the
//! lobe's NDF amplitude is the released code's 2/(π r⁴), twice the textbook one (METHOD.md §5.4), and the diffuse
//! term is not weighted by (1 − F).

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

/// `material` as glTF; `lobe` says how the grey model's s enters the lobe and its F₀ (unused by metallic–roughness,
/// whose lobe is F₀ = 1 with s setting it).
pub fn to_gltf(material: &ModelMaterial, lobe: &LobeModel) -> GltfMaterial {
    match *material {
        ModelMaterial::Grey {
            albedo,
            roughness,
            specular_albedo,
        } => {
            let f0 = lobe.fresnel_f0 as f32;
            let (specular_factor, colour) = if lobe.specular_albedo_sets_f0 {
                (1.0, f0 * specular_albedo / GLTF_DIELECTRIC_F0)
            } else {
                (specular_albedo, f0 / GLTF_DIELECTRIC_F0)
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
        } => GltfMaterial {
            base_color_factor: base_color,
            metallic_factor: metallic,
            roughness_factor: roughness,
            specular_factor: 1.0,
            specular_color_factor: [dielectric_f0 / GLTF_DIELECTRIC_F0; 3],
        },
    }
}

/// The inverse of [`to_gltf`] into `parameterisation` under `lobe`: exact on what [`to_gltf`] writes. Elsewhere
/// it keeps what the model can hold: the channel mean of the dielectric f0 (s_d within [0, 1], to be bounded by
/// `dielectric_f0_max` where a network is to hold it) and, in grey, the diffuse colour as a, since grey has no
/// metal.
pub fn from_gltf(
    gltf: &GltfMaterial,
    parameterisation: MaterialParameterisation,
    lobe: &LobeModel,
) -> ModelMaterial {
    let f0 = gltf.dielectric_f0();
    let mean_f0 = (f0[0] + f0[1] + f0[2]) / 3.0;
    match parameterisation {
        MaterialParameterisation::Grey => ModelMaterial::Grey {
            albedo: gltf.diffuse_color(),
            roughness: gltf.roughness_factor,
            specular_albedo: if lobe.specular_albedo_sets_f0 {
                (mean_f0 / lobe.fresnel_f0 as f32).clamp(0.0, 1.0)
            } else {
                gltf.dielectric_f90()
            },
        },
        MaterialParameterisation::MetallicRoughness => ModelMaterial::MetallicRoughness {
            base_color: gltf.base_color_factor,
            roughness: gltf.roughness_factor,
            metallic: gltf.metallic_factor,
            dielectric_f0: mean_f0.clamp(0.0, 1.0),
        },
    }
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
    let colour = [0, 1, 2].map(|c| mean(&mut samples.base_color.iter().map(|b| b[c])));
    let roughness = mean(&mut samples.roughness.iter().copied());
    let specular = mean(&mut samples.specular.iter().copied());
    Some(match parameterisation {
        MaterialParameterisation::Grey => ModelMaterial::Grey {
            albedo: colour,
            roughness,
            specular_albedo: specular,
        },
        MaterialParameterisation::MetallicRoughness => ModelMaterial::MetallicRoughness {
            base_color: colour,
            roughness,
            metallic: mean(&mut samples.metallic.iter().copied()),
            dielectric_f0: specular,
        },
    })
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
    use crate::sg::ggx::{FRESNEL_F0, ggx_ndf};
    use crate::stage3::material::metallic_forward;

    /// The grey lobes of the presets: the paper's (F₀ = 0.02, s scaling) and s setting F₀ = 1.
    fn grey_lobes() -> [LobeModel; 2] {
        [
            LobeModel::default(),
            LobeModel {
                fresnel_f0: 1.0,
                specular_albedo_sets_f0: true,
                ..LobeModel::default()
            },
        ]
    }

    fn grid() -> impl Iterator<Item = ([f32; 3], f32, f32, f32)> {
        let colours = [
            [0.0, 0.0, 0.0],
            [1.0, 0.77, 0.34],
            [0.3, 0.9, 0.05],
            [1.0; 3],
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
        let mr_lobe = grey_lobes()[1];
        for (b, r, m, s) in grid() {
            let model = ModelMaterial::MetallicRoughness {
                base_color: b,
                roughness: r,
                metallic: m,
                dielectric_f0: s,
            };
            let back = from_gltf(
                &to_gltf(&model, &mr_lobe),
                MaterialParameterisation::MetallicRoughness,
                &mr_lobe,
            );
            close(&parts(&model), &parts(&back), 1e-6, "metallic–roughness");
            for lobe in grey_lobes() {
                // the grid's metallic doubles as a grey s
                let model = ModelMaterial::Grey {
                    albedo: b,
                    roughness: r,
                    specular_albedo: m,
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
    fn gltf_formulas_reproduce_the_model_albedo_and_f0() {
        let mr_lobe = grey_lobes()[1];
        for (b, r, m, s) in grid() {
            let model = ModelMaterial::MetallicRoughness {
                base_color: b,
                roughness: r,
                metallic: m,
                dielectric_f0: s,
            };
            let gltf = to_gltf(&model, &mr_lobe);
            let (albedo, f0) = metallic_forward(b, m, s);
            close(&gltf.diffuse_color(), &albedo, 1e-6, "c_diff = a");
            close(&gltf.f0(), &f0, 1e-6, "glTF F0 = ours");
            assert_eq!(gltf.dielectric_f90(), 1.0, "Schlick rises to 1");
            assert_eq!(gltf.roughness_factor, r);
            for lobe in grey_lobes() {
                let gltf = to_gltf(
                    &ModelMaterial::Grey {
                        albedo: b,
                        roughness: r,
                        specular_albedo: m,
                    },
                    &lobe,
                );
                close(&gltf.diffuse_color(), &b, 0.0, "grey c_diff = a");
                // F₀·s at normal incidence; at grazing incidence 1 when s sets F₀, s when it scales the lobe.
                close(
                    &gltf.f0(),
                    &[lobe.fresnel_f0 as f32 * m; 3],
                    1e-6,
                    "grey F0",
                );
                let f90 = if lobe.specular_albedo_sets_f0 { 1.0 } else { m };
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
        let json = to_gltf(&mean, &grey_lobes()[1]).to_json("object");
        let pbr = &json["pbrMetallicRoughness"];
        assert_eq!(pbr["baseColorFactor"][3], 1.0);
        assert!((pbr["metallicFactor"].as_f64().unwrap() - 0.75).abs() < 1e-6);
        let spec = &json["extensions"][SPECULAR_EXTENSION];
        assert!((spec["specularColorFactor"][1].as_f64().unwrap() - 1.625).abs() < 1e-5);
        assert!(mean_material(&samples, &[0.0, 0.0], MaterialParameterisation::Grey).is_none());
    }
}
