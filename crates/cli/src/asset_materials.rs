//! The one place where the asset export meets the trained models' own representation of materials: a
//! [`MaterialSource`] turns surface points into the glTF quantities the baker stores ([`PbrSample`]).
//!
//! * With stage 3: the physical glTF material that renders as the model does
//!   ([`neus::stage3::gltf_material::point_materials`]): base colour, roughness (the GGX α = r², glTF's
//!   convention), metalness and the dielectric F₀ (`KHR_materials_specular`), with the NDF amplitude of the lobe
//!   carried into them (the code's lobe reflects twice a normalised GGX with the same F₀). The specular albedo
//!   network sees the reflection direction; with no viewer the asset stores its value at normal view (ω_r = n).
//! * Without stage 3: base colour = stage 1's diffuse colour c_d (it still holds the capture's shading), roughness
//!   1, metalness 0, F₀ = 0.04 (glTF's default dielectric).
//!
//! Points are first moved onto the SDF's zero level along their normal (one Newton step, x − f(x)·n): the
//! simplified mesh lies a little off the surface where the material fields were fitted. There the SDF's normal (on
//! the stencil stage 3 shaded with) is the detail the normal map keeps, and the normal the materials are read with.

use asset::bake::PbrSample;
use neus::stage1::Stage1Model;
use neus::stage3::gltf_material::point_materials;
use neus::stage3::{Stage3Model, SurfacePixel};
use neus::surface::{ModelProbe, unit_normals};

/// Roughness of a run without stage 3 (fully rough: the base colour then looks as the photos did).
const STAGE1_ROUGHNESS: f32 = 1.0;
/// F₀ of a run without stage 3: glTF's default dielectric (ior 1.5).
const STAGE1_F0: f32 = 0.04;

/// The largest move onto the surface (normalised units, 1 % of the unit sphere's diameter): the simplified mesh is
/// far closer than that, so a larger |f| means a point where the SDF is no distance and the move would mislead.
const MAX_SNAP: f32 = 0.02;
/// An SDF normal shorter than this (before normalising) came from a flat stretch of the SDF, where the caller's
/// normal is used instead.
const MIN_NORMAL_LENGTH: f32 = 0.5;

/// Where the materials come from.
pub struct MaterialSource<'a> {
    /// The stage-1 model (the surface, and the diffuse colour without stage 3).
    pub stage1: &'a Stage1Model,
    /// The stage-3 model, when the run has one.
    pub stage3: Option<Stage3Model>,
    /// The SDF normals' stencil, × stage 1's normal step (`stage3.shading_normal_scale`).
    pub normal_scale: f32,
}

impl MaterialSource<'_> {
    /// What the base colour is, for the user and `asset.json`.
    pub fn base_colour_source(&self) -> &'static str {
        match self.stage3 {
            Some(_) => "stage-3 base colour",
            None => {
                "stage-1 diffuse colour (the run has no stage 3: no albedo, roughness, specular or light)"
            }
        }
    }

    /// The materials at `points` (normalised frame) with unit normals `normals`.
    pub fn samples(&self, points: &[[f32; 3]], normals: &[[f32; 3]]) -> Vec<PbrSample> {
        let points = onto_surface(self.stage1, points, normals);
        let normals = self.sdf_normals(&points, normals);
        let normals = normals.as_slice();
        match &self.stage3 {
            Some(model) => {
                let pixels: Vec<SurfacePixel> = points
                    .iter()
                    .zip(normals)
                    .map(|(&point, &normal)| SurfacePixel {
                        point,
                        normal,
                        view_dir: normal,
                        target_rgb: [0.0; 3],
                        weight: 1.0,
                    })
                    .collect();
                point_materials(model, &model.materials(&pixels))
                    .into_iter()
                    .zip(normals)
                    .map(|(gltf, &normal)| PbrSample {
                        base_colour: gltf.base_color_factor,
                        roughness: gltf.roughness_factor,
                        metallic: gltf.metallic_factor,
                        specular_f0: gltf.dielectric_f0(),
                        normal,
                    })
                    .collect()
            }
            None => {
                let mut colour = vec![[0.0; 3]; points.len()];
                ModelProbe::new(self.stage1).diffuse_colour(&points, &mut colour);
                colour
                    .into_iter()
                    .zip(normals)
                    .map(|(base_colour, &normal)| PbrSample {
                        base_colour,
                        roughness: STAGE1_ROUGHNESS,
                        metallic: 0.0,
                        specular_f0: [STAGE1_F0; 3],
                        normal,
                    })
                    .collect()
            }
        }
    }

    /// The SDF's unit normals at `points` (normalised frame); where its gradient vanishes, `fallback`'s.
    pub fn sdf_normals(&self, points: &[[f32; 3]], fallback: &[[f32; 3]]) -> Vec<[f32; 3]> {
        let sdf = unit_normals(&mut ModelProbe::new(self.stage1), points, self.normal_scale);
        sdf.into_iter()
            .zip(fallback)
            .map(|(g, &f)| {
                let length = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
                if length >= MIN_NORMAL_LENGTH {
                    g.map(|c| c / length)
                } else {
                    f
                }
            })
            .collect()
    }
}

/// x − f(x)·n for every point (module docs); points where |f| exceeds [`MAX_SNAP`] (or is not finite) stay.
fn onto_surface(model: &Stage1Model, points: &[[f32; 3]], normals: &[[f32; 3]]) -> Vec<[f32; 3]> {
    let f = model.sdf_values(points);
    points
        .iter()
        .zip(normals)
        .zip(f)
        .map(|((p, n), f)| {
            let f = if f.abs() <= MAX_SNAP { f } else { 0.0 };
            [0, 1, 2].map(|a| p[a] - f * n[a])
        })
        .collect()
}
