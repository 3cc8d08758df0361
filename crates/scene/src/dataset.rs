//! The one dataset type every loader produces, and loading with options (format, downscale, holdouts, ROI, masks).

use std::path::{Path, PathBuf};

use glam::DVec3;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::camera::{Camera, Ray};
use crate::error::{Result, SceneError};
use crate::formats::{self, DatasetFormat, RawFrame};
use crate::image::{self, ColourSpace, Mask, RgbImage};
use crate::normalization::Normalization;
use crate::roi::{self, RoiSource, Sphere};

/// Which part of the dataset a frame belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Split {
    /// Used for training.
    Train,
    /// Validation (NeRF-synthetic's `val`).
    Val,
    /// Held out for evaluation.
    Test,
}

impl Split {
    /// The split's name in files and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Self::Train => "train",
            Self::Val => "val",
            Self::Test => "test",
        }
    }
}

/// One posed photo.
#[derive(Clone, Debug)]
pub struct Frame {
    /// The image file's stem (e.g. `000000`, `r_0`, `0001`).
    pub name: String,
    /// Train, val or test.
    pub split: Split,
    /// Camera in the input's WORLD units (OpenCV axes and pixel centres), at the loaded (downscaled) resolution.
    pub camera: Camera,
    /// The image file it came from.
    pub image_path: PathBuf,
    /// Linear RGB at the loaded resolution as recorded over a black backdrop (a PNG's straight colour is
    /// multiplied by its alpha); `None` only when loaded with `LoadOptions::pixels = false`.
    pub image: Option<RgbImage>,
    /// Foreground coverage (mask file, or the image's alpha), same size as the image.
    pub mask: Option<Mask>,
}

/// A loaded dataset: frames, the world ↔ normalised similarity, and what the loader noticed.
#[derive(Clone, Debug)]
pub struct Dataset {
    /// The folder it was read from.
    pub root: PathBuf,
    /// The format it was read as.
    pub format: DatasetFormat,
    /// Frames in the format's order.
    pub frames: Vec<Frame>,
    /// Maps normalised space (ROI = unit sphere) to world units.
    pub normalization: Normalization,
    /// Where the ROI came from.
    pub roi_source: RoiSource,
    /// Encoding of the source images (stage 1 fits sRGB values for sRGB inputs, linear for EXR/HDR).
    pub colour_space: ColourSpace,
    /// Sparse points in world units (COLMAP), empty otherwise.
    pub sparse_points: Vec<DVec3>,
    /// Things the user should know (missing images, cameras looking away from the ROI, …).
    pub warnings: Vec<String>,
}

/// How to load a dataset.
#[derive(Clone, Debug)]
pub struct LoadOptions {
    /// Read as this format instead of detecting it.
    pub format: Option<DatasetFormat>,
    /// Box-filter images, masks and intrinsics down by this integer factor (1 = full resolution).
    pub downscale: u32,
    /// Frame indices (in load order) that become test frames.
    pub holdout: Vec<usize>,
    /// Frames whose images are missing are an error instead of a warning.
    pub strict: bool,
    /// Use this world-space sphere as the ROI instead of estimating one.
    pub roi: Option<Sphere>,
    /// Read masks (mask files or alpha); off ignores them.
    pub masks: bool,
    /// Decode images; off reads only their sizes (masks are still read), for fast inspection.
    pub pixels: bool,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            format: None,
            downscale: 1,
            holdout: Vec::new(),
            strict: false,
            roi: None,
            masks: true,
            pixels: true,
        }
    }
}

/// Bytes per pixel the loader holds for an image: linear RGB as three f32 ([`RgbImage`]).
pub const IMAGE_BYTES_PER_PIXEL: u64 = 12;
/// Bytes per pixel of a mask: coverage as one f32 ([`Mask`]).
pub const MASK_BYTES_PER_PIXEL: u64 = 4;

