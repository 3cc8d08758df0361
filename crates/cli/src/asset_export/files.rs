//! The asset folder's maps, model files, light and viewer page.

use anyhow::{Context, Result};
use asset::bake::MaterialMaps;
use asset::frame::{LATLONG_MAPPING, normalised_to_asset};
use asset::glb::{GlbTextures, write_glb};
use asset::model::{ObjMaterial, TexturedMesh, write_coloured_ply};
use asset::tangents::TangentAtlas;
use asset::textures::{Encoding, grey_png, metallic_roughness_rgb, normal_rgb, rgb_png};
use glam::DVec3;
use neus::stage3::export::{DEFAULT_ENV_HEIGHT, DEFAULT_ENV_WIDTH, light_image, write_lobes_json};
use pipeline::{AssetLayout, Trained};
use scene::image::write_hdr;

use super::description::LightJson;
use super::staging::Output;
use super::{MapPngs, Models};
use crate::asset_materials::MaterialSource;
use crate::choices::ModelFormat;
use crate::viewer_page::{ViewerSources, data_url, viewer_html};

impl MapPngs {
    /// Encodes the glTF maps of `maps` and writes them into `output`.
    pub(super) fn write(output: &mut Output, maps: &MaterialMaps, size: u32) -> Result<Self> {
        Ok(Self {
            base_colour: output.map(
                AssetLayout::BASE_COLOUR,
                "base colour (glTF baseColorTexture; map_Kd)",
                Encoding::Srgb,
                rgb_png(&maps.base_colour, size, Encoding::Srgb),
            )?,
            metallic_roughness: output.map(
                AssetLayout::METALLIC_ROUGHNESS,
                "glTF metallicRoughnessTexture: G = roughness (GGX alpha = roughness²), B = metalness, R unused (0)",
                Encoding::Linear,
                rgb_png(&metallic_roughness_rgb(maps), size, Encoding::Linear),
            )?,
            specular: output.map(
                AssetLayout::SPECULAR,
                "specular F0 at normal incidence (KHR_materials_specular specularColorTexture)",
                Encoding::Srgb,
                rgb_png(&maps.specular_f0, size, Encoding::Srgb),
            )?,
            normal: output.map(
                AssetLayout::NORMAL,
                "tangent-space normal of the SDF against the mesh's MikkTSpace frame (glTF normalTexture; norm / map_Bump): \
                 RGB = (x, y, z)/2 + 1/2, x along the tangent, y up the image",
                Encoding::Linear,
                rgb_png(&normal_rgb(maps), size, Encoding::Linear),
            )?,
        })
    }
}

/// A normalised-frame vector in the asset frame (y up), as the model files store it.
fn to_asset(v: DVec3) -> [f32; 3] {
    normalised_to_asset(v).as_vec3().to_array()
}

/// The atlas mesh in the asset frame, as `model.glb` and `model.obj` store it.
pub(super) fn asset_mesh(tangent_atlas: &TangentAtlas) -> TexturedMesh {
    TexturedMesh {
        positions: tangent_atlas
            .atlas
            .positions
            .iter()
            .map(|&p| to_asset(p))
            .collect(),
        normals: tangent_atlas.normals.iter().map(|&n| to_asset(n)).collect(),
        tangents: tangent_atlas
            .tangents
            .iter()
            .map(|t| {
                let [x, y, z] = to_asset(DVec3::new(t[0].into(), t[1].into(), t[2].into()));
                [x, y, z, t[3]]
            })
            .collect(),
        uvs: tangent_atlas.atlas.uvs.clone(),
        triangles: tangent_atlas.atlas.triangles.clone(),
    }
}

