//! COLMAP sparse model, text or binary: `cameras`, `images`, `points3D` in `sparse/0/`, `sparse/` or the folder
//! itself, images in `images/`, optional masks in `masks/` (`NAME.png` or `NAME`).
//!
//! Poses are world→camera (Hamilton quaternion qw qx qy qz, translation t; centre = −Rᵀt), OpenCV axes; COLMAP
//! puts pixel centres at +½, so cx, cy shift by −½. Models: SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use glam::{DMat3, DMat4, DQuat, DVec3};

use super::{RawDataset, RawFrame, create_dir, write_frame_image};
use crate::camera::{Camera, Distortion, Intrinsics};
use crate::dataset::{Dataset, Split};
use crate::error::{Result, SceneError, write_atomically};

/// COLMAP's pixel centres are at +½; the internal convention puts them at 0.
const PIXEL_CENTRE_SHIFT: f64 = 0.5;

/// Text or binary model files.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encoding {
    /// `cameras.txt`, `images.txt`, `points3D.txt`.
    Text,
    /// `cameras.bin`, `images.bin`, `points3D.bin` (little-endian).
    Binary,
}

impl Encoding {
    fn extension(self) -> &'static str {
        match self {
            Self::Text => "txt",
            Self::Binary => "bin",
        }
    }
}

/// The supported camera models: (COLMAP model id, name, parameter count).
const MODELS: [(i32, &str, usize); 5] = [
    (0, "SIMPLE_PINHOLE", 3),
    (1, "PINHOLE", 4),
    (2, "SIMPLE_RADIAL", 4),
    (3, "RADIAL", 5),
    (4, "OPENCV", 8),
];

/// The folder holding `cameras.{bin,txt}`, if any.
pub fn model_dir(root: &Path) -> Option<PathBuf> {
    [
        root.join("sparse").join("0"),
        root.join("sparse"),
        root.to_path_buf(),
    ]
    .into_iter()
    .find(|d| d.join("cameras.bin").is_file() || d.join("cameras.txt").is_file())
}

/// A COLMAP camera before the pose is known.
struct ColmapCamera {
    intrinsics: Intrinsics,
    distortion: Option<Distortion>,
}

/// One registered image.
struct ColmapImage {
    id: i64,
    quaternion: [f64; 4],
    translation: [f64; 3],
    camera_id: i64,
    name: String,
}

fn camera_from_params(
    model: &str,
    width: u64,
    height: u64,
    p: &[f64],
) -> std::result::Result<ColmapCamera, String> {
    let (fx, fy, cx, cy, d) = match model {
        "SIMPLE_PINHOLE" => (p[0], p[0], p[1], p[2], Distortion::default()),
        "PINHOLE" => (p[0], p[1], p[2], p[3], Distortion::default()),
        "SIMPLE_RADIAL" => (
            p[0],
            p[0],
            p[1],
            p[2],
            Distortion {
                k1: p[3],
                ..Distortion::default()
            },
        ),
        "RADIAL" => (
            p[0],
            p[0],
            p[1],
            p[2],
            Distortion {
                k1: p[3],
                k2: p[4],
                ..Distortion::default()
            },
        ),
        "OPENCV" => (
            p[0],
            p[1],
            p[2],
            p[3],
            Distortion {
                k1: p[4],
                k2: p[5],
                p1: p[6],
                p2: p[7],
                k3: 0.0,
            },
        ),
        other => return Err(format!("camera model {other} is not supported")),
    };
    // Focal lengths and the principal point are checked with every format's once the image size is known.
    if p.iter().any(|v| !v.is_finite()) {
        return Err(format!("camera parameters {p:?} are not all finite"));
    }
    let (width, height) = (
        u32::try_from(width).map_err(|_| "width too large")?,
        u32::try_from(height).map_err(|_| "height too large")?,
    );
    let intrinsics = Intrinsics {
        fx,
        fy,
        cx: cx - PIXEL_CENTRE_SHIFT,
        cy: cy - PIXEL_CENTRE_SHIFT,
        width,
        height,
    };
    Ok(ColmapCamera {
        intrinsics,
        distortion: (!d.is_identity()).then_some(d),
    })
}

