//! One batch of camera rays through the stage-1 model: sampling, selective evaluation, volume and surface
//! rendering (forward), and the matching backward.
//!
//! Sampling (METHOD.md §1.6, plus empty-space skipping): uniform samples over the unit-sphere chord, NeuS
//! up-sampling near the surface, with the SDF (forward only) at every sample point, the last up-sampling step's
//! included. Samples in cells the occupancy grid marks empty take the grid's stored SDF instead of a network
//! evaluation. The SDF at a section midpoint, where the fields are evaluated, is first estimated as the mean of the
//! section's two ends (the up-sampler's own estimate), where the reference queries the network at every midpoint:
//! 16 queries per ray instead of up to 96 (docs/NOTEBOOK.md, "A hash grid for the colour heads; a cheaper sampler").
//!
//! Selective evaluation, the rule: from the estimated midpoint SDF a conservative NeuS alpha (section slope, as in
//! the up-sampler) gives each sample an estimated weight. A sample gets the full evaluation — finite-difference normal,
//! colour heads, exact alpha, backward — when its estimated weight is at least `weight_threshold`, and always when
//! it is one of the two samples bracketing the first sign change (the surface branch needs both). Other samples keep
//! their estimated alpha as a constant and contribute no colour: their weight is below the threshold by
//! construction. There is deliberately no cap on the count per ray: early in training the density is wide and
//! many samples matter; dropping some of them (black, constant) biased the surface outwards by 40% of the radius
//! in the sphere test, while the threshold alone settles at about 11 samples per ray once inv_s has grown.

use glam::Vec3;
use rayon::prelude::*;

use super::model::Stage1Model;
use crate::field::{HeadOutputs, HeadWorkspace, SdfWorkspace};
use crate::occupancy::OccupancyGrid;
use crate::render::alpha::{
    neus_alpha_backward, neus_alpha_forward, true_cos_backward, true_cos_forward,
};
use crate::render::composite::{composite_backward, composite_forward, weights_forward};
use crate::render::loss::{
    eikonal_backward, eikonal_loss, normal_consistency_backward, normal_consistency_loss,
};
use crate::render::math::sigmoid;
use crate::render::sphere::{
    EIKONAL_RADIUS, ROI_RADIUS, last_section_length, near_far_unit_sphere, sample_points, sections,
    uniform_samples,
};
use crate::render::srgb::{
    SurfaceCurve, display_srgb, surface_colour_backward, surface_colour_forward,
};
use crate::render::surface::{surface_blend_backward, surface_blend_forward};
use crate::render::upsample::{HierarchicalSampler, midpoint_sdf};
use crate::stencil::{stencil_backward, stencil_forward, stencil_points};

/// The conservative slope bound of the estimated alpha (the up-sampler's clip, METHOD.md §1.6).
const SLOPE_MIN: f32 = -1e3;
/// Added in the estimated alpha's ratio, as in the exact one (METHOD.md §1.7).
const ALPHA_EPS: f32 = 1e-5;

/// What a trace is for.
#[derive(Clone, Copy, Debug)]
pub struct TraceOptions {
    /// cos-annealing ratio r of the current step.
    pub anneal: f32,
    /// Evaluate the diffuse/specular heads and the surface branch.
    pub surface: bool,
    /// sRGB curve on the surface colour (sRGB targets) or identity (linear targets).
    pub curve: SurfaceCurve,
}

/// Points beyond the camera samples that get a finite-difference normal for a regulariser.
#[derive(Clone, Copy, Debug, Default)]
pub struct ExtraPoints<'a> {
    /// Points that get the eikonal loss and report their SDF value ([`Tracer::extra_values`]).
    pub eikonal: &'a [[f32; 3]],
    /// One offset per ray (or none: off): each ray with a surface bracket pairs its first inside sample with the
    /// point that offset away, for the normal-consistency loss.
    pub consistency_offsets: &'a [[f32; 3]],
}

/// The factors the regularisers have in the total loss, for [`Tracer::backward`].
#[derive(Clone, Copy, Debug)]
pub struct RegulariserScales {
    /// Of the eikonal loss.
    pub eikonal: f64,
    /// Of the normal-consistency loss.
    pub normal_consistency: f64,
}

