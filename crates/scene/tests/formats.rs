//! Every format written from known cameras reads back to the same cameras, and converters agree with each other.

mod common;

use common::*;
use scene::camera::Distortion;
use scene::dataset::{Dataset, LoadOptions, Split};
use scene::formats::{self, DatasetFormat, colmap};
use scene::roi::RoiSource;

const TOL: f64 = 1e-9;

fn round_trip(format: DatasetFormat, source: &Dataset) -> Dataset {
    let dir = tempfile::tempdir().unwrap();
    formats::write(source, dir.path(), format).unwrap();
    assert_eq!(formats::detect(dir.path()).unwrap(), format);
    Dataset::load(dir.path(), &LoadOptions::default()).unwrap()
}

#[test]
fn pinhole_cameras_survive_every_format() {
    let source = dataset(6, None);
    for format in DatasetFormat::ALL {
        let back = round_trip(format, &source);
        assert_eq!(back.format, format);
        assert_same_cameras(&cameras_of(&source), &cameras_of(&back), TOL);
        let names: Vec<&str> = back.frames.iter().map(|f| f.name.as_str()).collect();
        if format != DatasetFormat::Neus {
            assert_eq!(
                names,
                ["f00", "f01", "f02", "f03", "f04", "f05"],
                "{format}"
            );
        }
        // Pixels come back within one 8-bit sRGB step; the NeRF-synthetic layout stores the mask as the PNG's
        // straight alpha, so its frames come back as recorded over black.
        let frame = &source.frames[2];
        let a = frame.image.as_ref().unwrap();
        let a = match (format, &frame.mask) {
            (DatasetFormat::Blender, Some(mask)) => a.composited(mask, [0.0; 3]),
            _ => a.clone(),
        };
        let b = back.frames[2].image.as_ref().unwrap();
        let worst = a
            .data
            .iter()
            .zip(&b.data)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0_f32, f32::max);
        assert!(worst < 0.01, "{format}: pixel error {worst}");
    }
}

#[test]
fn distorted_cameras_survive_ngp_and_colmap_text_and_binary() {
    let distortion = Some(Distortion {
        k1: 0.05,
        k2: -0.02,
        p1: 0.001,
        p2: -0.0005,
        k3: 0.0,
    });
    let source = dataset(4, distortion);
    let back = round_trip(DatasetFormat::Ngp, &source);
    assert_same_cameras(&cameras_of(&source), &cameras_of(&back), TOL);
    for encoding in [colmap::Encoding::Text, colmap::Encoding::Binary] {
        let dir = tempfile::tempdir().unwrap();
        colmap::write(&source, dir.path(), encoding).unwrap();
        let back = Dataset::load(dir.path(), &LoadOptions::default()).unwrap();
        assert_same_cameras(&cameras_of(&source), &cameras_of(&back), TOL);
        assert_eq!(back.sparse_points.len(), source.sparse_points.len());
        assert!((back.sparse_points[3] - source.sparse_points[3]).length() < TOL);
        assert_eq!(back.roi_source, RoiSource::SparsePoints, "{encoding:?}");
    }
}

#[test]
fn converting_through_a_chain_of_formats_keeps_the_cameras() {
    let source = dataset(5, None);
    let mut current = source.clone();
    for format in [
        DatasetFormat::Neus,
        DatasetFormat::Colmap,
        DatasetFormat::Blender,
        DatasetFormat::Ngp,
        DatasetFormat::Neus,
    ] {
        current = round_trip(format, &current);
    }
    assert_same_cameras(&cameras_of(&source), &cameras_of(&current), TOL);
}

