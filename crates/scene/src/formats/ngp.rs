//! instant-ngp / nerfstudio: one `transforms.json`, `file_path` with extension, shared or per-frame intrinsics with
//! OPENCV distortion, optional `mask_path`. Every frame is a training frame (holdouts come from the load options).
//! A COLMAP model beside the file (`sparse/0`, as `prepare` writes it, in the same frame as the poses) lends its
//! sparse points to the region of interest.

use std::path::Path;

use super::transforms::{frame_json, read_file};
use super::{RawDataset, create_dir, write_frame_image, write_json};
use crate::dataset::{Dataset, Split};
use crate::error::Result;

/// The file this format is read from.
pub const FILE: &str = "transforms.json";

pub(crate) fn read(root: &Path) -> Result<RawDataset> {
    Ok(RawDataset {
        frames: read_file(&root.join(FILE), Split::Train, &[])?,
        sparse_points: super::colmap::sparse_points_in(root)?,
        ..RawDataset::default()
    })
}

pub(crate) fn write(dataset: &Dataset, dir: &Path) -> Result<()> {
    create_dir(&dir.join("images"))?;
    let with_masks = dataset.frames.iter().all(|f| f.mask.is_some());
    if with_masks {
        create_dir(&dir.join("masks"))?;
    }
    let mut frames = Vec::with_capacity(dataset.frames.len());
    for (i, frame) in dataset.frames.iter().enumerate() {
        let file = write_frame_image(dataset, i, &dir.join("images"), &frame.name, false)?;
        let mask = match (&frame.mask, with_masks) {
            (Some(mask), true) => {
                let name = format!("masks/{}.png", frame.name);
                crate::image::write_mask_png(&dir.join(&name), mask)?;
                Some(name)
            }
            _ => None,
        };
        frames.push(frame_json(
            &frame.camera,
            &format!("images/{file}"),
            mask.as_deref(),
        ));
    }
    write_json(&dir.join(FILE), &serde_json::json!({ "frames": frames }))
}
