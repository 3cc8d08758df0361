//! Bad input gives a clear error naming the file and what is wrong, never a panic.

mod common;

use std::path::Path;

use common::*;
use glam::DVec3;
use scene::camera::Camera;
use scene::dataset::{Dataset, LoadOptions};
use scene::formats::{self, DatasetFormat, colmap};
use scene::roi::Sphere;

fn load_error(dir: &Path, options: &LoadOptions) -> String {
    Dataset::load(dir, options)
        .expect_err("loading should fail")
        .to_string()
}

fn written(format: DatasetFormat) -> tempfile::TempDir {
    written_with(format, 3, |_, _| {})
}

/// The `n`-frame test dataset with frame i's camera changed by `edit(i, camera)` (images and masks rendered from
/// the changed cameras), written in `format`.
fn written_with(
    format: DatasetFormat,
    n: usize,
    edit: impl Fn(usize, &mut Camera),
) -> tempfile::TempDir {
    let mut source = dataset(n, None);
    for (i, frame) in source.frames.iter_mut().enumerate() {
        edit(i, &mut frame.camera);
        let (image, mask) = render(&frame.camera);
        (frame.image, frame.mask) = (Some(image), Some(mask));
    }
    let dir = tempfile::tempdir().unwrap();
    formats::write(&source, dir.path(), format).unwrap();
    dir
}

/// Loading options without masks: the ROI then comes from the cameras or the camera file alone.
fn without_masks() -> LoadOptions {
    LoadOptions {
        masks: false,
        ..Default::default()
    }
}

fn truncate(path: &Path) {
    let bytes = std::fs::read(path).unwrap();
    std::fs::write(path, &bytes[..bytes.len() / 2]).unwrap();
}

fn assert_names(err: &str, file: &str, what: &str) {
    assert!(
        err.contains(file) && err.contains(what),
        "error `{err}` should name `{file}` and say `{what}`"
    );
}

#[test]
fn missing_folder_and_missing_files() {
    let err = load_error(Path::new("/no/such/dataset"), &LoadOptions::default());
    assert_names(&err, "/no/such/dataset", "does not exist");
    let empty = tempfile::tempdir().unwrap();
    assert_names(
        &load_error(empty.path(), &LoadOptions::default()),
        &empty.path().display().to_string(),
        "no dataset found",
    );
    assert_names(
        &load_error(empty.path(), &options(DatasetFormat::Ngp)),
        "transforms.json",
        "cannot read",
    );
    let neus = written(DatasetFormat::Neus);
    std::fs::remove_dir_all(neus.path().join("image")).unwrap();
    assert_names(
        &load_error(neus.path(), &LoadOptions::default()),
        "image",
        "image folder is missing",
    );
}

#[test]
fn truncated_png_jpeg_and_npz() {
    let dir = written(DatasetFormat::Neus);
    truncate(&dir.path().join("image/000001.png"));
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "000001.png",
        "cannot decode image",
    );

    let dir = written(DatasetFormat::Neus);
    truncate(&dir.path().join("cameras_sphere.npz"));
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "cameras_sphere.npz",
        "npz",
    );

    // An ngp dataset whose images are JPEGs, one of them cut short.
    let dir = written(DatasetFormat::Ngp);
    let json_path = dir.path().join("transforms.json");
    let json = std::fs::read_to_string(&json_path)
        .unwrap()
        .replace(".png\"", ".jpg\"");
    std::fs::write(&json_path, json).unwrap();
    for i in 0..3 {
        let png = dir.path().join(format!("images/f{i:02}.png"));
        let jpg = png.with_extension("jpg");
        image::open(&png)
            .unwrap()
            .to_rgb8()
            .save_with_format(&jpg, image::ImageFormat::Jpeg)
            .unwrap();
    }
    assert!(
        Dataset::load(
            dir.path(),
            &LoadOptions {
                masks: false,
                ..Default::default()
            }
        )
        .is_ok()
    );
    truncate(&dir.path().join("images/f02.jpg"));
    assert_names(
        &load_error(
            dir.path(),
            &LoadOptions {
                masks: false,
                ..Default::default()
            },
        ),
        "f02.jpg",
        "cannot decode image",
    );
}