#[test]
fn masks_are_read_from_mask_files_and_alpha_and_give_a_visual_hull_roi() {
    let source = dataset(8, None);
    for format in [
        DatasetFormat::Neus,
        DatasetFormat::Blender,
        DatasetFormat::Ngp,
    ] {
        let back = round_trip(format, &source);
        assert!(back.has_masks(), "{format}");
        assert_eq!(
            back.frames[1].mask.as_ref().unwrap().data,
            source.frames[1].mask.as_ref().unwrap().data,
            "{format}"
        );
        assert_eq!(back.roi_source, RoiSource::VisualHull, "{format}");
        // The ROI holds the whole object and is not much larger (8 views on a ring elongate the hull along z).
        let roi = back.roi();
        let reach = (roi.center - OBJECT.center).length() + OBJECT.radius;
        assert!(
            reach <= roi.radius && roi.radius < 1.5 * OBJECT.radius,
            "{format}: {roi:?}"
        );
        assert!(back.warnings.is_empty(), "{format}: {:?}", back.warnings);
    }
    // Masks off: the ngp copy falls back to the cameras' look-at point, which is the object's centre.
    let dir = tempfile::tempdir().unwrap();
    formats::write(&source, dir.path(), DatasetFormat::Ngp).unwrap();
    let no_masks = Dataset::load(
        dir.path(),
        &LoadOptions {
            masks: false,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(!no_masks.has_masks());
    assert_eq!(no_masks.roi_source, RoiSource::CameraLookAt);
    assert!((no_masks.roi().center - OBJECT.center).length() < 1e-9);
}

#[test]
fn options_downscale_holdout_roi_override_and_format_override_apply() {
    let source = dataset(4, None);
    let dir = tempfile::tempdir().unwrap();
    // Two layouts of the same scene in one folder: detection prefers NeuS, the override picks ngp.
    formats::write(&source, dir.path(), DatasetFormat::Ngp).unwrap();
    formats::write(&source, dir.path(), DatasetFormat::Neus).unwrap();
    assert_eq!(formats::detect(dir.path()).unwrap(), DatasetFormat::Neus);
    let roi = scene::roi::Sphere {
        center: glam::DVec3::new(0.1, 0.2, 0.3),
        radius: 2.0,
    };
    let options = LoadOptions {
        format: Some(DatasetFormat::Ngp),
        downscale: 2,
        holdout: vec![1, 3],
        roi: Some(roi),
        ..Default::default()
    };
    let d = Dataset::load(dir.path(), &options).unwrap();
    assert_eq!(d.format, DatasetFormat::Ngp);
    assert_eq!(d.indices(Split::Test), [1, 3]);
    assert_eq!(d.roi_source, RoiSource::Override);
    assert_eq!(
        (d.normalization.scale, d.normalization.center),
        (2.0, roi.center)
    );
    let k = d.frames[0].camera.intrinsics;
    assert_eq!(
        (k.width, k.height, d.frames[0].image.as_ref().unwrap().width),
        (WIDTH / 2, HEIGHT / 2, WIDTH / 2)
    );
    assert!((k.cx - ((19.25 + 0.5) / 2.0 - 0.5)).abs() < TOL && (k.fx - 41.25 / 2.0).abs() < TOL);
    // A normalised ray from the dataset maps to the world ray of the world camera.
    let rays = scene::rays::PixelRays::new(&d);
    let ray = rays.ray(2, 5, 7);
    let world = d.normalization.to_world_ray(&ray);
    let expected = d.frames[2].camera.ray(glam::DVec2::new(5.0, 7.0));
    assert!(
        (world.origin - expected.origin).length() < TOL
            && (world.direction - expected.direction).length() < 1e-12
    );
}

#[test]
fn distorted_rays_from_the_table_match_direct_undistortion() {
    let distortion = Some(Distortion {
        k1: 0.08,
        k2: -0.03,
        p1: 0.002,
        p2: 0.001,
        k3: 0.01,
    });
    let source = dataset(2, distortion);
    let back = round_trip(DatasetFormat::Ngp, &source);
    let rays = scene::rays::PixelRays::new(&back);
    for (x, y) in [(0, 0), (39, 29), (17, 3)] {
        let table = rays.ray(1, x, y);
        let direct = back.normalized_ray(1, glam::DVec2::new(f64::from(x), f64::from(y)));
        assert!(
            (table.direction - direct.direction).length() < 1e-6,
            "pixel ({x},{y})"
        );
        assert!((table.origin - direct.origin).length() < 1e-12);
    }
}

#[test]
fn straight_png_alpha_loads_composited_on_black_and_downscales_premultiplied() {
    let source = dataset(4, None);
    let dir = tempfile::tempdir().unwrap();
    formats::write(&source, dir.path(), DatasetFormat::Blender).unwrap();
    // Frame 2's file rewritten with straight colour `image` and a soft edge: alpha 0.5 on its first 40 pixels.
    let image = source.frames[2].image.clone().unwrap();
    let mut alpha = scene::image::Mask::filled(image.width, image.height, 1.0);
    for v in alpha.data.iter_mut().take(40) {
        *v = 0.5;
    }
    let path = Dataset::load(dir.path(), &LoadOptions::default())
        .unwrap()
        .frames[2]
        .image_path
        .clone();
    scene::image::write_png(&path, &image, Some(&alpha)).unwrap();
    let full = Dataset::load(dir.path(), &LoadOptions::default()).unwrap();
    let loaded = full.frames[2].image.as_ref().unwrap();
    for p in 0..50 {
        for c in 0..3 {
            let expected = image.data[3 * p + c] * alpha.data[p];
            let got = loaded.data[3 * p + c];
            assert!(
                (expected - got).abs() < 0.01,
                "pixel {p}: {got} against colour × coverage {expected}"
            );
        }
    }
    // Downscaling averages the premultiplied colour: a 2×2 block's mean of c·m, not mean(c)·mean(m).
    let half = Dataset::load(
        dir.path(),
        &LoadOptions {
            downscale: 2,
            ..Default::default()
        },
    )
    .unwrap();
    let half_image = half.frames[2].image.as_ref().unwrap();
    let w = loaded.width as usize;
    for c in 0..3 {
        let block_mean = [(0, 0), (1, 0), (0, 1), (1, 1)]
            .iter()
            .map(|(dx, dy)| loaded.data[3 * (dy * w + dx) + c])
            .sum::<f32>()
            / 4.0;
        assert!(
            (half_image.data[c] - block_mean).abs() < 1e-5,
            "{} against {block_mean}",
            half_image.data[c]
        );
    }
}
