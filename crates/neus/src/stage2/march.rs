//! Secondary rays through the frozen stage-1 SDF: visibility 1 − Σ w (NeuS weights, inside-sphere only) and the
//! first hit, where the stage-1 radiance is read (METHOD.md §2.2). Rays start at `starts` (the caller offsets them
//! off the surface, see `stage2::targets`) and run over t ∈ [0, length].
//!
//! * `paper`, exactly as written: `coarse_samples` uniform t over [0, length] (f without gradient), a single NeuS
//!   up-sampling step with the learned inv_s returning `importance_samples` samples (the coarse ones are not kept),
//!   NeuS alphas on their section midpoints with cos_anneal_ratio 0, the last section `last_section` long, alphas
//!   zeroed outside the unit sphere; the hit is the first + → − sign change among those samples, linearly
//!   interpolated.
//! * `fast`: the occupancy grid and sphere tracing find the first crossing t_c (crate::surface). The NeuS weights
//!   are evaluated only in the window [t_c − W, t_c + W] ∩ [0, length], W = `window_widths`/inv_s, on
//!   `window_samples` section midpoints of equal length; the hit is t_c itself. A ray without a crossing that comes
//!   within W/2 of the surface (a grazing near-miss, which the paper's weights see as partial occlusion) gets the
//!   same window about its closest approach; any other ray has V = 1 and no hit. The rule drops the weight of
//!   surfaces approached before the crossing and of everything beyond the window: with W = 8 NeuS widths the
//!   logistic density outside the window is below e⁻⁸ of its peak. The default start offset (8 widths) exceeds
//!   W/2, so a ray's own start point never counts as a near-miss.

use crate::config::{MarchKind, Stage2MarchConfig};
use crate::occupancy::OccupancyGrid;
use crate::render::alpha::neus_alpha_forward;
use crate::render::composite::weights_forward;
use crate::render::sphere::{ROI_RADIUS, sample_points, sections};
use crate::render::surface::{interpolated_crossing, surface_brackets};
use crate::render::upsample::upsample_step;
use crate::stencil::{stencil_forward, stencil_points};
use crate::surface::{RadianceProbe, SdfProbe, TraceSettings, at, trace_first_crossings};

/// Secondary rays marched together by the paper march (bounds the coarse buffers to a few MB).
const PAPER_CHUNK_RAYS: usize = 512;
/// cos_anneal_ratio of the secondary-ray alphas (METHOD.md §2.2).
const SECONDARY_ANNEAL: f32 = 0.0;
/// A near-miss counts when the closest approach is within this fraction of the window half-width.
const NEAR_MISS_FRACTION: f32 = 0.5;

/// What the march measured per secondary ray.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MarchOutputs {
    /// 1 − Σ_k w_k^inside.
    pub visibility: Vec<f32>,
    /// The first hit's point, if any.
    pub hit: Vec<Option<[f32; 3]>>,
    /// Stage-1 radiance at the hit seen along the ray, clipped to [0, 1]; 0 without a hit.
    pub radiance: Vec<[f32; 3]>,
}

/// Marches every secondary ray `starts[i] + t·dirs[i]` with the rule `config.kind` selects (module docs).
pub fn march_secondary<P: RadianceProbe + ?Sized>(
    probe: &mut P,
    grid: Option<&OccupancyGrid>,
    config: &Stage2MarchConfig,
    inv_s: f32,
    starts: &[[f32; 3]],
    dirs: &[[f32; 3]],
) -> MarchOutputs {
    let mut out = MarchOutputs::default();
    match config.kind {
        MarchKind::Paper => {
            for (s, d) in starts
                .chunks(PAPER_CHUNK_RAYS)
                .zip(dirs.chunks(PAPER_CHUNK_RAYS))
            {
                paper_march(probe, config, inv_s, s, d, &mut out);
            }
        }
        MarchKind::Fast => fast_march(probe, grid, config, inv_s, starts, dirs, &mut out),
    }
    let hits: Vec<usize> = (0..starts.len())
        .filter(|&i| out.hit[i].is_some())
        .collect();
    let points: Vec<[f32; 3]> = hits.iter().filter_map(|&i| out.hit[i]).collect();
    let hit_dirs: Vec<[f32; 3]> = hits.iter().map(|&i| dirs[i]).collect();
    let mut colour = vec![[0.0; 3]; points.len()];
    probe.radiance(&points, &hit_dirs, &mut colour);
    out.radiance = vec![[0.0; 3]; starts.len()];
    for (&i, c) in hits.iter().zip(colour) {
        out.radiance[i] = c.map(|v| v.clamp(0.0, 1.0));
    }
    out
}