/// Per-ray results of the last forward.
#[derive(Debug, Default, Clone)]
pub struct RayOutputs {
    /// Volume-rendered colour.
    pub colour: Vec<[f32; 3]>,
    /// Σ weights.
    pub opacity: Vec<f32>,
    /// Surface-branch colour (1 where the ray has no bracket, as the reference does).
    pub surface: Vec<[f32; 3]>,
    /// Whether the ray has a surface bracket.
    pub has_surface: Vec<bool>,
    /// Weighted mean unit normal (normalised space), zero where nothing was hit.
    pub normal: Vec<[f32; 3]>,
    /// Weighted mean distance along the ray.
    pub depth: Vec<f32>,
}

/// Buffers of a trace, reused across batches.
#[derive(Default)]
pub struct Tracer {
    near: Vec<f32>,
    far: Vec<f32>,
    t_coarse: Vec<f32>,
    f_coarse: Vec<f32>,
    points: Vec<[f32; 3]>,
    sampler: HierarchicalSampler,
    skip: SkipEvaluator,
    t: Vec<f32>,
    delta: Vec<f32>,
    mid: Vec<f32>,
    mid_points: Vec<[f32; 3]>,
    f_mid: Vec<f32>,
    alpha: Vec<f32>,
    trans: Vec<f32>,
    weights: Vec<f32>,
    inside: Vec<f32>,
    brackets: Vec<Option<u32>>,
    /// Sample index (ray·n + k) of each active sample; `active_of[sample]` is its position or u32::MAX.
    active: Vec<u32>,
    active_of: Vec<u32>,
    order: Vec<u32>,
    // Active samples, then the extra eikonal points, then the normal-consistency partners.
    x: Vec<f32>,
    d: Vec<f32>,
    stencil: Vec<f32>,
    sdf_out: Vec<f32>,
    value: Vec<f32>,
    grad: Vec<[f32; 3]>,
    z: Vec<f32>,
    true_cos: Vec<f32>,
    alpha_active: Vec<f32>,
    delta_active: Vec<f32>,
    relax: Vec<f32>,
    sdf_ws: SdfWorkspace,
    heads: HeadOutputs,
    head_ws: HeadWorkspace,
    colour: Vec<[f32; 3]>,
    bracket_diffuse: Vec<[f32; 3]>,
    bracket_specular: Vec<f32>,
    bracket_colour: Vec<[f32; 3]>,
    trans_inside: Vec<f32>,
    grads_flat: Vec<f32>,
    /// (active sample, partner) indices into `grad` of the normal-consistency pairs.
    pairs: Vec<(u32, u32)>,
    scratch: BackwardScratch,
    /// Samples per ray of the last forward.
    n: usize,
    rays: usize,
    /// Extra points of the last forward: all of them, and the eikonal ones among them (which come first).
    extra: usize,
    extra_eikonal: usize,
    eps: f32,
    options: Option<TraceOptions>,
    /// Results of the last forward.
    pub out: RayOutputs,
}

/// Gradient buffers of [`Tracer::backward`], kept between steps so the hot loop does not allocate.
#[derive(Default)]
struct BackwardScratch {
    d_alpha: Vec<f32>,
    d_sample_colour: Vec<[f32; 3]>,
    d_diffuse: Vec<f32>,
    d_specular: Vec<f32>,
    d_bracket: Vec<[f32; 3]>,
    d_bracket_diffuse: Vec<[f32; 3]>,
    d_bracket_specular: Vec<f32>,
    d_alpha_active: Vec<f32>,
    d_value: Vec<f32>,
    d_true_cos: Vec<f32>,
    d_grad: Vec<[f32; 3]>,
    d_volume: Vec<f32>,
    d_g_flat: Vec<f32>,
    d_z: Vec<f32>,
    d_out: Vec<f32>,
}

/// Clears `v` and refills it with `len` copies of `value`, keeping its allocation.
fn refill<T: Copy>(v: &mut Vec<T>, len: usize, value: T) {
    v.clear();
    v.resize(len, value);
}

/// Points per parallel task of the occupancy lookups: each is a multiply and a (likely uncached) load.
const CHUNK_POINTS: usize = 1024;

/// SDF evaluation that answers from the occupancy grid in empty space and asks the network elsewhere.
#[derive(Default)]
struct SkipEvaluator {
    needs_network: Vec<bool>,
    index: Vec<usize>,
    points: Vec<f32>,
    values: Vec<f32>,
    ws: SdfWorkspace,
}

