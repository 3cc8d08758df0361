//! NeuS/IDR "DTU" format: `image/`, optional `mask/` (matched by sorted order), `cameras_sphere.npz` (or IDR's
//! `cameras.npz`) with `world_mat_i` (P = K[R|t] plus a `[0,0,0,1]` row) and `scale_mat_i` (normalised → world).
//!
//! As in IDR's `load_K_Rt_from_P`, P·scale_mat is decomposed into K, R and the normalised centre; the camera is then
//! mapped back to world units through scale_mat. NeuS's pixel grid has no half-pixel offset, so K needs no shift.

use std::path::{Path, PathBuf};

use glam::DMat4;
use npyz::WriterBuilder;

use super::{RawDataset, RawFrame, create_dir, write_frame_image};
use crate::dataset::{Dataset, Split};
use crate::error::{Result, SceneError, write_atomically};
use crate::normalization::Normalization;
use crate::projection::{self, Projection};

/// Camera file names, in order of preference.
const CAMERA_FILES: [&str; 2] = ["cameras_sphere.npz", "cameras.npz"];
/// Extensions accepted in `image/` and `mask/`.
pub(crate) const IMAGE_EXTENSIONS: [&str; 5] = ["png", "jpg", "jpeg", "exr", "hdr"];
/// Skew (relative to fx) above which the dropped K[0][1] is reported.
const SKEW_WARNING: f64 = 1e-6;
/// Relative tolerance for "scale_mat is a uniform scale" and "all scale_mats agree".
const SCALE_MAT_TOLERANCE: f64 = 1e-9;

/// The camera file of a NeuS folder, if any.
pub fn camera_file(root: &Path) -> Option<PathBuf> {
    CAMERA_FILES
        .iter()
        .map(|n| root.join(n))
        .find(|p| p.is_file())
}

/// Image files of a folder, sorted by name.
pub(crate) fn sorted_images(dir: &Path) -> Result<Vec<PathBuf>> {
    let entries = std::fs::read_dir(dir)
        .map_err(|e| SceneError::new(dir, format!("cannot list folder: {e}")))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| IMAGE_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
        })
        .collect();
    files.sort();
    Ok(files)
}

pub(crate) fn read(root: &Path) -> Result<RawDataset> {
    let npz_path = camera_file(root).ok_or_else(|| {
        SceneError::new(root, "no cameras_sphere.npz or cameras.npz in the folder")
    })?;
    let image_dir = root.join("image");
    if !image_dir.is_dir() {
        return Err(SceneError::new(&image_dir, "image folder is missing"));
    }
    let images = sorted_images(&image_dir)?;
    if images.is_empty() {
        return Err(SceneError::new(&image_dir, "no images in the folder"));
    }
    let mask_dir = root.join("mask");
    let masks = if mask_dir.is_dir() {
        sorted_images(&mask_dir)?
    } else {
        Vec::new()
    };
    if !masks.is_empty() && masks.len() != images.len() {
        return Err(SceneError::new(
            &mask_dir,
            format!(
                "{} masks for {} images (they are matched by sorted order)",
                masks.len(),
                images.len()
            ),
        ));
    }
    let mut archive = npyz::npz::NpzArchive::open(&npz_path)
        .map_err(|e| SceneError::new(&npz_path, format!("cannot open npz: {e}")))?;
    let mut raw = RawDataset::default();
    let mut skewed = 0;
    let mut differing_scale_mats = 0;
    for (i, image_path) in images.iter().enumerate() {
        let name = stem(image_path);
        let world_mat = read_matrix(&mut archive, &npz_path, &format!("world_mat_{i}"))?
            .ok_or_else(|| {
                SceneError::new(
                    &npz_path,
                    format!("has no world_mat_{i} for image {}", image_path.display()),
                )
            })?;
        let scale_mat = match read_matrix(&mut archive, &npz_path, &format!("scale_mat_{i}"))? {
            Some(m) => DMat4::from_cols_array_2d(&m).transpose(),
            None => DMat4::IDENTITY,
        };
        let normalization = similarity(&scale_mat).ok_or_else(|| {
            SceneError::new(
                &npz_path,
                format!("scale_mat_{i} is not a uniform scale plus translation"),
            )
        })?;
        let p: Projection = [world_mat[0], world_mat[1], world_mat[2]];
        let decomposed = projection::decompose(&projection::times(&p, &scale_mat))
            .map_err(|e| SceneError::new(&npz_path, format!("world_mat_{i}·scale_mat_{i}: {e}")))?;
        if decomposed.relative_skew().abs() > SKEW_WARNING {
            skewed += 1;
        }
        let camera = normalization.to_world_camera(&projection::to_camera(&decomposed, 0, 0));
        let first = *raw.scale_mat.get_or_insert(normalization);
        if !same_similarity(&first, &normalization) {
            differing_scale_mats += 1;
        }
        raw.frames.push(RawFrame {
            name,
            split: Split::Train,
            camera,
            image_path: image_path.clone(),
            mask_path: masks.get(i).cloned(),
            intrinsics_file: npz_path.clone(),
        });
    }
    if differing_scale_mats > 0 {
        raw.warnings.push(format!(
            "{}: {differing_scale_mats} scale_mat_i differ from scale_mat_0; the ROI uses scale_mat_0",
            npz_path.display()
        ));
    }
    if skewed > 0 {
        raw.warnings.push(format!(
            "{}: {skewed} cameras have a skewed K; the skew is dropped",
            npz_path.display()
        ));
    }
    Ok(raw)
}

