//! NeuS hierarchical up-sampling (METHOD.md §1.6 step 3): no gradient, fixed inv_s per step.
//!
//! One step turns the sorted t and SDF values of a ray into `n_new` new sorted t values by deterministic inverse-CDF
//! sampling of the weights that a conservative (min-cos) NeuS alpha gives. [`merge_sorted`] and [`gather_merged`]
//! merge the new samples in and carry values (the SDF) along; [`HierarchicalSampler`] runs the whole 4-step loop.

use rayon::prelude::*;

use super::composite::TRANSMITTANCE_EPS;
use super::math::sigmoid;
use super::sphere::{ROI_RADIUS, sample_points};

/// inv_s of up-sampling step 0; step i uses 64·2^i (METHOD.md §1.6 step 3).
pub const BASE_INV_S: f32 = 64.0;
/// Added to the section length in the finite-difference slope (f_{k+1} − f_k)/(t_{k+1} − t_k + 1e-5) (METHOD.md §1.6).
const SLOPE_EPS: f32 = 1e-5;
/// Lower clip of the slope estimate; the upper clip is 0 (METHOD.md §1.6).
const SLOPE_MIN: f32 = -1e3;
/// Added to numerator and denominator of the up-sampling alpha (METHOD.md §1.6).
const ALPHA_EPS: f32 = 1e-5;
/// Added to every weight before normalising it into a pdf (METHOD.md §1.6).
const PDF_EPS: f32 = 1e-5;
/// A CDF step below this uses a denominator of 1 in the in-bin interpolation (METHOD.md §1.6).
const CDF_STEP_MIN: f32 = 1e-5;

/// inv_s of up-sampling step `step` (0-based): 64·2^step.
pub fn step_inv_s(step: u32) -> f32 {
    BASE_INV_S * (1u32 << step) as f32
}

/// Rays per parallel task of [`upsample_step`]: a ray is a few hundred operations, so tasks must hold many.
const CHUNK_RAYS: usize = 64;

/// One up-sampling step for every ray: from `n` sorted `t` and their `sdf` values to `n_new` new sorted samples
/// written to `t_new` (`n_new` per ray). Rays are independent and run on the thread pool.
#[allow(clippy::too_many_arguments)]
pub fn upsample_step(
    n: usize,
    n_new: usize,
    origins: &[[f32; 3]],
    dirs: &[[f32; 3]],
    t: &[f32],
    sdf: &[f32],
    inv_s: f32,
    t_new: &mut [f32],
) {
    t_new
        .par_chunks_mut(CHUNK_RAYS * n_new)
        .enumerate()
        .for_each_init(
            || vec![0.0f32; n],
            |cdf, (chunk, new_chunk)| {
                let first = chunk * CHUNK_RAYS;
                for (r, new_ray) in new_chunk.chunks_exact_mut(n_new).enumerate() {
                    let ray = first + r;
                    let (t_ray, f_ray) = (&t[ray * n..(ray + 1) * n], &sdf[ray * n..(ray + 1) * n]);
                    section_cdf(origins[ray], dirs[ray], t_ray, f_ray, inv_s, cdf);
                    invert_cdf(t_ray, cdf, new_ray);
                }
            },
        );
}

