//! NeRF-synthetic (Blender): `transforms_{train,val,test}.json`, `file_path` without extension, RGBA PNGs whose
//! alpha is the mask, focal from `camera_angle_x` (or instant-nsr-pl's optional `fl_x …` fields).

use std::path::Path;

use super::transforms::{camera_angle_x, frame_json, read_file};
use super::{RawDataset, create_dir, write_frame_image, write_json};
use crate::dataset::{Dataset, Split};
use crate::error::{Result, SceneError};

/// Extensions tried, in order, for an extension-less `file_path`.
const EXTENSIONS: [&str; 2] = ["png", "exr"];

/// The split files and the split each one feeds.
const SPLIT_FILES: [(&str, Split); 3] = [
    ("transforms_train.json", Split::Train),
    ("transforms_val.json", Split::Val),
    ("transforms_test.json", Split::Test),
];

pub(crate) fn read(root: &Path) -> Result<RawDataset> {
    let mut raw = RawDataset::default();
    let mut found = false;
    for (file, split) in SPLIT_FILES {
        let path = root.join(file);
        if path.is_file() {
            found = true;
            raw.frames.extend(read_file(&path, split, &EXTENSIONS)?);
        }
    }
    if !found {
        return Err(SceneError::new(
            root,
            "no transforms_train.json, transforms_val.json or transforms_test.json",
        ));
    }
    Ok(raw)
}

pub(crate) fn write(dataset: &Dataset, dir: &Path) -> Result<()> {
    for (file, split) in SPLIT_FILES {
        let indices: Vec<usize> = (0..dataset.frames.len())
            .filter(|&i| dataset.frames[i].split == split)
            .collect();
        let Some(&first) = indices.first() else {
            continue;
        };
        let folder = split.name();
        create_dir(&dir.join(folder))?;
        let mut frames = Vec::with_capacity(indices.len());
        for &i in &indices {
            let name = &dataset.frames[i].name;
            write_frame_image(dataset, i, &dir.join(folder), name, true)?;
            frames.push(frame_json(
                &dataset.frames[i].camera,
                &format!("./{folder}/{name}"),
                None,
            ));
        }
        let value = serde_json::json!({
            "camera_angle_x": camera_angle_x(&dataset.frames[first].camera),
            "frames": frames,
        });
        write_json(&dir.join(file), &value)?;
    }
    Ok(())
}
