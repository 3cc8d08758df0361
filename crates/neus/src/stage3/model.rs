//! The stage-3 model: the raw SG environment light and the material networks, with the shared forward pass of a
//! batch of surface pixels (materials, per-lobe visibility, indirect lobes, closed-form shading).

use std::path::Path;

use nn::{Parameter, TensorView};
use rand::SeedableRng;

use super::cone::{ConeSamples, ConeScratch};
use super::gltf_material::{GltfMaterial, point_materials};
use super::material::{MaterialField, MaterialSamples, MaterialWorkspace};
use super::pixels::{SurfacePixel, reflect};
use super::shading::{PointRender, RenderBatch, ShadingModel, output_colour};
use super::transport::LightTransport;
use crate::config::Stage3Config;
use crate::error::{NeusError, Result};
use crate::render::srgb::SurfaceCurve;
use crate::sg::ggx::LobeModel;
use crate::sg::light::{decode_lobes, init_light_raw};
use crate::sg::lobe::LOBE_LEN;
use crate::sg::shade::SurfacePoint;
use crate::sg::{Sg, V3};

/// Index of the raw light in [`Stage3Model::params`].
pub const LIGHT_PARAM: usize = 0;
/// Checkpoint name of the raw light (7 numbers per lobe: axis, λ, μ; METHOD.md §3.2).
const LIGHT_NAME: &str = "light";
/// Mixed into the seed for the material initialisation so it is independent of the light's draws.
const MATERIAL_SEED_MIX: u64 = 0xD1B5_4A32_D192_ED03;
/// Pixels per forward pass of the inference helpers (bounds their memory).
const INFERENCE_CHUNK: usize = 4096;

/// The trained quantities of stage 3.
pub struct Stage3Model {
    /// The configuration it was built from.
    pub config: Stage3Config,
    /// The material networks.
    pub material: MaterialField,
    /// All parameters: the raw light first ([`LIGHT_PARAM`]), then the material networks'.
    pub params: Vec<Parameter>,
}

/// Buffers of one batch forward, reused across steps.
#[derive(Default)]
pub struct BatchWorkspace {
    pub(crate) points: Vec<[f32; 3]>,
    pub(crate) normals: Vec<[f32; 3]>,
    pub(crate) reflect: Vec<[f32; 3]>,
    pub(crate) visibility: Vec<f32>,
    pub(crate) indirect: Vec<Sg<f32>>,
    pub(crate) indirect_per_point: usize,
    pub(crate) surface: Vec<SurfacePoint<f32>>,
    pub(crate) renders: Vec<PointRender<f32>>,
    pub(crate) materials: MaterialSamples,
    pub(crate) material_ws: MaterialWorkspace,
    cone: ConeScratch,
}

/// How the inference helpers render.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderSettings {
    /// Output curve: sRGB for sRGB training images, identity for linear ones.
    pub curve: SurfaceCurve,
    /// Cone samples per light lobe for the visibility.
    pub cone_samples: usize,
    /// Seed of the cone directions.
    pub seed: u64,
    /// Add the transport's indirect lobes (they belong to the capture's lighting, so relighting leaves them out).
    pub include_indirect: bool,
    /// The shading model's switches (`sai_on_direct`, F₀).
    pub shading: ShadingModel,
}

/// Per-pixel outputs of [`Stage3Model::render`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RenderedPixels {
    /// Output colour C in the training colour space, in [0, 1].
    pub colour: Vec<[f32; 3]>,
    /// Diffuse radiance (direct + indirect), linear.
    pub diffuse: Vec<[f32; 3]>,
    /// Specular radiance (direct + indirect), linear.
    pub specular: Vec<[f32; 3]>,
    /// The materials.
    pub materials: MaterialSamples,
}