/// The normalised CDF over the n − 1 sections of one ray (cdf[0] = 0, cdf[n − 1] = 1).
fn section_cdf(o: [f32; 3], d: [f32; 3], t: &[f32], f: &[f32], inv_s: f32, cdf: &mut [f32]) {
    let n = t.len();
    let oo = o[0] * o[0] + o[1] * o[1] + o[2] * o[2];
    let od = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
    let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    // Inside-sphere rule on the sample points themselves (not midpoints), as the reference does.
    let inside = |t: f32| oo + t * (2.0 * od + t * dd) < ROI_RADIUS * ROI_RADIUS;
    cdf[0] = 0.0;
    let mut trans = 1.0f32;
    let mut prev_slope = 0.0f32;
    let mut was_inside = n > 0 && inside(t[0]);
    let mut total = 0.0f32;
    for k in 0..n - 1 {
        let dist = t[k + 1] - t[k];
        let slope = (f[k + 1] - f[k]) / (dist + SLOPE_EPS);
        let next_inside = inside(t[k + 1]);
        // min with the previous section's raw slope keeps the estimate conservative next to a local SDF minimum.
        let mut cos = slope.min(prev_slope).clamp(SLOPE_MIN, 0.0);
        if !(was_inside || next_inside) {
            cos = 0.0;
        }
        prev_slope = slope;
        was_inside = next_inside;
        let mid = 0.5 * (f[k] + f[k + 1]);
        let cdf_prev = sigmoid((mid - cos * dist * 0.5) * inv_s);
        let cdf_next = sigmoid((mid + cos * dist * 0.5) * inv_s);
        let alpha = (cdf_prev - cdf_next + ALPHA_EPS) / (cdf_prev + ALPHA_EPS);
        let weight = alpha * trans + PDF_EPS;
        trans *= 1.0 - alpha + TRANSMITTANCE_EPS as f32;
        total += weight;
        cdf[k + 1] = weight;
    }
    let inv_total = 1.0 / total;
    let mut acc = 0.0f32;
    for c in cdf[1..].iter_mut() {
        acc += *c * inv_total;
        *c = acc;
    }
}

/// Deterministic inverse-CDF sampling at u_j = linspace(0.5/m, 1 − 0.5/m, m), linear inside each bin.
fn invert_cdf(bins: &[f32], cdf: &[f32], out: &mut [f32]) {
    let (n, m) = (cdf.len(), out.len());
    let mut above = 0usize;
    for (j, sample) in out.iter_mut().enumerate() {
        let u = if m > 1 {
            0.5 / m as f32 + (1.0 - 1.0 / m as f32) * (j as f32 / (m - 1) as f32)
        } else {
            0.5
        };
        // searchsorted(right = true): the first index whose CDF exceeds u; u ascends, so the search resumes.
        while above < n && cdf[above] <= u {
            above += 1;
        }
        let below = above.saturating_sub(1);
        let hi = above.min(n - 1);
        let step = cdf[hi] - cdf[below];
        let denom = if step < CDF_STEP_MIN { 1.0 } else { step };
        let frac = (u - cdf[below]) / denom;
        *sample = bins[below] + frac * (bins[hi] - bins[below]);
    }
}

/// Merges two sorted lists per ray (`na` and `nb` entries) into `merged` (`na + nb` per ray) and records where each
/// entry came from in `source`: i < na is a[i], otherwise b[i − na]. Ties keep a first.
pub fn merge_sorted(
    na: usize,
    nb: usize,
    a: &[f32],
    b: &[f32],
    merged: &mut [f32],
    source: &mut [u32],
) {
    let nm = na + nb;
    for (((a_ray, b_ray), m_ray), s_ray) in a
        .chunks_exact(na)
        .zip(b.chunks_exact(nb))
        .zip(merged.chunks_exact_mut(nm))
        .zip(source.chunks_exact_mut(nm))
    {
        let (mut i, mut j) = (0usize, 0usize);
        for (m, s) in m_ray.iter_mut().zip(s_ray.iter_mut()) {
            if j >= nb || (i < na && a_ray[i] <= b_ray[j]) {
                *m = a_ray[i];
                *s = i as u32;
                i += 1;
            } else {
                *m = b_ray[j];
                *s = (na + j) as u32;
                j += 1;
            }
        }
    }
}

/// Reorders values that belong to the two inputs of [`merge_sorted`] the same way: out[i] = a or b at source[i].
pub fn gather_merged<T: Copy>(
    na: usize,
    nb: usize,
    a: &[T],
    b: &[T],
    source: &[u32],
    out: &mut [T],
) {
    let nm = na + nb;
    for (((a_ray, b_ray), s_ray), o_ray) in a
        .chunks_exact(na)
        .zip(b.chunks_exact(nb))
        .zip(source.chunks_exact(nm))
        .zip(out.chunks_exact_mut(nm))
    {
        for (o, &s) in o_ray.iter_mut().zip(s_ray) {
            let s = s as usize;
            *o = if s < na { a_ray[s] } else { b_ray[s - na] };
        }
    }
}

