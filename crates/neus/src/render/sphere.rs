//! Ray geometry against the unit-sphere region of interest and sample placement along rays (METHOD.md §0, §1.6, §1.7).
//!
//! Layout used by all render kernels: a batch of rays; per-ray values are one entry per ray, per-sample values are
//! `n` consecutive entries per ray (row-major), 3-vectors are `[f32; 3]`.

/// Half the chord length of a ray through the ROI: near/far are t_mid ∓ 1 (METHOD.md §0).
pub const HALF_CHORD: f32 = 1.0;
/// Radius of the region of interest; samples inside it use the SDF (METHOD.md §0, §1.7).
pub const ROI_RADIUS: f32 = 1.0;
/// Radius within which samples count for the eikonal loss (METHOD.md §1.9: |x| < 1.2).
pub const EIKONAL_RADIUS: f32 = 1.2;
/// Span over which the single per-ray jitter moves the uniform samples: t += (u − 0.5)·2/N_s (METHOD.md §1.6 step 1).
const JITTER_SPAN: f32 = 2.0;
/// First outside-sample coordinate s: linspace(1e-3, 1 − 1/(N_out + 1), N_out) (METHOD.md §1.6 step 4).
const OUTSIDE_FIRST_S: f32 = 1e-3;

/// near/far of each ray: t_mid = −(o·d)/(d·d), near = t_mid − 1, far = t_mid + 1, no clamping (METHOD.md §0).
pub fn near_far_unit_sphere(
    origins: &[[f32; 3]],
    dirs: &[[f32; 3]],
    near: &mut [f32],
    far: &mut [f32],
) {
    for (((o, d), near), far) in origins
        .iter()
        .zip(dirs)
        .zip(near.iter_mut())
        .zip(far.iter_mut())
    {
        let od = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
        let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        let t_mid = -od / dd;
        *near = t_mid - HALF_CHORD;
        *far = t_mid + HALF_CHORD;
    }
}

/// The `n` uniform samples per ray, t_k = near + (far − near)·k/(n − 1) (a linspace with both ends), each ray shifted
/// by one offset (u − 0.5)·2/n when `jitter` gives u ∈ [0, 1) per ray (training), unshifted when it is `None`.
pub fn uniform_samples(n: usize, near: &[f32], far: &[f32], jitter: Option<&[f32]>, t: &mut [f32]) {
    let step_scale = if n > 1 { 1.0 / (n - 1) as f32 } else { 0.0 };
    for (ray, t_ray) in t.chunks_exact_mut(n).enumerate() {
        let offset = jitter.map_or(0.0, |u| (u[ray] - 0.5) * JITTER_SPAN / n as f32);
        let (lo, span) = (near[ray] + offset, far[ray] - near[ray]);
        for (k, t) in t_ray.iter_mut().enumerate() {
            *t = lo + span * (k as f32 * step_scale);
        }
    }
}

/// The `n_out` background samples per ray beyond the sphere (METHOD.md §1.6 step 4): s = linspace(1e-3, 1 − 1/(n_out+1),
/// n_out), stratified inside the cells between midpoints when `jitter` gives one u ∈ [0, 1) per sample, then
/// t = far/flip(s) + 1/n_uniform (ascending, from ≈1.03·far to ≈1000·far).
pub fn outside_samples(
    n_out: usize,
    n_uniform: usize,
    far: &[f32],
    jitter: Option<&[f32]>,
    t_out: &mut [f32],
) {
    let last_s = 1.0 - 1.0 / (n_out as f32 + 1.0);
    let s_at = |j: usize| {
        if n_out > 1 {
            OUTSIDE_FIRST_S + (last_s - OUTSIDE_FIRST_S) * (j as f32 / (n_out - 1) as f32)
        } else {
            OUTSIDE_FIRST_S
        }
    };
    let offset = 1.0 / n_uniform as f32;
    for (ray, t_ray) in t_out.chunks_exact_mut(n_out).enumerate() {
        for (i, t) in t_ray.iter_mut().enumerate() {
            // Output i is s index j = n_out − 1 − i (the flip), so t ascends.
            let j = n_out - 1 - i;
            let s = match jitter {
                None => s_at(j),
                Some(u) => {
                    let lower = if j == 0 {
                        s_at(0)
                    } else {
                        0.5 * (s_at(j - 1) + s_at(j))
                    };
                    let upper = if j + 1 == n_out {
                        s_at(j)
                    } else {
                        0.5 * (s_at(j) + s_at(j + 1))
                    };
                    lower + (upper - lower) * u[ray * n_out + j]
                }
            };
            *t = far[ray] / s + offset;
        }
    }
}

