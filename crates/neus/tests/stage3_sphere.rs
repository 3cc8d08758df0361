//! Stage 3 end to end on a synthetic problem: pixels on a sphere rendered with a known material under a known SG
//! light by the closed-form renderer itself; training from the default initialisation must explain them, and
//! with the light known the metallic–roughness materials must recover a gold-like metal's coloured F₀.

use neus::config::{Config, MaterialParameterisation, Stage3Config};
use neus::render::srgb::SurfaceCurve;
use neus::sg::shade::SurfacePoint;
use neus::sg::{Sg, V3};
use neus::stage3::cone::{ConeSamples, ConeScratch};
use neus::stage3::model::LIGHT_PARAM;
use neus::stage3::shading::{ShadingModel, output_colour, render_point};
use neus::stage3::{Stage3Model, SurfacePixel, TrainOptions, Trainer, Unoccluded};
use neus::trainer::Optimised;
use rand::SeedableRng;
use scene::image::ColourSpace;

const ALBEDO: [f32; 3] = [0.7, 0.45, 0.25];
const ROUGHNESS: f32 = 0.35;
const SPECULAR_ALBEDO: f32 = 0.6;
/// A gold-like metal: its reflectance at normal incidence, no diffuse albedo (METHOD.md §3.3).
const GOLD_F0: [f32; 3] = [1.0, 0.77, 0.34];
const GOLD_ROUGHNESS: f32 = 0.3;
const LIGHT_SCALE: f32 = 0.35;

/// The true material of the sphere and the lobe it is rendered with.
#[derive(Clone, Copy)]
struct Truth {
    albedo: [f32; 3],
    roughness: f32,
    specular_albedo: [f32; 3],
    shading: ShadingModel,
}

/// The grey material of the paper's lobe.
const GREY: Truth = Truth {
    albedo: ALBEDO,
    roughness: ROUGHNESS,
    specular_albedo: [SPECULAR_ALBEDO; 3],
    shading: ShadingModel {
        specular_albedo: true,
        sai_on_direct: true,
        lobe: neus::sg::ggx::LobeModel {
            ndf: neus::sg::ggx::NdfAmplitude::Code,
            fresnel_f0: neus::sg::ggx::FRESNEL_F0,
            specular_albedo_sets_f0: false,
        },
    },
};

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

/// Fibonacci points on a sphere of radius 0.5, each seen from a direction up to ~50° off its normal, shaded as
/// `truth` under `light` with the per-lobe visibility of the method (zero below the horizon) estimated with many
/// cone samples.
fn pixels(n: usize, truth: Truth, light: &[Sg<f32>]) -> Vec<SurfacePixel> {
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
    let cones = ConeSamples::draw(light, 512, &mut rand_pcg::Pcg64::seed_from_u64(1));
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
                albedo: V3::from_array(truth.albedo),
                roughness: truth.roughness,
                specular_albedo: V3::from_array(truth.specular_albedo),
            };
            let vis = &visibility[i * light.len()..(i + 1) * light.len()];
            let out = render_point(&p, light, vis, &[], &[], truth.shading);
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
    assert_eq!(GREY.shading, ShadingModel::default());
    let data = pixels(600, GREY, &true_light());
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

#[test]
fn metallic_roughness_recovers_a_gold_like_f0_under_a_known_light() {
    let mut config = Config::preset("fast").unwrap().stage3;
    assert_eq!(
        config.material.parameterisation,
        MaterialParameterisation::MetallicRoughness
    );
    // The grey test's light dimmed: a metal reflects most of it, and clipped targets would hide its colour.
    let light: Vec<Sg<f32>> = true_light()
        .into_iter()
        .map(|l| Sg::new(l.axis, l.sharpness, l.amplitude * LIGHT_SCALE))
        .collect();
    config.light_lobes = light.len();
    config.batch_pixels = 256;
    config.iterations = 800;
    let options = TrainOptions {
        seed: 3,
        colour_space: ColourSpace::Linear,
    };
    let shading = Stage3Model::new(&config, 0).unwrap().shading_model();
    let gold = Truth {
        albedo: [0.0; 3],
        roughness: GOLD_ROUGHNESS,
        specular_albedo: GOLD_F0,
        shading,
    };
    let data = pixels(400, gold, &light);
    let brightest = data
        .iter()
        .flat_map(|p| p.target_rgb)
        .fold(0.0f32, f32::max);
    eprintln!("gold: brightest target {brightest:.3}");
    assert!(brightest < 0.95, "targets clip at {brightest}");
    let mut trainer = Trainer::new(&config, data.clone(), options).unwrap();
    // The light is known and held fixed (raw lobes: axis, sharpness, amplitude; METHOD.md §3.2), so only the
    // materials are fitted and the problem is well posed.
    let raw = &mut trainer.model.params[LIGHT_PARAM];
    raw.data = neus::sg::light::encode_lobes(&light, config.light_encoding);
    raw.lr = 0.0;
    let first = trainer.step(&Unoccluded).unwrap().loss_rgb;
    let mut last = first;
    while trainer.step_count() < config.iterations {
        last = trainer.step(&Unoccluded).unwrap().loss_rgb;
    }
    let m = trainer.model.materials(&data);
    let mean = |v: &mut dyn Iterator<Item = f32>| v.map(f64::from).sum::<f64>() / data.len() as f64;
    let f0 = [0, 1, 2].map(|c| mean(&mut m.specular_albedo.iter().map(|s| s[c])));
    let albedo = [0, 1, 2].map(|c| mean(&mut m.albedo.iter().map(|a| a[c])));
    let (metallic, roughness) = (
        mean(&mut m.metallic.iter().copied()),
        mean(&mut m.roughness.iter().copied()),
    );
    eprintln!(
        "gold: L1 {first:.4} → {last:.4}; F0 {f0:.3?} (truth {GOLD_F0:?}), albedo {albedo:.3?}, metallic \
         {metallic:.3}, roughness {roughness:.3} (truth {GOLD_ROUGHNESS})"
    );
    for c in 0..3 {
        assert!(
            (f0[c] - f64::from(GOLD_F0[c])).abs() < 0.05,
            "channel {c}: F0 {} against {}",
            f0[c],
            GOLD_F0[c]
        );
        assert!(
            albedo[c] < 0.05,
            "channel {c}: diffuse albedo {}",
            albedo[c]
        );
    }
}
