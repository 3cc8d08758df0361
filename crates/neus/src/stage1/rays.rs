//! Training rays: random pixels across all training images, with their targets in the space the loss compares.
//!
//! Stage 1 fits the colours as stored: sRGB values for sRGB inputs (PNG/JPEG), linear values for EXR/HDR
//! (METHOD.md §1.9, §5 item 3). The dataset holds linear RGB, so sRGB targets are re-encoded once here.

use rand::RngExt;
use scene::colour::linear_to_srgb;
use scene::dataset::{Dataset, Split};
use scene::image::ColourSpace;
use scene::rays::PixelRays;

use crate::error::{NeusError, Result};

/// One training frame's pixels, ready for sampling.
struct TrainingFrame {
    index: usize,
    width: u32,
    target: Vec<f32>,
    mask: Option<Vec<f32>>,
}

/// The pool of training pixels.
pub struct TrainingRays {
    frames: Vec<TrainingFrame>,
    /// Cumulative pixel counts, for uniform sampling over all pixels.
    offsets: Vec<u64>,
    /// Whether targets are sRGB-encoded.
    pub colour_space: ColourSpace,
    /// Whether masks take part (coverage weights the colour losses and drives the mask loss).
    pub use_masks: bool,
    /// Normalised rays per pixel, with undistortion precomputed once instead of solved for every drawn pixel.
    pixel_rays: PixelRays,
}

/// A batch of rays in normalised space with their targets.
#[derive(Debug, Default, Clone)]
pub struct RayBatch {
    /// Ray origins.
    pub origins: Vec<[f32; 3]>,
    /// Unit directions.
    pub dirs: Vec<[f32; 3]>,
    /// Target colours in the loss's space.
    pub targets: Vec<[f32; 3]>,
    /// Foreground coverage (1 when masks are not used).
    pub mask: Vec<f32>,
}

impl TrainingRays {
    /// Collects the training frames of `dataset`; `use_masks` requires every training frame to have a mask.
    pub fn new(dataset: &Dataset, use_masks: bool) -> Result<Self> {
        let indices = dataset.indices(Split::Train);
        if indices.is_empty() {
            return Err(NeusError::Dataset(format!(
                "{} has no training frames",
                dataset.root.display()
            )));
        }
        let encode = dataset.colour_space == ColourSpace::Srgb;
        let mut frames = Vec::with_capacity(indices.len());
        let mut offsets = vec![0u64];
        for index in indices {
            let frame = &dataset.frames[index];
            let image = frame.image.as_ref().ok_or_else(|| {
                NeusError::Dataset(format!(
                    "{}: pixels were not loaded",
                    frame.image_path.display()
                ))
            })?;
            let mask = match (&frame.mask, use_masks) {
                (Some(m), true) => Some(m.data.clone()),
                (None, true) => {
                    return Err(NeusError::Dataset(format!(
                        "masks were requested but {} has none",
                        frame.image_path.display()
                    )));
                }
                _ => None,
            };
            let target = if encode {
                image
                    .data
                    .iter()
                    .map(|&v| linear_to_srgb(v).clamp(0.0, 1.0))
                    .collect()
            } else {
                image.data.clone()
            };
            offsets.push(offsets.last().unwrap() + image.width as u64 * image.height as u64);
            frames.push(TrainingFrame {
                index,
                width: image.width,
                target,
                mask,
            });
        }
        Ok(Self {
            frames,
            offsets,
            colour_space: dataset.colour_space,
            use_masks,
            pixel_rays: PixelRays::new(dataset),
        })
    }

    /// Draws `count` pixels uniformly over all training pixels into `batch`.
    pub fn sample(&self, count: usize, rng: &mut impl rand::Rng, batch: &mut RayBatch) {
        batch.origins.clear();
        batch.dirs.clear();
        batch.targets.clear();
        batch.mask.clear();
        let total = *self.offsets.last().unwrap();
        for _ in 0..count {
            let k = rng.random_range(0..total);
            let f = self.offsets.partition_point(|&o| o <= k) - 1;
            let frame = &self.frames[f];
            let local = (k - self.offsets[f]) as u32;
            let (x, y) = (local % frame.width, local / frame.width);
            let ray = self.pixel_rays.ray(frame.index, x, y);
            batch.origins.push(ray.origin.as_vec3().to_array());
            batch.dirs.push(ray.direction.as_vec3().to_array());
            let p = (y * frame.width + x) as usize;
            batch.targets.push([
                frame.target[3 * p],
                frame.target[3 * p + 1],
                frame.target[3 * p + 2],
            ]);
            batch.mask.push(frame.mask.as_ref().map_or(1.0, |m| m[p]));
        }
    }
}
