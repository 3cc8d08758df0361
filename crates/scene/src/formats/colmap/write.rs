//! Writing a COLMAP model, text or binary, from the project's cameras.

use std::path::Path;

use glam::DVec3;

use super::Encoding;
use super::convert::{colmap_pose, model_of};
use crate::camera::Camera;
use crate::dataset::Dataset;
use crate::error::{Result, SceneError, write_atomically};
use crate::formats::{create_dir, write_frame_image};

/// Writes `dataset` as a COLMAP model in `dir/sparse/0` with images in `dir/images` (one camera per frame).
pub fn write(dataset: &Dataset, dir: &Path, encoding: Encoding) -> Result<()> {
    create_dir(&dir.join("images"))?;
    let mut names = Vec::with_capacity(dataset.frames.len());
    for (i, frame) in dataset.frames.iter().enumerate() {
        names.push(write_frame_image(
            dataset,
            i,
            &dir.join("images"),
            &frame.name,
            false,
        )?);
    }
    let cameras: Vec<Camera> = dataset.frames.iter().map(|f| f.camera).collect();
    write_model(
        &dir.join("sparse").join("0"),
        &cameras,
        &names,
        &dataset.sparse_points,
        encoding,
    )
}

/// Writes the model files (`cameras`, `images`, `points3D`) of `cameras` (one COLMAP camera each) viewing the
/// images `names` and of `points` (empty tracks) into `model`.
pub fn write_model(
    model: &Path,
    cameras: &[Camera],
    names: &[String],
    points: &[DVec3],
    encoding: Encoding,
) -> Result<()> {
    create_dir(model)?;
    if let Some(name) = cameras
        .iter()
        .zip(names)
        .find(|(c, _)| c.distortion.is_some_and(|d| d.k3 != 0.0))
        .map(|(_, n)| n)
    {
        return Err(SceneError::new(
            model,
            format!("image {name}: k3 has no place in COLMAP's OPENCV model"),
        ));
    }
    let file = |stem: &str| model.join(format!("{stem}.{}", encoding.extension()));
    let (cameras, images, points) = match encoding {
        Encoding::Text => text_files(cameras, names, points),
        Encoding::Binary => binary_files(cameras, names, points),
    };
    for (path, bytes) in [
        (file("cameras"), cameras),
        (file("images"), images),
        (file("points3D"), points),
    ] {
        write_atomically(&path, |tmp| {
            std::fs::write(tmp, bytes).map_err(|e| e.to_string())
        })?;
    }
    Ok(())
}

/// The text files' contents, in `cameras`, `images`, `points3D` order.
fn text_files(cams: &[Camera], names: &[String], sparse: &[DVec3]) -> (Vec<u8>, Vec<u8>, Vec<u8>) {
    let mut cameras = String::from("# CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]\n");
    let mut images = String::from(
        "# IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME\n# POINTS2D[] as (X, Y, POINT3D_ID)\n",
    );
    for (i, (camera, name)) in cams.iter().zip(names).enumerate() {
        let (_, model, params) = model_of(camera);
        let k = &camera.intrinsics;
        let params: Vec<String> = params.iter().map(f64::to_string).collect();
        cameras += &format!(
            "{} {model} {} {} {}\n",
            i + 1,
            k.width,
            k.height,
            params.join(" ")
        );
        let (q, t) = colmap_pose(camera);
        images += &format!(
            "{} {} {} {} {} {} {} {} {} {name}\n\n",
            i + 1,
            q[0],
            q[1],
            q[2],
            q[3],
            t[0],
            t[1],
            t[2],
            i + 1
        );
    }
    let mut points = String::from("# POINT3D_ID X Y Z R G B ERROR TRACK[]\n");
    for (i, p) in sparse.iter().enumerate() {
        points += &format!("{} {} {} {} 128 128 128 0\n", i + 1, p.x, p.y, p.z);
    }
    (
        cameras.into_bytes(),
        images.into_bytes(),
        points.into_bytes(),
    )
}

/// The binary files' contents, in `cameras`, `images`, `points3D` order.
fn binary_files(
    cams: &[Camera],
    names: &[String],
    sparse: &[DVec3],
) -> (Vec<u8>, Vec<u8>, Vec<u8>) {
    let count = |n: usize| (n as u64).to_le_bytes();
    let mut cameras = count(cams.len()).to_vec();
    let mut images = cameras.clone();
    for (i, (camera, name)) in cams.iter().zip(names).enumerate() {
        let id = (i as i32 + 1).to_le_bytes();
        let (model_id, _, params) = model_of(camera);
        let k = &camera.intrinsics;
        cameras.extend(id.iter().chain(&model_id.to_le_bytes()));
        cameras.extend(
            u64::from(k.width)
                .to_le_bytes()
                .iter()
                .chain(&u64::from(k.height).to_le_bytes()),
        );
        params.iter().for_each(|p| cameras.extend(p.to_le_bytes()));
        let (q, t) = colmap_pose(camera);
        images.extend(id);
        q.iter()
            .chain(&t)
            .for_each(|v| images.extend(v.to_le_bytes()));
        images.extend(id);
        images.extend(name.as_bytes());
        images.push(0);
        images.extend(count(0));
    }
    let mut points = count(sparse.len()).to_vec();
    for (i, p) in sparse.iter().enumerate() {
        points.extend((i as u64 + 1).to_le_bytes());
        p.to_array()
            .iter()
            .for_each(|v| points.extend(v.to_le_bytes()));
        points.extend([128u8; 3]);
        points.extend(0.0f64.to_le_bytes());
        points.extend(count(0));
    }
    (cameras, images, points)
}
