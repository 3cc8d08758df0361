//! Stage 3 end to end on a synthetic problem: pixels on a sphere rendered with a known material under a known SG
//! light by the closed-form renderer itself; training from the default initialisation must explain them.

use neus::config::{Config, Stage3Config};
use neus::render::srgb::SurfaceCurve;
use neus::sg::shade::SurfacePoint;
use neus::sg::{Sg, V3};
use neus::stage3::cone::{ConeSamples, ConeScratch};
use neus::stage3::shading::{ShadingModel, output_colour, render_point};
use neus::stage3::{SurfacePixel, TrainOptions, Trainer, Unoccluded};
use rand::SeedableRng;
use scene::image::ColourSpace;

const ALBEDO: [f32; 3] = [0.7, 0.45, 0.25];
const ROUGHNESS: f32 = 0.35;
const SPECULAR_ALBEDO: f32 = 0.6;

fn unit(x: f32, y: f32, z: f32) -> V3<f32> {
    let l = (x * x + y * y + z * z).sqrt();
    V3::new(x / l, y / l, z / l)
}

fn true_light() -> Vec<Sg<f32>> {
    vec![
        Sg::new(unit(0.3, 0.2, 0.93), 8.0, V3::new(1.5, 1.3, 1.1)),
        Sg::new(unit(-0.6, 0.5, 0.4), 15.0, V3::new(0.6, 0.7, 0.9)),
        Sg::new(unit(0.0, -0.7, 0.7), 4.0, V3::new(0.3, 0.3, 0.3)),
        Sg::new(unit(0.2, -0.3, -0.9), 3.0, V3::new(0.4, 0.35, 0.3)),
    ]
}

/// Fibonacci points on a sphere of radius 0.5, each seen from a direction up to ~50° off its normal, shaded with
/// the per-lobe visibility of the method (zero below the horizon) estimated with many cone samples.
fn pixels(n: usize) -> Vec<SurfacePixel> {
    let light = true_light();
    let mut geometry = Vec::with_capacity(n);
    for i in 0..n {
        let y = 1.0 - 2.0 * (i as f32 + 0.5) / n as f32;
        let r = (1.0 - y * y).sqrt();
        let a = i as f32 * 2.399_963;
        let normal = V3::new(r * a.cos(), y, r * a.sin());
        let tangent = unit(-normal.z, 0.0, normal.x + 1e-3);
        let tilt = 0.85 * ((i * 7 % 13) as f32 / 12.0);
        geometry.push((normal, normal * tilt.cos() + tangent * tilt.sin()));
    }
    let cones = ConeSamples::draw(&light, 512, &mut rand_pcg::Pcg64::seed_from_u64(1));
    let points: Vec<[f32; 3]> = geometry
        .iter()
        .map(|(n, _)| (*n * 0.5).to_array())
        .collect();
    let normals: Vec<[f32; 3]> = geometry.iter().map(|(n, _)| n.to_array()).collect();
    let mut visibility = vec![0.0; n * light.len()];
    cones.visibility(
        &Unoccluded,
        &points,
        &normals,
        &mut visibility,
        &mut ConeScratch::default(),
    );
    geometry
        .iter()
        .enumerate()
        .map(|(i, &(normal, view))| {
            let p = SurfacePoint {
                normal,
                view,
                albedo: V3::from_array(ALBEDO),
                roughness: ROUGHNESS,
                specular_albedo: V3::splat(SPECULAR_ALBEDO),
            };
            let vis = &visibility[i * light.len()..(i + 1) * light.len()];
            let out = render_point(&p, &light, vis, &[], &[], ShadingModel::default());
            SurfacePixel {
                point: points[i],
                normal: normals[i],
                view_dir: view.to_array(),
                target_rgb: output_colour(SurfaceCurve::Linear, out.linear).0,
                weight: 1.0,
            }
        })
        .collect()
}

/// Trains `config` on the sphere and returns the first step's L1, the mean L1 of the last 20 steps and the
/// per-channel albedo RMSE after the least-squares scale alignment.
fn train(config: &Stage3Config) -> (f64, f64, [f64; 3]) {
    let data = pixels(600);
    let options = TrainOptions {
        seed: 3,
        colour_space: ColourSpace::Linear,
    };
    let mut trainer = Trainer::new(config, data.clone(), options).unwrap();
    let first = trainer.step(&Unoccluded).unwrap().loss_rgb;
    let mut tail = Vec::new();
    for i in 1..config.iterations {
        let r = trainer.step(&Unoccluded).unwrap();
        if i + 20 >= config.iterations {
            tail.push(r.loss_rgb);
        }
    }
    let last = tail.iter().sum::<f64>() / tail.len() as f64;
    eprintln!("stage-3 sphere: L1 {first:.4} → {last:.4}");
    // Light and albedo are only defined up to a per-channel scale (μ·a is what the diffuse term sees), so the
    // albedo is compared after the least-squares scale s_c = Σ gt·pred / Σ pred² (METHOD.md §4.1).
    let materials = trainer.model.materials(&data);
    let rmse = [0, 1, 2].map(|c| {
        let pred: Vec<f64> = materials.albedo.iter().map(|a| f64::from(a[c])).collect();
        let gt = f64::from(ALBEDO[c]);
        let scale =
            pred.iter().map(|p| p * gt).sum::<f64>() / pred.iter().map(|p| p * p).sum::<f64>();
        let rmse =
            (pred.iter().map(|p| (scale * p - gt).powi(2)).sum::<f64>() / pred.len() as f64).sqrt();
        eprintln!("channel {c}: scale {scale:.3}, aligned RMSE {rmse:.4}");
        rmse
    });
    (first, last, rmse)
}

#[test]
fn training_from_the_default_init_recovers_the_albedo_up_to_scale() {
    let mut config = Config::preset("fast").unwrap().stage3;
    // 32 lobes from the default initialisation keep the test at a few seconds; 128 lobes behave the same
    // (aligned RMSE 0.050 / 0.033 / 0.017 after 300 steps).
    config.iterations = 300;
    config.light_lobes = 32;
    config.batch_pixels = 256;
    let (first, last, rmse) = train(&config);
    assert!(last < 0.05 * first, "loss {first} → {last}");
    for c in 0..3 {
        assert!(
            rmse[c] < 0.12 * f64::from(ALBEDO[c]),
            "channel {c}: aligned albedo RMSE {}",
            rmse[c]
        );
    }
}

#[test]
#[ignore = "the full fast preset (minutes): cargo test -p neus --release --test stage3_sphere -- --ignored --nocapture"]
fn the_full_fast_preset_explains_the_sphere() {
    // Measured (1500 steps, s from 0.25): L1 0.771 → 0.0020 and aligned RMSE 0.083 / 0.048 / 0.028 (11–12 %; the
    // 3000-step preset with s from 0.5 gave 15–18 %): past a few hundred steps the hash-grid albedo keeps absorbing
    // shading the light could explain, so the error grows again.
    let config = Config::preset("fast").unwrap().stage3;
    let (first, last, rmse) = train(&config);
    assert!(last < 0.01 * first, "loss {first} → {last}");
    for c in 0..3 {
        assert!(
            rmse[c] < 0.25 * f64::from(ALBEDO[c]),
            "channel {c}: {}",
            rmse[c]
        );
    }
}
