//! Writers for the dataset folder: NeRF-synthetic JSON + RGBA PNG + EXR, NeuS/IDR (`image/`, `mask/`,
//! `cameras_sphere.npz`), COLMAP text (`sparse/0`) and the per-test-view ground-truth maps.

use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use glam::{DMat3, DMat4, DQuat, DVec3};
use image::{ImageBuffer, Luma, Rgb, Rgba};
use npyz::WriterBuilder;
use scene::camera::Camera;
use scene::colour::linear_to_srgb;
use scene::mesh::TriMesh;
use serde_json::json;

use crate::SynthError;
use crate::render::{TruthMaps, ViewRender};

/// Pixels with at least this coverage are foreground in `mask/` and in the ground-truth mask.
pub const MASK_THRESHOLD: f32 = 0.5;

fn io_error(path: &Path) -> impl FnOnce(std::io::Error) -> SynthError + '_ {
    move |error| SynthError::Io {
        path: path.to_path_buf(),
        error,
    }
}

fn image_error(path: &Path, e: impl std::fmt::Display) -> SynthError {
    SynthError::Image {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Creates `dir` and its parents.
pub fn create_dir(dir: &Path) -> Result<(), SynthError> {
    fs::create_dir_all(dir).map_err(io_error(dir))
}

#[inline]
fn to_u8(x: f32) -> u8 {
    (x.clamp(0.0, 1.0) * 255.0).round() as u8
}

fn save<P, C>(image: ImageBuffer<P, C>, path: &Path) -> Result<(), SynthError>
where
    P: image::Pixel + image::PixelWithColorType,
    [P::Subpixel]: image::EncodableLayout,
    C: std::ops::Deref<Target = [P::Subpixel]>,
{
    image.save(path).map_err(|e| image_error(path, e))
}

/// Writes `{stem}.png` (sRGB, straight alpha = coverage) and `{stem}.exr` (linear, premultiplied RGBA).
pub fn write_rgba_view(view: &ViewRender, stem: &Path) -> Result<(), SynthError> {
    let (w, h) = (view.width, view.height);
    let mut png = Vec::with_capacity((w * h * 4) as usize);
    let mut exr = Vec::with_capacity((w * h * 4) as usize);
    for (c, &a) in view.radiance.iter().zip(&view.alpha) {
        let straight = if a > 0.0 { c.map(|x| x / a) } else { [0.0; 3] };
        png.extend(straight.map(|x| to_u8(linear_to_srgb(x))));
        png.push(to_u8(a));
        exr.extend_from_slice(c);
        exr.push(a);
    }
    save(
        ImageBuffer::<Rgba<u8>, _>::from_raw(w, h, png).expect("size"),
        &stem.with_extension("png"),
    )?;
    save(
        ImageBuffer::<Rgba<f32>, _>::from_raw(w, h, exr).expect("size"),
        &stem.with_extension("exr"),
    )
}

/// Writes the NeuS/IDR image (sRGB composited on black) and binary mask.
pub fn write_neus_view(
    view: &ViewRender,
    image_path: &Path,
    mask_path: &Path,
) -> Result<(), SynthError> {
    let (w, h) = (view.width, view.height);
    let rgb: Vec<u8> = view
        .radiance
        .iter()
        .flat_map(|c| c.map(|x| to_u8(linear_to_srgb(x))))
        .collect();
    save(
        ImageBuffer::<Rgb<u8>, _>::from_raw(w, h, rgb).expect("size"),
        image_path,
    )?;
    save(
        ImageBuffer::<Luma<u8>, _>::from_raw(w, h, binary_mask(&view.alpha)).expect("size"),
        mask_path,
    )
}

fn binary_mask(alpha: &[f32]) -> Vec<u8> {
    alpha
        .iter()
        .map(|&a| if a >= MASK_THRESHOLD { 255 } else { 0 })
        .collect()
}

/// Writes the ground-truth maps of one test view as `{prefix}_{name}.exr` and `.png`; returns the depth-PNG scale
/// (world units at 65535).
pub fn write_truth(truth: &TruthMaps, view: &ViewRender, prefix: &Path) -> Result<f32, SynthError> {
    let (w, h) = (view.width, view.height);
    let name =
        |suffix: &str, ext: &str| PathBuf::from(format!("{}_{suffix}.{ext}", prefix.display()));
    let colour_maps: [(&str, &Vec<[f32; 3]>, bool); 3] = [
        ("diffuse_albedo", &truth.diffuse, true),
        ("specular_albedo", &truth.specular, true),
        ("normal", &truth.normal, false),
    ];
    for (suffix, data, srgb) in colour_maps {
        let exr: Vec<f32> = data.iter().flatten().copied().collect();
        save(
            ImageBuffer::<Rgb<f32>, _>::from_raw(w, h, exr).expect("size"),
            &name(suffix, "exr"),
        )?;
        let png: Vec<u8> = data
            .iter()
            .flat_map(|c| {
                c.map(|x| {
                    if srgb {
                        to_u8(linear_to_srgb(x))
                    } else {
                        to_u8(0.5 * (x + 1.0))
                    }
                })
            })
            .collect();
        save(
            ImageBuffer::<Rgb<u8>, _>::from_raw(w, h, png).expect("size"),
            &name(suffix, "png"),
        )?;
    }
    let mask: Vec<f32> = binary_mask(&view.alpha)
        .iter()
        .map(|&m| f32::from(m) / 255.0)
        .collect();
    let depth_max = truth
        .depth
        .iter()
        .copied()
        .fold(0.0f32, f32::max)
        .max(f32::MIN_POSITIVE);
    let scalar_maps: [(&str, &[f32]); 3] = [
        ("roughness", &truth.roughness),
        ("depth", &truth.depth),
        ("mask", &mask),
    ];
    for (suffix, data) in scalar_maps {
        // EXR through the image crate needs three channels; the value is repeated.
        let exr: Vec<f32> = data.iter().flat_map(|&x| [x; 3]).collect();
        save(
            ImageBuffer::<Rgb<f32>, _>::from_raw(w, h, exr).expect("size"),
            &name(suffix, "exr"),
        )?;
        if suffix == "depth" {
            let png: Vec<u16> = data
                .iter()
                .map(|&d| (d / depth_max * 65535.0).round() as u16)
                .collect();
            save(
                ImageBuffer::<Luma<u16>, _>::from_raw(w, h, png).expect("size"),
                &name(suffix, "png"),
            )?;
        } else {
            let png: Vec<u8> = data.iter().map(|&x| to_u8(x)).collect();
            save(
                ImageBuffer::<Luma<u8>, _>::from_raw(w, h, png).expect("size"),
                &name(suffix, "png"),
            )?;
        }
    }
    Ok(depth_max)
}

/// Camera-to-world in OpenGL/Blender camera axes (x right, y up, looking down −z), as NeRF JSON expects.
pub fn opengl_camera_to_world(camera: &Camera) -> DMat4 {
    let m = camera.camera_to_world;
    DMat4::from_cols(m.x_axis, -m.y_axis, -m.z_axis, m.w_axis)
}

fn rows(m: &DMat4) -> Vec<Vec<f64>> {
    (0..4).map(|r| m.row(r).to_array().to_vec()).collect()
}

/// Writes a NeRF-synthetic `transforms_*.json`; `file_stems` are relative paths without extension.
/// Pixel-centre conversion: NeRF/ngp put centres at +½, so cx = cx_opencv + ½.
pub fn write_nerf_json(
    path: &Path,
    cameras: &[Camera],
    file_stems: &[String],
    extra: Option<(&str, &str)>,
) -> Result<(), SynthError> {
    let k = cameras[0].intrinsics;
    let frames: Vec<_> = cameras
        .iter()
        .zip(file_stems)
        .map(|(c, stem)| json!({ "file_path": stem, "rotation": 0.0, "transform_matrix": rows(&opengl_camera_to_world(c)) }))
        .collect();
    let mut doc = json!({
        "camera_angle_x": 2.0 * (0.5 * f64::from(k.width) / k.fx).atan(),
        "fl_x": k.fx, "fl_y": k.fy, "cx": k.cx + 0.5, "cy": k.cy + 0.5, "w": k.width, "h": k.height,
        "frames": frames,
    });
    if let Some((key, value)) = extra {
        doc[key] = json!(value);
    }
    write_text(path, &serde_json::to_string_pretty(&doc).expect("json"))
}

fn write_text(path: &Path, text: &str) -> Result<(), SynthError> {
    fs::write(path, text).map_err(io_error(path))
}

/// World-to-camera rotation and translation (OpenCV).
fn world_to_camera(camera: &Camera) -> (DMat3, DVec3) {
    let r = camera.rotation().transpose();
    (r, -(r * camera.centre()))
}

/// The NeuS/IDR projection K[R|t] with a [0, 0, 0, 1] row appended (OpenCV pixel centres: NeuS has no offset).
pub fn neus_world_mat(camera: &Camera) -> DMat4 {
    let k = camera.intrinsics;
    let kmat = DMat3::from_cols(
        DVec3::new(k.fx, 0.0, 0.0),
        DVec3::new(0.0, k.fy, 0.0),
        DVec3::new(k.cx, k.cy, 1.0),
    );
    let (r, t) = world_to_camera(camera);
    let kr = kmat * r;
    let kt = kmat * t;
    DMat4::from_cols(
        kr.x_axis.extend(0.0),
        kr.y_axis.extend(0.0),
        kr.z_axis.extend(0.0),
        kt.extend(1.0),
    )
}

/// Writes `cameras_sphere.npz` with `world_mat_i`, `scale_mat_i` (diag(r, r, r, 1), centre 0) and `camera_mat_i`.
pub fn write_neus_npz(path: &Path, cameras: &[Camera], roi_radius: f64) -> Result<(), SynthError> {
    let npz_error = |e: std::io::Error| SynthError::Io {
        path: path.to_path_buf(),
        error: e,
    };
    let file = fs::File::create(path).map_err(npz_error)?;
    let mut npz = npyz::npz::NpzWriter::new(BufWriter::new(file));
    let scale = DMat4::from_diagonal(glam::DVec4::new(roi_radius, roi_radius, roi_radius, 1.0));
    for (i, camera) in cameras.iter().enumerate() {
        let k = camera.intrinsics;
        let camera_mat = DMat4::from_cols(
            glam::DVec4::new(k.fx, 0.0, 0.0, 0.0),
            glam::DVec4::new(0.0, k.fy, 0.0, 0.0),
            glam::DVec4::new(k.cx, k.cy, 1.0, 0.0),
            glam::DVec4::W,
        );
        for (name, m) in [
            ("world_mat", neus_world_mat(camera)),
            ("scale_mat", scale),
            ("camera_mat", camera_mat),
        ] {
            let data: Vec<f64> = rows(&m).into_iter().flatten().collect();
            npz.array(&format!("{name}_{i}"), Default::default())
                .map_err(|e| npz_error(std::io::Error::other(e)))?
                .default_dtype()
                .shape(&[4, 4])
                .begin_nd()
                .map_err(npz_error)?
                .extend(data)
                .map_err(npz_error)?;
        }
    }
    Ok(())
}

/// Writes COLMAP text `cameras.txt`, `images.txt`, `points3D.txt` under `dir`; image names are `names`, points
/// are up to `max_points` mesh vertices with their linear albedo `colours` (one per vertex; empty tracks).
pub fn write_colmap(
    dir: &Path,
    cameras: &[Camera],
    names: &[String],
    mesh: &TriMesh,
    colours: &[[f32; 3]],
    max_points: usize,
) -> Result<(), SynthError> {
    let k = cameras[0].intrinsics;
    let mut text = String::from(
        "# Camera list with one line of data per camera:\n#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n",
    );
    // COLMAP puts pixel centres at +½.
    text += &format!(
        "1 PINHOLE {} {} {} {} {} {}\n",
        k.width,
        k.height,
        k.fx,
        k.fy,
        k.cx + 0.5,
        k.cy + 0.5
    );
    write_text(&dir.join("cameras.txt"), &text)?;
    let mut text = String::from(
        "# Image list with two lines of data per image:\n#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n#   POINTS2D[] as (X, Y, POINT3D_ID)\n",
    );
    for (i, (camera, name)) in cameras.iter().zip(names).enumerate() {
        let (r, t) = world_to_camera(camera);
        let mut q = DQuat::from_mat3(&r).normalize();
        if q.w < 0.0 {
            q = -q;
        }
        text += &format!(
            "{} {} {} {} {} {} {} {} 1 {}\n\n",
            i + 1,
            q.w,
            q.x,
            q.y,
            q.z,
            t.x,
            t.y,
            t.z,
            name
        );
    }
    write_text(&dir.join("images.txt"), &text)?;
    let path = dir.join("points3D.txt");
    let file = fs::File::create(&path).map_err(io_error(&path))?;
    let mut w = BufWriter::new(file);
    let step = mesh.positions.len().div_ceil(max_points.max(1)).max(1);
    let mut body = || -> std::io::Result<()> {
        writeln!(
            w,
            "# 3D point list with one line of data per point:\n#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[]"
        )?;
        for (id, (p, c)) in mesh.positions.iter().zip(colours).step_by(step).enumerate() {
            let c = c.map(|x| to_u8(linear_to_srgb(x)));
            writeln!(
                w,
                "{} {} {} {} {} {} {} 0",
                id + 1,
                p.x,
                p.y,
                p.z,
                c[0],
                c[1],
                c[2]
            )?;
        }
        w.flush()
    };
    body().map_err(io_error(&path))
}