/// Length of the last section of a ray, which has no next sample: 2/N_s with N_s the uniform count (METHOD.md §1.7).
pub fn last_section_length(n_uniform: usize) -> f32 {
    JITTER_SPAN / n_uniform as f32
}

/// Section lengths δ_k = t_{k+1} − t_k (the last one `last_delta`) and sample positions mid_k = t_k + δ_k/2, where the
/// fields are evaluated (METHOD.md §1.7).
pub fn sections(n: usize, t: &[f32], last_delta: f32, delta: &mut [f32], mid: &mut [f32]) {
    for ((t_ray, delta_ray), mid_ray) in t
        .chunks_exact(n)
        .zip(delta.chunks_exact_mut(n))
        .zip(mid.chunks_exact_mut(n))
    {
        for k in 0..n {
            let d = if k + 1 < n {
                t_ray[k + 1] - t_ray[k]
            } else {
                last_delta
            };
            delta_ray[k] = d;
            mid_ray[k] = t_ray[k] + 0.5 * d;
        }
    }
}

/// The points o + t·d of every sample.
pub fn sample_points(
    n: usize,
    origins: &[[f32; 3]],
    dirs: &[[f32; 3]],
    t: &[f32],
    points: &mut [[f32; 3]],
) {
    for (ray, (t_ray, p_ray)) in t
        .chunks_exact(n)
        .zip(points.chunks_exact_mut(n))
        .enumerate()
    {
        let (o, d) = (origins[ray], dirs[ray]);
        for (p, &t) in p_ray.iter_mut().zip(t_ray) {
            *p = [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
        }
    }
}

/// 1.0 where the sample point o + t·d lies strictly inside the ball of `radius`, else 0.0; a multiplicative mask
/// (ROI_RADIUS for the inside-sphere rule, EIKONAL_RADIUS for the eikonal loss).
pub fn radius_mask(
    n: usize,
    origins: &[[f32; 3]],
    dirs: &[[f32; 3]],
    t: &[f32],
    radius: f32,
    mask: &mut [f32],
) {
    let r2 = radius * radius;
    for (ray, (t_ray, m_ray)) in t.chunks_exact(n).zip(mask.chunks_exact_mut(n)).enumerate() {
        let (o, d) = (origins[ray], dirs[ray]);
        let oo = o[0] * o[0] + o[1] * o[1] + o[2] * o[2];
        let od = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
        let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        for (m, &t) in m_ray.iter_mut().zip(t_ray) {
            let dist2 = oo + t * (2.0 * od + t * dd);
            *m = if dist2 < r2 { 1.0 } else { 0.0 };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_far_is_a_chord_of_length_two_centred_on_the_closest_point() {
        let origins = [[0.0, 0.0, -3.0], [0.5, 2.0, -4.0]];
        let s = (1.0f32 + 4.0).sqrt();
        let dirs = [[0.0, 0.0, 1.0], [0.0, -2.0 / s, 1.0 / s]];
        let (mut near, mut far) = ([0.0; 2], [0.0; 2]);
        near_far_unit_sphere(&origins, &dirs, &mut near, &mut far);
        assert!((near[0] - 2.0).abs() < 1e-6 && (far[0] - 4.0).abs() < 1e-6);
        // The closest point to the origin along ray 1 is at t_mid; check it is the minimiser of |o + t d|.
        let t_mid = 0.5 * (near[1] + far[1]);
        let dist = |t: f32| {
            let p = [
                origins[1][0] + t * dirs[1][0],
                origins[1][1] + t * dirs[1][1],
                origins[1][2] + t * dirs[1][2],
            ];
            (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()
        };
        assert!(dist(t_mid) < dist(t_mid + 1e-2) && dist(t_mid) < dist(t_mid - 1e-2));
        assert!((far[1] - near[1] - 2.0).abs() < 1e-6);
    }

    #[test]
    fn uniform_samples_are_a_linspace_shifted_by_one_offset_per_ray() {
        let (near, far) = ([1.0, 2.0], [3.0, 4.0]);
        let n = 64;
        let mut plain = vec![0.0; 2 * n];
        uniform_samples(n, &near, &far, None, &mut plain);
        assert_eq!(plain[0], 1.0);
        assert!((plain[n - 1] - 3.0).abs() < 1e-6);
        assert!((plain[1] - plain[0] - 2.0 / 63.0).abs() < 1e-6);
        let mut jittered = vec![0.0; 2 * n];
        uniform_samples(n, &near, &far, Some(&[1.0, 0.25]), &mut jittered);
        for k in 0..n {
            assert!((jittered[k] - plain[k] - 1.0 / 64.0).abs() < 1e-5);
            assert!((jittered[n + k] - plain[n + k] + 0.5 / 64.0).abs() < 1e-5);
        }
    }

    #[test]
    fn outside_samples_ascend_from_just_beyond_far_to_a_thousand_times_far() {
        let (n_out, far) = (32, [2.0f32]);
        let mut t = vec![0.0; n_out];
        outside_samples(n_out, 64, &far, None, &mut t);
        assert!((t[0] - (2.0 / (1.0 - 1.0 / 33.0) + 1.0 / 64.0)).abs() < 1e-5);
        assert!((t[n_out - 1] - (2.0 / 1e-3 + 1.0 / 64.0)).abs() < 1e-2);
        assert!(t.windows(2).all(|w| w[0] < w[1]));
        // Jitter of 0.5 everywhere keeps every sample inside its own stratum, so the order is kept.
        let mut jittered = vec![0.0; n_out];
        outside_samples(n_out, 64, &far, Some(&[0.5; 32]), &mut jittered);
        assert!(jittered.windows(2).all(|w| w[0] < w[1]));
        assert!(jittered[0] > far[0] && jittered[n_out - 1] < 2.0 / 1e-3 + 1.0);
    }

    #[test]
    fn sections_and_masks_follow_the_sample_positions() {
        let t = [0.0, 0.5, 1.5, 2.0];
        let (mut delta, mut mid) = ([0.0; 4], [0.0; 4]);
        sections(4, &t, last_section_length(64), &mut delta, &mut mid);
        assert_eq!(delta, [0.5, 1.0, 0.5, 2.0 / 64.0]);
        assert_eq!(mid[1], 1.0);
        let mut mask = [0.0; 4];
        radius_mask(
            4,
            &[[0.0, 0.0, -1.2]],
            &[[0.0, 0.0, 1.0]],
            &mid,
            ROI_RADIUS,
            &mut mask,
        );
        // mid = 0.25, 1.0, 1.75, 2.0 + 1/64 → z = −0.95, −0.2, 0.55, 0.8156.
        assert_eq!(mask, [1.0, 1.0, 1.0, 1.0]);
        radius_mask(
            4,
            &[[0.0, 0.0, -1.2]],
            &[[0.0, 0.0, 1.0]],
            &t,
            0.5,
            &mut mask,
        );
        assert_eq!(mask, [0.0, 0.0, 1.0, 0.0]);
        let mut points = [[0.0; 3]; 4];
        sample_points(4, &[[1.0, 0.0, 0.0]], &[[0.0, 2.0, 0.0]], &t, &mut points);
        assert_eq!(points[2], [1.0, 3.0, 0.0]);
    }
}
