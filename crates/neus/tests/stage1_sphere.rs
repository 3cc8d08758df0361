//! Stage 1 end to end on a tiny analytic scene: a sphere seen by a ring of cameras.

use glam::{DMat4, DVec2, DVec3};
use neus::config::Config;
use neus::stage1::{TrainOptions, Trainer};
use neus::trainer::Optimised;
use scene::camera::{Camera, Intrinsics, look_at_pose};
use scene::dataset::{Dataset, Frame, Split};
use scene::formats::DatasetFormat;
use scene::image::{ColourSpace, Mask, RgbImage};
use scene::normalization::Normalization;
use scene::roi::RoiSource;

const RADIUS: f64 = 0.6;
const SIZE: u32 = 32;

/// Views of a sphere of radius 0.6 with a smooth colour that depends on the normal (so the image has texture),
/// over a black background.
fn sphere_dataset(views: usize) -> Dataset {
    sphere_dataset_over(views, |_| [0.0; 3])
}

/// The same views over a background whose colour depends on the ray direction (a distant environment).
fn sphere_dataset_over(views: usize, background: impl Fn(DVec3) -> [f32; 3]) -> Dataset {
    let mut frames = Vec::new();
    for i in 0..views {
        let azimuth = i as f64 / views as f64 * std::f64::consts::TAU;
        let elevation: f64 = if i % 2 == 0 { 0.3 } else { -0.2 };
        let eye = 3.0
            * DVec3::new(
                azimuth.cos() * elevation.cos(),
                azimuth.sin() * elevation.cos(),
                elevation.sin(),
            );
        let pose: DMat4 = look_at_pose(eye, DVec3::ZERO, DVec3::Z);
        let focal = SIZE as f64 * 1.4;
        let c = (SIZE as f64 - 1.0) / 2.0;
        let camera = Camera {
            intrinsics: Intrinsics {
                fx: focal,
                fy: focal,
                cx: c,
                cy: c,
                width: SIZE,
                height: SIZE,
            },
            distortion: None,
            camera_to_world: pose,
        };
        let mut image = RgbImage::new(SIZE, SIZE);
        let mut mask = Mask::filled(SIZE, SIZE, 0.0);
        for y in 0..SIZE {
            for x in 0..SIZE {
                let ray = camera.ray(DVec2::new(x as f64, y as f64));
                let b = ray.origin.dot(ray.direction);
                let disc = b * b - (ray.origin.length_squared() - RADIUS * RADIUS);
                if disc > 0.0 {
                    let t = -b - disc.sqrt();
                    let n = ray.at(t).normalize();
                    let rgb = [0.5 + 0.4 * n.x, 0.5 + 0.4 * n.y, 0.5 + 0.4 * n.z].map(|v| v as f32);
                    image.set_pixel(x, y, rgb);
                    mask.data[(y * SIZE + x) as usize] = 1.0;
                } else {
                    image.set_pixel(x, y, background(ray.direction));
                }
            }
        }
        frames.push(Frame {
            name: format!("view_{i:02}"),
            split: Split::Train,
            camera,
            image_path: format!("view_{i:02}.png").into(),
            image: Some(image),
            mask: Some(mask),
        });
    }
    Dataset {
        root: "memory://sphere".into(),
        format: DatasetFormat::Blender,
        frames,
        normalization: Normalization::from_sphere(DVec3::ZERO, 1.0),
        roi_source: RoiSource::Override,
        colour_space: ColourSpace::Linear,
        sparse_points: Vec::new(),
        warnings: Vec::new(),
    }
}

/// The `fast` preset shrunk to a few hundred steps on 32² views. The variance learns at 1e-2 instead of the
/// preset's 2e-3: the preset's rate is sized for thousands of steps, and after 400 steps at 2e-3 the density is
/// still so wide that the zero level sits 7% outside the sphere (the bias NeuS has before inv_s grows).
fn small_config(iterations: u64) -> Config {
    let overrides = format!(
        "[stage1]\niterations = {iterations}\nbatch_rays = 256\nwarmup_iterations = 20\neikonal_random_points = 128\n\
         variance_learning_rate = 1e-2\n\
         checkpoint_every = 20\n[stage1.sdf]\nhash_levels = 8\nhash_log2_table = 14\nhash_finest_resolution = 128\n\
         hash_start_levels = 4\nhash_level_every = 50\n[stage1.sampler]\ncoarse_samples = 32\noccupancy_resolution = 32\n\
         occupancy_update_every = 20\n"
    );
    Config::from_toml("fast", Some(("test overrides", &overrides))).unwrap()
}

/// The outermost radius along `dir` where the SDF turns from negative to non-negative (what a camera sees);
/// NaN when there is none.
fn outermost_zero_level(trainer: &Trainer, dir: [f32; 3]) -> f64 {
    let radii: Vec<f32> = (0..=400).map(|i| i as f32 / 400.0).collect();
    let points: Vec<[f32; 3]> = radii.iter().map(|r| dir.map(|c| c * r)).collect();
    let sdf = trainer.model.sdf_values(&points);
    let crossing = (1..sdf.len())
        .rev()
        .find(|&i| sdf[i - 1] < 0.0 && sdf[i] >= 0.0)
        .map(|i| radii[i]);
    f64::from(crossing.unwrap_or(f32::NAN))
}

