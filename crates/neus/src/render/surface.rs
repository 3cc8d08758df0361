//! The stage-1 surface branch (METHOD.md §1.8): the two samples bracketing the first SDF sign change, their
//! inside-sphere-only volume weights, and the weight blend of their surface colours; forward and backward. Also the
//! interpolated zero crossing t* used by stages 2 and 3.
//!
//! The caller evaluates the surface colour heads at the two bracket samples of each valid ray; their colours are
//! stored two per ray (slot 2·ray for sample k* − 1, slot 2·ray + 1 for k*); slots of invalid rays are ignored.

use nn::Real;

use super::composite::{TRANSMITTANCE_EPS, weights_backward_ray};

/// Added to both blend weights w_a and w_b (METHOD.md §1.8 step 3).
pub const BLEND_WEIGHT_EPS: f64 = 1e-5;
/// Added to f_a − f_b in t* = (f_a t_b − f_b t_a)/(f_a − f_b + 1e-10) (METHOD.md §1.8, stages 2–3).
pub const CROSSING_EPS: f64 = 1e-10;
/// Surface colour of rays without a valid bracket; the reference fills them with ones and masks them out of the loss.
pub const NO_SURFACE_COLOUR: f64 = 1.0;

/// k* = the first sample with f < 0 on each ray, valid only when k* ≥ 1 and at least one sample of the ray lies inside
/// the unit sphere (`inside` is the 0/1 mask of the sample midpoints); `None` otherwise (METHOD.md §1.8 step 1).
pub fn surface_brackets<R: Real>(n: usize, sdf: &[R], inside: &[R], brackets: &mut [Option<u32>]) {
    for ((f_ray, in_ray), bracket) in sdf
        .chunks_exact(n)
        .zip(inside.chunks_exact(n))
        .zip(brackets.iter_mut())
    {
        let any_inside = in_ray.iter().any(|&m| m > R::ZERO);
        let first_negative = f_ray.iter().position(|&f| f < R::ZERO);
        *bracket = match first_negative {
            Some(k) if k >= 1 && any_inside => Some(k as u32),
            _ => None,
        };
    }
}

/// Blend weights (w_a + 1e-5, w_b + 1e-5) of one bracket from the inside-only alphas α_in = α·inside; writes T_in of
/// samples 0..=k* into `transmittance`.
#[inline]
fn bracket_weights<R: Real>(
    k_star: usize,
    alpha: &[R],
    inside: &[R],
    transmittance: &mut [R],
) -> (R, R) {
    let eps = R::from_f64(TRANSMITTANCE_EPS);
    let mut trans = R::ONE;
    for k in 0..=k_star {
        transmittance[k] = trans;
        trans *= R::ONE - alpha[k] * inside[k] + eps;
    }
    let w = |k| blend_weight(alpha, inside, transmittance, k);
    (w(k_star - 1), w(k_star))
}

/// w_in + 1e-5 of sample k, with w_in = α_k·inside_k·T_in,k.
#[inline]
fn blend_weight<R: Real>(alpha: &[R], inside: &[R], transmittance: &[R], k: usize) -> R {
    alpha[k] * inside[k] * transmittance[k] + R::from_f64(BLEND_WEIGHT_EPS)
}

/// C_surf = (w_a c_a + w_b c_b)/(w_a + w_b) of each valid ray (METHOD.md §1.8 step 3), [`NO_SURFACE_COLOUR`] elsewhere.
/// `alpha` is the SDF alpha of the `n` inner samples, `inside` their 0/1 inside-sphere mask; `transmittance`
/// (`n` per ray) receives the inside-only T that backward needs. Call it again with the diffuse or specular colours
/// for those images.
pub fn surface_blend_forward<R: Real>(
    n: usize,
    brackets: &[Option<u32>],
    alpha: &[R],
    inside: &[R],
    bracket_colour: &[[R; 3]],
    transmittance: &mut [R],
    out: &mut [[R; 3]],
) {
    for (ray, bracket) in brackets.iter().enumerate() {
        let Some(k) = *bracket else {
            out[ray] = [R::from_f64(NO_SURFACE_COLOUR); 3];
            continue;
        };
        let span = ray * n..(ray + 1) * n;
        let (w_a, w_b) = bracket_weights(
            k as usize,
            &alpha[span.clone()],
            &inside[span.clone()],
            &mut transmittance[span],
        );
        let (c_a, c_b) = (bracket_colour[2 * ray], bracket_colour[2 * ray + 1]);
        let inv = R::ONE / (w_a + w_b);
        out[ray] = [0, 1, 2].map(|ch| (w_a * c_a[ch] + w_b * c_b[ch]) * inv);
    }
}

