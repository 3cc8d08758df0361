//! The stage-3 companions of a rendered view, from the trained materials and light at the stage-1 surface:
//! `_albedo.png` (diffuse albedo, linear, sRGB-encoded), `_roughness.png` (grey, value·255 as stored),
//! `_specular_albedo.png` (the RGB reflectance at normal incidence of the physical material the model renders as,
//! `Stage3Model::reflectance_at_normal_incidence`; linear, sRGB-encoded), with metallic–roughness `_base_color.png`
//! and `_metallic.png` (that material's glTF base colour, linear, sRGB-encoded, and metalness, grey, value·255: what
//! the exported asset stores), `_diffuse_shading.png` and `_specular_shading.png` (the diffuse and
//! specular radiance, direct + indirect, linear, sRGB-encoded) and `_rerender.png` (the stage-3 rendering
//! equation's output, as the photos are stored). The background is black.

use std::path::Path;

use anyhow::Result;
use neus::config::MaterialParameterisation;
use neus::render::srgb::SurfaceCurve;
use neus::sg::Sg;
use neus::stage2::Stage2Transport;
use neus::stage3::gltf_material::{GltfMaterial, point_materials};
use neus::stage3::relight::relight;
use neus::stage3::{RenderedPixels, Stage3Model};
use pipeline::{Trained, stage3_pixels::ViewPixels};
use scene::image::{ColourSpace, RgbImage, write_png};
use scene::rays::PixelRays;

use crate::images::display_image;

/// Seed of the cone directions of the visibility (the same for every view, so images are reproducible).
pub const RENDER_SEED: u64 = 0x5EED_C0DE;

/// A run's trained stage-3 model with its light transport, ready to render.
pub struct Stage3Renderer {
    /// The materials and light.
    pub model: Stage3Model,
    /// The stage-2 fields.
    pub transport: Stage2Transport,
    /// Rays of every frame of the dataset.
    pub rays: PixelRays,
}

/// A linear image from per-pixel values (clipped to [0, 1]); [`write_png`] sRGB-encodes it.
pub fn linear_image(width: u32, height: u32, values: &[[f32; 3]]) -> RgbImage {
    RgbImage {
        width,
        height,
        data: values
            .iter()
            .flat_map(|c| c.map(|v| v.clamp(0.0, 1.0)))
            .collect(),
    }
}

impl Stage3Renderer {
    /// The run's stage-3 model and its transport, or `None` when the run has no stage-3 checkpoint (or no stage 2).
    pub fn open(trained: &Trained) -> Result<Option<Self>> {
        let Some((config, fields)) = crate::stage2_run::load_fields(trained)? else {
            return Ok(None);
        };
        let Some(model) = crate::stage3_run::load_model(trained, &config)? else {
            return Ok(None);
        };
        Ok(Some(Self {
            model,
            transport: Stage2Transport::new(fields),
            rays: PixelRays::new(&trained.dataset),
        }))
    }

    /// Renders frame `index` at full resolution and writes the stage-3 images `<stem>_*.png` into `dir` (six, or
    /// eight with metallic–roughness materials).
    pub fn write_view(
        &self,
        trained: &Trained,
        index: usize,
        dir: &Path,
        stem: &str,
    ) -> Result<()> {
        let view = ViewPixels::trace(
            trained,
            &self.rays,
            index,
            self.model.config.shading_normal_scale,
        );
        let space = trained.dataset.colour_space;
        let settings = self
            .model
            .render_settings(SurfaceCurve::from(space), true, RENDER_SEED);
        let out = self.model.render(
            &view.pixels,
            &self.model.lights(),
            &self.transport,
            &settings,
        );
        let m = &out.materials;
        // The physical material the model renders as, as the asset stores it (gltf_material's module docs).
        let gltf = point_materials(&self.model, m);
        let (w, h) = (view.width, view.height);
        let full = |values: Vec<[f32; 3]>| view.scatter(values.into_iter(), [0.0; 3]);
        let grey = |values: &[f32]| {
            display_image(
                w,
                h,
                full(values.iter().map(|&v| [v; 3]).collect()).into_iter(),
            )
        };
        let mut images = vec![
            ("albedo", linear_image(w, h, &full(m.albedo.clone()))),
            ("roughness", grey(&m.roughness)),
            (
                "specular_albedo",
                linear_image(w, h, &full(gltf.iter().map(GltfMaterial::f0).collect())),
            ),
            ("diffuse_shading", linear_image(w, h, &full(out.diffuse))),
            ("specular_shading", linear_image(w, h, &full(out.specular))),
            (
                "rerender",
                match space {
                    ColourSpace::Srgb => display_image(w, h, full(out.colour).into_iter()),
                    ColourSpace::Linear => linear_image(w, h, &full(out.colour)),
                },
            ),
        ];
        if self.model.material.parameterisation() == MaterialParameterisation::MetallicRoughness {
            let base = gltf.iter().map(|g| g.base_color_factor).collect();
            let metallic: Vec<f32> = gltf.iter().map(|g| g.metallic_factor).collect();
            images.push(("base_color", linear_image(w, h, &full(base))));
            images.push(("metallic", grey(&metallic)));
        }
        for (suffix, image) in images {
            write_png(&dir.join(format!("{stem}_{suffix}.png")), &image, None)?;
        }
        Ok(())
    }
}

impl Stage3Renderer {
    /// Frame `index` shaded with the trained materials under `lights` (no capture-time indirect light): the
    /// traced view and its per-pixel diffuse and specular radiance.
    pub fn relit_view(
        &self,
        trained: &Trained,
        index: usize,
        lights: &[Sg<f32>],
    ) -> (ViewPixels, RenderedPixels) {
        let view = ViewPixels::trace(
            trained,
            &self.rays,
            index,
            self.model.config.shading_normal_scale,
        );
        let out = relight(
            &self.model,
            &view.pixels,
            lights,
            &self.transport,
            SurfaceCurve::Linear,
            RENDER_SEED,
        );
        (view, out)
    }
}

/// Per-channel factors on the two radiance terms of a relit view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RelitScale {
    /// Multiplies the diffuse radiance (linear in the albedo, so this rescales the albedo).
    pub diffuse: [f32; 3],
    /// Multiplies the specular radiance (linear in s, or with the diffuse factor in the light's brightness).
    pub specular: [f32; 3],
}

impl RelitScale {
    /// The rendering as it is.
    pub const NONE: Self = Self {
        diffuse: [1.0; 3],
        specular: [1.0; 3],
    };
}

/// The linear image of a relit view with its diffuse and specular radiance scaled per channel by `scale`:
/// clip(k_d·diffuse + k_s·specular), black background.
pub fn relit_image(view: &ViewPixels, out: &RenderedPixels, scale: RelitScale) -> RgbImage {
    let colour = out
        .diffuse
        .iter()
        .zip(&out.specular)
        .map(|(d, s)| [0, 1, 2].map(|c| scale.diffuse[c] * d[c] + scale.specular[c] * s[c]));
    linear_image(view.width, view.height, &view.scatter(colour, [0.0; 3]))
}
