//! Background composition of the "womask" configuration (METHOD.md §1.5, §1.7); forward and backward.
//!
//! Layout: per ray, the `n_in` inner samples (inside the ROI chord) come first and the `n_out` outside samples follow;
//! [`super::sphere::outside_samples`] puts every outside t beyond far + 1/N_s, so this concatenation is the sorted list
//! of all `n_in + n_out` samples whenever far > 0. The background field is evaluated at the midpoints of that merged
//! list (its own sections, [`super::sphere::sections`] over the merged t); the SDF alpha and colour cover the inner
//! samples. Inside the sphere the SDF values are used, outside the background values, then all samples are composited
//! with [`super::composite`].

use nn::Real;

use super::math::sigmoid;

/// Background alpha α = 1 − exp(−softplus(σ)·δ) of every sample (METHOD.md §1.5).
pub fn background_alpha_forward<R: Real>(sigma: &[R], delta: &[R], alpha: &mut [R]) {
    for ((a, &s), &d) in alpha.iter_mut().zip(sigma).zip(delta) {
        *a = R::ONE - (-s.softplus::<false>() * d).exp();
    }
}

/// Backward of [`background_alpha_forward`]: dL/dσ += dL/dα · exp(−softplus(σ)δ) · δ · sigmoid(σ).
pub fn background_alpha_backward<R: Real>(
    sigma: &[R],
    delta: &[R],
    d_alpha: &[R],
    d_sigma: &mut [R],
) {
    for (((ds, &s), &d), &g) in d_sigma.iter_mut().zip(sigma).zip(delta).zip(d_alpha) {
        *ds += g * (-s.softplus::<false>() * d).exp() * d * sigmoid(s);
    }
}

/// The merged per-sample alpha and colour (`n_in + n_out` per ray): inner sample k takes the SDF values where
/// `inside[k]` = 1 (|x| < 1 at its midpoint) and the background values where it is 0; outside samples take the
/// background values. `inside`, `sdf_alpha` and `sdf_colour` have `n_in` per ray; `bg_*` and the outputs `n_in + n_out`.
#[allow(clippy::too_many_arguments)]
pub fn merge_background_forward<R: Real>(
    n_in: usize,
    n_out: usize,
    inside: &[R],
    sdf_alpha: &[R],
    sdf_colour: &[[R; 3]],
    bg_alpha: &[R],
    bg_colour: &[[R; 3]],
    alpha: &mut [R],
    colour: &mut [[R; 3]],
) {
    let n = n_in + n_out;
    for ray in 0..alpha.len() / n.max(1) {
        for k in 0..n {
            let (i, m) = (ray * n_in + k, ray * n + k);
            if k < n_in {
                let w = inside[i];
                let wb = R::ONE - w;
                alpha[m] = sdf_alpha[i] * w + bg_alpha[m] * wb;
                for ch in 0..3 {
                    colour[m][ch] = sdf_colour[i][ch] * w + bg_colour[m][ch] * wb;
                }
            } else {
                alpha[m] = bg_alpha[m];
                colour[m] = bg_colour[m];
            }
        }
    }
}