/// Backward of [`surface_blend_forward`]: from dL/dC_surf per ray to dL/dc at both bracket samples and, through the
/// blend weights, to dL/dα of samples 0..=k* (accumulated; zero where `inside` is 0).
#[allow(clippy::too_many_arguments)]
pub fn surface_blend_backward<R: Real>(
    n: usize,
    brackets: &[Option<u32>],
    alpha: &[R],
    inside: &[R],
    transmittance: &[R],
    bracket_colour: &[[R; 3]],
    d_out: &[[R; 3]],
    d_bracket_colour: &mut [[R; 3]],
    d_alpha: &mut [R],
) {
    for (ray, bracket) in brackets.iter().enumerate() {
        let Some(k) = *bracket else { continue };
        let (b, a) = (k as usize, k as usize - 1);
        let base = ray * n;
        let (al, ins, tr) = (
            &alpha[base..base + n],
            &inside[base..base + n],
            &transmittance[base..base + n],
        );
        let (w_a, w_b) = (blend_weight(al, ins, tr, a), blend_weight(al, ins, tr, b));
        let (c_a, c_b, d) = (
            bracket_colour[2 * ray],
            bracket_colour[2 * ray + 1],
            d_out[ray],
        );
        let inv = R::ONE / (w_a + w_b);
        let (mut g_a, mut g_b) = (R::ZERO, R::ZERO);
        for ch in 0..3 {
            let blended = (w_a * c_a[ch] + w_b * c_b[ch]) * inv;
            d_bracket_colour[2 * ray][ch] += d[ch] * w_a * inv;
            d_bracket_colour[2 * ray + 1][ch] += d[ch] * w_b * inv;
            g_a += d[ch] * (c_a[ch] - blended) * inv;
            g_b += d[ch] * (c_b[ch] - blended) * inv;
        }
        let d_weight = |j: usize| {
            if j == b {
                g_b
            } else if j == a {
                g_a
            } else {
                R::ZERO
            }
        };
        let da = &mut d_alpha[base..base + n];
        weights_backward_ray(
            b + 1,
            |j| al[j] * ins[j],
            tr,
            d_weight,
            |j, g| da[j] += g * ins[j],
        );
    }
}

