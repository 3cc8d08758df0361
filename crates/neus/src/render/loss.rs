//! Stage-1 losses (METHOD.md §1.9): values summed in f64, gradients accumulated into caller buffers.
//!
//! L = L_vol + L_surf + 0.1·L_eik + λ_mask·L_mask. Each `*_backward` takes `scale`, the factor this loss has in the
//! total (its weight times the upstream gradient), so the caller can pass the weights below.

use nn::Real;

use super::math::dot3;

/// Added to the mask sums that normalise the colour losses, ΣM + 1e-5 (METHOD.md §1.9).
pub const MASK_SUM_EPS: f64 = 1e-5;
/// λ_surf, the factor inside the surface colour loss |λ_surf(C_surf − C_gt)·M| (METHOD.md §1.9).
pub const SURFACE_LOSS_WEIGHT: f64 = 0.1;
/// Weight of the eikonal loss in L (METHOD.md §1.9).
pub const EIKONAL_WEIGHT: f64 = 0.1;
/// λ_mask of the "wmask" configuration (METHOD.md §1.9; 0 for "womask").
pub const MASK_LOSS_WEIGHT: f64 = 0.1;
/// Added to the count of samples with |x| < 1.2 that the eikonal mean divides by, as the reference code does.
pub const EIKONAL_COUNT_EPS: f64 = 1e-5;
/// Opacity is clipped to [1e-3, 1 − 1e-3] before the mask BCE (METHOD.md §1.9).
pub const OPACITY_CLIP: f64 = 1e-3;

/// Σ over included rays and channels of factor·|pred − target|·M, and the normaliser 1/(Σ_included M + 1e-5).
fn masked_l1<R: Real>(
    pred: &[[R; 3]],
    target: &[[R; 3]],
    mask: &[R],
    include: impl Fn(usize) -> bool,
) -> (f64, f64) {
    let (mut sum, mut mask_sum) = (0.0f64, 0.0f64);
    for (ray, ((p, t), &m)) in pred.iter().zip(target).zip(mask).enumerate() {
        if include(ray) {
            let m = m.to_f64();
            sum += (0..3).map(|ch| (p[ch] - t[ch]).to_f64().abs()).sum::<f64>() * m;
            mask_sum += m;
        }
    }
    (sum, 1.0 / (mask_sum + MASK_SUM_EPS))
}

fn masked_l1_backward<R: Real>(
    pred: &[[R; 3]],
    target: &[[R; 3]],
    mask: &[R],
    include: impl Fn(usize) -> bool,
    scale: f64,
    d_pred: &mut [[R; 3]],
) {
    let (_, norm) = masked_l1(pred, target, mask, &include);
    let k = R::from_f64(scale * norm);
    for (ray, (((p, t), &m), d)) in pred
        .iter()
        .zip(target)
        .zip(mask)
        .zip(d_pred.iter_mut())
        .enumerate()
    {
        if include(ray) {
            for ch in 0..3 {
                d[ch] += k * m * (p[ch] - t[ch]).abs_derivative();
            }
        }
    }
}

/// L_vol = Σ_rays Σ_rgb |C − C_gt|·M / (ΣM + 1e-5): L1 summed over channels, averaged over (masked) rays.
pub fn colour_l1_loss<R: Real>(pred: &[[R; 3]], target: &[[R; 3]], mask: &[R]) -> f64 {
    let (sum, norm) = masked_l1(pred, target, mask, |_| true);
    sum * norm
}

/// Backward of [`colour_l1_loss`] (sign(0) = 0), times `scale`, accumulated into `d_pred`.
pub fn colour_l1_backward<R: Real>(
    pred: &[[R; 3]],
    target: &[[R; 3]],
    mask: &[R],
    scale: f64,
    d_pred: &mut [[R; 3]],
) {
    masked_l1_backward(pred, target, mask, |_| true, scale, d_pred);
}

/// L_surf = Σ_{valid rays} Σ_rgb |λ_surf(C_surf − C_gt)·M| / (Σ_{valid} M + 1e-5) with λ_surf = 0.1; a ray is valid
/// when its bracket is `Some` (METHOD.md §1.8, §1.9).
pub fn surface_l1_loss<R: Real>(
    pred: &[[R; 3]],
    target: &[[R; 3]],
    mask: &[R],
    brackets: &[Option<u32>],
) -> f64 {
    let (sum, norm) = masked_l1(pred, target, mask, |r| brackets[r].is_some());
    SURFACE_LOSS_WEIGHT * sum * norm
}