/// World→camera (q, t) → camera-to-world pose.
fn pose_from_colmap(q: [f64; 4], t: [f64; 3]) -> std::result::Result<DMat4, String> {
    let quat = DQuat::from_xyzw(q[1], q[2], q[3], q[0]);
    if !quat.is_finite() || !DVec3::from_array(t).is_finite() || quat.length() < 1e-9 {
        return Err(format!("pose q = {q:?}, t = {t:?} is not finite"));
    }
    let world_to_camera = DMat3::from_quat(quat.normalize());
    let centre = -(world_to_camera.transpose() * DVec3::from_array(t));
    let r = world_to_camera.transpose();
    Ok(DMat4::from_cols(
        r.x_axis.extend(0.0),
        r.y_axis.extend(0.0),
        r.z_axis.extend(0.0),
        centre.extend(1.0),
    ))
}

/// A triangulated point of a sparse model.
#[derive(Clone, Debug, PartialEq)]
pub struct SparsePoint {
    /// Position in the model's world units.
    pub position: DVec3,
    /// Mean reprojection error in pixels, as COLMAP stores it.
    pub error: f64,
    /// Ids of the images that observe it (one per observation, so an image may repeat).
    pub track: Vec<i64>,
}

/// A registered image of a sparse model.
#[derive(Clone, Debug)]
pub struct RegisteredImage {
    /// COLMAP's image id, which point tracks refer to.
    pub id: i64,
    /// The file name relative to the image folder.
    pub name: String,
    /// Its camera (OpenCV axes and pixel centres, camera-to-world, model units).
    pub camera: Camera,
}

/// A whole sparse model as read from one folder: what `prepare` needs beyond the loader (tracks and errors).
#[derive(Clone, Debug, Default)]
pub struct SparseModel {
    /// Registered images in file order.
    pub images: Vec<RegisteredImage>,
    /// Triangulated points (empty when the model has no points file).
    pub points: Vec<SparsePoint>,
}

/// Reads the model in `dir` (text or binary, by which `cameras` file is present). A missing points file gives an
/// empty point list; the caller decides whether that matters.
pub fn read_model(dir: &Path) -> Result<SparseModel> {
    let encoding = if dir.join("cameras.bin").is_file() {
        Encoding::Binary
    } else {
        Encoding::Text
    };
    let file = |stem: &str| dir.join(format!("{stem}.{}", encoding.extension()));
    let (cameras_path, images_path, points_path) =
        (file("cameras"), file("images"), file("points3D"));
    let (cameras, images) = match encoding {
        Encoding::Text => (text::cameras(&cameras_path)?, text::images(&images_path)?),
        Encoding::Binary => (
            binary::cameras(&cameras_path)?,
            binary::images(&images_path)?,
        ),
    };
    let points = match (points_path.is_file(), encoding) {
        (false, _) => Vec::new(),
        (true, Encoding::Text) => text::points(&points_path)?,
        (true, Encoding::Binary) => binary::points(&points_path)?,
    };
    let mut model = SparseModel {
        images: Vec::with_capacity(images.len()),
        points,
    };
    for image in images {
        let camera = cameras.get(&image.camera_id).ok_or_else(|| {
            SceneError::new(
                &images_path,
                format!(
                    "image {} refers to camera {} which cameras file lacks",
                    image.name, image.camera_id
                ),
            )
        })?;
        let pose = pose_from_colmap(image.quaternion, image.translation)
            .map_err(|e| SceneError::new(&images_path, format!("image {}: {e}", image.name)))?;
        model.images.push(RegisteredImage {
            id: image.id,
            name: image.name,
            camera: Camera {
                intrinsics: camera.intrinsics,
                distortion: camera.distortion,
                camera_to_world: pose,
            },
        });
    }
    Ok(model)
}

