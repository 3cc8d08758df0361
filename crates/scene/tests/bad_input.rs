//! Bad input gives a clear error naming the file and what is wrong, never a panic.

mod common;

use std::path::Path;

use common::*;
use scene::dataset::{Dataset, LoadOptions};
use scene::formats::{self, DatasetFormat, colmap};

fn load_error(dir: &Path, options: &LoadOptions) -> String {
    Dataset::load(dir, options)
        .expect_err("loading should fail")
        .to_string()
}

fn written(format: DatasetFormat) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    formats::write(&dataset(3, None), dir.path(), format).unwrap();
    dir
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