impl Models<'_> {
    /// Writes each requested format once, in the order asked; returns the model files written and the size of
    /// `model.glb` when it is one of them.
    pub(super) fn write(&self, output: &mut Output) -> Result<(Vec<&'static str>, Option<u64>)> {
        let mut glb_bytes = None;
        let mut models = Vec::new();
        for format in dedup(self.export.options.formats) {
            match format {
                ModelFormat::Glb => {
                    glb_bytes = Some(self.write_glb(output)?);
                    models.push(AssetLayout::GLB);
                }
                ModelFormat::Obj => {
                    self.write_obj(output)?;
                    models.extend([AssetLayout::OBJ, AssetLayout::MTL]);
                }
                ModelFormat::Ply => {
                    self.write_ply(output)?;
                    models.push(AssetLayout::PLY);
                }
            }
        }
        Ok((models, glb_bytes))
    }

    /// Writes `model.glb` with the maps embedded; returns its size in bytes.
    fn write_glb(&self, output: &Output) -> Result<u64> {
        let path = output.dir.join(AssetLayout::GLB);
        let pngs = self.pngs;
        let textures = GlbTextures {
            base_colour: &pngs.base_colour,
            metallic_roughness: &pngs.metallic_roughness,
            specular: &pngs.specular,
            normal: &pngs.normal,
        };
        write_glb(&path, &self.textured, textures, self.generator)?;
        Ok(std::fs::metadata(&path)?.len())
    }

    /// Writes `model.obj` and `model.mtl`, with the grey roughness and metalness maps the MTL names.
    fn write_obj(&self, output: &mut Output) -> Result<()> {
        let size = self.export.options.texture_size;
        let maps = &self.surface.maps;
        let channel = |c: usize| maps.roughness_metallic.iter().map(move |v| v[c]);
        output.map(
            AssetLayout::ROUGHNESS,
            "roughness, grey (map_Pr)",
            Encoding::Linear,
            grey_png(channel(0), size),
        )?;
        output.map(
            AssetLayout::METALLIC,
            "metalness, grey (map_Pm)",
            Encoding::Linear,
            grey_png(channel(1), size),
        )?;
        let material = ObjMaterial {
            base_colour: AssetLayout::BASE_COLOUR,
            roughness: AssetLayout::ROUGHNESS,
            metallic: AssetLayout::METALLIC,
            normal: AssetLayout::NORMAL,
            comment: self.generator,
        };
        self.textured.write_obj(
            &output.dir.join(AssetLayout::OBJ),
            &output.dir.join(AssetLayout::MTL),
            &material,
        )?;
        Ok(())
    }

    /// Writes `model.ply`: the simplified mesh (no atlas seams) with SDF normals and base colours per vertex.
    fn write_ply(&self, output: &Output) -> Result<()> {
        let (mesh, normals) = (&self.surface.simplified.mesh, &self.surface.normals);
        let as_f32 = |v: &DVec3| v.as_vec3().to_array();
        let points: Vec<[f32; 3]> = mesh.positions.iter().map(as_f32).collect();
        let unit: Vec<[f32; 3]> = normals.iter().map(as_f32).collect();
        let colours: Vec<[u8; 3]> = self
            .export
            .materials
            .samples(&points, &unit)
            .iter()
            .map(|s| s.base_colour.map(|c| Encoding::Srgb.byte(c)))
            .collect();
        let positions: Vec<[f32; 3]> = mesh.positions.iter().map(|&p| to_asset(p)).collect();
        let turned: Vec<[f32; 3]> = normals.iter().map(|&n| to_asset(n)).collect();
        write_coloured_ply(
            &output.dir.join(AssetLayout::PLY),
            &positions,
            &turned,
            &colours,
            &mesh.triangles,
        )?;
        Ok(())
    }
}

/// Writes stage 3's light (the lat-long HDR and its lobes) when there is one; returns its `asset.json` entry.
pub(super) fn write_light(
    output: &mut Output,
    materials: &MaterialSource<'_>,
) -> Result<Option<LightJson>> {
    let Some(model) = &materials.stage3 else {
        return Ok(None);
    };
    let lobes = model.lights();
    let image = light_image(&lobes, DEFAULT_ENV_WIDTH, DEFAULT_ENV_HEIGHT)?;
    write_hdr(&output.dir.join(AssetLayout::ENVIRONMENT), &image)?;
    write_lobes_json(&output.dir.join(AssetLayout::ENVIRONMENT_LOBES), &lobes)?;
    output
        .files
        .extend([AssetLayout::ENVIRONMENT, AssetLayout::ENVIRONMENT_LOBES]);
    Ok(Some(LightJson {
        file: AssetLayout::ENVIRONMENT,
        width: DEFAULT_ENV_WIDTH,
        height: DEFAULT_ENV_HEIGHT,
        frame: "asset (y up)",
        mapping: LATLONG_MAPPING,
        lobes: AssetLayout::ENVIRONMENT_LOBES,
        lobes_frame: "the normalised scene's axes (z up): an asset direction (X, Y, Z) is the lobes' (X, −Z, Y)",
    }))
}

/// Writes the self-contained viewer page: `model.glb` and, `with_light`, the environment inlined as data URLs.
pub(super) fn write_viewer(output: &mut Output, trained: &Trained, with_light: bool) -> Result<()> {
    let read = |name: &str| {
        let path = output.dir.join(name);
        std::fs::read(&path).with_context(|| format!("cannot read {}", path.display()))
    };
    let sources = ViewerSources {
        model: data_url("model/gltf-binary", &read(AssetLayout::GLB)?),
        environment: if with_light {
            Some(data_url(
                "image/vnd.radiance",
                &read(AssetLayout::ENVIRONMENT)?,
            ))
        } else {
            None
        },
        user_environment: None,
    };
    let title = format!("{} — factored-neus asset", trained.run.root().display());
    output.write(
        AssetLayout::VIEWER,
        viewer_html(&title, &sources).as_bytes(),
    )
}

/// `formats` without repeats, in their order.
fn dedup(formats: &[ModelFormat]) -> Vec<ModelFormat> {
    let mut out = Vec::new();
    for &f in formats {
        if !out.contains(&f) {
            out.push(f);
        }
    }
    out
}