impl SkipEvaluator {
    fn eval(
        &mut self,
        model: &Stage1Model,
        grid: Option<&OccupancyGrid>,
        points: &[[f32; 3]],
        out: &mut [f32],
    ) {
        // The lookups on the pool (they were a fifth of the main thread's serial work), the gather serially.
        refill(&mut self.needs_network, points.len(), true);
        if let Some(grid) = grid {
            out.par_chunks_mut(CHUNK_POINTS)
                .zip(self.needs_network.par_chunks_mut(CHUNK_POINTS))
                .zip(points.par_chunks(CHUNK_POINTS))
                .for_each(|((out, needs), points)| {
                    for ((o, need), p) in out.iter_mut().zip(needs).zip(points) {
                        if let Some(v) = grid.empty_space_sdf(*p) {
                            *o = v;
                            *need = false;
                        }
                    }
                });
        }
        self.index.clear();
        self.points.clear();
        for (i, p) in points.iter().enumerate() {
            if self.needs_network[i] {
                self.index.push(i);
                self.points.extend_from_slice(p);
            }
        }
        if self.index.is_empty() {
            return;
        }
        let width = model.sdf.output_dim();
        self.values.resize(self.index.len() * width, 0.0);
        model
            .sdf
            .forward(&model.params, &self.points, &mut self.values, &mut self.ws);
        for (k, &i) in self.index.iter().enumerate() {
            out[i] = self.values[k * width];
        }
    }
}

impl Tracer {
    /// Samples, evaluates and renders the rays; `extra` points get a normal (for the regularisers) and nothing
    /// else. Results are in [`Self::out`].
    #[allow(clippy::too_many_arguments)]
    pub fn forward(
        &mut self,
        model: &Stage1Model,
        grid: Option<&OccupancyGrid>,
        origins: &[[f32; 3]],
        dirs: &[[f32; 3]],
        jitter: Option<&[f32]>,
        extra: ExtraPoints<'_>,
        options: TraceOptions,
    ) {
        let sampler_config = &model.config.sampler;
        let rays = origins.len();
        let nc = sampler_config.coarse_samples;
        self.near.resize(rays, 0.0);
        self.far.resize(rays, 0.0);
        near_far_unit_sphere(origins, dirs, &mut self.near, &mut self.far);
        self.t_coarse.resize(rays * nc, 0.0);
        uniform_samples(nc, &self.near, &self.far, jitter, &mut self.t_coarse);
        self.points.resize(rays * nc, [0.0; 3]);
        sample_points(nc, origins, dirs, &self.t_coarse, &mut self.points);
        self.f_coarse.resize(rays * nc, 0.0);
        self.skip
            .eval(model, grid, &self.points, &mut self.f_coarse);
        let skip = &mut self.skip;
        let (t, f) = self.sampler.run(
            nc,
            sampler_config.upsample_steps,
            sampler_config.samples_per_step,
            origins,
            dirs,
            &self.t_coarse,
            &self.f_coarse,
            |p, out| skip.eval(model, grid, p, out),
        );
        let n = nc + sampler_config.upsample_steps as usize * sampler_config.samples_per_step;
        self.t.clear();
        self.t.extend_from_slice(t);
        self.f_mid.resize(rays * n, 0.0);
        midpoint_sdf(n, f, &mut self.f_mid);
        self.n = n;
        self.rays = rays;
        self.options = Some(options);
        self.delta.resize(rays * n, 0.0);
        self.mid.resize(rays * n, 0.0);
        sections(
            n,
            &self.t,
            last_section_length(nc),
            &mut self.delta,
            &mut self.mid,
        );
        self.mid_points.resize(rays * n, [0.0; 3]);
        sample_points(n, origins, dirs, &self.mid, &mut self.mid_points);
        self.inside.clear();
        self.inside.extend(
            self.mid_points
                .iter()
                .map(|p| f32::from(Vec3::from(*p).length() < ROI_RADIUS)),
        );
        self.estimate_alpha(model.inv_s().value);
        self.select(model, options.surface);
        self.evaluate_active(model, dirs, extra, options);
        self.render(rays, n, options);
    }

