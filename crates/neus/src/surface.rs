//! Surface points of rays through a frozen SDF: the first + → − sign change along each ray, refined to the
//! zero crossing, with finite-difference unit normals. Stage 2, stage 3, `render` and texture baking share it.
//!
//! Search (batched: every iteration evaluates the current point of all unfinished rays in one SDF call):
//! * the occupancy grid, when given, limits the search to the ray's occupied intervals ([`OccupancyGrid::march`]);
//!   by the grid's rule the surface cannot cross an empty cell;
//! * inside an interval the ray advances by sphere tracing, step = clamp(|f|·[`STEP_SAFETY`], min_step, max_step):
//!   a learned SDF is only roughly a distance, so the step is shortened and capped, and the minimum step keeps
//!   grazing rays moving. The last point of every interval is evaluated before jumping to the next one;
//! * the first sample with f < 0 after a sample with f ≥ 0 brackets the crossing (a ray that starts inside first
//!   walks out; the stage-1 rule "first + → − sign change");
//! * the bracket is refined by [`TraceSettings::refine_steps`] batched steps alternating the secant point and the
//!   midpoint (the secant converges fast on a smooth SDF, the midpoint guarantees the bracket shrinks), and the
//!   crossing is the secant point of the final bracket.
//!
//! Rays that reach their far end, or run out of iterations, have no hit.

use crate::field::{HeadOutputs, HeadWorkspace, SdfWorkspace};
use crate::occupancy::OccupancyGrid;
use crate::render::sphere::near_far_unit_sphere;
use crate::stage1::Stage1Model;
use crate::stencil::{stencil_forward, stencil_points};

/// Sphere-tracing steps are this fraction of |f| (a learned SDF may over-estimate the distance).
pub const STEP_SAFETY: f32 = 0.9;
/// Points per SDF call of a [`ModelProbe`] (bounds the workspace).
const PROBE_BATCH: usize = 1 << 16;
/// Floor of a gradient norm before normalising it into a normal.
const MIN_GRADIENT_NORM: f32 = 1e-12;

/// Something whose SDF can be evaluated at a batch of points: the stage-1 model, or an analytic stand-in in tests.
pub trait SdfProbe {
    /// f at every point (`out` has one entry per point).
    fn sdf(&mut self, points: &[[f32; 3]], out: &mut [f32]);
    /// Step of the finite-difference normals.
    fn normal_step(&self) -> f32;
}

/// An [`SdfProbe`] that also has a radiance field: the stage-1 volume colour c_vol (METHOD.md §1.3).
pub trait RadianceProbe: SdfProbe {
    /// c_vol at `points` seen along the ray directions `dirs` (the stage-1 output space, not clipped).
    fn radiance(&mut self, points: &[[f32; 3]], dirs: &[[f32; 3]], out: &mut [[f32; 3]]);
}

/// A frozen stage-1 model as a probe, with its evaluation buffers.
pub struct ModelProbe<'a> {
    model: &'a Stage1Model,
    sdf_ws: SdfWorkspace,
    rows: Vec<f32>,
    stencil: Vec<f32>,
    x: Vec<f32>,
    d: Vec<f32>,
    g: Vec<f32>,
    z: Vec<f32>,
    heads: HeadOutputs,
    head_ws: HeadWorkspace,
}

impl<'a> ModelProbe<'a> {
    /// Wraps `model` (its progressive levels as they are).
    pub fn new(model: &'a Stage1Model) -> Self {
        Self {
            model,
            sdf_ws: SdfWorkspace::default(),
            rows: Vec::new(),
            stencil: Vec::new(),
            x: Vec::new(),
            d: Vec::new(),
            g: Vec::new(),
            z: Vec::new(),
            heads: HeadOutputs::default(),
            head_ws: HeadWorkspace::default(),
        }
    }

    /// The wrapped model.
    pub fn model(&self) -> &Stage1Model {
        self.model
    }
}