/// Buffers for the whole NeuS up-sampling loop over one batch (or one rayon chunk) of rays, reused across
/// iterations: they grow to the largest batch seen and are never shrunk.
#[derive(Default)]
pub struct HierarchicalSampler {
    t: Vec<f32>,
    sdf: Vec<f32>,
    t_new: Vec<f32>,
    sdf_new: Vec<f32>,
    points: Vec<[f32; 3]>,
    source: Vec<u32>,
}

impl HierarchicalSampler {
    /// Runs `steps` up-sampling steps of `per_step` new samples each on the `n` sorted samples `t` (with their `sdf`)
    /// of every ray, at inv_s = 64·2^i, calling `eval_sdf(points, out)` for the new points after every step
    /// (METHOD.md §1.6; the reference skips the last step's). Returns the `n + steps·per_step` sorted t values per
    /// ray and the SDF at each.
    #[allow(clippy::too_many_arguments)]
    pub fn run(
        &mut self,
        n: usize,
        steps: u32,
        per_step: usize,
        origins: &[[f32; 3]],
        dirs: &[[f32; 3]],
        t: &[f32],
        sdf: &[f32],
        mut eval_sdf: impl FnMut(&[[f32; 3]], &mut [f32]),
    ) -> (&[f32], &[f32]) {
        let rays = origins.len();
        let total = n + steps as usize * per_step;
        for buf in [&mut self.t, &mut self.sdf] {
            buf.resize(2 * rays * total, 0.0);
        }
        self.t_new.resize(rays * per_step, 0.0);
        self.sdf_new.resize(rays * per_step, 0.0);
        self.points.resize(rays * per_step, [0.0; 3]);
        self.source.resize(rays * total, 0);
        // Ping-pong halves of t/sdf: [0, rays·total) and [rays·total, 2·rays·total).
        let half = rays * total;
        self.t[..rays * n].copy_from_slice(t);
        self.sdf[..rays * n].copy_from_slice(sdf);
        let (mut cur, mut count) = (0usize, n);
        for step in 0..steps {
            let (t_cur, f_cur) = (
                &self.t[cur..cur + rays * count],
                &self.sdf[cur..cur + rays * count],
            );
            let t_new = &mut self.t_new[..];
            upsample_step(
                count,
                per_step,
                origins,
                dirs,
                t_cur,
                f_cur,
                step_inv_s(step),
                t_new,
            );
            let next = half - cur;
            let merged = count + per_step;
            let (lo, hi) = self.t.split_at_mut(half);
            let (src_t, dst_t) = if cur == 0 {
                (&lo[..], &mut hi[..])
            } else {
                (&hi[..], &mut lo[..])
            };
            let source = &mut self.source[..rays * merged];
            merge_sorted(
                count,
                per_step,
                &src_t[..rays * count],
                &self.t_new,
                &mut dst_t[..rays * merged],
                source,
            );
            sample_points(per_step, origins, dirs, &self.t_new, &mut self.points);
            eval_sdf(&self.points, &mut self.sdf_new);
            let (lo, hi) = self.sdf.split_at_mut(half);
            let (src_f, dst_f) = if cur == 0 {
                (&lo[..], &mut hi[..])
            } else {
                (&hi[..], &mut lo[..])
            };
            gather_merged(
                count,
                per_step,
                &src_f[..rays * count],
                &self.sdf_new,
                source,
                &mut dst_f[..rays * merged],
            );
            cur = next;
            count = merged;
        }
        (
            &self.t[cur..cur + rays * count],
            &self.sdf[cur..cur + rays * count],
        )
    }
}