    /// The estimated alpha of every sample from the estimated midpoint SDF (see the module docs).
    fn estimate_alpha(&mut self, inv_s: f32) {
        let n = self.n;
        self.alpha.resize(self.rays * n, 0.0);
        let (f_mid, mid, delta) = (&self.f_mid, &self.mid, &self.delta);
        self.alpha
            .par_chunks_mut(n)
            .enumerate()
            .for_each(|(ray, alpha)| {
                let (f, mid, delta) = (
                    &f_mid[ray * n..(ray + 1) * n],
                    &mid[ray * n..(ray + 1) * n],
                    &delta[ray * n..(ray + 1) * n],
                );
                for k in 0..n {
                    let (a, b) = if k + 1 < n {
                        (k, k + 1)
                    } else {
                        (k.saturating_sub(1), k)
                    };
                    let slope = if b > a {
                        ((f[b] - f[a]) / (mid[b] - mid[a]).max(1e-6)).clamp(SLOPE_MIN, 0.0)
                    } else {
                        0.0
                    };
                    let prev = f[k] - slope * delta[k] * 0.5;
                    let next = f[k] + slope * delta[k] * 0.5;
                    let (cp, cn) = (sigmoid(prev * inv_s), sigmoid(next * inv_s));
                    alpha[k] = ((cp - cn + ALPHA_EPS) / (cp + ALPHA_EPS)).clamp(0.0, 1.0);
                }
            });
        self.trans.resize(self.rays * n, 0.0);
        self.weights.resize(self.rays * n, 0.0);
        weights_forward(n, &self.alpha, &mut self.trans, &mut self.weights);
    }

    /// Chooses the samples that get the full evaluation (the rule in the module docs) and finds the brackets.
    fn select(&mut self, model: &Stage1Model, surface: bool) {
        let (n, rays) = (self.n, self.rays);
        let sampler = &model.config.sampler;
        self.brackets.resize(rays, None);
        crate::render::surface::surface_brackets(n, &self.f_mid, &self.inside, &mut self.brackets);
        self.active.clear();
        self.active_of.clear();
        self.active_of.resize(rays * n, u32::MAX);
        for ray in 0..rays {
            let w = &self.weights[ray * n..(ray + 1) * n];
            self.order.clear();
            self.order
                .extend((0..n as u32).filter(|&k| w[k as usize] >= sampler.weight_threshold));
            if surface && let Some(k) = self.brackets[ray] {
                self.order.extend([k - 1, k]);
            }
            self.order.sort_unstable();
            self.order.dedup();
            for &k in &self.order {
                let sample = ray * n + k as usize;
                self.active_of[sample] = self.active.len() as u32;
                self.active.push(sample as u32);
            }
        }
    }