impl SdfProbe for ModelProbe<'_> {
    fn sdf(&mut self, points: &[[f32; 3]], out: &mut [f32]) {
        let width = self.model.sdf.output_dim();
        for (chunk, out) in points.chunks(PROBE_BATCH).zip(out.chunks_mut(PROBE_BATCH)) {
            self.rows.resize(chunk.len() * width, 0.0);
            self.model.sdf.forward(
                &self.model.params,
                chunk.as_flattened(),
                &mut self.rows,
                &mut self.sdf_ws,
            );
            for (o, row) in out.iter_mut().zip(self.rows.chunks_exact(width)) {
                *o = row[0];
            }
        }
    }

    fn normal_step(&self) -> f32 {
        self.model.normal_step()
    }
}

impl ModelProbe<'_> {
    /// Evaluates the colour heads at `points` seen along `dirs` (at most a quarter of [`PROBE_BATCH`], as the
    /// stencil takes four points each) into `self.heads`; with `surface` the diffuse and specular heads too.
    fn heads_at(&mut self, points: &[[f32; 3]], dirs: &[[f32; 3]], surface: bool) {
        let model = self.model;
        let (width, f) = (model.sdf.output_dim(), model.sdf.feature_dim());
        let eps = model.normal_step();
        let n = points.len();
        self.stencil.clear();
        for p in points {
            for q in stencil_points(*p, eps) {
                self.stencil.extend_from_slice(&q);
            }
        }
        self.rows.resize(4 * n * width, 0.0);
        model.sdf.forward(
            &model.params,
            &self.stencil,
            &mut self.rows,
            &mut self.sdf_ws,
        );
        self.g.resize(3 * n, 0.0);
        self.z.resize(f * n, 0.0);
        // The value, gradient and feature vector as the stage-1 tracer forms them (mean of the four rows).
        for i in 0..n {
            let rows = &self.rows[4 * i * width..4 * (i + 1) * width];
            let (_, g) = stencil_forward([0, 1, 2, 3].map(|j| rows[j * width]), eps);
            self.g[3 * i..3 * i + 3].copy_from_slice(&g);
            for c in 0..f {
                self.z[i * f + c] = 0.25 * (0..4).map(|j| rows[j * width + 1 + c]).sum::<f32>();
            }
        }
        self.x.clear();
        self.x.extend_from_slice(points.as_flattened());
        self.d.clear();
        self.d.extend_from_slice(dirs.as_flattened());
        model.heads.forward(
            &model.params,
            &self.x,
            &self.d,
            &self.g,
            &self.z,
            surface,
            &mut self.heads,
            &mut self.head_ws,
        );
    }

    /// The surface branch's diffuse colour c_d (METHOD.md §1.4; linear, view-independent) at `points`, e.g. for
    /// the base colour of a run without stage 3.
    pub fn diffuse_colour(&mut self, points: &[[f32; 3]], out: &mut [[f32; 3]]) {
        // c_d does not see the view; the specular head evaluated beside it needs some direction.
        let dirs = vec![[0.0, 0.0, -1.0]; points.len().min(PROBE_BATCH / 4)];
        for (chunk, out) in points
            .chunks(PROBE_BATCH / 4)
            .zip(out.chunks_mut(PROBE_BATCH / 4))
        {
            self.heads_at(chunk, &dirs[..chunk.len()], true);
            for (o, c) in out.iter_mut().zip(self.heads.diffuse.chunks_exact(3)) {
                *o = [c[0], c[1], c[2]];
            }
        }
    }
}

impl RadianceProbe for ModelProbe<'_> {
    fn radiance(&mut self, points: &[[f32; 3]], dirs: &[[f32; 3]], out: &mut [[f32; 3]]) {
        let quarter = PROBE_BATCH / 4;
        for ((chunk, dir_chunk), out) in points
            .chunks(quarter)
            .zip(dirs.chunks(quarter))
            .zip(out.chunks_mut(quarter))
        {
            self.heads_at(chunk, dir_chunk, false);
            for (o, c) in out.iter_mut().zip(self.heads.volume.chunks_exact(3)) {
                *o = [c[0], c[1], c[2]];
            }
        }
    }
}