/// The `cameras` file of the model in `dir`, which errors about intrinsics name.
fn cameras_file(dir: &Path) -> PathBuf {
    let binary = dir.join("cameras.bin");
    if binary.is_file() {
        binary
    } else {
        dir.join("cameras.txt")
    }
}

/// The sparse points of the COLMAP model in `root` (see [`model_dir`]), if there is one: formats without points
/// of their own (a `transforms.json` written beside the model it came from) take their ROI from them.
pub(crate) fn sparse_points_in(root: &Path) -> Result<Vec<DVec3>> {
    match model_dir(root) {
        Some(dir) => Ok(read_model(&dir)?
            .points
            .into_iter()
            .map(|p| p.position)
            .collect()),
        None => Ok(Vec::new()),
    }
}

pub(crate) fn read(root: &Path) -> Result<RawDataset> {
    let dir = model_dir(root)
        .ok_or_else(|| SceneError::new(root, "no COLMAP model (cameras.bin or cameras.txt)"))?;
    let model = read_model(&dir)?;
    let cameras_path = cameras_file(&dir);
    let mut raw = RawDataset::default();
    if model.points.is_empty() {
        raw.warnings.push(format!(
            "{}: no points3D file or no points; no sparse points for the ROI",
            dir.display()
        ));
    }
    raw.sparse_points = model.points.iter().map(|p| p.position).collect();
    let image_dir = root.join("images");
    let mask_dir = root.join("masks");
    for image in model.images {
        let mask_path = [
            mask_dir.join(format!("{}.png", image.name)),
            mask_dir.join(&image.name),
        ]
        .into_iter()
        .find(|p| p.is_file());
        raw.frames.push(RawFrame {
            name: super::neus::stem(Path::new(&image.name)),
            split: Split::Train,
            camera: image.camera,
            image_path: image_dir.join(&image.name),
            mask_path,
            intrinsics_file: cameras_path.clone(),
        });
    }
    raw.frames.sort_by(|a, b| a.image_path.cmp(&b.image_path));
    Ok(raw)
}

/// Text model files.
mod text {
    use super::*;

