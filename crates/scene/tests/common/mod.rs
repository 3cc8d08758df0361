//! A tiny synthetic dataset with known cameras, for the loader tests.

#![allow(dead_code)] // each test binary uses a different part

use glam::{DVec2, DVec3};
use scene::camera::{Camera, Distortion, Intrinsics, look_at_pose};
use scene::dataset::{Dataset, Frame, Split};
use scene::formats::DatasetFormat;
use scene::image::{ColourSpace, Mask, RgbImage};
use scene::normalization::Normalization;
use scene::roi::{RoiSource, Sphere};

/// The object: a sphere the masks outline.
pub const OBJECT: Sphere = Sphere {
    center: DVec3::new(0.5, -0.25, 0.125),
    radius: 0.75,
};

pub const WIDTH: u32 = 40;
pub const HEIGHT: u32 = 30;

/// `n` cameras on a ring around the object, with a slightly off-centre principal point and unequal focals.
pub fn cameras(n: usize, distortion: Option<Distortion>) -> Vec<Camera> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            let eye =
                OBJECT.center + DVec3::new(4.0 * a.cos(), 4.0 * a.sin(), 1.0 + 0.1 * i as f64);
            Camera {
                intrinsics: Intrinsics {
                    fx: 41.25,
                    fy: 40.75,
                    cx: 19.25,
                    cy: 14.75,
                    width: WIDTH,
                    height: HEIGHT,
                },
                distortion,
                camera_to_world: look_at_pose(eye, OBJECT.center, DVec3::Z),
            }
        })
        .collect()
}

/// The exact mask of [`OBJECT`] and a shaded image for it.
pub fn render(camera: &Camera) -> (RgbImage, Mask) {
    let mut image = RgbImage::new(WIDTH, HEIGHT);
    let mut mask = Mask::filled(WIDTH, HEIGHT, 0.0);
    for y in 0..HEIGHT {
        for x in 0..WIDTH {
            let ray = camera.ray(DVec2::new(f64::from(x), f64::from(y)));
            let oc = ray.origin - OBJECT.center;
            let b = oc.dot(ray.direction);
            let hit = b * b - (oc.length_squared() - OBJECT.radius * OBJECT.radius) >= 0.0;
            let v = if hit { 0.8 } else { 0.1 };
            image.set_pixel(x, y, [v, 0.5 * v, f32::from(x as u8) / WIDTH as f32]);
            mask.data[(y * WIDTH + x) as usize] = if hit { 1.0 } else { 0.0 };
        }
    }
    (image, mask)
}

/// A dataset built in memory from known cameras.
pub fn dataset(n: usize, distortion: Option<Distortion>) -> Dataset {
    let frames = cameras(n, distortion)
        .into_iter()
        .enumerate()
        .map(|(i, camera)| {
            let (image, mask) = render(&camera);
            Frame {
                name: format!("f{i:02}"),
                split: Split::Train,
                camera,
                image_path: format!("f{i:02}.png").into(),
                image: Some(image),
                mask: Some(mask),
            }
        })
        .collect();
    Dataset {
        root: ".".into(),
        format: DatasetFormat::Ngp,
        frames,
        normalization: Normalization::from_sphere(OBJECT.center, 1.5 * OBJECT.radius),
        roi_source: RoiSource::Override,
        colour_space: ColourSpace::Srgb,
        sparse_points: (0..20)
            .map(|i| {
                OBJECT.center
                    + 0.5
                        * DVec3::new(
                            (i as f64).sin(),
                            (i as f64).cos(),
                            0.1 * (i % 5) as f64 - 0.2,
                        )
            })
            .collect(),
        warnings: Vec::new(),
    }
}

/// Asserts two camera lists agree to `tol` in pose and intrinsics.
pub fn assert_same_cameras(expected: &[Camera], got: &[Camera], tol: f64) {
    assert_eq!(expected.len(), got.len());
    for (i, (a, b)) in expected.iter().zip(got).enumerate() {
        let pose_error = (a.camera_to_world - b.camera_to_world)
            .to_cols_array()
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!(
            pose_error < tol,
            "frame {i}: pose differs by {pose_error}\n{a:?}\n{b:?}"
        );
        let (ka, kb) = (a.intrinsics, b.intrinsics);
        let k_error = [ka.fx - kb.fx, ka.fy - kb.fy, ka.cx - kb.cx, ka.cy - kb.cy]
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!(
            k_error < tol,
            "frame {i}: intrinsics differ by {k_error}: {ka:?} vs {kb:?}"
        );
        assert_eq!((ka.width, ka.height), (kb.width, kb.height));
        match (a.distortion, b.distortion) {
            (None, None) => {}
            (Some(da), Some(db)) => {
                let e = [
                    da.k1 - db.k1,
                    da.k2 - db.k2,
                    da.p1 - db.p1,
                    da.p2 - db.p2,
                    da.k3 - db.k3,
                ];
                assert!(
                    e.iter().all(|v| v.abs() < tol),
                    "frame {i}: distortion {da:?} vs {db:?}"
                );
            }
            other => panic!("frame {i}: distortion presence differs: {other:?}"),
        }
    }
}

/// The cameras of a dataset.
pub fn cameras_of(d: &Dataset) -> Vec<Camera> {
    d.frames.iter().map(|f| f.camera).collect()
}

/// Loading options for a given format.
pub fn options(format: DatasetFormat) -> scene::dataset::LoadOptions {
    scene::dataset::LoadOptions {
        format: Some(format),
        ..Default::default()
    }
}