fn paper_march<P: SdfProbe + ?Sized>(
    probe: &mut P,
    config: &Stage2MarchConfig,
    inv_s: f32,
    starts: &[[f32; 3]],
    dirs: &[[f32; 3]],
    out: &mut MarchOutputs,
) {
    let (rays, n, m) = (
        starts.len(),
        config.coarse_samples,
        config.importance_samples,
    );
    let step = config.length / (n - 1) as f32;
    let t: Vec<f32> = (0..rays * n).map(|i| (i % n) as f32 * step).collect();
    let mut points = vec![[0.0; 3]; rays * n];
    sample_points(n, starts, dirs, &t, &mut points);
    let mut f = vec![0.0; rays * n];
    probe.sdf(&points, &mut f);
    let mut t_new = vec![0.0; rays * m];
    upsample_step(n, m, starts, dirs, &t, &f, inv_s, &mut t_new);
    let (mut delta, mut mid) = (vec![0.0; rays * m], vec![0.0; rays * m]);
    sections(m, &t_new, config.last_section, &mut delta, &mut mid);
    let samples = evaluate_samples(probe, starts, dirs, m, &mid, &delta, inv_s);
    let mut brackets = vec![None; rays];
    surface_brackets(m, &samples.sdf, &samples.inside, &mut brackets);
    let mut t_star = vec![None; rays];
    interpolated_crossing(m, &brackets, &mid, &samples.sdf, &mut t_star);
    out.visibility.extend_from_slice(&samples.visibility);
    out.hit.extend(
        t_star
            .iter()
            .enumerate()
            .map(|(i, t)| t.map(|t| at(starts[i], dirs[i], t))),
    );
}

fn fast_march<P: SdfProbe + ?Sized>(
    probe: &mut P,
    grid: Option<&OccupancyGrid>,
    config: &Stage2MarchConfig,
    inv_s: f32,
    starts: &[[f32; 3]],
    dirs: &[[f32; 3]],
    out: &mut MarchOutputs,
) {
    let rays = starts.len();
    let near = vec![0.0; rays];
    let far = vec![config.length; rays];
    let crossings = trace_first_crossings(
        probe,
        grid,
        starts,
        dirs,
        &near,
        &far,
        &TraceSettings::default(),
    );
    let half = config.window_widths / inv_s;
    let k = config.window_samples;
    let mut windowed = Vec::new();
    let (mut w_starts, mut w_dirs, mut mid, mut delta) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (i, c) in crossings.iter().enumerate() {
        let centre = match c.t {
            Some(t) => t,
            None if c.closest_sdf < NEAR_MISS_FRACTION * half => c.closest_t,
            None => continue,
        };
        let (a, b) = ((centre - half).max(0.0), (centre + half).min(config.length));
        let d = (b - a) / k as f32;
        windowed.push(i);
        w_starts.push(starts[i]);
        w_dirs.push(dirs[i]);
        for j in 0..k {
            mid.push(a + (j as f32 + 0.5) * d);
            delta.push(d);
        }
    }
    let samples = evaluate_samples(probe, &w_starts, &w_dirs, k, &mid, &delta, inv_s);
    let first = out.visibility.len();
    out.visibility.resize(first + rays, 1.0);
    for (&i, &v) in windowed.iter().zip(&samples.visibility) {
        out.visibility[first + i] = v;
    }
    out.hit.extend(
        crossings
            .iter()
            .enumerate()
            .map(|(i, c)| c.t.map(|t| at(starts[i], dirs[i], t))),
    );
}

/// The SDF, inside-sphere mask and resulting visibility of `n` samples per ray.
struct Samples {
    sdf: Vec<f32>,
    inside: Vec<f32>,
    visibility: Vec<f32>,
}