/// A file's name without extension.
pub(crate) fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// Reads a 4×4 (or 3×4, padded with `[0,0,0,1]`) float array, rows first; `None` when the array is absent.
fn read_matrix<R: std::io::Read + std::io::Seek>(
    archive: &mut npyz::npz::NpzArchive<R>,
    path: &Path,
    name: &str,
) -> Result<Option<[[f64; 4]; 4]>> {
    let bad = |m: String| SceneError::new(path, format!("array {name}: {m}"));
    let Some(npy) = archive
        .by_name(name)
        .map_err(|e| bad(format!("cannot read: {e}")))?
    else {
        return Ok(None);
    };
    let shape = npy.shape().to_vec();
    if shape != [4, 4] && shape != [3, 4] {
        return Err(bad(format!("shape {shape:?}, expected [4, 4] or [3, 4]")));
    }
    let fortran = npy.order() == npyz::Order::Fortran;
    let values: Vec<f64> = match npy.dtype() {
        npyz::DType::Plain(t) if t.type_char() == npyz::TypeChar::Float && t.size_field() == 4 => {
            npy.into_vec::<f32>()
                .map_err(|e| bad(format!("cannot read data: {e}")))?
                .into_iter()
                .map(f64::from)
                .collect()
        }
        npyz::DType::Plain(t) if t.type_char() == npyz::TypeChar::Float && t.size_field() == 8 => {
            npy.into_vec::<f64>()
                .map_err(|e| bad(format!("cannot read data: {e}")))?
        }
        other => {
            return Err(bad(format!(
                "dtype {}, expected float32 or float64",
                other.descr()
            )));
        }
    };
    let rows = shape[0] as usize;
    let mut m = [
        [0.0, 0.0, 0.0, 0.0],
        [0.0; 4],
        [0.0; 4],
        [0.0, 0.0, 0.0, 1.0],
    ];
    for (r, row) in m.iter_mut().enumerate().take(rows) {
        for (c, v) in row.iter_mut().enumerate() {
            *v = if fortran {
                values[c * rows + r]
            } else {
                values[r * 4 + c]
            };
        }
    }
    Ok(Some(m))
}

/// The similarity a scale_mat encodes, when it is one (uniform positive scale, no rotation).
fn similarity(m: &DMat4) -> Option<Normalization> {
    let s = m.x_axis.x;
    let tol = SCALE_MAT_TOLERANCE * s.abs().max(1.0);
    let uniform = (m.y_axis.y - s).abs() < tol && (m.z_axis.z - s).abs() < tol;
    let off_diagonal = [
        m.x_axis.y, m.x_axis.z, m.y_axis.x, m.y_axis.z, m.z_axis.x, m.z_axis.y, m.x_axis.w,
        m.y_axis.w, m.z_axis.w,
    ];
    let clean = off_diagonal.iter().all(|v| v.abs() < tol) && (m.w_axis.w - 1.0).abs() < tol;
    (uniform && clean && s > 0.0 && m.is_finite())
        .then(|| Normalization::from_sphere(m.w_axis.truncate(), s))
}

fn same_similarity(a: &Normalization, b: &Normalization) -> bool {
    let tol = SCALE_MAT_TOLERANCE * a.scale.max(1.0);
    (a.scale - b.scale).abs() < tol && (a.center - b.center).length() < tol
}

pub(crate) fn write(dataset: &Dataset, dir: &Path) -> Result<()> {
    let image_dir = dir.join("image");
    let mask_dir = dir.join("mask");
    create_dir(&image_dir)?;
    let with_masks = dataset.frames.iter().all(|f| f.mask.is_some());
    if with_masks {
        create_dir(&mask_dir)?;
    }
    let npz_path = dir.join(CAMERA_FILES[0]);
    let scale_mat = dataset
        .normalization
        .to_world_matrix()
        .transpose()
        .to_cols_array();
    let mut world_mats = Vec::with_capacity(dataset.frames.len());
    for (i, frame) in dataset.frames.iter().enumerate() {
        if frame.camera.distortion.is_some_and(|d| !d.is_identity()) {
            return Err(SceneError::new(
                &npz_path,
                format!(
                    "frame {} is distorted; NeuS cameras are pinholes",
                    frame.name
                ),
            ));
        }
        write_frame_image(dataset, i, &image_dir, &format!("{i:06}"), false)?;
        if let (true, Some(mask)) = (with_masks, &frame.mask) {
            crate::image::write_mask_png(&mask_dir.join(format!("{i:03}.png")), mask)?;
        }
        world_mats.push(projection::to_world_mat(&projection::compose(&frame.camera)).concat());
    }
    write_atomically(&npz_path, |tmp| {
        let write_all = || -> std::io::Result<()> {
            let mut npz = npyz::npz::NpzWriter::create(tmp)?;
            for (i, world_mat) in world_mats.iter().enumerate() {
                for (name, data) in [
                    (format!("world_mat_{i}"), world_mat.as_slice()),
                    (format!("scale_mat_{i}"), &scale_mat[..]),
                ] {
                    let mut w = npz
                        .array::<f64>(&name, Default::default())?
                        .default_dtype()
                        .shape(&[4, 4])
                        .begin_nd()?;
                    w.extend(data.iter().copied())?;
                    w.finish()?;
                }
            }
            npz.zip_writer().finish()?;
            Ok(())
        };
        write_all().map_err(|e| format!("cannot write npz: {e}"))
    })
}