/// Limits of the sphere tracer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceSettings {
    /// Smallest step (normalised units).
    pub min_step: f32,
    /// Largest step (normalised units).
    pub max_step: f32,
    /// Iterations before a ray is given up (no hit).
    pub max_iterations: usize,
    /// Bracket refinement steps.
    pub refine_steps: usize,
    /// The finite-difference step of the hit normals as a multiple of the model's own normal step. Above 1 the
    /// normals average the SDF over a wider stencil, which smooths the finest hash levels' noise out of the
    /// shading normals (stage 3's `shading_normal_scale`).
    pub normal_step_scale: f32,
}

impl Default for TraceSettings {
    /// 1/1024 of the unit sphere's diameter as the finest step, 1/40 as the coarsest, 6 refinement steps (the
    /// bracket shrinks at least 8-fold, the secant steps far more on a smooth field).
    fn default() -> Self {
        Self {
            min_step: 2.0 / 1024.0,
            max_step: 0.05,
            max_iterations: 1024,
            refine_steps: 6,
            normal_step_scale: 1.0,
        }
    }
}

/// The result of tracing one ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    /// Ray parameter of the first zero crossing, if any.
    pub t: Option<f32>,
    /// The smallest SDF value met along the ray (over the evaluated samples).
    pub closest_sdf: f32,
    /// Where it was met.
    pub closest_t: f32,
}

/// A ray's surface point in normalised space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceHit {
    /// Ray parameter of the zero crossing.
    pub t: f32,
    /// origin + t·dir.
    pub point: [f32; 3],
    /// Unit outward normal ∇f/|∇f| (finite differences on the tetrahedral stencil).
    pub normal: [f32; 3],
}

/// Per-ray state of the tracer.
#[derive(Clone, Copy)]
struct RayState {
    t: f32,
    interval: usize,
    /// Last sample with f ≥ 0, if any.
    positive: Option<(f32, f32)>,
}

/// Traces every ray `origins[i] + t·dirs[i]` over [t_near[i], t_far[i]] to its first + → − crossing (module docs).
pub fn trace_first_crossings<P: SdfProbe + ?Sized>(
    probe: &mut P,
    grid: Option<&OccupancyGrid>,
    origins: &[[f32; 3]],
    dirs: &[[f32; 3]],
    t_near: &[f32],
    t_far: &[f32],
    settings: &TraceSettings,
) -> Vec<Crossing> {
    let rays = origins.len();
    let mut intervals: Vec<[f32; 2]> = Vec::new();
    let mut first = Vec::with_capacity(rays + 1);
    for i in 0..rays {
        first.push(intervals.len());
        match grid {
            Some(g) => g.march(origins[i], dirs[i], t_near[i], t_far[i], &mut intervals),
            None if t_near[i] < t_far[i] => intervals.push([t_near[i], t_far[i]]),
            None => {}
        }
    }
    first.push(intervals.len());
    let mut out = vec![
        Crossing {
            t: None,
            closest_sdf: f32::INFINITY,
            closest_t: 0.0,
        };
        rays
    ];
    let mut state: Vec<RayState> = (0..rays)
        .map(|i| RayState {
            t: intervals.get(first[i]).map_or(0.0, |iv| iv[0]),
            interval: first[i],
            positive: None,
        })
        .collect();
    let mut active: Vec<usize> = (0..rays).filter(|&i| first[i] < first[i + 1]).collect();
    // Brackets found: (ray, t_a, f_a ≥ 0, t_b, f_b < 0).
    let mut brackets: Vec<(usize, f32, f32, f32, f32)> = Vec::new();
    let (mut points, mut values) = (Vec::new(), Vec::new());
    for _ in 0..settings.max_iterations {
        if active.is_empty() {
            break;
        }
        points.clear();
        points.extend(active.iter().map(|&i| at(origins[i], dirs[i], state[i].t)));
        values.resize(points.len(), 0.0);
        probe.sdf(&points, &mut values);
        let mut keep = 0;
        for k in 0..active.len() {
            let i = active[k];
            let (s, f) = (&mut state[i], values[k]);
            if !f.is_finite() {
                continue;
            }
            if f < out[i].closest_sdf {
                out[i].closest_sdf = f;
                out[i].closest_t = s.t;
            }
            if f < 0.0 {
                if let Some((ta, fa)) = s.positive {
                    brackets.push((i, ta, fa, s.t, f));
                    continue;
                }
            } else {
                s.positive = Some((s.t, f));
            }
            let end = intervals[s.interval][1];
            if s.t >= end {
                s.interval += 1;
                if s.interval >= first[i + 1] {
                    continue;
                }
                s.t = intervals[s.interval][0];
            } else {
                let step = (f.abs() * STEP_SAFETY).clamp(settings.min_step, settings.max_step);
                s.t = (s.t + step).min(end);
            }
            active[keep] = i;
            keep += 1;
        }
        active.truncate(keep);
    }
    refine(probe, origins, dirs, &mut brackets, settings.refine_steps);
    for (i, ta, fa, tb, fb) in brackets {
        out[i].t = Some(secant(ta, fa, tb, fb));
    }
    out
}