/// Rewrites the NeuS npz with `world_mat_i` replaced by `edit(i)` (None drops it).
fn rewrite_npz(dir: &Path, edit: impl Fn(usize) -> Option<[f64; 16]>) {
    use npyz::WriterBuilder;
    let path = dir.join("cameras_sphere.npz");
    let mut npz = npyz::npz::NpzWriter::create(&path).unwrap();
    for i in 0..3 {
        if let Some(m) = edit(i) {
            let mut w = npz
                .array::<f64>(&format!("world_mat_{i}"), Default::default())
                .unwrap()
                .default_dtype()
                .shape(&[4, 4])
                .begin_nd()
                .unwrap();
            w.extend(m).unwrap();
            w.finish().unwrap();
        }
    }
    npz.zip_writer().finish().unwrap();
}

fn world_mat(camera: &scene::camera::Camera) -> [f64; 16] {
    let p = scene::projection::compose(camera);
    let m = scene::projection::to_world_mat(&p);
    std::array::from_fn(|i| m[i / 4][i % 4])
}

#[test]
fn npz_without_world_mat_singular_or_non_finite() {
    let cams = cameras(3, None);
    let dir = written(DatasetFormat::Neus);
    rewrite_npz(dir.path(), |i| (i != 2).then(|| world_mat(&cams[i])));
    let err = load_error(dir.path(), &LoadOptions::default());
    assert_names(&err, "cameras_sphere.npz", "no world_mat_2");
    assert!(err.contains("000002.png"), "{err}");

    rewrite_npz(dir.path(), |i| {
        Some(if i == 1 {
            [0.0; 16]
        } else {
            world_mat(&cams[i])
        })
    });
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "cameras_sphere.npz",
        "singular",
    );

    rewrite_npz(dir.path(), |i| {
        let mut m = world_mat(&cams[i]);
        m[5] = f64::INFINITY;
        Some(m)
    });
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "cameras_sphere.npz",
        "non-finite",
    );
}

#[test]
fn image_and_mask_sizes_that_differ() {
    let dir = written(DatasetFormat::Neus);
    let small = scene::image::Mask::filled(10, 10, 1.0);
    scene::image::write_mask_png(&dir.path().join("mask/001.png"), &small).unwrap();
    let err = load_error(dir.path(), &LoadOptions::default());
    assert_names(&err, "001.png", "mask is 10×10 but image");
}

#[test]
fn json_of_the_wrong_shape() {
    let dir = written(DatasetFormat::Ngp);
    let path = dir.path().join("transforms.json");
    for bad in [
        r#"{"frames": {}}"#,
        r#"{"fl_x": 10, "frames": [{"file_path": "images/f00.png", "transform_matrix": [[1,0,0],[0,1,0],[0,0,1]]}]}"#,
        r#"[1, 2, 3]"#,
        r#"{"fl_x": 10, "frames": [{"file_path": "images/f00.png""#,
    ] {
        std::fs::write(&path, bad).unwrap();
        assert_names(
            &load_error(dir.path(), &LoadOptions::default()),
            "transforms.json",
            "not the expected JSON",
        );
    }
    std::fs::write(&path, r#"{"frames": [{"file_path": "images/f00.png", "transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}"#).unwrap();
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "transforms.json",
        "no focal length",
    );
    std::fs::write(&path, r#"{"fl_x": 10, "frames": [{"file_path": "images/f00.png", "transform_matrix": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}"#).unwrap();
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "transforms.json",
        "not a rigid",
    );
}

