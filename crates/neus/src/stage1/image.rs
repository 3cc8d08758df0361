//! Rendering whole images from a trained stage-1 model (validation views, `render`, the report).

use glam::DVec2;
use scene::camera::Camera;

use super::model::Stage1Model;
use super::trace::{ExtraPoints, TraceOptions, Tracer};
use super::train::composite_background;
use crate::occupancy::OccupancyGrid;
use crate::render::srgb::pixel_curve_forward;

/// Rays traced per batch while rendering an image.
const RENDER_BATCH: usize = 4096;

/// One rendered view; every buffer is row-major with one entry per pixel.
#[derive(Clone, Debug, Default)]
pub struct RenderedImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Volume-rendered colour (the loss's colour space: sRGB values for sRGB data), with the background field
    /// composited behind the object when the model has one.
    pub colour: Vec<[f32; 3]>,
    /// Accumulated opacity.
    pub opacity: Vec<f32>,
    /// Weighted mean unit normal in normalised space (world axes).
    pub normal: Vec<[f32; 3]>,
    /// Surface-branch diffuse colour, display sRGB (black where no surface).
    pub diffuse: Vec<[f32; 3]>,
    /// Surface-branch specular colour, display sRGB (black where no surface).
    pub specular: Vec<[f32; 3]>,
    /// Weighted mean ray distance (normalised units).
    pub depth: Vec<f32>,
}

/// Renders `camera` (in normalised space) at its own resolution.
pub fn render_image(
    model: &Stage1Model,
    grid: Option<&OccupancyGrid>,
    camera: &Camera,
    options: TraceOptions,
) -> RenderedImage {
    let (width, height) = (camera.intrinsics.width, camera.intrinsics.height);
    let pixels = width as usize * height as usize;
    let mut image = RenderedImage {
        width,
        height,
        ..Default::default()
    };
    let mut tracer = Tracer::default();
    let mut background_ws = crate::field::BackgroundWorkspace::default();
    let mut background_colour = Vec::with_capacity(RENDER_BATCH);
    let mut pixel_slope = Vec::with_capacity(RENDER_BATCH);
    let (mut origins, mut dirs) = (
        Vec::with_capacity(RENDER_BATCH),
        Vec::with_capacity(RENDER_BATCH),
    );
    for start in (0..pixels).step_by(RENDER_BATCH) {
        origins.clear();
        dirs.clear();
        for p in start..(start + RENDER_BATCH).min(pixels) {
            let pixel = DVec2::new((p % width as usize) as f64, (p / width as usize) as f64);
            let ray = camera.ray(pixel);
            origins.push(ray.origin.as_vec3().to_array());
            dirs.push(ray.direction.as_vec3().to_array());
        }
        tracer.forward(
            model,
            grid,
            &origins,
            &dirs,
            None,
            ExtraPoints::default(),
            options,
        );
        let out = &tracer.out;
        let first = image.colour.len();
        image.colour.extend_from_slice(&out.colour);
        if model.behind_object(
            &origins,
            &dirs,
            None,
            &mut background_colour,
            &mut background_ws,
        ) {
            composite_background(&mut image.colour[first..], &out.opacity, &background_colour);
        }
        if model.encodes_pixels(options.curve) {
            pixel_curve_forward(options.curve, &mut image.colour[first..], &mut pixel_slope);
        }
        image.opacity.extend_from_slice(&out.opacity);
        image.normal.extend_from_slice(&out.normal);
        image.depth.extend_from_slice(&out.depth);
        if options.surface {
            let (d, s) = tracer.split_images();
            image.diffuse.extend_from_slice(&d);
            image.specular.extend_from_slice(&s);
        } else {
            image.diffuse.resize(image.colour.len(), [0.0; 3]);
            image.specular.resize(image.colour.len(), [0.0; 3]);
        }
    }
    image
}