    /// Finite-difference SDF, normal and feature at the active samples and the extra points, then the exact
    /// alpha and the colour heads at the active samples.
    fn evaluate_active(
        &mut self,
        model: &Stage1Model,
        dirs: &[[f32; 3]],
        extra: ExtraPoints<'_>,
        options: TraceOptions,
    ) {
        let m = self.active.len();
        self.x.clear();
        self.d.clear();
        for &s in &self.active {
            self.x.extend_from_slice(&self.mid_points[s as usize]);
            self.d.extend_from_slice(&dirs[s as usize / self.n]);
        }
        for p in extra.eikonal {
            self.x.extend_from_slice(p);
        }
        self.extra_eikonal = extra.eikonal.len();
        self.pairs.clear();
        for (ray, offset) in extra.consistency_offsets.iter().enumerate() {
            let Some(k) = self.brackets[ray] else {
                continue;
            };
            let i = self.active_of[ray * self.n + k as usize];
            if i == u32::MAX {
                continue;
            }
            let p = self.mid_points[ray * self.n + k as usize];
            let partner = self.x.len() / 3;
            self.x.extend((0..3).map(|a| p[a] + offset[a]));
            self.pairs.push((i, partner as u32));
        }
        let total = self.x.len() / 3;
        self.extra = total - m;
        self.eps = model.normal_step();
        self.stencil.clear();
        for i in 0..total {
            for p in stencil_points(
                [self.x[3 * i], self.x[3 * i + 1], self.x[3 * i + 2]],
                self.eps,
            ) {
                self.stencil.extend_from_slice(&p);
            }
        }
        let width = model.sdf.output_dim();
        let f = model.sdf.feature_dim();
        self.sdf_out.resize(4 * total * width, 0.0);
        model.sdf.forward(
            &model.params,
            &self.stencil,
            &mut self.sdf_out,
            &mut self.sdf_ws,
        );
        self.value.resize(total, 0.0);
        self.grad.resize(total, [0.0; 3]);
        self.z.resize(total * f, 0.0);
        for i in 0..total {
            let rows = &self.sdf_out[4 * i * width..4 * (i + 1) * width];
            let values = [0, 1, 2, 3].map(|j| rows[j * width]);
            let (v, g) = stencil_forward(values, self.eps);
            self.value[i] = v;
            self.grad[i] = g;
            let z = &mut self.z[i * f..(i + 1) * f];
            for (c, zc) in z.iter_mut().enumerate() {
                *zc = 0.25 * (0..4).map(|j| rows[j * width + 1 + c]).sum::<f32>();
            }
        }
        self.relax.clear();
        self.relax.extend((0..total).map(|i| {
            f32::from(
                Vec3::new(self.x[3 * i], self.x[3 * i + 1], self.x[3 * i + 2]).length()
                    < EIKONAL_RADIUS,
            )
        }));
        let dirs_active: &[[f32; 3]] = bytemuck_triples(&self.d);
        self.true_cos.resize(m, 0.0);
        true_cos_forward(1, dirs_active, &self.grad[..m], &mut self.true_cos);
        self.delta_active.clear();
        self.delta_active
            .extend(self.active.iter().map(|&s| self.delta[s as usize]));
        self.alpha_active.resize(m, 0.0);
        let inv_s = model.inv_s().value;
        neus_alpha_forward(
            &self.value[..m],
            &self.true_cos,
            &self.delta_active,
            inv_s,
            options.anneal,
            &mut self.alpha_active,
        );
        for (i, &s) in self.active.iter().enumerate() {
            self.alpha[s as usize] = self.alpha_active[i];
        }
        self.grads_flat.clear();
        self.grads_flat.extend(self.grad[..m].iter().flatten());
        model.heads.forward(
            &model.params,
            &self.x[..3 * m],
            &self.d,
            &self.grads_flat,
            &self.z[..m * f],
            options.surface,
            &mut self.heads,
            &mut self.head_ws,
        );
    }

    /// Volume compositing, the surface branch and the auxiliary images.
    fn render(&mut self, rays: usize, n: usize, options: TraceOptions) {
        self.colour.clear();
        self.colour.resize(rays * n, [0.0; 3]);
        for (i, &s) in self.active.iter().enumerate() {
            self.colour[s as usize] = [
                self.heads.volume[3 * i],
                self.heads.volume[3 * i + 1],
                self.heads.volume[3 * i + 2],
            ];
        }
        let out = &mut self.out;
        out.colour.resize(rays, [0.0; 3]);
        out.opacity.resize(rays, 0.0);
        composite_forward(
            n,
            &self.alpha,
            &self.colour,
            &mut self.trans,
            &mut self.weights,
            &mut out.colour,
            &mut out.opacity,
        );
        out.normal.clear();
        out.normal.resize(rays, [0.0; 3]);
        out.depth.clear();
        out.depth.resize(rays, 0.0);
        for (i, &s) in self.active.iter().enumerate() {
            let ray = s as usize / n;
            let w = self.weights[s as usize];
            let g = Vec3::from(self.grad[i]).normalize_or_zero();
            for a in 0..3 {
                out.normal[ray][a] += w * g[a];
            }
            out.depth[ray] += w * self.mid[s as usize];
        }
        out.has_surface.clear();
        out.has_surface
            .extend(self.brackets.iter().map(|b| b.is_some()));
        out.surface.resize(rays, [0.0; 3]);
        if !options.surface {
            out.surface.iter_mut().for_each(|c| *c = [0.0; 3]);
            return;
        }
        self.bracket_diffuse.resize(2 * rays, [0.0; 3]);
        self.bracket_specular.resize(2 * rays, 0.0);
        for (slot, i) in bracket_slots(&self.brackets, &self.active_of, n) {
            self.bracket_diffuse[slot] = [
                self.heads.diffuse[3 * i],
                self.heads.diffuse[3 * i + 1],
                self.heads.diffuse[3 * i + 2],
            ];
            self.bracket_specular[slot] = self.heads.specular[i];
        }
        self.bracket_colour.resize(2 * rays, [0.0; 3]);
        surface_colour_forward(
            options.curve,
            &self.bracket_diffuse,
            &self.bracket_specular,
            &mut self.bracket_colour,
        );
        self.trans_inside.resize(rays * n, 0.0);
        surface_blend_forward(
            n,
            &self.brackets,
            &self.alpha,
            &self.inside,
            &self.bracket_colour,
            &mut self.trans_inside,
            &mut out.surface,
        );
    }

