//! `asset.json`: what an export wrote and how to read it.

use asset::frame::world_to_asset;
use asset::glb::{SPECULAR_COLOR_FACTOR, SPECULAR_EXTENSION};
use serde::Serialize;

use super::Models;

/// `asset.json`.
#[derive(Serialize)]
pub(super) struct AssetJson {
    generator: String,
    run: String,
    source_mesh: String,
    stage3: bool,
    base_colour_source: &'static str,
    triangles: usize,
    vertices: usize,
    source_triangles: usize,
    simplification_error: f32,
    texture_size: u32,
    charts: u32,
    atlas_utilization: f32,
    atlas_padding_texels: u32,
    dilation_texels: u32,
    frame: FrameJson,
    models: Vec<&'static str>,
    maps: Vec<MapJson>,
    specular: SpecularJson,
    light: Option<LightJson>,
    seconds: f64,
}

#[derive(Serialize)]
struct FrameJson {
    up: &'static str,
    units: &'static str,
    /// Row-major 4 × 4: asset = M · [world; 1].
    world_to_asset: [[f64; 4]; 4],
}

#[derive(Serialize)]
pub(super) struct MapJson {
    pub(super) file: &'static str,
    pub(super) content: &'static str,
    pub(super) colour_space: &'static str,
}

#[derive(Serialize)]
struct SpecularJson {
    extension: &'static str,
    specular_factor: f32,
    specular_color_factor: f32,
    meaning: &'static str,
}

#[derive(Serialize)]
pub(super) struct LightJson {
    pub(super) file: &'static str,
    pub(super) width: usize,
    pub(super) height: usize,
    pub(super) frame: &'static str,
    pub(super) mapping: &'static str,
    pub(super) lobes: &'static str,
    pub(super) lobes_frame: &'static str,
}

impl Models<'_> {
    /// `asset.json` of the export, with the model files, maps and light written.
    pub(super) fn describe(
        &self,
        models: Vec<&'static str>,
        maps: Vec<MapJson>,
        light: Option<LightJson>,
    ) -> AssetJson {
        let (export, surface) = (self.export, self.surface);
        let m = world_to_asset(&surface.to_world);
        AssetJson {
            generator: self.generator.to_string(),
            run: export.trained.run.root().display().to_string(),
            source_mesh: export.options.mesh.display().to_string(),
            stage3: export.materials.stage3.is_some(),
            base_colour_source: export.materials.base_colour_source(),
            triangles: surface.simplified.mesh.triangles.len(),
            vertices: self.textured.positions.len(),
            source_triangles: surface.source_triangles,
            simplification_error: surface.simplified.relative_error,
            texture_size: export.options.texture_size,
            charts: surface.charts,
            atlas_utilization: surface.utilization,
            atlas_padding_texels: surface.padding,
            dilation_texels: surface.dilation,
            frame: FrameJson {
                up: "+Y",
                units: "the normalised scene: the region of interest is the unit sphere",
                world_to_asset: [0, 1, 2, 3].map(|r| m.row(r).to_array()),
            },
            models,
            maps,
            specular: SpecularJson {
                extension: SPECULAR_EXTENSION,
                specular_factor: 1.0,
                specular_color_factor: SPECULAR_COLOR_FACTOR,
                meaning: "glTF's dielectric F0 = min(0.04 · specularColorFactor · specularColorTexture, 1) · specularFactor; \
                          with the factor 1/0.04 the renderer's F0 is the texture's value",
            },
            light,
            seconds: export.started.elapsed().as_secs_f64(),
        }
    }
}