/// Bytes the loader holds for the decoded images (and masks, when `masks`) of frames of `sizes` loaded at
/// `downscale`: what a training run of the dataset keeps in memory for its pixels, which dominates everything else
/// it holds for photo-sized inputs.
pub fn pixel_bytes(sizes: &[(u32, u32)], downscale: u32, masks: bool) -> u64 {
    let per_pixel = IMAGE_BYTES_PER_PIXEL + if masks { MASK_BYTES_PER_PIXEL } else { 0 };
    let k = downscale.max(1);
    sizes
        .iter()
        .map(|&(w, h)| u64::from(w / k) * u64::from(h / k) * per_pixel)
        .sum()
}

/// A frame's decoded content.
struct Decoded {
    image: Option<RgbImage>,
    mask: Option<Mask>,
    size: (u32, u32),
    colour_space: ColourSpace,
}

/// Extensions that can carry an alpha channel (JPEG cannot, so it is never decoded just to look for one).
const ALPHA_CAPABLE: [&str; 2] = ["png", "exr"];
/// Camera centres whose RMS spread is at most this fraction of their mean distance to the ROI count as one point:
/// there is no baseline to triangulate from.
const MIN_CAMERA_SPREAD: f64 = 1e-3;

impl Dataset {
    /// Loads the dataset in `root`.
    pub fn load(root: &Path, options: &LoadOptions) -> Result<Self> {
        if !root.is_dir() {
            return Err(SceneError::new(root, "dataset folder does not exist"));
        }
        if options.downscale == 0 {
            return Err(SceneError::new(root, "downscale factor must be at least 1"));
        }
        let format = match options.format {
            Some(f) => f,
            None => formats::detect(root)?,
        };
        let raw = formats::read(root, format, options.strict)?;
        let decoded: Vec<Decoded> = raw
            .frames
            .par_iter()
            .map(|f| decode_frame(f, options))
            .collect::<Result<_>>()?;
        let mut warnings = raw.warnings;
        let colour_space = decoded[0].colour_space;
        if decoded.iter().any(|d| d.colour_space != colour_space) {
            warnings.push(
                "images mix sRGB and linear encodings; all are treated as linear inside".into(),
            );
        }
        let mut frames = Vec::with_capacity(raw.frames.len());
        for (raw_frame, d) in raw.frames.into_iter().zip(decoded) {
            frames.push(finish_frame(raw_frame, d, options.downscale)?);
        }
        for &i in &options.holdout {
            let n = frames.len();
            let frame = frames.get_mut(i).ok_or_else(|| {
                SceneError::new(
                    root,
                    format!("holdout index {i} but the dataset has {n} frames"),
                )
            })?;
            frame.split = Split::Test;
        }
        warnings.extend(principal_point_warning(&frames));
        let cameras: Vec<Camera> = frames.iter().map(|f| f.camera).collect();
        let roi = choose_roi(
            options.roi,
            &frames,
            &cameras,
            raw.scale_mat,
            &raw.sparse_points,
            &mut warnings,
        );
        check_camera_layout(root, &cameras, roi)?;
        let (sphere, roi_source) = roi.ok_or_else(|| {
            SceneError::new(
                root,
                "cannot estimate a region of interest (cameras are parallel); pass --roi",
            )
        })?;
        let names: Vec<&str> = frames.iter().map(|f| f.name.as_str()).collect();
        warnings.extend(roi::roi_warnings(&names, &cameras, sphere));
        Ok(Self {
            root: root.to_path_buf(),
            format,
            frames,
            normalization: Normalization::from_sphere(sphere.center, sphere.radius),
            roi_source,
            colour_space,
            sparse_points: raw.sparse_points,
            warnings,
        })
    }

    /// Indices of the frames in `split`.
    pub fn indices(&self, split: Split) -> Vec<usize> {
        (0..self.frames.len())
            .filter(|&i| self.frames[i].split == split)
            .collect()
    }

    /// True when every frame has a mask.
    pub fn has_masks(&self) -> bool {
        self.frames.iter().all(|f| f.mask.is_some())
    }

    /// The ROI as a world-space sphere.
    pub fn roi(&self) -> Sphere {
        Sphere {
            center: self.normalization.center,
            radius: self.normalization.scale,
        }
    }

    /// Frame `index`'s camera posed in normalised space.
    pub fn normalized_camera(&self, index: usize) -> Camera {
        self.normalization
            .to_normalized_camera(&self.frames[index].camera)
    }