/// The linearly interpolated zero crossing t* = (f_a t_b − f_b t_a)/(f_a − f_b + 1e-10) between the bracket samples of
/// each valid ray (stages 2–3; `t` are the sample positions, i.e. the section midpoints); `None` for invalid rays.
pub fn interpolated_crossing(
    n: usize,
    brackets: &[Option<u32>],
    t: &[f32],
    sdf: &[f32],
    t_star: &mut [Option<f32>],
) {
    for (ray, (bracket, out)) in brackets.iter().zip(t_star.iter_mut()).enumerate() {
        *out = bracket.map(|k| {
            let (b, a) = (ray * n + k as usize, ray * n + k as usize - 1);
            (sdf[a] * t[b] - sdf[b] * t[a]) / (sdf[a] - sdf[b] + CROSSING_EPS as f32)
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::math::testing::{Uniform, assert_close, central_difference};

    const N: usize = 8;

    #[test]
    fn brackets_follow_the_validity_rules() {
        let sdf = [
            [0.3, 0.2, 0.1, -0.1, -0.2, 0.1, -0.3, 0.2f32], // first negative at 3
            [-0.3, -0.2, 0.1, 0.1, 0.2, 0.1, 0.3, 0.2],     // starts inside: k* = 0 is invalid
            [0.3, 0.2, 0.1, 0.1, 0.2, 0.1, 0.3, 0.0],       // no f < 0 (0 is not negative)
            [0.3, 0.2, 0.1, -0.1, -0.2, 0.1, -0.3, 0.2], // crossing but no sample inside the sphere
        ]
        .concat();
        let mut inside = vec![1.0f32; 4 * N];
        inside[3 * N..].fill(0.0);
        let mut brackets = [Some(99); 4];
        surface_brackets(N, &sdf, &inside, &mut brackets);
        assert_eq!(brackets, [Some(3), None, None, None]);
        let t: Vec<f32> = (0..4 * N).map(|k| (k % N) as f32 * 0.5).collect();
        let mut t_star = [Some(0.0); 4];
        interpolated_crossing(N, &brackets, &t, &sdf, &mut t_star);
        // f goes 0.1 → −0.1 between t = 1.0 and 1.5: the crossing is halfway.
        assert!((t_star[0].unwrap() - 1.25).abs() < 1e-6);
        assert_eq!(t_star[1], None);
    }

    struct Case {
        brackets: Vec<Option<u32>>,
        alpha: Vec<f64>,
        inside: Vec<f64>,
        colour: Vec<[f64; 3]>,
        d_out: Vec<[f64; 3]>,
    }

    fn case() -> Case {
        let mut u = Uniform::new(5);
        let rays = 3;
        let mut inside = vec![1.0; rays * N];
        inside[0] = 0.0; // ray 0 enters the sphere at sample 1
        inside[2 * N + 4] = 0.0; // an outside sample before k* on ray 2
        Case {
            brackets: vec![Some(4), None, Some(6)],
            alpha: (0..rays * N).map(|_| u.next(0.05, 0.7)).collect(),
            inside,
            colour: (0..2 * rays)
                .map(|_| [u.next(0.0, 1.0), u.next(0.0, 1.0), u.next(0.0, 1.0)])
                .collect(),
            d_out: (0..rays)
                .map(|_| [u.next(-1.0, 1.0), u.next(-1.0, 1.0), u.next(-1.0, 1.0)])
                .collect(),
        }
    }

    fn loss(c: &Case, alpha: &[f64], colour: &[[f64; 3]]) -> f64 {
        let rays = c.brackets.len();
        let (mut t, mut out) = (vec![0.0; rays * N], vec![[0.0; 3]; rays]);
        surface_blend_forward(N, &c.brackets, alpha, &c.inside, colour, &mut t, &mut out);
        (0..rays)
            .filter(|&r| c.brackets[r].is_some())
            .map(|r| (0..3).map(|i| c.d_out[r][i] * out[r][i]).sum::<f64>())
            .sum()
    }

    #[test]
    fn blend_backward_matches_finite_differences_in_colours_and_alphas() {
        let c = case();
        let rays = c.brackets.len();
        let (mut t, mut out) = (vec![0.0; rays * N], vec![[0.0; 3]; rays]);
        surface_blend_forward(
            N,
            &c.brackets,
            &c.alpha,
            &c.inside,
            &c.colour,
            &mut t,
            &mut out,
        );
        assert_eq!(out[1], [1.0; 3]);
        let (mut dc, mut da) = (vec![[0.0; 3]; 2 * rays], vec![0.0; rays * N]);
        surface_blend_backward(
            N,
            &c.brackets,
            &c.alpha,
            &c.inside,
            &t,
            &c.colour,
            &c.d_out,
            &mut dc,
            &mut da,
        );
        for i in 0..rays * N {
            let numeric = central_difference(
                |x| {
                    let mut a = c.alpha.clone();
                    a[i] = x;
                    loss(&c, &a, &c.colour)
                },
                c.alpha[i],
                1e-6,
            );
            assert_close(da[i], numeric, 1e-7, &format!("dL/dalpha[{i}]"));
        }
        assert_eq!(da[7], 0.0, "samples behind k* do not influence the blend");
        assert_eq!(
            da[0], 0.0,
            "outside-sphere samples do not influence the blend"
        );
        for i in 0..2 * rays {
            for ch in 0..3 {
                let numeric = central_difference(
                    |x| {
                        let mut col = c.colour.clone();
                        col[i][ch] = x;
                        loss(&c, &c.alpha, &col)
                    },
                    c.colour[i][ch],
                    1e-6,
                );
                assert_close(dc[i][ch], numeric, 1e-7, &format!("dL/dc[{i}][{ch}]"));
            }
        }
    }

    #[test]
    fn blend_of_equal_colours_is_that_colour() {
        let alpha = [0.1f64, 0.2, 0.9, 0.5];
        let (mut t, mut out) = ([0.0; 4], [[0.0; 3]]);
        let colour = [[0.2, 0.4, 0.6]; 2];
        surface_blend_forward(4, &[Some(2)], &alpha, &[1.0; 4], &colour, &mut t, &mut out);
        for ch in 0..3 {
            assert!((out[0][ch] - colour[0][ch]).abs() < 1e-12);
        }
    }
}
