//! The stage-3 surface pixels of a run: camera rays traced to the frozen stage-1 surface, for training (the
//! training views' pixels with their photo colours) and for rendering one view.

use anyhow::{Result, bail};
use neus::stage3::SurfacePixel;
use neus::surface::{ModelProbe, TraceSettings, surface_points_of};
use rand::{RngExt, SeedableRng};
use scene::colour::linear_to_srgb;
use scene::dataset::Split;
use scene::image::ColourSpace;
use scene::rays::PixelRays;

use crate::trained::Trained;

/// Most training rays traced for stage 3. A run with more training pixels draws this many uniformly at random
/// (seeded), which keeps the trace to seconds and the pixel set to ~14 MB while still covering every view.
pub const MAX_TRAINING_RAYS: usize = 1 << 18;
/// Rays per call of the surface tracer (bounds its memory).
const TRACE_CHUNK: usize = 1 << 16;
/// Mixed into the run's seed for the pixel draw.
const PIXEL_SEED_MIX: u64 = 0x3A5F_17C3_0B2D_9E41;

/// One pixel of a frame.
#[derive(Clone, Copy)]
struct PixelRef {
    frame: usize,
    x: u32,
    y: u32,
}

/// Traces `pixels` of the run's dataset and keeps the hits, with `target_and_weight` giving each hit its photo
/// colour and loss weight and normals from `normal_scale` × stage 1's normal step (`stage3.shading_normal_scale`).
/// Returns the indices (into `pixels`) of the hits and their surface pixels.
fn trace(
    trained: &Trained,
    rays: &PixelRays,
    pixels: &[PixelRef],
    normal_scale: f32,
    target_and_weight: impl Fn(&PixelRef) -> ([f32; 3], f32),
) -> (Vec<usize>, Vec<SurfacePixel>) {
    let settings = TraceSettings {
        normal_step_scale: normal_scale,
        ..TraceSettings::default()
    };
    let mut probe = ModelProbe::new(&trained.model);
    let (mut hit_index, mut out) = (Vec::new(), Vec::new());
    let (mut origins, mut dirs) = (Vec::new(), Vec::new());
    for (chunk_index, chunk) in pixels.chunks(TRACE_CHUNK).enumerate() {
        origins.clear();
        dirs.clear();
        for p in chunk {
            let ray = rays.ray(p.frame, p.x, p.y);
            origins.push(ray.origin.as_vec3().to_array());
            dirs.push(ray.direction.as_vec3().to_array());
        }
        let hits = surface_points_of(
            &mut probe,
            trained.grid.as_ref(),
            &origins,
            &dirs,
            &settings,
        );
        for (i, hit) in hits.iter().enumerate() {
            let Some(hit) = hit else { continue };
            let (target, weight) = target_and_weight(&chunk[i]);
            if let Some(pixel) =
                SurfacePixel::from_ray(hit.point, hit.normal, dirs[i], target, weight)
            {
                hit_index.push(chunk_index * TRACE_CHUNK + i);
                out.push(pixel);
            }
        }
    }
    (hit_index, out)
}

/// The training pixels of stage 3: every training pixel inside the mask (every pixel without masks; at most
/// [`MAX_TRAINING_RAYS`] of them, drawn at random beyond) whose ray hits the stage-1 surface, with its photo colour
/// in the training colour space (sRGB values for sRGB photos, as stage 1 fits them and
/// `stage3::TrainOptions::colour_space` expects; linear for EXR) and, with masks, the mask coverage as weight.
pub fn training_pixels(
    trained: &Trained,
    use_masks: bool,
    normal_scale: f32,
) -> Result<Vec<SurfacePixel>> {
    let dataset = &trained.dataset;
    let frames = dataset.indices(Split::Train);
    let mut sizes = Vec::with_capacity(frames.len());
    for &f in &frames {
        let frame = &dataset.frames[f];
        let Some(image) = &frame.image else {
            bail!("{}: pixels were not loaded", frame.image_path.display());
        };
        if use_masks && frame.mask.is_none() {
            bail!(
                "masks were requested but {} has none",
                frame.image_path.display()
            );
        }
        sizes.push((image.width, image.height));
    }
    let coverage = |p: &PixelRef| {
        let frame = &dataset.frames[p.frame];
        let w = frame.image.as_ref().map_or(0, |i| i.width);
        let i = (p.y * w + p.x) as usize;
        match (&frame.mask, use_masks) {
            (Some(mask), true) => mask.data[i],
            _ => 1.0,
        }
    };
    // With masks only covered pixels are candidates, so the whole ray budget lands on the object.
    let candidates: Vec<PixelRef> = frames
        .iter()
        .zip(&sizes)
        .flat_map(|(&frame, &(w, h))| {
            (0..h).flat_map(move |y| (0..w).map(move |x| PixelRef { frame, x, y }))
        })
        .filter(|p| coverage(p) > 0.0)
        .collect();
    let mut chosen: Vec<usize> = if candidates.len() <= MAX_TRAINING_RAYS {
        (0..candidates.len()).collect()
    } else {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(trained.meta.seed ^ PIXEL_SEED_MIX);
        (0..MAX_TRAINING_RAYS)
            .map(|_| rng.random_range(0..candidates.len()))
            .collect()
    };
    chosen.sort_unstable();
    chosen.dedup();
    let pixels: Vec<PixelRef> = chosen.into_iter().map(|i| candidates[i]).collect();
    let encode = dataset.colour_space == ColourSpace::Srgb;
    let rays = PixelRays::new(dataset);
    let (_, out) = trace(trained, &rays, &pixels, normal_scale, |p| {
        let frame = &dataset.frames[p.frame];
        let image = frame.image.as_ref().expect("checked above");
        let i = 3 * (p.y * image.width + p.x) as usize;
        // Frames are recorded over a black backdrop (colour × coverage), but a ray that hits the surface sees the
        // surface's own colour: the recorded value divided by the coverage (candidates have coverage > 0).
        let m = coverage(p);
        let rgb = [image.data[i], image.data[i + 1], image.data[i + 2]].map(|v| v / m);
        let target = if encode {
            rgb.map(|v| linear_to_srgb(v).clamp(0.0, 1.0))
        } else {
            rgb
        };
        (target, m)
    });
    Ok(out)
}

/// The surface pixels of one view at full resolution (no photo: target 0, weight 1).
pub struct ViewPixels {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Row-major pixel index of each entry of `pixels`.
    pub index: Vec<usize>,
    /// The hit pixels.
    pub pixels: Vec<SurfacePixel>,
}

impl ViewPixels {
    /// Traces every pixel of frame `frame` (rays from `rays`, built once per dataset; normals as in
    /// [`training_pixels`]).
    pub fn trace(trained: &Trained, rays: &PixelRays, frame: usize, normal_scale: f32) -> Self {
        let k = trained.dataset.normalized_camera(frame).intrinsics;
        let (width, height) = (k.width, k.height);
        let all: Vec<PixelRef> = (0..height)
            .flat_map(|y| (0..width).map(move |x| PixelRef { frame, x, y }))
            .collect();
        let (index, pixels) = trace(trained, rays, &all, normal_scale, |_| ([0.0; 3], 1.0));
        Self {
            width,
            height,
            index,
            pixels,
        }
    }

    /// A full image with `values[i]` at the pixel of `pixels[i]` and `background` elsewhere.
    pub fn scatter<T: Copy>(&self, values: impl Iterator<Item = T>, background: T) -> Vec<T> {
        let mut image = vec![background; self.width as usize * self.height as usize];
        for (&i, v) in self.index.iter().zip(values) {
            image[i] = v;
        }
        image
    }
}