impl Stage3Model {
    /// A fresh model: the light of METHOD.md §3.2 and freshly initialised material networks, from `seed`.
    pub fn new(config: &Stage3Config, seed: u64) -> Result<Self> {
        let raw = init_light_raw(config.light_lobes, seed, config.light_encoding)
            .map_err(|e| NeusError::Config(format!("stage3.light_lobes: {e}")))?;
        let mut params = vec![Parameter::dense(
            LIGHT_NAME,
            raw,
            vec![TensorView {
                name: "lobes".into(),
                shape: vec![config.light_lobes, LOBE_LEN],
                offset: 0,
            }],
            config.light_learning_rate,
        )];
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed ^ MATERIAL_SEED_MIX);
        let material = MaterialField::new(
            &config.material,
            config.view_independent_specular_albedo,
            config.learning_rate,
            config.grid_learning_rate,
            &mut params,
            &mut rng,
        )?;
        Ok(Self {
            config: config.clone(),
            material,
            params,
        })
    }

    /// Reads a model from a checkpoint written by [`crate::stage3::Trainer::save`]; returns it with the number of
    /// steps it was trained for.
    pub fn load(config: &Stage3Config, path: &Path) -> Result<(Self, u64)> {
        let mut model = Self::new(config, 0)?;
        let mut adam = nn::Adam::new(
            nn::AdamConfig::default(),
            nn::LrSchedule::constant(),
            &model.params,
        );
        nn::checkpoint::load(path, &mut model.params, &mut adam)
            .map_err(|e| crate::trainer::checkpoint_error(path, e))?;
        Ok((model, adam.step))
    }

    /// The raw light parameters (7 per lobe).
    pub fn light_raw(&self) -> &[f32] {
        &self.params[LIGHT_PARAM].data
    }

    /// The decoded light lobes (unit axis, λ and μ per the configured encoding).
    pub fn lights(&self) -> Vec<Sg<f32>> {
        decode_lobes(self.light_raw(), self.config.light_encoding)
    }

    /// Forward pass of a batch: materials, the per-lobe visibility from the transport along `cones`, the indirect
    /// lobes (when `include_indirect`), and the shading of every pixel into `ws.renders`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn forward_batch(
        &self,
        pixels: &[SurfacePixel],
        lights: &[Sg<f32>],
        cones: &ConeSamples,
        transport: &dyn LightTransport,
        include_indirect: bool,
        shading: ShadingModel,
        ws: &mut BatchWorkspace,
    ) {
        let n = pixels.len();
        ws.points.clear();
        ws.normals.clear();
        ws.reflect.clear();
        for p in pixels {
            ws.points.push(p.point);
            ws.normals.push(p.normal);
            ws.reflect.push(reflect(p.view_dir, p.normal));
        }
        self.material.forward(
            &self.params,
            &ws.points,
            &ws.reflect,
            &mut ws.materials,
            &mut ws.material_ws,
        );
        ws.visibility.resize(n * lights.len(), 0.0);
        cones.visibility(
            transport,
            &ws.points,
            &ws.normals,
            &mut ws.visibility,
            &mut ws.cone,
        );
        ws.indirect_per_point = if include_indirect {
            transport.indirect_lobes_per_point()
        } else {
            0
        };
        ws.indirect.resize(n * ws.indirect_per_point, Sg::ZERO);
        if ws.indirect_per_point > 0 {
            transport.indirect_lobes(&ws.points, &mut ws.indirect);
        }
        ws.surface.clear();
        let m = &ws.materials;
        for (i, p) in pixels.iter().enumerate() {
            ws.surface.push(SurfacePoint {
                normal: V3::from_array(p.normal),
                view: V3::from_array(p.view_dir),
                albedo: V3::from_array(m.albedo[i]),
                roughness: m.roughness[i],
                specular_albedo: V3::from_array(m.specular_albedo[i]),
            });
        }
        let mut renders = std::mem::take(&mut ws.renders);
        renders.resize(n, PointRender::default());
        batch_of(ws, lights, shading).render(&mut renders);
        ws.renders = renders;
    }

    /// The shading switches of this model's configuration.
    pub fn shading_model(&self) -> ShadingModel {
        ShadingModel {
            specular_albedo: self.config.specular_albedo,
            sai_on_direct: self.config.sai_on_direct,
            lobe: LobeModel {
                fresnel_f0: self.config.fresnel_f0,
                specular_albedo_sets_f0: self.config.specular_albedo_sets_f0,
                ndf: self.config.ndf_amplitude,
            },
        }
    }

    /// Settings that render as training does: this model's cone samples and shading model, indirect light
    /// included or not, output through `curve`.
    pub fn render_settings(
        &self,
        curve: SurfaceCurve,
        include_indirect: bool,
        seed: u64,
    ) -> RenderSettings {
        RenderSettings {
            curve,
            cone_samples: self.config.cone_samples,
            seed,
            include_indirect,
            shading: self.shading_model(),
        }
    }

    /// Materials at the given surface pixels (forward only, in chunks), e.g. for albedo/roughness maps.
    pub fn materials(&self, pixels: &[SurfacePixel]) -> MaterialSamples {
        let mut all = MaterialSamples::default();
        let mut ws = MaterialWorkspace::default();
        let mut out = MaterialSamples::default();
        for chunk in pixels.chunks(INFERENCE_CHUNK) {
            let points: Vec<[f32; 3]> = chunk.iter().map(|p| p.point).collect();
            let dirs: Vec<[f32; 3]> = chunk
                .iter()
                .map(|p| reflect(p.view_dir, p.normal))
                .collect();
            self.material
                .forward(&self.params, &points, &dirs, &mut out, &mut ws);
            all.append(&out);
        }
        all
    }

    /// The reflectance at normal incidence of `materials` as the physical material (the normalised GGX of glTF,
    /// Blender and Mitsuba) that renders as this model's lobe does, per channel: glTF's F₀ of [`point_materials`],
    /// at most 1 since every glTF factor it mixes is clipped to glTF's range. That is `fresnel_f0` × the RGB specular albedo (in metallic–roughness, F₀ = 1, the
    /// coloured (1 − m)·s_d + m·b), times the lobe's [`LobeModel::reflectance_scale`]: 2 with the code's NDF
    /// amplitude, whose lobe is twice the normalised one.
    pub fn reflectance_at_normal_incidence(&self, materials: &MaterialSamples) -> Vec<[f32; 3]> {
        point_materials(self, materials)
            .iter()
            .map(GltfMaterial::f0)
            .collect()
    }

    /// Renders `pixels` under `lights` (this model's own light, or fitted lobes for relighting) with the
    /// transport's visibility (and indirect light if asked), in chunks.
    pub fn render(
        &self,
        pixels: &[SurfacePixel],
        lights: &[Sg<f32>],
        transport: &dyn LightTransport,
        settings: &RenderSettings,
    ) -> RenderedPixels {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(settings.seed);
        let cones = ConeSamples::draw(lights, settings.cone_samples.max(1), &mut rng);
        let mut ws = BatchWorkspace::default();
        let mut out = RenderedPixels::default();
        for chunk in pixels.chunks(INFERENCE_CHUNK) {
            self.forward_batch(
                chunk,
                lights,
                &cones,
                transport,
                settings.include_indirect,
                settings.shading,
                &mut ws,
            );
            for r in &ws.renders {
                out.colour.push(output_colour(settings.curve, r.linear).0);
                out.diffuse
                    .push((r.direct.diffuse + r.indirect.diffuse).to_array());
                out.specular
                    .push((r.direct.specular + r.indirect.specular).to_array());
            }
            out.materials.append(&ws.materials);
        }
        out
    }
}

/// The [`RenderBatch`] view of a forward's buffers.
pub(crate) fn batch_of<'a>(
    ws: &'a BatchWorkspace,
    lights: &'a [Sg<f32>],
    shading: ShadingModel,
) -> RenderBatch<'a> {
    RenderBatch {
        points: &ws.surface,
        lights,
        visibility: &ws.visibility,
        indirect: &ws.indirect,
        indirect_per_point: ws.indirect_per_point,
        model: shading,
    }
}