/// Shrinks every bracket by `steps` batched evaluations, alternating the secant point and the midpoint.
fn refine<P: SdfProbe + ?Sized>(
    probe: &mut P,
    origins: &[[f32; 3]],
    dirs: &[[f32; 3]],
    brackets: &mut [(usize, f32, f32, f32, f32)],
    steps: usize,
) {
    let mut points = Vec::with_capacity(brackets.len());
    let mut trial = Vec::with_capacity(brackets.len());
    let mut values = vec![0.0; brackets.len()];
    for step in 0..steps {
        points.clear();
        trial.clear();
        for &(i, ta, fa, tb, fb) in brackets.iter() {
            let t = if step % 2 == 0 {
                secant(ta, fa, tb, fb)
            } else {
                0.5 * (ta + tb)
            };
            trial.push(t);
            points.push(at(origins[i], dirs[i], t));
        }
        probe.sdf(&points, &mut values);
        for ((b, &t), &f) in brackets.iter_mut().zip(&trial).zip(&values) {
            if !f.is_finite() {
                continue;
            }
            if f >= 0.0 {
                (b.1, b.2) = (t, f);
            } else {
                (b.3, b.4) = (t, f);
            }
        }
    }
}

/// The zero of the line through (t_a, f_a ≥ 0) and (t_b, f_b < 0).
#[inline]
fn secant(ta: f32, fa: f32, tb: f32, fb: f32) -> f32 {
    let denom = fa - fb;
    if denom > 0.0 {
        ta + (tb - ta) * (fa / denom)
    } else {
        0.5 * (ta + tb)
    }
}

/// o + t·d.
#[inline]
pub fn at(o: [f32; 3], d: [f32; 3], t: f32) -> [f32; 3] {
    [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]]
}

/// Unit normals ∇f/|∇f| at `points` from the tetrahedral stencil of `step_scale` × the probe's normal step (one
/// batched SDF call of 4 points each).
pub fn unit_normals<P: SdfProbe + ?Sized>(
    probe: &mut P,
    points: &[[f32; 3]],
    step_scale: f32,
) -> Vec<[f32; 3]> {
    let eps = probe.normal_step() * step_scale;
    let stencil: Vec<[f32; 3]> = points
        .iter()
        .flat_map(|p| stencil_points(*p, eps))
        .collect();
    let mut values = vec![0.0; stencil.len()];
    probe.sdf(&stencil, &mut values);
    values
        .chunks_exact(4)
        .map(|v| {
            let (_, g) = stencil_forward([v[0], v[1], v[2], v[3]], eps);
            let norm = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2])
                .sqrt()
                .max(MIN_GRADIENT_NORM);
            g.map(|c| c / norm)
        })
        .collect()
}