fn options() -> TrainOptions {
    TrainOptions {
        seed: 11,
        surface_branch: true,
        use_masks: true,
    }
}

#[test]
fn training_reduces_the_loss_and_finds_the_sphere() {
    let dataset = sphere_dataset(12);
    let config = small_config(400);
    let mut trainer = Trainer::new(&config.stage1, &dataset, options()).unwrap();
    let mut losses = Vec::new();
    for _ in 0..config.stage1.iterations {
        losses.push(trainer.step().unwrap().loss);
    }
    let early: f64 = losses[..20].iter().sum::<f64>() / 20.0;
    let late: f64 = losses[losses.len() - 20..].iter().sum::<f64>() / 20.0;
    assert!(late < 0.5 * early, "loss {early} → {late}");
    // The outermost zero level along several directions (what a camera sees) sits at the true radius.
    let dirs = [
        [1.0f32, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.6, 0.8],
        [-0.577, 0.577, -0.577],
    ];
    for dir in dirs {
        let r = outermost_zero_level(&trainer, dir);
        assert!(
            (r - RADIUS).abs() < 0.04 * RADIUS,
            "zero level along {dir:?} at {r}, want {RADIUS}"
        );
    }
}

/// A smooth sky: brighter and bluer upwards.
fn sky(d: DVec3) -> [f32; 3] {
    [0.45 + 0.2 * d.x, 0.5 + 0.15 * d.y, 0.55 + 0.3 * d.z].map(|v| v as f32)
}

#[test]
fn without_masks_the_background_field_takes_the_background_and_the_sphere_is_found() {
    let dataset = sphere_dataset_over(12, sky);
    let config = small_config(400);
    let options = TrainOptions {
        use_masks: false,
        ..options()
    };
    let mut trainer = Trainer::new(&config.stage1, &dataset, options).unwrap();
    assert!(trainer.model.background.is_some());
    let mut psnr = Vec::new();
    for i in 0..config.stage1.iterations {
        let r = trainer.step().unwrap();
        if i % 50 == 0 {
            eprintln!(
                "{i}: boundary {} psnr {} inv_s {} vol {}",
                r.loss_boundary, r.psnr, r.inv_s, r.loss_volume
            );
        }
        // The boundary loss is for runs with masks only.
        assert_eq!(r.loss_boundary, 0.0);
        psnr.push(r.psnr);
    }
    let late = psnr[psnr.len() - 20..].iter().sum::<f64>() / 20.0;
    assert!(late > 25.0, "whole-image batch PSNR {late} dB at the end");
    for dir in [[1.0f32, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.6, 0.8]] {
        let r = outermost_zero_level(&trainer, dir);
        assert!(
            (r - RADIUS).abs() < 0.06 * RADIUS,
            "zero level along {dir:?} at {r}, want {RADIUS}"
        );
    }
}

#[test]
fn resuming_from_a_checkpoint_equals_the_uninterrupted_run() {
    resume_equals_uninterrupted(true);
    resume_equals_uninterrupted(false);
}

fn resume_equals_uninterrupted(use_masks: bool) {
    let dataset = sphere_dataset_over(6, sky);
    let config = small_config(40);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("stage1.safetensors");
    let options = || TrainOptions {
        use_masks,
        ..options()
    };
    let mut straight = Trainer::new(&config.stage1, &dataset, options()).unwrap();
    for step in 0..40 {
        straight.step().unwrap();
        if step == 19 {
            straight.save(&path).unwrap();
        }
    }
    let mut resumed = Trainer::new(&config.stage1, &dataset, options()).unwrap();
    resumed.load(&path).unwrap();
    assert_eq!(resumed.step_count(), 20);
    for _ in 20..40 {
        resumed.step().unwrap();
    }
    for (a, b) in straight.model.params.iter().zip(&resumed.model.params) {
        assert!(
            a.data == b.data,
            "parameter {} differs after resume",
            a.name
        );
    }
}

#[test]
fn a_nan_in_the_targets_stops_training_naming_the_step() {
    let mut dataset = sphere_dataset(4);
    for frame in &mut dataset.frames {
        frame
            .image
            .as_mut()
            .unwrap()
            .data
            .iter_mut()
            .for_each(|v| *v = f32::NAN);
    }
    let config = small_config(10);
    let mut trainer = Trainer::new(&config.stage1, &dataset, options()).unwrap();
    let err = trainer.step().unwrap_err().to_string();
    assert!(
        err.contains("step 0") && err.contains("not finite"),
        "{err}"
    );
}

#[test]
fn a_dataset_without_training_frames_or_masks_is_refused() {
    let mut dataset = sphere_dataset(2);
    for frame in &mut dataset.frames {
        frame.split = Split::Test;
    }
    let config = small_config(10);
    let err = Trainer::new(&config.stage1, &dataset, options())
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("no training frames"), "{err}");
    let mut dataset = sphere_dataset(2);
    dataset.frames[1].mask = None;
    let err = Trainer::new(&config.stage1, &dataset, options())
        .err()
        .unwrap()
        .to_string();
    assert!(
        err.contains("masks were requested") && err.contains("view_01"),
        "{err}"
    );
}