    /// Non-comment lines with their 1-based line numbers (empty lines kept: an image's point list may be empty).
    fn lines(path: &Path) -> Result<Vec<(usize, String)>> {
        let text = crate::error::read_text(path)?;
        Ok(text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.starts_with('#'))
            .map(|(i, l)| (i + 1, l.trim().to_string()))
            .collect())
    }

    fn number<T: std::str::FromStr>(
        path: &Path,
        line: usize,
        field: &str,
        what: &str,
    ) -> Result<T> {
        field.parse().map_err(|_| {
            SceneError::new(
                path,
                format!("line {line}: {what} `{field}` is not a number"),
            )
        })
    }

    pub(super) fn cameras(path: &Path) -> Result<HashMap<i64, ColmapCamera>> {
        let mut out = HashMap::new();
        for (n, line) in lines(path)?.into_iter().filter(|(_, l)| !l.is_empty()) {
            let f: Vec<&str> = line.split_whitespace().collect();
            if f.len() < 4 {
                return Err(SceneError::new(
                    path,
                    format!("line {n}: expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]"),
                ));
            }
            let &(_, _, count) = MODELS.iter().find(|m| m.1 == f[1]).ok_or_else(|| {
                SceneError::new(
                    path,
                    format!("line {n}: camera model {} is not supported", f[1]),
                )
            })?;
            if f.len() != 4 + count {
                return Err(SceneError::new(
                    path,
                    format!(
                        "line {n}: {} needs {count} parameters, found {}",
                        f[1],
                        f.len() - 4
                    ),
                ));
            }
            let params = f[4..]
                .iter()
                .map(|v| number(path, n, v, "parameter"))
                .collect::<Result<Vec<f64>>>()?;
            let camera = camera_from_params(
                f[1],
                number(path, n, f[2], "width")?,
                number(path, n, f[3], "height")?,
                &params,
            )
            .map_err(|e| SceneError::new(path, format!("line {n}: {e}")))?;
            out.insert(number(path, n, f[0], "camera id")?, camera);
        }
        Ok(out)
    }

    pub(super) fn images(path: &Path) -> Result<Vec<ColmapImage>> {
        let all = lines(path)?;
        let mut out = Vec::new();
        let mut rows = all.iter();
        while let Some((n, line)) = rows.next() {
            if line.is_empty() {
                continue;
            }
            let f: Vec<&str> = line.split_whitespace().collect();
            if f.len() < 10 {
                return Err(SceneError::new(
                    path,
                    format!(
                        "line {n}: expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME (file truncated?)"
                    ),
                ));
            }
            let v = |i: usize, what: &str| number::<f64>(path, *n, f[i], what);
            out.push(ColmapImage {
                id: number(path, *n, f[0], "image id")?,
                quaternion: [v(1, "QW")?, v(2, "QX")?, v(3, "QY")?, v(4, "QZ")?],
                translation: [v(5, "TX")?, v(6, "TY")?, v(7, "TZ")?],
                camera_id: number(path, *n, f[8], "camera id")?,
                name: f[9..].join(" "),
            });
            // The second line of each image lists its 2-D points, which the loader does not need.
            let _points = rows.next();
        }
        Ok(out)
    }

    pub(super) fn points(path: &Path) -> Result<Vec<SparsePoint>> {
        let mut out = Vec::new();
        for (n, line) in lines(path)?.into_iter().filter(|(_, l)| !l.is_empty()) {
            let f: Vec<&str> = line.split_whitespace().collect();
            if f.len() < 8 || !(f.len() - 8).is_multiple_of(2) {
                return Err(SceneError::new(
                    path,
                    format!(
                        "line {n}: expected POINT3D_ID X Y Z R G B ERROR TRACK[] with (IMAGE_ID, POINT2D_IDX) \
                         pairs (file truncated?)"
                    ),
                ));
            }
            let track = f[8..]
                .iter()
                .step_by(2)
                .map(|v| number(path, n, v, "track image id"))
                .collect::<Result<Vec<i64>>>()?;
            out.push(SparsePoint {
                position: DVec3::new(
                    number(path, n, f[1], "X")?,
                    number(path, n, f[2], "Y")?,
                    number(path, n, f[3], "Z")?,
                ),
                error: number(path, n, f[7], "ERROR")?,
                track,
            });
        }
        Ok(out)
    }
}

/// Binary model files (little-endian, as COLMAP's `read_write_model.py`).
mod binary {
    use super::*;