/// Surface points of camera rays through the stage-1 model, searched over each ray's unit-sphere chord
/// (METHOD.md §0 near/far); `None` where a ray has no crossing.
pub fn surface_points(
    model: &Stage1Model,
    grid: Option<&OccupancyGrid>,
    origins: &[[f32; 3]],
    dirs: &[[f32; 3]],
) -> Vec<Option<SurfaceHit>> {
    surface_points_of(
        &mut ModelProbe::new(model),
        grid,
        origins,
        dirs,
        &TraceSettings::default(),
    )
}

/// [`surface_points`] for any probe and tracer settings.
pub fn surface_points_of<P: SdfProbe + ?Sized>(
    probe: &mut P,
    grid: Option<&OccupancyGrid>,
    origins: &[[f32; 3]],
    dirs: &[[f32; 3]],
    settings: &TraceSettings,
) -> Vec<Option<SurfaceHit>> {
    let (mut near, mut far) = (vec![0.0; origins.len()], vec![0.0; origins.len()]);
    near_far_unit_sphere(origins, dirs, &mut near, &mut far);
    let crossings = trace_first_crossings(probe, grid, origins, dirs, &near, &far, settings);
    let hit_rays: Vec<usize> = (0..origins.len())
        .filter(|&i| crossings[i].t.is_some())
        .collect();
    let points: Vec<[f32; 3]> = hit_rays
        .iter()
        .map(|&i| at(origins[i], dirs[i], crossings[i].t.unwrap_or_default()))
        .collect();
    let normals = unit_normals(probe, &points, settings.normal_step_scale);
    let mut hits = vec![None; origins.len()];
    for ((&i, point), normal) in hit_rays.iter().zip(points).zip(normals) {
        hits[i] = crossings[i].t.map(|t| SurfaceHit { t, point, normal });
    }
    hits
}

#[cfg(test)]
pub(crate) mod testing {
    //! An analytic scene for the tests of everything that marches an SDF: a sphere resting on a plane.

    use super::{RadianceProbe, SdfProbe};

    /// min(sphere, plane z = 0): a sphere of `radius` centred at (0, 0, `centre_z`), above the plane.
    pub struct SphereOnPlane {
        /// Sphere radius.
        pub radius: f32,
        /// Height of the sphere's centre above the plane.
        pub centre_z: f32,
        /// SDF evaluations so far (tests check the batching).
        pub calls: usize,
    }

    /// Radiance of the sphere (the plane is [`PLANE_COLOUR`]).
    pub const SPHERE_COLOUR: [f32; 3] = [0.9, 0.3, 0.1];
    /// Radiance of the plane.
    pub const PLANE_COLOUR: [f32; 3] = [0.2, 0.6, 0.4];

    impl SphereOnPlane {
        /// The sphere resting on the plane (touching it at the origin).
        pub fn resting(radius: f32) -> Self {
            Self {
                radius,
                centre_z: radius,
                calls: 0,
            }
        }

        fn sphere(&self, p: [f32; 3]) -> f32 {
            let dz = p[2] - self.centre_z;
            (p[0] * p[0] + p[1] * p[1] + dz * dz).sqrt() - self.radius
        }

        /// The exact SDF.
        pub fn value(&self, p: [f32; 3]) -> f32 {
            self.sphere(p).min(p[2])
        }
    }

    impl SdfProbe for SphereOnPlane {
        fn sdf(&mut self, points: &[[f32; 3]], out: &mut [f32]) {
            self.calls += 1;
            for (o, p) in out.iter_mut().zip(points) {
                *o = self.value(*p);
            }
        }

        fn normal_step(&self) -> f32 {
            1e-3
        }
    }

