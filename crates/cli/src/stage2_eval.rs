//! Visibility against exact ground truth: for 10⁵ (surface point, direction) pairs from the test views, V_gt is a
//! ray cast against the ground-truth mesh (mapped into normalised space) with the BVH of the `synth` crate, and the
//! learned V and the marched stage-2 targets are compared with it.
//!
//! Points are the learned surface's (the first crossing of test-view camera rays) with the sampler's directions;
//! the ground-truth ray starts where the march starts (the stage-2 offset along the normal) and is `length` long.
//! Where the learned surface lies off the true one the pair measures that error too. The indirect SGs have no exact
//! reference here; they are compared with the marched targets, beside the targets' mean (the error of predicting 0).

use anyhow::{Result, bail};
use glam::{DVec2, Vec3};
use neus::config::Config;
use neus::sg::Sg;
use neus::sg::V3;
use neus::stage2::sampler::DIRECTIONS_PER_POINT;
use neus::stage2::targets::start_offset;
use neus::stage2::{Stage2Transport, TargetPool};
use neus::stage3::LightTransport;
use neus::surface::{ModelProbe, SurfaceHit, surface_points};
use pipeline::Trained;
use rand::{RngExt, SeedableRng};
use rayon::prelude::*;
use scene::dataset::Split;
use scene::mesh::TriMesh;
use serde_json::json;
use synth::bvh::{Bvh, Ray};

/// (point, direction) pairs evaluated.
const PAIRS: usize = 100_000;
/// Camera rays drawn per round while collecting surface points.
const ROUND_RAYS: usize = 16_384;
/// Rounds before giving up on a run whose surface the test views rarely see.
const MAX_ROUNDS: usize = 64;
/// Seed of the pixel and direction draws.
const EVAL_SEED: u64 = 0xE7A1_0002;

/// MAE of the learned V and of the marched targets against V_gt, as a `metrics.json` entry.
pub fn visibility_metrics(
    trained: &Trained,
    config: &Config,
    transport: &Stage2Transport,
    gt_mesh: &TriMesh,
) -> Result<serde_json::Value> {
    let dataset = &trained.dataset;
    let views = dataset.indices(Split::Test);
    if views.is_empty() {
        bail!("{} has no test views", dataset.root.display());
    }
    let stage = &config.stage2;
    let inv_s = trained.model.inv_s().value;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(EVAL_SEED);
    let mut probe = ModelProbe::new(&trained.model);
    let mut pool = TargetPool::default();
    let wanted = PAIRS / DIRECTIONS_PER_POINT;
    for _ in 0..MAX_ROUNDS {
        if pool.len() >= wanted {
            break;
        }
        let (mut origins, mut dirs) = (Vec::new(), Vec::new());
        for _ in 0..ROUND_RAYS {
            let camera = dataset.normalized_camera(views[rng.random_range(0..views.len())]);
            let (w, h) = (camera.intrinsics.width, camera.intrinsics.height);
            let pixel = DVec2::new(rng.random_range(0..w) as f64, rng.random_range(0..h) as f64);
            let ray = camera.ray(pixel);
            origins.push(ray.origin.as_vec3().to_array());
            dirs.push(ray.direction.as_vec3().to_array());
        }
        let hits: Vec<SurfaceHit> =
            surface_points(&trained.model, trained.grid.as_ref(), &origins, &dirs)
                .into_iter()
                .flatten()
                .take(wanted - pool.len())
                .collect();
        pool.extend(
            &mut probe,
            trained.grid.as_ref(),
            stage,
            inv_s,
            trained.volume_space(),
            &hits,
            &mut rng,
        );
    }
    if pool.is_empty() {
        bail!("no test-view camera ray reaches the learned surface");
    }
    let norm = &dataset.normalization;
    let corners: Vec<[Vec3; 3]> = gt_mesh
        .triangles
        .iter()
        .map(|t| t.map(|i| ((gt_mesh.positions[i as usize] - norm.center) / norm.scale).as_vec3()))
        .collect();
    let bvh = Bvh::build(&corners);
    let offset = start_offset(stage, inv_s);
    let truth: Vec<f32> = (0..pool.dirs.len())
        .into_par_iter()
        .map(|k| {
            let (p, n) = (
                pool.points[k / DIRECTIONS_PER_POINT],
                pool.normals[k / DIRECTIONS_PER_POINT],
            );
            let start = Vec3::from(p) + offset * Vec3::from(n);
            let ray = Ray::new(start, Vec3::from(pool.dirs[k]));
            if bvh.occluded(&ray, 0.0, stage.march.length) {
                0.0
            } else {
                1.0
            }
        })
        .collect();
    let repeated: Vec<[f32; 3]> = pool
        .points
        .iter()
        .flat_map(|&p| std::iter::repeat_n(p, DIRECTIONS_PER_POINT))
        .collect();
    let mut learned = vec![0.0; pool.dirs.len()];
    transport.visibility(&repeated, &pool.dirs, &mut learned);
    let per_point = transport.indirect_lobes_per_point();
    let mut lobes = vec![Sg::ZERO; pool.len() * per_point];
    transport.indirect_lobes(&pool.points, &mut lobes);
    let (mut indirect_error, mut indirect_magnitude) = (0.0f64, 0.0f64);
    for (k, (omega, target)) in pool.dirs.iter().zip(&pool.indirect).enumerate() {
        let p = k / DIRECTIONS_PER_POINT;
        let omega = V3::from_array(*omega);
        let pred = lobes[p * per_point..(p + 1) * per_point]
            .iter()
            .fold(V3::ZERO, |acc, lobe| acc + lobe.eval(omega));
        for (c, t) in pred.to_array().iter().zip(target) {
            indirect_error += (c - t).abs() as f64;
            indirect_magnitude += t.abs() as f64;
        }
    }
    let channels = (3 * pool.dirs.len()) as f64;
    let mae = |a: &[f32]| {
        a.iter()
            .zip(&truth)
            .map(|(x, y)| (x - y).abs() as f64)
            .sum::<f64>()
            / truth.len() as f64
    };
    Ok(json!({
        "pairs": truth.len(),
        "occluded_fraction_gt": truth.iter().filter(|&&v| v < 0.5).count() as f64 / truth.len() as f64,
        "mae_learned": mae(&learned),
        "mae_marched_targets": mae(&pool.visibility),
        "march": format!("{:?}", stage.march.kind).to_lowercase(),
        "indirect_mae_learned_vs_marched": indirect_error / channels,
        "indirect_mean_marched": indirect_magnitude / channels,
    }))
}