    /// The normalised-space ray through pixel coordinates `pixel` of frame `index` (undistorted per call; use
    /// [`crate::rays::PixelRays`] for many integer pixels).
    pub fn normalized_ray(&self, index: usize, pixel: glam::DVec2) -> Ray {
        self.normalized_camera(index).ray(pixel)
    }
}

/// Decodes a frame's image (or reads its size) and mask.
fn decode_frame(frame: &RawFrame, options: &LoadOptions) -> Result<Decoded> {
    let may_have_alpha = frame
        .image_path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| ALPHA_CAPABLE.contains(&e.to_ascii_lowercase().as_str()));
    let need_alpha = options.masks && frame.mask_path.is_none() && may_have_alpha;
    let (image, alpha, size, colour_space) = if options.pixels || need_alpha {
        let d = image::read_image(&frame.image_path)?;
        let size = (d.rgb.width, d.rgb.height);
        // A frame holds what a camera records over a black backdrop, colour times coverage, as the NeuS layout
        // and EXR (premultiplied) store it. PNG's alpha is straight: left so, every partly covered pixel would ask
        // a volume renderer for the object's full colour, i.e. for full opacity, and fitted silhouettes would
        // grow by a fraction of a pixel. Compositing comes before any downscale, which must average
        // premultiplied colour.
        let rgb = match (&d.alpha, d.colour_space) {
            (Some(alpha), ColourSpace::Srgb) => d.rgb.composited(alpha, [0.0; 3]),
            _ => d.rgb,
        };
        (options.pixels.then_some(rgb), d.alpha, size, d.colour_space)
    } else {
        let linear = frame
            .image_path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("exr") || e.eq_ignore_ascii_case("hdr"));
        let space = if linear {
            ColourSpace::Linear
        } else {
            ColourSpace::Srgb
        };
        (None, None, image::image_size(&frame.image_path)?, space)
    };
    let mask = match (&frame.mask_path, options.masks) {
        (Some(path), true) => {
            let m = image::read_mask(path)?;
            if (m.width, m.height) != size {
                return Err(SceneError::new(
                    path,
                    format!(
                        "mask is {}×{} but image {} is {}×{}",
                        m.width,
                        m.height,
                        frame.image_path.display(),
                        size.0,
                        size.1
                    ),
                ));
            }
            Some(m)
        }
        (None, true) => alpha,
        (_, false) => None,
    };
    Ok(Decoded {
        image,
        mask,
        size,
        colour_space,
    })
}

/// Checks the camera against the image size and for intrinsics no image comes from, and applies the downscale.
fn finish_frame(raw: RawFrame, d: Decoded, k: u32) -> Result<Frame> {
    let mut camera = raw.camera;
    let intrinsics = &mut camera.intrinsics;
    if (intrinsics.width, intrinsics.height) == (0, 0) {
        (intrinsics.width, intrinsics.height) = d.size;
    } else if (intrinsics.width, intrinsics.height) != d.size {
        return Err(SceneError::new(
            &raw.image_path,
            format!(
                "image is {}×{} but its camera says {}×{}",
                d.size.0, d.size.1, intrinsics.width, intrinsics.height
            ),
        ));
    }
    camera
        .intrinsics
        .check()
        .map_err(|e| SceneError::new(&raw.intrinsics_file, format!("frame {}: {e}", raw.name)))?;
    if d.size.0 < k || d.size.1 < k {
        return Err(SceneError::new(
            &raw.image_path,
            format!("image is smaller than the downscale factor {k}"),
        ));
    }
    let (camera, image, mask) = if k == 1 {
        (camera, d.image, d.mask)
    } else {
        (
            camera.downscaled(k),
            d.image.map(|i| i.downscaled(k)),
            d.mask.map(|m| m.downscaled(k)),
        )
    };
    Ok(Frame {
        name: raw.name,
        split: raw.split,
        camera,
        image_path: raw.image_path,
        image,
        mask,
    })
}