    impl RadianceProbe for SphereOnPlane {
        fn radiance(&mut self, points: &[[f32; 3]], _dirs: &[[f32; 3]], out: &mut [[f32; 3]]) {
            for (o, p) in out.iter_mut().zip(points) {
                *o = if self.sphere(*p) < p[2] {
                    SPHERE_COLOUR
                } else {
                    PLANE_COLOUR
                };
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::testing::SphereOnPlane;
    use super::*;
    use crate::config::Config;

    fn grid_of(scene: &SphereOnPlane, resolution: usize) -> OccupancyGrid {
        let mut grid = OccupancyGrid::new(resolution);
        let values: Vec<f32> = grid
            .cell_centres()
            .iter()
            .map(|&c| scene.value(c))
            .collect();
        grid.update_from_sdf(&values, 0.0);
        grid
    }

    #[test]
    fn camera_rays_hit_the_sphere_and_the_plane_where_the_geometry_says() {
        let mut scene = SphereOnPlane::resting(0.3);
        let grid = grid_of(&scene, 32);
        // Straight down onto the sphere's top, onto the plane beside it, and a ray that misses both.
        let origins = [[0.0, 0.0, 3.0], [0.6, 0.1, 3.0], [0.0, 0.0, 3.0]];
        let dirs = [[0.0, 0.0, -1.0], [0.0, 0.0, -1.0], [0.0, 0.0, 1.0]];
        for g in [None, Some(&grid)] {
            let hits = surface_points_of(&mut scene, g, &origins, &dirs, &TraceSettings::default());
            let top = hits[0].expect("the sphere's top");
            assert!((top.point[2] - 0.6).abs() < 1e-5, "{top:?}");
            assert!((top.t - 2.4).abs() < 1e-5);
            assert!(top.normal[2] > 0.9999, "{top:?}");
            let plane = hits[1].expect("the plane");
            assert!(plane.point[2].abs() < 1e-5, "{plane:?}");
            assert!((plane.normal[2] - 1.0).abs() < 1e-4, "{plane:?}");
            assert_eq!(hits[2], None);
        }
    }

    /// The plane z = 0 with a ripple of amplitude `AMPLITUDE` and a period of 3 normal steps along x, standing in for
    /// the finest hash levels' noise on a smooth surface.
    struct RippledPlane;

    impl RippledPlane {
        const AMPLITUDE: f32 = 2e-4;
        const STEP: f32 = 1e-3;
    }

    impl SdfProbe for RippledPlane {
        fn sdf(&mut self, points: &[[f32; 3]], out: &mut [f32]) {
            let k = std::f32::consts::TAU / (3.0 * Self::STEP);
            for (o, p) in out.iter_mut().zip(points) {
                *o = p[2] - Self::AMPLITUDE * (k * p[0]).sin();
            }
        }

        fn normal_step(&self) -> f32 {
            Self::STEP
        }
    }

    #[test]
    fn a_wider_normal_stencil_smooths_fine_ripples_out_of_the_normals() {
        let points: Vec<[f32; 3]> = (0..200).map(|i| [i as f32 * 1.3e-4, 0.2, 0.0]).collect();
        let mean_tilt = |scale: f32| {
            let normals = unit_normals(&mut RippledPlane, &points, scale);
            normals
                .iter()
                .map(|n| n[2].clamp(-1.0, 1.0).acos())
                .sum::<f32>()
                / normals.len() as f32
        };
        let (own, wide) = (mean_tilt(1.0), mean_tilt(4.0));
        // The stencil's slope estimate is the true slope times sin(kε)/(kε): 0.41 at the own step, 0.10 at 4×.
        assert!(own > 0.05, "own step tilt {own}");
        assert!(wide < 0.35 * own, "4× step tilt {wide} against {own}");
    }

    #[test]
    fn oblique_rays_land_on_the_sphere_with_its_radial_normal() {
        let mut scene = SphereOnPlane::resting(0.3);
        let grid = grid_of(&scene, 48);
        let dir = {
            let d = [-0.5f32, -0.3, -0.8];
            let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            d.map(|c| c / n)
        };
        let origins: Vec<[f32; 3]> = (0..64)
            .map(|k| {
                let s = (k as f32 / 63.0 - 0.5) * 0.4;
                [1.5 + s, 0.9 - s, 2.4]
            })
            .collect();
        let dirs = vec![dir; origins.len()];
        let calls_before = scene.calls;
        let hits = surface_points_of(
            &mut scene,
            Some(&grid),
            &origins,
            &dirs,
            &TraceSettings::default(),
        );
        let mut on_sphere = 0;
        for hit in hits.iter().flatten() {
            let p = hit.point;
            assert!(scene.value(p).abs() < 1e-5, "{hit:?}");
            let radial = [p[0], p[1], p[2] - 0.3].map(|c| c / 0.3);
            if p[2] > 1e-3 {
                on_sphere += 1;
                let cos: f32 = (0..3).map(|a| radial[a] * hit.normal[a]).sum();
                assert!(cos > 0.9999, "{hit:?}");
            }
        }
        assert!(on_sphere > 10, "only {on_sphere} rays hit the sphere");
        // Batched: far fewer SDF calls than rays × steps.
        assert!(
            scene.calls - calls_before < 200,
            "{} calls",
            scene.calls - calls_before
        );
    }

    #[test]
    fn on_the_untrained_stage1_model_the_hit_is_the_first_crossing_of_a_dense_scan() {
        let config = Config::preset("fast").unwrap();
        let model = Stage1Model::new(&config.stage1, 1).unwrap();
        let origins = [[0.05, 0.02, -2.0], [2.0, 2.0, 2.0]];
        let dirs = [[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]];
        let hits = surface_points(&model, None, &origins, &dirs);
        let hit = hits[0].expect("the ray through the centre hits the initial sphere");
        // A dense scan of the chord t ∈ [1, 3] (near/far of this ray).
        let n = 20_000;
        let ts: Vec<f32> = (0..=n).map(|i| 1.0 + 2.0 * i as f32 / n as f32).collect();
        let points: Vec<[f32; 3]> = ts.iter().map(|&t| at(origins[0], dirs[0], t)).collect();
        let f = model.sdf_values(&points);
        let k = f.iter().position(|&v| v < 0.0).expect("a crossing");
        assert!(
            k > 0 && (hit.t - ts[k]).abs() < 2.0 / n as f32 + 1e-4,
            "{hit:?} vs {}",
            ts[k]
        );
        assert!(model.sdf_values(&[hit.point])[0].abs() < 1e-4);
        let len = hit.normal.iter().map(|c| c * c).sum::<f32>().sqrt();
        assert!((len - 1.0).abs() < 1e-5 && hit.normal[2] < -0.5, "{hit:?}");
        assert_eq!(hits[1], None);
    }

    #[test]
    fn the_diffuse_colour_is_a_colour_and_does_not_depend_on_the_batch() {
        let config = Config::preset("fast").unwrap();
        let model = Stage1Model::new(&config.stage1, 3).unwrap();
        let mut probe = ModelProbe::new(&model);
        // More points than one chunk of the probe, so the chunking is exercised.
        let points: Vec<[f32; 3]> = (0..PROBE_BATCH / 4 + 7)
            .map(|i| {
                let a = i as f32 * 0.37;
                [0.5 * a.cos(), 0.5 * a.sin(), 0.3 * (0.11 * a).sin()]
            })
            .collect();
        let mut all = vec![[0.0; 3]; points.len()];
        probe.diffuse_colour(&points, &mut all);
        assert!(all.iter().flatten().all(|&c| c > 0.0 && c < 1.0));
        let last = points.len() - 1;
        let mut one = [[0.0; 3]];
        probe.diffuse_colour(&points[last..], &mut one);
        assert_eq!(one[0], all[last]);
    }
}