/// Backward of [`merge_background_forward`]: routes dL/dα and dL/dc of the merged samples to the SDF and background
/// inputs (accumulated).
#[allow(clippy::too_many_arguments)]
pub fn merge_background_backward<R: Real>(
    n_in: usize,
    n_out: usize,
    inside: &[R],
    d_alpha: &[R],
    d_colour: &[[R; 3]],
    d_sdf_alpha: &mut [R],
    d_sdf_colour: &mut [[R; 3]],
    d_bg_alpha: &mut [R],
    d_bg_colour: &mut [[R; 3]],
) {
    let n = n_in + n_out;
    for ray in 0..d_alpha.len() / n.max(1) {
        for k in 0..n {
            let (i, m) = (ray * n_in + k, ray * n + k);
            let (w, wb) = if k < n_in {
                (inside[i], R::ONE - inside[i])
            } else {
                (R::ZERO, R::ONE)
            };
            if k < n_in {
                d_sdf_alpha[i] += d_alpha[m] * w;
            }
            d_bg_alpha[m] += d_alpha[m] * wb;
            for ch in 0..3 {
                if k < n_in {
                    d_sdf_colour[i][ch] += d_colour[m][ch] * w;
                }
                d_bg_colour[m][ch] += d_colour[m][ch] * wb;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::composite::{composite_backward, composite_forward};
    use crate::render::math::testing::{Uniform, assert_close, central_difference};

    const N_IN: usize = 5;
    const N_OUT: usize = 3;
    const N: usize = N_IN + N_OUT;

    struct Case {
        inside: Vec<f64>,
        sdf_alpha: Vec<f64>,
        sdf_colour: Vec<[f64; 3]>,
        sigma: Vec<f64>,
        delta: Vec<f64>,
        bg_colour: Vec<[f64; 3]>,
        d_colour: [f64; 3],
    }

    fn case() -> Case {
        let mut u = Uniform::new(11);
        let mut col = || [u.next(0.0, 1.0), u.next(0.0, 1.0), u.next(0.0, 1.0)];
        let sdf_colour = (0..N_IN).map(|_| col()).collect();
        let bg_colour = (0..N).map(|_| col()).collect();
        let mut u = Uniform::new(12);
        Case {
            inside: vec![0.0, 1.0, 1.0, 1.0, 0.0],
            sdf_alpha: (0..N_IN).map(|_| u.next(0.0, 0.8)).collect(),
            sdf_colour,
            sigma: (0..N).map(|_| u.next(-3.0, 3.0)).collect(),
            delta: (0..N).map(|_| u.next(0.01, 0.5)).collect(),
            bg_colour,
            d_colour: [0.3, -0.7, 0.5],
        }
    }

    /// dC·C of the merged composite as a function of SDF alpha and background σ.
    fn loss(c: &Case, sdf_alpha: &[f64], sigma: &[f64]) -> f64 {
        let mut bg_alpha = vec![0.0; N];
        background_alpha_forward(sigma, &c.delta, &mut bg_alpha);
        let (mut alpha, mut colour) = (vec![0.0; N], vec![[0.0; 3]; N]);
        let (inside, sdf_colour, bg_colour) = (&c.inside, &c.sdf_colour, &c.bg_colour);
        merge_background_forward(
            N_IN,
            N_OUT,
            inside,
            sdf_alpha,
            sdf_colour,
            &bg_alpha,
            bg_colour,
            &mut alpha,
            &mut colour,
        );
        let (mut t, mut w, mut out, mut op) = (vec![0.0; N], vec![0.0; N], [[0.0; 3]], [0.0]);
        composite_forward(N, &alpha, &colour, &mut t, &mut w, &mut out, &mut op);
        (0..3).map(|i| c.d_colour[i] * out[0][i]).sum()
    }

    #[test]
    fn background_merge_backward_matches_finite_differences() {
        let c = case();
        let mut bg_alpha = vec![0.0; N];
        background_alpha_forward(&c.sigma, &c.delta, &mut bg_alpha);
        let (mut alpha, mut colour) = (vec![0.0; N], vec![[0.0; 3]; N]);
        merge_background_forward(
            N_IN,
            N_OUT,
            &c.inside,
            &c.sdf_alpha,
            &c.sdf_colour,
            &bg_alpha,
            &c.bg_colour,
            &mut alpha,
            &mut colour,
        );
        assert_eq!(
            alpha[0], bg_alpha[0],
            "outside the sphere the background alpha is used"
        );
        assert_eq!(
            alpha[2], c.sdf_alpha[2],
            "inside the sphere the SDF alpha is used"
        );
        let (mut t, mut w, mut out, mut op) = (vec![0.0; N], vec![0.0; N], [[0.0; 3]], [0.0]);
        composite_forward(N, &alpha, &colour, &mut t, &mut w, &mut out, &mut op);
        let (mut da, mut dc) = (vec![0.0; N], vec![[0.0; 3]; N]);
        composite_backward(
            N,
            &alpha,
            &colour,
            &t,
            &[c.d_colour],
            &[0.0],
            &mut da,
            &mut dc,
        );
        let (mut d_sdf_alpha, mut d_sdf_colour) = (vec![0.0; N_IN], vec![[0.0; 3]; N_IN]);
        let (mut d_bg_alpha, mut d_bg_colour) = (vec![0.0; N], vec![[0.0; 3]; N]);
        merge_background_backward(
            N_IN,
            N_OUT,
            &c.inside,
            &da,
            &dc,
            &mut d_sdf_alpha,
            &mut d_sdf_colour,
            &mut d_bg_alpha,
            &mut d_bg_colour,
        );
        let mut d_sigma = vec![0.0; N];
        background_alpha_backward(&c.sigma, &c.delta, &d_bg_alpha, &mut d_sigma);
        for i in 0..N_IN {
            let numeric = central_difference(
                |x| {
                    let mut a = c.sdf_alpha.clone();
                    a[i] = x;
                    loss(&c, &a, &c.sigma)
                },
                c.sdf_alpha[i],
                1e-6,
            );
            assert_close(
                d_sdf_alpha[i],
                numeric,
                1e-7,
                &format!("dL/d sdf alpha[{i}]"),
            );
        }
        for i in 0..N {
            let numeric = central_difference(
                |x| {
                    let mut s = c.sigma.clone();
                    s[i] = x;
                    loss(&c, &c.sdf_alpha, &s)
                },
                c.sigma[i],
                1e-6,
            );
            assert_close(d_sigma[i], numeric, 1e-7, &format!("dL/d sigma[{i}]"));
        }
        // Colour routing: the SDF colour of an outside-sphere sample gets nothing, the background colour all.
        assert_eq!(d_sdf_colour[0], [0.0; 3]);
        assert_eq!(d_bg_colour[0], dc[0]);
        assert_eq!(d_sdf_colour[1], dc[1]);
        assert_eq!(d_bg_colour[N_IN], dc[N_IN]);
    }

    #[test]
    fn outside_samples_follow_all_inner_samples_so_the_merged_list_is_a_concatenation() {
        use crate::render::sphere::{near_far_unit_sphere, outside_samples, uniform_samples};
        use crate::render::upsample::merge_sorted;
        let (origins, dirs) = ([[0.3f32, -0.2, -2.0]], [[0.0f32, 0.0, 1.0]]);
        let (mut near, mut far) = ([0.0], [0.0]);
        near_far_unit_sphere(&origins, &dirs, &mut near, &mut far);
        let (mut t_in, mut t_out) = ([0.0; 64], [0.0; 32]);
        // The largest jitter puts the last inner sample at far + 1/64, as close to the outside samples as it gets.
        uniform_samples(64, &near, &far, Some(&[0.999_999]), &mut t_in);
        outside_samples(32, 64, &far, Some(&[0.0; 32]), &mut t_out);
        let (mut merged, mut source) = ([0.0; 96], [0u32; 96]);
        merge_sorted(64, 32, &t_in, &t_out, &mut merged, &mut source);
        assert!(
            source.iter().enumerate().all(|(i, &s)| s as usize == i),
            "merge reordered: {source:?}"
        );
        assert!(t_out[0] > t_in[63] + 0.05);
    }
}