#[test]
fn truncated_colmap_files() {
    for (encoding, file) in [
        (colmap::Encoding::Binary, "images.bin"),
        (colmap::Encoding::Binary, "cameras.bin"),
        (colmap::Encoding::Binary, "points3D.bin"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        colmap::write(&dataset(3, None), dir.path(), encoding).unwrap();
        truncate(&dir.path().join("sparse/0").join(file));
        assert_names(
            &load_error(dir.path(), &LoadOptions::default()),
            file,
            "truncated",
        );
    }
    let dir = tempfile::tempdir().unwrap();
    colmap::write(&dataset(3, None), dir.path(), colmap::Encoding::Text).unwrap();
    let cams = dir.path().join("sparse/0/cameras.txt");
    let text = std::fs::read_to_string(&cams).unwrap();
    std::fs::write(&cams, &text[..text.len() - 12]).unwrap();
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "cameras.txt",
        "parameters",
    );
    let images = dir.path().join("sparse/0/images.txt");
    std::fs::write(&cams, text).unwrap();
    let text = std::fs::read_to_string(&images).unwrap();
    let cut = text.rfind("f02").unwrap() - 20;
    std::fs::write(&images, &text[..cut]).unwrap();
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "images.txt",
        "truncated",
    );
}

#[test]
fn listed_frames_without_images_warn_once_or_fail_when_strict() {
    let dir = written(DatasetFormat::Ngp);
    std::fs::remove_file(dir.path().join("images/f01.png")).unwrap();
    let d = Dataset::load(dir.path(), &LoadOptions::default()).unwrap();
    assert_eq!(d.frames.len(), 2);
    let missing: Vec<&String> = d
        .warnings
        .iter()
        .filter(|w| w.contains("no image file"))
        .collect();
    assert_eq!(missing.len(), 1, "{:?}", d.warnings);
    assert!(
        missing[0].contains("1 of 3") && missing[0].contains("f01.png"),
        "{}",
        missing[0]
    );
    let strict = LoadOptions {
        strict: true,
        ..Default::default()
    };
    assert_names(
        &load_error(dir.path(), &strict),
        "f01.png",
        "1 of 3 listed frames have no image file",
    );
    for i in [0, 2] {
        std::fs::remove_file(dir.path().join(format!("images/f{i:02}.png"))).unwrap();
    }
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "3 of 3",
        "no image file",
    );
}

#[test]
fn bad_options_are_errors() {
    let dir = written(DatasetFormat::Ngp);
    let err = load_error(
        dir.path(),
        &LoadOptions {
            holdout: vec![7],
            ..Default::default()
        },
    );
    assert!(
        err.contains("holdout index 7") && err.contains("3 frames"),
        "{err}"
    );
    let err = load_error(
        dir.path(),
        &LoadOptions {
            downscale: 0,
            ..Default::default()
        },
    );
    assert!(err.contains("downscale"), "{err}");
}

#[test]
fn fields_of_view_outside_zero_to_pi_are_errors() {
    // NeRF-synthetic files carry fl_x beside camera_angle_x; a bad angle is refused even then.
    let dir = written(DatasetFormat::Blender);
    let path = dir.path().join("transforms_train.json");
    let text = std::fs::read_to_string(&path).unwrap();
    for angle in [0.0, std::f64::consts::PI, 4.0] {
        let mut value: serde_json::Value = serde_json::from_str(&text).unwrap();
        value["camera_angle_x"] = angle.into();
        std::fs::write(&path, value.to_string()).unwrap();
        assert_names(
            &load_error(dir.path(), &LoadOptions::default()),
            "transforms_train.json",
            &format!(
                "frame 0 (./train/f00): camera_angle_x = {angle} is not a field of view (radians, between 0 and π)"
            ),
        );
    }
}

#[test]
fn zero_and_negative_focal_lengths_are_errors_naming_the_frame() {
    let dir = written_with(DatasetFormat::Ngp, 3, |i, c| {
        if i == 1 {
            c.intrinsics.fx = 0.0;
        }
    });
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "transforms.json",
        "frame f01: focal length fx = 0, fy = 40.75 px is not positive",
    );
    let dir = written_with(DatasetFormat::Colmap, 3, |i, c| {
        if i == 2 {
            c.intrinsics.fy = -40.75;
        }
    });
    assert_names(
        &load_error(dir.path(), &LoadOptions::default()),
        "cameras.txt",
        "frame f02: focal length fx = 41.25, fy = -40.75 px is not positive",
    );
}

