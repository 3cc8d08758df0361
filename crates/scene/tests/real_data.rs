//! Checks on the real datasets in ../shared/data; each prints a notice and returns when the data is absent.

use std::path::PathBuf;

use scene::dataset::{Dataset, LoadOptions};
use scene::formats::DatasetFormat;
use scene::roi::RoiSource;

/// `../shared` beside the repository, or `$FACTORED_NEUS_SHARED` when the checkout lives elsewhere.
fn data(name: &str) -> Option<PathBuf> {
    let shared = std::env::var_os("FACTORED_NEUS_SHARED")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared")));
    let path = shared.join("data").join(name);
    if path.is_dir() {
        Some(path)
    } else {
        eprintln!("skipping: {} is absent", path.display());
        None
    }
}

/// Reads `name` (4×4, float32 as DTU stores it) from an npz file, rows first.
fn npz_matrix(
    archive: &mut npyz::npz::NpzArchive<std::io::BufReader<std::fs::File>>,
    name: &str,
) -> glam::DMat4 {
    let v: Vec<f64> = archive
        .by_name(name)
        .unwrap()
        .unwrap()
        .into_vec::<f32>()
        .unwrap()
        .into_iter()
        .map(f64::from)
        .collect();
    glam::DMat4::from_cols_slice(&v).transpose()
}

#[test]
fn dtu_scan37_cameras_reproduce_world_mat_times_scale_mat() {
    let Some(root) = data("dtu_scan37") else {
        return;
    };
    let options = LoadOptions {
        pixels: false,
        masks: false,
        ..Default::default()
    };
    let d = Dataset::load(&root, &options).unwrap();
    assert_eq!(d.format, DatasetFormat::Neus);
    assert_eq!(d.frames.len(), 49);
    assert_eq!(d.roi_source, RoiSource::ScaleMat);
    let mut archive = npyz::npz::NpzArchive::open(root.join("cameras_sphere.npz")).unwrap();
    let mut worst = 0.0_f64;
    for i in 0..d.frames.len() {
        let k = d.frames[i].camera.intrinsics;
        assert_eq!((k.width, k.height), (1600, 1200));
        let p = npz_matrix(&mut archive, &format!("world_mat_{i}"))
            * npz_matrix(&mut archive, &format!("scale_mat_{i}"));
        let rebuilt = scene::projection::compose(&d.normalized_camera(i));
        // Compare the 3×4 blocks after normalising each to unit Frobenius norm (P is defined up to scale).
        let expected: Vec<f64> = (0..3)
            .flat_map(|r| (0..4).map(move |c| p.row(r)[c]))
            .collect();
        let got: Vec<f64> = rebuilt.iter().flatten().copied().collect();
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let (ne, ng) = (norm(&expected), norm(&got));
        let error = expected
            .iter()
            .zip(&got)
            .map(|(a, b)| (a / ne - b / ng).abs())
            .fold(0.0, f64::max);
        worst = worst.max(error);
    }
    eprintln!("dtu_scan37: worst relative reprojection-matrix error {worst:.3e}");
    assert!(worst < 1e-6, "worst relative error {worst}");
}

#[test]
fn dtu_scan37_visual_hull_roi_lies_inside_the_scale_mat_sphere() {
    let Some(root) = data("dtu_scan37") else {
        return;
    };
    let options = LoadOptions {
        pixels: false,
        downscale: 4,
        ..Default::default()
    };
    let d = Dataset::load(&root, &options).unwrap();
    assert_eq!(d.roi_source, RoiSource::VisualHull);
    let mut archive = npyz::npz::NpzArchive::open(root.join("cameras_sphere.npz")).unwrap();
    let scale_mat = npz_matrix(&mut archive, "scale_mat_0");
    let (scale, center) = (scale_mat.x_axis.x, scale_mat.w_axis.truncate());
    let roi = d.roi();
    let reach = ((roi.center - center).length() + roi.radius) / scale;
    eprintln!(
        "dtu_scan37: hull ROI {roi:?}; reaches {reach:.3} of the scale_mat sphere; warnings {:?}",
        d.warnings
    );
    assert!(
        reach < 1.0,
        "visual-hull ROI reaches {reach} of the unit sphere"
    );
    assert!(reach > 0.2, "visual-hull ROI implausibly small: {reach}");
}

#[test]
fn fox_loads_the_fifty_frames_whose_images_exist() {
    let Some(root) = data("fox") else { return };
    let d = Dataset::load(
        &root,
        &LoadOptions {
            pixels: false,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(d.format, DatasetFormat::Ngp);
    assert_eq!(d.frames.len(), 50);
    let missing: Vec<&String> = d
        .warnings
        .iter()
        .filter(|w| w.contains("no image file"))
        .collect();
    assert_eq!(missing.len(), 1);
    assert!(
        missing[0].contains("17 of 67") && missing[0].contains("0005.jpg"),
        "{}",
        missing[0]
    );
    let camera = d.frames[0].camera;
    assert!(
        (camera.intrinsics.cx - 554.058).abs() < 1e-9
            && (camera.intrinsics.cy - 964.768).abs() < 1e-9
    );
    assert!(
        camera
            .distortion
            .is_some_and(|k| (k.k1 - 0.0578421).abs() < 1e-12)
    );
    assert_eq!(d.roi_source, RoiSource::CameraLookAt);
    let strict = Dataset::load(
        &root,
        &LoadOptions {
            pixels: false,
            strict: true,
            ..Default::default()
        },
    );
    assert!(strict.unwrap_err().to_string().contains("17 of 67"));
}