/// Backward of [`surface_l1_loss`], times `scale`, accumulated into `d_pred`.
pub fn surface_l1_backward<R: Real>(
    pred: &[[R; 3]],
    target: &[[R; 3]],
    mask: &[R],
    brackets: &[Option<u32>],
    scale: f64,
    d_pred: &mut [[R; 3]],
) {
    masked_l1_backward(
        pred,
        target,
        mask,
        |r| brackets[r].is_some(),
        SURFACE_LOSS_WEIGHT * scale,
        d_pred,
    );
}

/// 1/(Σ relax + 1e-5), the eikonal normaliser.
fn eikonal_norm<R: Real>(relax: &[R]) -> f64 {
    1.0 / (relax.iter().map(|m| m.to_f64()).sum::<f64>() + EIKONAL_COUNT_EPS)
}

/// L_eik = mean over samples with |x| < 1.2 (`relax` is their 0/1 mask) of (|∇f| − 1)².
pub fn eikonal_loss<R: Real>(gradients: &[[R; 3]], relax: &[R]) -> f64 {
    let sum: f64 = gradients
        .iter()
        .zip(relax)
        .map(|(&g, &m)| {
            let err = dot3(g, g).sqrt() - R::ONE;
            (err * err * m).to_f64()
        })
        .sum();
    sum * eikonal_norm(relax)
}

/// Backward of [`eikonal_loss`]: dL/dg = 2(|g| − 1)·g/|g|·relax/(Σ relax + 1e-5), times `scale`, accumulated
/// (0 at g = 0).
pub fn eikonal_backward<R: Real>(
    gradients: &[[R; 3]],
    relax: &[R],
    scale: f64,
    d_gradients: &mut [[R; 3]],
) {
    let k = R::from_f64(2.0 * scale * eikonal_norm(relax));
    for ((&g, &m), d) in gradients.iter().zip(relax).zip(d_gradients.iter_mut()) {
        let len = dot3(g, g).sqrt();
        if len > R::ZERO {
            let f = k * m * (len - R::ONE) / len;
            for ch in 0..3 {
                d[ch] += f * g[ch];
            }
        }
    }
}

/// Unit vector of `g` and its length (zero vector and 0 for g = 0).
fn unit_and_length<R: Real>(g: [R; 3]) -> ([R; 3], R) {
    let len = dot3(g, g).sqrt();
    if len > R::ZERO {
        (g.map(|c| c / len), len)
    } else {
        ([R::ZERO; 3], R::ZERO)
    }
}

/// L_ns = mean over pairs (a, b) of |n_a − n_b|², n = ∇f/|∇f|: the normal-consistency loss between a surface
/// sample and a point a small offset away. It penalises normals that turn faster than the offset, which is what a
/// hash grid's high-frequency noise does, while a smooth surface of curvature κ pays only (κ·offset)².
pub fn normal_consistency_loss<R: Real>(gradients: &[[R; 3]], pairs: &[(u32, u32)]) -> f64 {
    let sum: f64 = pairs
        .iter()
        .map(|&(a, b)| {
            let (na, _) = unit_and_length(gradients[a as usize]);
            let (nb, _) = unit_and_length(gradients[b as usize]);
            let d = [na[0] - nb[0], na[1] - nb[1], na[2] - nb[2]];
            dot3(d, d).to_f64()
        })
        .sum();
    sum / pairs.len().max(1) as f64
}

/// Backward of [`normal_consistency_loss`], times `scale`, accumulated into `d_gradients`: with e = n_a − n_b,
/// dL/dg_a = 2(I − n_a n_aᵀ)e/|g_a|/P and dL/dg_b = −2(I − n_b n_bᵀ)e/|g_b|/P (0 at g = 0).
pub fn normal_consistency_backward<R: Real>(
    gradients: &[[R; 3]],
    pairs: &[(u32, u32)],
    scale: f64,
    d_gradients: &mut [[R; 3]],
) {
    let k = R::from_f64(2.0 * scale / pairs.len().max(1) as f64);
    for &(a, b) in pairs {
        let (na, la) = unit_and_length(gradients[a as usize]);
        let (nb, lb) = unit_and_length(gradients[b as usize]);
        let e = [na[0] - nb[0], na[1] - nb[1], na[2] - nb[2]];
        for (index, n, len, sign) in [(a, na, la, R::ONE), (b, nb, lb, -R::ONE)] {
            if len > R::ZERO {
                let ne = dot3(n, e);
                let d = &mut d_gradients[index as usize];
                for ch in 0..3 {
                    d[ch] += sign * k * (e[ch] - ne * n[ch]) / len;
                }
            }
        }
    }
}