    /// The diffuse and specular surface images (display sRGB) of the last forward, for visualisation.
    pub fn split_images(&mut self) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
        let (rays, n) = (self.rays, self.n);
        let display = |c: [f32; 3]| c.map(display_srgb);
        let diffuse: Vec<[f32; 3]> = self.bracket_diffuse.iter().map(|&c| display(c)).collect();
        let specular: Vec<[f32; 3]> = self
            .bracket_specular
            .iter()
            .map(|&s| display([s; 3]))
            .collect();
        let mut out_d = vec![[0.0; 3]; rays];
        let mut out_s = vec![[0.0; 3]; rays];
        surface_blend_forward(
            n,
            &self.brackets,
            &self.alpha,
            &self.inside,
            &diffuse,
            &mut self.trans_inside,
            &mut out_d,
        );
        surface_blend_forward(
            n,
            &self.brackets,
            &self.alpha,
            &self.inside,
            &specular,
            &mut self.trans_inside,
            &mut out_s,
        );
        for ray in 0..rays {
            if self.brackets[ray].is_none() {
                out_d[ray] = [0.0; 3];
                out_s[ray] = [0.0; 3];
            }
        }
        (out_d, out_s)
    }

    /// The SDF values at the extra eikonal points of the last forward, in their order.
    pub fn extra_values(&self) -> &[f32] {
        let m = self.active.len();
        &self.value[m..m + self.extra_eikonal]
    }

    /// The eikonal loss over the active samples and extra points of the last forward.
    pub fn eikonal_loss(&self) -> f64 {
        eikonal_loss(&self.grad, &self.relax)
    }

    /// The normal-consistency loss over the pairs of the last forward (0 when there were none).
    pub fn normal_consistency_loss(&self) -> f64 {
        normal_consistency_loss(&self.grad, &self.pairs)
    }

    /// The surface brackets (first sign change) of the last forward, one per ray.
    pub fn brackets(&self) -> &[Option<u32>] {
        &self.brackets
    }

    /// Number of samples that got the full evaluation in the last forward.
    pub fn active_samples(&self) -> usize {
        self.active.len()
    }

    /// Back-propagates loss gradients w.r.t. the outputs of the last forward into the model's parameter gradients.
    pub fn backward(
        &mut self,
        model: &mut Stage1Model,
        d_colour: &[[f32; 3]],
        d_opacity: &[f32],
        d_surface: &[[f32; 3]],
        d_extra_value: &[f32],
        scales: RegulariserScales,
    ) {
        let options = self.options.expect("backward follows a forward");
        let (rays, n, m) = (self.rays, self.n, self.active.len());
        let total = m + self.extra;
        let f = model.sdf.feature_dim();
        let g = &mut self.scratch;
        refill(&mut g.d_alpha, rays * n, 0.0);
        refill(&mut g.d_sample_colour, rays * n, [0.0; 3]);
        composite_backward(
            n,
            &self.alpha,
            &self.colour,
            &self.trans,
            d_colour,
            d_opacity,
            &mut g.d_alpha,
            &mut g.d_sample_colour,
        );
        refill(&mut g.d_diffuse, 3 * m, 0.0);
        refill(&mut g.d_specular, m, 0.0);
        if options.surface {
            refill(&mut g.d_bracket, 2 * rays, [0.0; 3]);
            surface_blend_backward(
                n,
                &self.brackets,
                &self.alpha,
                &self.inside,
                &self.trans_inside,
                &self.bracket_colour,
                d_surface,
                &mut g.d_bracket,
                &mut g.d_alpha,
            );
            refill(&mut g.d_bracket_diffuse, 2 * rays, [0.0; 3]);
            refill(&mut g.d_bracket_specular, 2 * rays, 0.0);
            surface_colour_backward(
                options.curve,
                &self.bracket_diffuse,
                &self.bracket_specular,
                &g.d_bracket,
                &mut g.d_bracket_diffuse,
                &mut g.d_bracket_specular,
            );
            for (slot, i) in bracket_slots(&self.brackets, &self.active_of, n) {
                for a in 0..3 {
                    g.d_diffuse[3 * i + a] += g.d_bracket_diffuse[slot][a];
                }
                g.d_specular[i] += g.d_bracket_specular[slot];
            }
        }
        g.d_alpha_active.clear();
        g.d_alpha_active
            .extend(self.active.iter().map(|&s| g.d_alpha[s as usize]));
        refill(&mut g.d_value, total, 0.0);
        for (d, &e) in g.d_value[m..].iter_mut().zip(d_extra_value) {
            *d += e;
        }
        refill(&mut g.d_true_cos, m, 0.0);
        let d_v = neus_alpha_backward(
            &self.value[..m],
            &self.true_cos,
            &self.delta_active,
            model.inv_s(),
            options.anneal,
            &g.d_alpha_active,
            &mut g.d_value[..m],
            &mut g.d_true_cos,
        );
        model.add_variance_grad(d_v);
        refill(&mut g.d_grad, total, [0.0; 3]);
        true_cos_backward(
            1,
            bytemuck_triples(&self.d),
            &g.d_true_cos,
            &mut g.d_grad[..m],
        );
        g.d_volume.clear();
        g.d_volume.extend(
            self.active
                .iter()
                .flat_map(|&s| g.d_sample_colour[s as usize]),
        );
        refill(&mut g.d_g_flat, 3 * m, 0.0);
        refill(&mut g.d_z, total * f, 0.0);
        model.heads.backward(
            &mut model.params,
            &self.d,
            &self.grads_flat,
            &g.d_volume,
            &g.d_diffuse,
            &g.d_specular,
            &mut g.d_g_flat,
            &mut g.d_z[..m * f],
            &mut self.head_ws,
        );
        for i in 0..m {
            for a in 0..3 {
                g.d_grad[i][a] += g.d_g_flat[3 * i + a];
            }
        }
        eikonal_backward(&self.grad, &self.relax, scales.eikonal, &mut g.d_grad);
        normal_consistency_backward(
            &self.grad,
            &self.pairs,
            scales.normal_consistency,
            &mut g.d_grad,
        );
        let width = model.sdf.output_dim();
        // Every value of every row (1 + f wide) is written below, so no zero fill first. On the pool: these rows
        // are the SDF backward's whole input, several MB a step, and the main thread would otherwise write them
        // while both workers wait.
        g.d_out.resize(4 * total * width, 0.0);
        let (d_value, d_grad, d_z, eps) = (&g.d_value, &g.d_grad, &g.d_z, self.eps);
        g.d_out
            .par_chunks_mut(4 * width)
            .enumerate()
            .for_each(|(i, rows)| {
                let d_stencil = stencil_backward(d_value[i], d_grad[i], eps);
                for (row, &ds) in rows.chunks_exact_mut(width).zip(&d_stencil) {
                    row[0] = ds;
                    for (r, &dz) in row[1..1 + f].iter_mut().zip(&d_z[i * f..(i + 1) * f]) {
                        *r = 0.25 * dz;
                    }
                }
            });
        model
            .sdf
            .backward(&mut model.params, &self.stencil, &g.d_out, &mut self.sdf_ws);
    }
}

/// For each ray with a surface bracket k, its two blend slots (2·ray, 2·ray + 1) with the active-sample indices of
/// samples k − 1 and k (both are active by the selection rule).
fn bracket_slots<'a>(
    brackets: &'a [Option<u32>],
    active_of: &'a [u32],
    n: usize,
) -> impl Iterator<Item = (usize, usize)> + 'a {
    brackets
        .iter()
        .enumerate()
        .filter_map(|(ray, b)| b.map(|k| (ray, k as usize)))
        .flat_map(move |(ray, k)| {
            [(2 * ray, ray * n + k - 1), (2 * ray + 1, ray * n + k)]
                .map(|(slot, s)| (slot, active_of[s] as usize))
        })
}

/// Views a flat `3n` slice as `n` triples.
fn bytemuck_triples(flat: &[f32]) -> &[[f32; 3]] {
    let (triples, rest) = flat.as_chunks::<3>();
    debug_assert!(rest.is_empty());
    triples
}