#[test]
fn a_principal_point_far_outside_the_image_is_an_error_and_an_off_centre_one_a_warning() {
    // 40 pixels wide: more than one image size beyond the right edge (at 39.5) is past 79.5.
    let far = |i: usize, c: &mut Camera| {
        if i == 2 {
            c.intrinsics.cx = 80.25;
        }
    };
    assert_names(
        &load_error(
            written_with(DatasetFormat::Ngp, 3, far).path(),
            &LoadOptions::default(),
        ),
        "transforms.json",
        "frame f02: principal point cx = 80.25, cy = 14.75 px (OpenCV pixel centres) lies more than one image size \
         outside the 40×30 image",
    );
    // The same check covers the cameras decomposed from NeuS's world_mat_i.
    assert_names(
        &load_error(
            written_with(DatasetFormat::Neus, 3, far).path(),
            &LoadOptions::default(),
        ),
        "cameras_sphere.npz",
        "lies more than one image size outside the 40×30 image",
    );
    let off = written_with(DatasetFormat::Ngp, 3, |i, c| {
        if i == 1 {
            c.intrinsics.cx = 32.0;
        }
    });
    let d = Dataset::load(off.path(), &LoadOptions::default()).unwrap();
    assert!(
        d.warnings.iter().any(|w| w
            == "the principal point lies more than a quarter of the image from its centre in 1 of 3 frames (f01: \
                cx 32, cy 14.75 px in a 40×30 image, OpenCV pixel centres); check that cx and cy are pixels of \
                these images: f01"),
        "{:?}",
        d.warnings
    );
    let plain = Dataset::load(written(DatasetFormat::Ngp).path(), &LoadOptions::default()).unwrap();
    assert!(plain.warnings.is_empty(), "{:?}", plain.warnings);
}

#[test]
fn cameras_all_at_one_point_are_an_error() {
    let centre = cameras(3, None)[0].centre();
    // ngp: no ROI can be found from such cameras; NeuS: the scale_mat gives one, and the centres' spread is nothing
    // against their distance to it.
    for format in [DatasetFormat::Ngp, DatasetFormat::Neus] {
        let dir = written_with(format, 3, |_, c| {
            c.camera_to_world.w_axis = centre.extend(1.0);
        });
        let err = load_error(dir.path(), &without_masks());
        assert_names(
            &err,
            &dir.path().display().to_string(),
            "all 3 cameras are at one point, (4.5000, -0.2500, 1.1250)",
        );
        assert!(
            err.ends_with("a reconstruction needs views from different places"),
            "{format}: {err}"
        );
    }
    let single = written_with(DatasetFormat::Ngp, 1, |_, _| {});
    assert_names(
        &load_error(single.path(), &without_masks()),
        &single.path().display().to_string(),
        "the dataset has a single camera, at (4.5000, -0.2500, 1.1250); a reconstruction needs views from different \
         places",
    );
}

#[test]
fn cameras_that_see_nothing_of_the_roi_warn_and_none_seeing_it_is_an_error() {
    // Frame 1 turns round (x and z axes negated: still a rotation) and faces away from the object.
    let dir = written_with(DatasetFormat::Ngp, 4, |i, c| {
        if i == 1 {
            c.camera_to_world.x_axis = -c.camera_to_world.x_axis;
            c.camera_to_world.z_axis = -c.camera_to_world.z_axis;
        }
    });
    let d = Dataset::load(
        dir.path(),
        &LoadOptions {
            roi: Some(OBJECT),
            ..without_masks()
        },
    )
    .unwrap();
    assert!(
        d.warnings.iter().any(|w| w
            == "1 of 4 cameras see nothing of the region of interest (it lies wholly outside their image): f01"),
        "{:?}",
        d.warnings
    );
    let above = Sphere {
        center: DVec3::new(0.0, 0.0, 100.0),
        radius: 0.1,
    };
    assert_names(
        &load_error(
            dir.path(),
            &LoadOptions {
                roi: Some(above),
                ..without_masks()
            },
        ),
        &dir.path().display().to_string(),
        "none of the 4 cameras sees any of the region of interest (given by the user: centre (0.0000, 0.0000, \
         100.0000), radius 0.1000); pass --roi to place it where the cameras look",
    );
}