/// L_mask = mean over rays of BCE(clip(opacity, 1e-3, 1 − 1e-3), M).
pub fn mask_bce_loss<R: Real>(opacity: &[R], mask: &[R]) -> f64 {
    let sum: f64 = opacity
        .iter()
        .zip(mask)
        .map(|(&o, &m)| {
            let (p, m) = (
                o.to_f64().clamp(OPACITY_CLIP, 1.0 - OPACITY_CLIP),
                m.to_f64(),
            );
            -(m * p.ln() + (1.0 - m) * (1.0 - p).ln())
        })
        .sum();
    sum / opacity.len().max(1) as f64
}

/// Backward of [`mask_bce_loss`], times `scale`, accumulated into `d_opacity` (0 where the clip is active).
pub fn mask_bce_backward<R: Real>(opacity: &[R], mask: &[R], scale: f64, d_opacity: &mut [R]) {
    let k = scale / opacity.len().max(1) as f64;
    for ((&o, &m), d) in opacity.iter().zip(mask).zip(d_opacity.iter_mut()) {
        let (p, m) = (o.to_f64(), m.to_f64());
        if (OPACITY_CLIP..=1.0 - OPACITY_CLIP).contains(&p) {
            *d += R::from_f64(k * (-m / p + (1.0 - m) / (1.0 - p)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::math::testing::{Uniform, assert_close, central_difference};

    const RAYS: usize = 6;

    fn colours(u: &mut Uniform) -> Vec<[f64; 3]> {
        (0..RAYS)
            .map(|_| [u.next(0.0, 1.0), u.next(0.0, 1.0), u.next(0.0, 1.0)])
            .collect()
    }

    #[test]
    fn colour_losses_match_their_definition_and_finite_differences() {
        let mut u = Uniform::new(21);
        let (pred, target) = (colours(&mut u), colours(&mut u));
        let mask = vec![1.0, 0.0, 1.0, 1.0, 0.0, 1.0];
        let brackets = vec![Some(3), Some(2), None, Some(5), Some(1), None];
        let direct: f64 = (0..RAYS)
            .map(|r| {
                (0..3)
                    .map(|c| (pred[r][c] - target[r][c]).abs())
                    .sum::<f64>()
                    * mask[r]
            })
            .sum();
        assert_close(
            colour_l1_loss(&pred, &target, &mask),
            direct / (4.0 + 1e-5),
            1e-12,
            "L_vol",
        );
        let direct_surf: f64 = [0, 3]
            .iter()
            .map(|&r| {
                (0..3)
                    .map(|c| 0.1 * (pred[r][c] - target[r][c]).abs())
                    .sum::<f64>()
            })
            .sum();
        assert_close(
            surface_l1_loss(&pred, &target, &mask, &brackets),
            direct_surf / (2.0 + 1e-5),
            1e-12,
            "L_surf",
        );
        let (mut d_vol, mut d_surf) = (vec![[0.0; 3]; RAYS], vec![[0.0; 3]; RAYS]);
        colour_l1_backward(&pred, &target, &mask, 2.0, &mut d_vol);
        surface_l1_backward(&pred, &target, &mask, &brackets, 2.0, &mut d_surf);
        for r in 0..RAYS {
            for c in 0..3 {
                let with = |x: f64| {
                    let mut p = pred.clone();
                    p[r][c] = x;
                    p
                };
                let fd = central_difference(
                    |x| 2.0 * colour_l1_loss(&with(x), &target, &mask),
                    pred[r][c],
                    1e-7,
                );
                assert_close(d_vol[r][c], fd, 1e-6, &format!("dL_vol/dC[{r}][{c}]"));
                let fd = central_difference(
                    |x| 2.0 * surface_l1_loss(&with(x), &target, &mask, &brackets),
                    pred[r][c],
                    1e-7,
                );
                assert_close(d_surf[r][c], fd, 1e-6, &format!("dL_surf/dC[{r}][{c}]"));
            }
        }
    }

    /// Checks the analytic gradient `d` of `loss` w.r.t. every component of `grads` by central differences.
    fn assert_gradients_match(
        grads: &[[f64; 3]],
        d: &[[f64; 3]],
        loss: impl Fn(&[[f64; 3]]) -> f64,
        what: &str,
    ) {
        for i in 0..grads.len() {
            for c in 0..3 {
                let fd = central_difference(
                    |x| {
                        let mut g = grads.to_vec();
                        g[i][c] = x;
                        loss(&g)
                    },
                    grads[i][c],
                    1e-7,
                );
                assert_close(d[i][c], fd, 1e-6, &format!("{what}[{i}][{c}]"));
            }
        }
    }

    #[test]
    fn eikonal_loss_is_zero_for_unit_gradients_and_matches_finite_differences() {
        let unit = [[0.6, 0.0, 0.8], [0.0, -1.0, 0.0]];
        assert!(eikonal_loss(&unit, &[1.0, 1.0]) < 1e-12);
        let mut u = Uniform::new(22);
        let grads: Vec<[f64; 3]> = (0..8)
            .map(|_| [u.next(-1.5, 1.5), u.next(-1.5, 1.5), u.next(-1.5, 1.5)])
            .collect();
        let relax = [1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0];
        let mut d = vec![[0.0; 3]; 8];
        eikonal_backward(&grads, &relax, 0.1, &mut d);
        assert_gradients_match(&grads, &d, |g| 0.1 * eikonal_loss(g, &relax), "dL_eik/dg");
        assert_eq!(
            d[2], [0.0; 3],
            "samples beyond |x| = 1.2 get no eikonal gradient"
        );
    }

    #[test]
    fn normal_consistency_is_zero_for_parallel_normals_and_matches_finite_differences() {
        let parallel = [[0.6, 0.0, 0.8], [1.2, 0.0, 1.6]];
        assert!(normal_consistency_loss(&parallel, &[(0, 1)]) < 1e-12);
        let opposite = [[0.0, 0.0, 1.0], [0.0, 0.0, -3.0]];
        assert_close(
            normal_consistency_loss(&opposite, &[(0, 1)]),
            4.0,
            1e-12,
            "opposite normals",
        );
        let mut u = Uniform::new(23);
        let grads: Vec<[f64; 3]> = (0..6)
            .map(|_| [u.next(-1.5, 1.5), u.next(-1.5, 1.5), u.next(-1.5, 1.5)])
            .collect();
        // Index 0 appears in two pairs, so accumulation is checked too.
        let pairs = [(0, 3), (1, 4), (2, 5), (0, 5)];
        let mut d = vec![[0.0; 3]; 6];
        normal_consistency_backward(&grads, &pairs, 0.3, &mut d);
        assert_gradients_match(
            &grads,
            &d,
            |g| 0.3 * normal_consistency_loss(g, &pairs),
            "dL_ns/dg",
        );
    }

    #[test]
    fn mask_bce_matches_finite_differences_and_clips() {
        let opacity = [0.2, 0.7, 0.99, 0.5, 1.0, 0.0];
        let mask = [0.0, 1.0, 1.0, 0.0, 1.0, 0.0];
        let loss = mask_bce_loss(&opacity, &mask);
        let direct =
            -(0.8f64.ln() + 0.7f64.ln() + 0.99f64.ln() + 0.5f64.ln() + (1.0 - 1e-3f64).ln() * 2.0)
                / 6.0;
        assert_close(loss, direct, 1e-12, "L_mask");
        let mut d = [0.0; 6];
        mask_bce_backward(&opacity, &mask, 1.0, &mut d);
        for i in 0..4 {
            let fd = central_difference(
                |x| {
                    let mut o = opacity;
                    o[i] = x;
                    mask_bce_loss(&o, &mask)
                },
                opacity[i],
                1e-7,
            );
            assert_close(d[i], fd, 1e-6, &format!("dL_mask/dopacity[{i}]"));
        }
        assert_eq!(&d[4..], &[0.0, 0.0], "no gradient through the clip");
    }
}