/// Evaluates f and ∇f (tetrahedral stencil, one batched call) at the sample midpoints `mid` (`n` per ray), the
/// NeuS alphas (cos_anneal 0) with section lengths `delta`, zeroed outside the unit sphere, and 1 − Σ w per ray.
fn evaluate_samples<P: SdfProbe + ?Sized>(
    probe: &mut P,
    starts: &[[f32; 3]],
    dirs: &[[f32; 3]],
    n: usize,
    mid: &[f32],
    delta: &[f32],
    inv_s: f32,
) -> Samples {
    let total = mid.len();
    let mut points = vec![[0.0; 3]; total];
    sample_points(n, starts, dirs, mid, &mut points);
    let eps = probe.normal_step();
    let stencil: Vec<[f32; 3]> = points
        .iter()
        .flat_map(|p| stencil_points(*p, eps))
        .collect();
    let mut values = vec![0.0; stencil.len()];
    probe.sdf(&stencil, &mut values);
    let (mut sdf, mut true_cos) = (vec![0.0; total], vec![0.0; total]);
    for (i, v) in values.chunks_exact(4).enumerate() {
        let (f, g) = stencil_forward([v[0], v[1], v[2], v[3]], eps);
        let d = dirs[i / n];
        sdf[i] = f;
        true_cos[i] = d[0] * g[0] + d[1] * g[1] + d[2] * g[2];
    }
    let mut alpha = vec![0.0; total];
    neus_alpha_forward(&sdf, &true_cos, delta, inv_s, SECONDARY_ANNEAL, &mut alpha);
    let inside: Vec<f32> = points
        .iter()
        .map(|p| f32::from(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] < ROI_RADIUS * ROI_RADIUS))
        .collect();
    for (a, m) in alpha.iter_mut().zip(&inside) {
        *a *= m;
    }
    let (mut trans, mut weights) = (vec![0.0; total], vec![0.0; total]);
    weights_forward(n, &alpha, &mut trans, &mut weights);
    let visibility = weights
        .chunks_exact(n)
        .map(|w| (1.0 - w.iter().sum::<f32>()).clamp(0.0, 1.0))
        .collect();
    Samples {
        sdf,
        inside,
        visibility,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::stage2::sampler::sample_directions;
    use crate::surface::testing::{PLANE_COLOUR, SPHERE_COLOUR, SphereOnPlane};
    use rand::SeedableRng;

    /// inv_s of the analytic scene: a well-trained stage 1 reaches a few hundred to a few thousand.
    const INV_S: f32 = 800.0;

    fn config(kind: MarchKind) -> Stage2MarchConfig {
        let mut c = Config::preset("paper").unwrap().stage2.march;
        c.kind = kind;
        c
    }

    fn grid_of(scene: &SphereOnPlane) -> OccupancyGrid {
        let mut grid = OccupancyGrid::new(48);
        let values: Vec<f32> = grid
            .cell_centres()
            .iter()
            .map(|&c| scene.value(c))
            .collect();
        grid.update_from_sdf(&values, 8.0 / INV_S);
        grid
    }

    /// Secondary rays from plane points around the sphere's foot and from points on the sphere, offset as the
    /// targets module does.
    fn rays(scene: &SphereOnPlane, per_point: usize) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(11);
        let offset = 8.0 / INV_S;
        let (mut starts, mut dirs) = (Vec::new(), Vec::new());
        let mut points: Vec<([f32; 3], [f32; 3])> = Vec::new();
        for k in 0..12 {
            let a = k as f32 * 0.52;
            let r = 0.08 + 0.05 * k as f32;
            points.push(([r * a.cos(), r * a.sin(), 0.0], [0.0, 0.0, 1.0]));
            let (s, c) = ((0.4 + 0.2 * k as f32).sin(), (0.4 + 0.2 * k as f32).cos());
            let n = [
                s * a.cos(),
                s * a.sin(),
                -c.abs() * if k % 2 == 0 { 1.0 } else { -1.0 },
            ];
            let p = [
                scene.radius * n[0],
                scene.radius * n[1],
                scene.centre_z + scene.radius * n[2],
            ];
            if p[2] > 0.02 {
                points.push((p, n));
            }
        }
        for (p, n) in points {
            let first = dirs.len();
            sample_directions(n, per_point, &mut rng, &mut dirs);
            for _ in first..dirs.len() {
                starts.push([0, 1, 2].map(|a| p[a] + offset * n[a]));
            }
        }
        (starts, dirs)
    }

    #[test]
    fn paper_and_fast_marches_give_the_same_targets() {
        let mut scene = SphereOnPlane::resting(0.3);
        let grid = grid_of(&scene);
        let (starts, dirs) = rays(&scene, 24);
        let paper = march_secondary(
            &mut scene,
            None,
            &config(MarchKind::Paper),
            INV_S,
            &starts,
            &dirs,
        );
        let fast = march_secondary(
            &mut scene,
            Some(&grid),
            &config(MarchKind::Fast),
            INV_S,
            &starts,
            &dirs,
        );
        let n = starts.len() as f32;
        let vis_mae = paper
            .visibility
            .iter()
            .zip(&fast.visibility)
            .map(|(a, b)| (a - b).abs())
            .sum::<f32>()
            / n;
        let ind_mae = paper
            .radiance
            .iter()
            .zip(&fast.radiance)
            .map(|(a, b)| (0..3).map(|c| (a[c] - b[c]).abs()).sum::<f32>() / 3.0)
            .sum::<f32>()
            / n;
        let occluded = paper.visibility.iter().filter(|&&v| v < 0.5).count();
        assert!(
            occluded > starts.len() / 10,
            "the scene must occlude: {occluded} of {}",
            starts.len()
        );
        assert!(vis_mae < 0.02, "visibility MAE {vis_mae}");
        assert!(ind_mae < 0.02, "indirect MAE {ind_mae}");
        // Occluded rays see the stage-1 colour of what they hit; unoccluded ones see nothing. (The paper march
        // can miss the sign change of an occluded ray when all 32 samples land past the surface.)
        for (v, c) in fast.visibility.iter().zip(&fast.radiance) {
            if *v > 0.99 {
                assert_eq!(*c, [0.0; 3]);
            } else if *v < 0.01 {
                assert!(*c == SPHERE_COLOUR || *c == PLANE_COLOUR, "{c:?}");
            }
        }
    }

    /// The fraction of the sampler's directions (sin φ uniform on [0, 0.95), θ uniform) about +z that point into
    /// the cone of half-angle β about the unit direction c: (1/0.95)∫ Δθ(u)/π du over u = sin φ, where Δθ is the
    /// half-range of azimuths inside the cone at polar angle φ (spherical law of cosines); midpoint rule.
    fn blocked_fraction(c: [f64; 3], beta: f64) -> f64 {
        let cos_c = c[2];
        let sin_c = (1.0 - cos_c * cos_c).sqrt();
        let steps = 20_000;
        let mut sum = 0.0;
        for i in 0..steps {
            let u = 0.95 * (i as f64 + 0.5) / steps as f64;
            let (sin_p, cos_p) = (u, (1.0 - u * u).sqrt());
            let x = (beta.cos() - cos_p * cos_c) / (sin_p * sin_c);
            sum += if x <= -1.0 {
                1.0
            } else if x >= 1.0 {
                0.0
            } else {
                x.acos() / std::f64::consts::PI
            };
        }
        sum / steps as f64
    }

    #[test]
    fn a_plane_point_beside_the_sphere_is_occluded_by_the_closed_form_fraction() {
        let mut scene = SphereOnPlane::resting(0.3);
        let grid = grid_of(&scene);
        let offset = 8.0 / INV_S;
        let mut rng = rand_pcg::Pcg64::seed_from_u64(3);
        for rho in [0.15f32, 0.3, 0.5] {
            let p = [rho, 0.0, 0.0];
            let mut dirs = Vec::new();
            sample_directions([0.0, 0.0, 1.0], 4096, &mut rng, &mut dirs);
            let starts = vec![[p[0], p[1], offset]; dirs.len()];
            // The exact cone seen from the march's start.
            let to_centre = [-rho as f64, 0.0, (scene.centre_z - offset) as f64];
            let dist = to_centre.iter().map(|c| c * c).sum::<f64>().sqrt();
            let c = to_centre.map(|v| v / dist);
            let expected = blocked_fraction(c, (scene.radius as f64 / dist).asin());
            for (kind, g) in [(MarchKind::Paper, None), (MarchKind::Fast, Some(&grid))] {
                let out = march_secondary(&mut scene, g, &config(kind), INV_S, &starts, &dirs);
                let blocked =
                    1.0 - out.visibility.iter().map(|&v| v as f64).sum::<f64>() / dirs.len() as f64;
                // Monte Carlo with 4096 directions: σ ≤ 0.008. The paper march over-occludes: where a ray misses
                // the sphere its 32 samples spread over the whole ray (sections ≈ 1/32 long), and with
                // cos_anneal 0 a grazing section's f_next = f − δ/4, so rays passing within ≈ 0.008 of the rim count
                // as blocked.
                let (tolerance, wrong_limit) = match kind {
                    MarchKind::Paper => (0.06, 0.07),
                    MarchKind::Fast => (0.025, 0.03),
                };
                assert!(
                    (blocked - expected).abs() < tolerance,
                    "{kind:?} at ρ = {rho}: marched {blocked}, closed form {expected}"
                );
                // Ray by ray against the exact ray–sphere test (soft only within a few NeuS widths of the rim).
                let wrong = dirs
                    .iter()
                    .zip(&out.visibility)
                    .filter(|(d, v)| {
                        let cos: f64 = (0..3).map(|a| d[a] as f64 * c[a]).sum();
                        let exact_blocked =
                            cos > (1.0 - (scene.radius as f64 / dist).powi(2)).sqrt();
                        (**v < 0.5) != exact_blocked
                    })
                    .count();
                let wrong_fraction = wrong as f64 / dirs.len() as f64;
                assert!(
                    wrong_fraction < wrong_limit,
                    "{kind:?} at ρ = {rho}: {wrong} rays disagree"
                );
            }
        }
    }
}