    /// A bounds-checked little-endian reader that names the file on truncation.
    struct Reader<'a> {
        path: &'a Path,
        bytes: Vec<u8>,
        at: usize,
    }

    impl<'a> Reader<'a> {
        fn open(path: &'a Path) -> Result<Self> {
            let bytes = std::fs::read(path)
                .map_err(|e| SceneError::new(path, format!("cannot read: {e}")))?;
            Ok(Self { path, bytes, at: 0 })
        }

        fn take<const N: usize>(&mut self) -> Result<[u8; N]> {
            let slice = self.bytes.get(self.at..self.at + N).ok_or_else(|| {
                SceneError::new(
                    self.path,
                    format!("truncated: needs {N} more bytes at offset {}", self.at),
                )
            })?;
            self.at += N;
            Ok(slice.try_into().expect("length checked"))
        }

        fn u64(&mut self) -> Result<u64> {
            self.take().map(u64::from_le_bytes)
        }
        fn i32(&mut self) -> Result<i32> {
            self.take().map(i32::from_le_bytes)
        }
        fn f64(&mut self) -> Result<f64> {
            self.take().map(f64::from_le_bytes)
        }

        /// A count that must fit in the rest of the file at `min_record` bytes per item.
        fn count(&mut self, min_record: usize) -> Result<usize> {
            let n = self.u64()?;
            let left = (self.bytes.len() - self.at) as u64;
            if n.saturating_mul(min_record as u64) > left {
                return Err(SceneError::new(
                    self.path,
                    format!("truncated: {n} records announced at offset {}", self.at - 8),
                ));
            }
            Ok(n as usize)
        }

        fn skip(&mut self, n: usize) -> Result<()> {
            if self.bytes.len() - self.at < n {
                return Err(SceneError::new(
                    self.path,
                    format!("truncated: needs {n} more bytes at offset {}", self.at),
                ));
            }
            self.at += n;
            Ok(())
        }

        fn name(&mut self) -> Result<String> {
            let rest = &self.bytes[self.at..];
            let end = rest
                .iter()
                .position(|&b| b == 0)
                .ok_or_else(|| SceneError::new(self.path, "truncated: unterminated image name"))?;
            let name = String::from_utf8_lossy(&rest[..end]).into_owned();
            self.at += end + 1;
            Ok(name)
        }
    }

    pub(super) fn cameras(path: &Path) -> Result<HashMap<i64, ColmapCamera>> {
        let mut r = Reader::open(path)?;
        let mut out = HashMap::new();
        for _ in 0..r.count(24)? {
            let id = r.i32()?;
            let model_id = r.i32()?;
            let (width, height) = (r.u64()?, r.u64()?);
            let &(_, name, count) = MODELS.iter().find(|m| m.0 == model_id).ok_or_else(|| {
                SceneError::new(
                    path,
                    format!("camera {id}: model id {model_id} is not supported"),
                )
            })?;
            let params = (0..count).map(|_| r.f64()).collect::<Result<Vec<f64>>>()?;
            let camera = camera_from_params(name, width, height, &params)
                .map_err(|e| SceneError::new(path, format!("camera {id}: {e}")))?;
            out.insert(i64::from(id), camera);
        }
        Ok(out)
    }

    pub(super) fn images(path: &Path) -> Result<Vec<ColmapImage>> {
        let mut r = Reader::open(path)?;
        let n = r.count(73)?;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            let id = i64::from(r.i32()?);
            let quaternion = [r.f64()?, r.f64()?, r.f64()?, r.f64()?];
            let translation = [r.f64()?, r.f64()?, r.f64()?];
            let camera_id = i64::from(r.i32()?);
            let name = r.name()?;
            let points = r.count(24)?;
            r.skip(points * 24)?;
            out.push(ColmapImage {
                id,
                quaternion,
                translation,
                camera_id,
                name,
            });
        }
        Ok(out)
    }

    pub(super) fn points(path: &Path) -> Result<Vec<SparsePoint>> {
        let mut r = Reader::open(path)?;
        let n = r.count(51)?;
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            let _id = r.u64()?;
            let position = DVec3::new(r.f64()?, r.f64()?, r.f64()?);
            r.skip(3)?; // colour
            let error = r.f64()?;
            let length = r.count(8)?;
            let mut track = Vec::with_capacity(length);
            for _ in 0..length {
                track.push(i64::from(r.i32()?));
                r.skip(4)?; // the observation's 2-D point index
            }
            out.push(SparsePoint {
                position,
                error,
                track,
            });
        }
        Ok(out)
    }
}

/// The COLMAP model and parameter list of a camera.
fn model_of(camera: &Camera) -> (i32, &'static str, Vec<f64>) {
    let k = &camera.intrinsics;
    let (cx, cy) = (k.cx + PIXEL_CENTRE_SHIFT, k.cy + PIXEL_CENTRE_SHIFT);
    match &camera.distortion {
        None => (1, "PINHOLE", vec![k.fx, k.fy, cx, cy]),
        Some(d) => (
            4,
            "OPENCV",
            vec![k.fx, k.fy, cx, cy, d.k1, d.k2, d.p1, d.p2],
        ),
    }
}

/// World→camera quaternion (w, x, y, z) and translation of a camera.
fn colmap_pose(camera: &Camera) -> ([f64; 4], [f64; 3]) {
    let world_to_camera = camera.rotation().transpose();
    let q = DQuat::from_mat3(&world_to_camera).normalize();
    let t = -(world_to_camera * camera.centre());
    ([q.w, q.x, q.y, q.z], t.to_array())
}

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