/// The SDF at each section midpoint (see [`crate::render::sphere::sections`]) interpolated from the values at the
/// samples: the mean of the section's two ends, and the last sample's value for the last section (it lies at the far
/// end of the chord, where nothing is rendered). This is the value NeuS's own up-sampler gives a section.
pub fn midpoint_sdf(n: usize, sdf: &[f32], out: &mut [f32]) {
    for (f_ray, out_ray) in sdf.chunks_exact(n).zip(out.chunks_exact_mut(n)) {
        for k in 0..n {
            out_ray[k] = if k + 1 < n {
                0.5 * (f_ray[k] + f_ray[k + 1])
            } else {
                f_ray[k]
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::sphere::{near_far_unit_sphere, uniform_samples};

    /// Sphere of radius 0.5 at the origin, negative inside.
    fn sphere_sdf(p: [f32; 3]) -> f32 {
        (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - 0.5
    }

    #[test]
    fn four_steps_concentrate_new_samples_at_the_first_crossing() {
        let origins: [[f32; 3]; 3] = [[0.0, 0.0, -2.5], [0.1, 0.2, -2.4], [0.0, 0.3, 2.0]];
        let dirs = origins.map(|o| {
            let l = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]).sqrt();
            [-o[0] / l, -o[1] / l, -o[2] / l]
        });
        let (rays, n) = (origins.len(), 64);
        let (mut near, mut far) = (vec![0.0; rays], vec![0.0; rays]);
        near_far_unit_sphere(&origins, &dirs, &mut near, &mut far);
        let mut t = vec![0.0; rays * n];
        uniform_samples(n, &near, &far, Some(&[0.3, 0.7, 0.5]), &mut t);
        let mut points = vec![[0.0; 3]; rays * n];
        sample_points(n, &origins, &dirs, &t, &mut points);
        let sdf: Vec<f32> = points.iter().map(|&p| sphere_sdf(p)).collect();
        let mut sampler = HierarchicalSampler::default();
        let mut evaluated = 0;
        let (all, all_sdf) = sampler.run(n, 4, 16, &origins, &dirs, &t, &sdf, |p, out| {
            evaluated += 1;
            for (o, &p) in out.iter_mut().zip(p) {
                *o = sphere_sdf(p);
            }
        });
        let (all, all_sdf) = (all.to_vec(), all_sdf.to_vec());
        assert_eq!(evaluated, 4, "SDF evaluated after every step");
        assert_eq!(all.len(), rays * 128);
        let mut all_points = vec![[0.0; 3]; rays * 128];
        sample_points(128, &origins, &dirs, &all, &mut all_points);
        for (k, (p, f)) in all_points.iter().zip(&all_sdf).enumerate() {
            assert!(
                (sphere_sdf(*p) - f).abs() < 1e-5,
                "sample {k}: carried SDF {f} vs {}",
                sphere_sdf(*p)
            );
        }
        for ray in 0..rays {
            let t_ray = &all[ray * 128..(ray + 1) * 128];
            assert!(
                t_ray.windows(2).all(|w| w[0] <= w[1]),
                "ray {ray} not sorted"
            );
            // First crossing of the radius-0.5 sphere along a ray towards the centre.
            let o = origins[ray];
            let dist = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]).sqrt();
            let crossing = dist - 0.5;
            // The 64 uniform samples are spaced 2/63 ≈ 0.032; the final step's samples must sit much closer.
            let near_count = t_ray
                .iter()
                .filter(|&&t| (t - crossing).abs() < 0.01)
                .count();
            assert!(
                near_count >= 32,
                "ray {ray}: only {near_count} samples within 0.01 of the crossing"
            );
        }
        // Last step alone (inv_s = 512): its 16 samples are the logistic quantiles 1/32..31/32 around the crossing,
        // ±ln(31)/512 ≈ ±0.0067, centred on it.
        let last_step_t = &sampler.t_new[..16];
        assert!(
            last_step_t.iter().all(|&t| (t - 2.0).abs() < 8e-3),
            "last step: {last_step_t:?}"
        );
        let centre = last_step_t.iter().sum::<f32>() / 16.0;
        assert!((centre - 2.0).abs() < 1e-3, "last step centred at {centre}");
    }

    #[test]
    fn section_weights_follow_the_min_cos_and_clip_rules() {
        // An SDF dip that reaches 0.02 without crossing, sampled every 0.1 inside the sphere.
        let t = [0.0f32, 0.1, 0.2, 0.3, 0.4];
        let f = [0.3f32, 0.1, 0.02, 0.1, 0.3];
        let mut cdf = [0.0; 5];
        section_cdf([0.0, 0.0, -0.2], [0.0, 0.0, 1.0], &t, &f, 64.0, &mut cdf);
        // Raw slopes (Δf/(0.1 + 1e-5)) −2, −0.8, +0.8, +2; after min with the previous one and the clip to ≤ 0:
        // −2, −2, −0.8, 0. Section 2 keeps a falling estimate thanks to the min rule.
        let slope = |df: f64| df / (0.1 + 1e-5);
        let cos = [slope(-0.2), slope(-0.2), slope(-0.08), 0.0];
        let sigmoid = |x: f64| 1.0 / (1.0 + (-64.0 * x).exp());
        let (mut trans, mut weights) = (1.0, [0.0f64; 4]);
        for k in 0..4 {
            let mid = 0.5 * (f[k] + f[k + 1]) as f64;
            let (prev, next) = (sigmoid(mid - cos[k] * 0.05), sigmoid(mid + cos[k] * 0.05));
            let alpha = (prev - next + 1e-5) / (prev + 1e-5);
            weights[k] = alpha * trans + 1e-5;
            trans *= 1.0 - alpha + 1e-7;
        }
        let total: f64 = weights.iter().sum();
        let mut acc = 0.0;
        for k in 0..4 {
            acc += weights[k] / total;
            assert!(
                (cdf[k + 1] as f64 - acc).abs() < 1e-5,
                "cdf[{}] = {} vs {acc}",
                k + 1,
                cdf[k + 1]
            );
        }
        assert!(
            weights[2] > 1e-3,
            "the min-cos rule gives the rising section a real weight"
        );
    }

    #[test]
    fn midpoint_sdf_is_exact_for_a_field_linear_along_the_ray() {
        let t = [[0.0f32, 0.1, 0.25, 0.3], [1.0, 1.5, 1.6, 2.0]].concat();
        let f: Vec<f32> = t.iter().map(|&t| 0.4 - 0.8 * t).collect();
        let (mut delta, mut mid) = ([0.0; 8], [0.0; 8]);
        crate::render::sphere::sections(4, &t, 0.05, &mut delta, &mut mid);
        let mut f_mid = [0.0; 8];
        midpoint_sdf(4, &f, &mut f_mid);
        for k in [0, 1, 2, 4, 5, 6] {
            assert!(
                (f_mid[k] - (0.4 - 0.8 * mid[k])).abs() < 1e-6,
                "section {k}"
            );
        }
        assert_eq!(
            (f_mid[3], f_mid[7]),
            (f[3], f[7]),
            "last sections take the last value"
        );
    }

    #[test]
    fn merge_keeps_order_and_gather_follows_it() {
        let (a, b) = ([0.0, 1.0, 3.0], [0.5, 3.0]);
        let (mut m, mut s) = ([0.0; 5], [0u32; 5]);
        merge_sorted(3, 2, &a, &b, &mut m, &mut s);
        assert_eq!(m, [0.0, 0.5, 1.0, 3.0, 3.0]);
        assert_eq!(s, [0, 3, 1, 2, 4]);
        let mut v = [0; 5];
        gather_merged(3, 2, &[10, 11, 12], &[20, 21], &s, &mut v);
        assert_eq!(v, [10, 20, 11, 12, 21]);
    }

    #[test]
    fn a_flat_weight_profile_gives_evenly_spread_samples() {
        // A ray that stays outside the sphere has cos = 0 everywhere: every section gets the same tiny alpha, so the
        // weights decay only through transmittance, which is ≈ 1: the samples are spread almost evenly.
        let n = 9;
        let t: Vec<f32> = (0..n).map(|k| k as f32).collect();
        let sdf = vec![5.0; n];
        let mut out = [0.0; 4];
        upsample_step(
            n,
            4,
            &[[0.0, 10.0, 0.0]],
            &[[1.0, 0.0, 0.0]],
            &t,
            &sdf,
            64.0,
            &mut out,
        );
        for (j, &x) in out.iter().enumerate() {
            let expected = 8.0 * (0.125 + 0.25 * j as f32);
            assert!((x - expected).abs() < 1e-3, "sample {j}: {x} vs {expected}");
        }
    }
}