/// Refuses cameras no reconstruction can come from: all at one point, judged against their distance to the ROI
/// (or, when none was found, the size of their coordinates: axes that start from one point meet only there, so
/// the look-at estimate fails for them as for parallel axes), or none seeing any of the ROI.
fn check_camera_layout(
    root: &Path,
    cameras: &[Camera],
    roi: Option<(Sphere, RoiSource)>,
) -> Result<()> {
    let (mean, spread) = roi::centre_spread(cameras);
    let distance = match roi {
        Some((sphere, _)) => {
            cameras
                .iter()
                .map(|c| (c.centre() - sphere.center).length())
                .sum::<f64>()
                / cameras.len() as f64
        }
        None => mean.length().max(1.0),
    };
    if spread <= MIN_CAMERA_SPREAD * distance {
        let point = format!("({:.4}, {:.4}, {:.4})", mean.x, mean.y, mean.z);
        let what = match cameras.len() {
            1 => format!("the dataset has a single camera, at {point}"),
            n => format!(
                "all {n} cameras are at one point, {point} (their centres lie within {spread:.2e} of it)"
            ),
        };
        return Err(SceneError::new(
            root,
            format!("{what}; a reconstruction needs views from different places"),
        ));
    }
    if let Some((sphere, source)) = roi
        && !cameras.iter().any(|c| roi::sees_any(c, sphere))
    {
        let c = sphere.center;
        return Err(SceneError::new(
            root,
            format!(
                "none of the {} cameras sees any of the region of interest ({}: centre ({:.4}, {:.4}, {:.4}), radius \
                 {:.4}); pass --roi to place it where the cameras look",
                cameras.len(),
                source.describe(),
                c.x,
                c.y,
                c.z,
                sphere.radius
            ),
        ));
    }
    Ok(())
}

/// A warning naming the frames whose principal point lies far from the image centre, if any.
fn principal_point_warning(frames: &[Frame]) -> Option<String> {
    let off: Vec<&Frame> = frames
        .iter()
        .filter(|f| f.camera.intrinsics.principal_point_off_centre())
        .collect();
    let first = off.first()?;
    let k = first.camera.intrinsics;
    let names: Vec<&str> = off.iter().map(|f| f.name.as_str()).collect();
    Some(format!(
        "the principal point lies more than a quarter of the image from its centre in {} of {} frames ({}: cx {}, \
         cy {} px in a {}×{} image, OpenCV pixel centres); check that cx and cy are pixels of these images: {}",
        off.len(),
        frames.len(),
        first.name,
        k.cx,
        k.cy,
        k.width,
        k.height,
        names.join(", ")
    ))
}

/// Picks the ROI by the documented order of preference.
fn choose_roi(
    user: Option<Sphere>,
    frames: &[Frame],
    cameras: &[Camera],
    scale_mat: Option<Normalization>,
    sparse: &[DVec3],
    warnings: &mut Vec<String>,
) -> Option<(Sphere, RoiSource)> {
    if let Some(s) = user {
        return Some((s, RoiSource::Override));
    }
    let scale_sphere = scale_mat.map(|n| Sphere {
        center: n.center,
        radius: n.scale,
    });
    let fallback = scale_sphere
        .map(|s| (s, RoiSource::ScaleMat))
        .or_else(|| roi::sparse_points_sphere(sparse).map(|s| (s, RoiSource::SparsePoints)))
        .or_else(|| roi::look_at_sphere(cameras).map(|s| (s, RoiSource::CameraLookAt)));
    let masks: Option<Vec<&Mask>> = frames.iter().map(|f| f.mask.as_ref()).collect();
    if let (Some(masks), Some((bounds, _))) = (masks, fallback) {
        // Carve inside a generous region around the fallback ROI: masks decide the final extent.
        let carve_bounds = if scale_sphere.is_some() {
            bounds
        } else {
            Sphere {
                radius: 2.0 * bounds.radius,
                ..bounds
            }
        };
        match roi::visual_hull_sphere(cameras, &masks, carve_bounds) {
            Some(s) => return Some((s, RoiSource::VisualHull)),
            None => warnings.push(
                "the masks carve away the whole region; the ROI falls back to the cameras".into(),
            ),
        }
    }
    fallback
}
