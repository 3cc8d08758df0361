//! The render kernels chained as the stage-1 trainer chains them, on analytic fields.

use neus::render::alpha::{
    InvS, neus_alpha_backward, neus_alpha_forward, true_cos_backward, true_cos_forward,
};
use neus::render::background::{background_alpha_forward, merge_background_forward};
use neus::render::composite::{composite_backward, composite_forward};
use neus::render::loss::{
    EIKONAL_WEIGHT, MASK_LOSS_WEIGHT, colour_l1_backward, colour_l1_loss, eikonal_backward,
    eikonal_loss, mask_bce_backward, mask_bce_loss, surface_l1_backward, surface_l1_loss,
};
use neus::render::sphere::{
    ROI_RADIUS, last_section_length, near_far_unit_sphere, outside_samples, radius_mask,
    sample_points, sections, uniform_samples,
};
use neus::render::surface::{
    interpolated_crossing, surface_blend_backward, surface_blend_forward, surface_brackets,
};
use neus::render::upsample::HierarchicalSampler;

const RADIUS: f32 = 0.5;
const FIELD_COLOUR: [f32; 3] = [0.2, 0.5, 0.8];

fn sphere_sdf(p: [f32; 3]) -> f32 {
    (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - RADIUS
}

fn normalised(v: [f32; 3]) -> [f32; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / l, v[1] / l, v[2] / l]
}

/// Rays of the sphere tests after sampling, up-sampling and the NeuS alpha of the analytic sphere SDF.
struct SphereRays {
    origins: Vec<[f32; 3]>,
    dirs: Vec<[f32; 3]>,
    far: Vec<f32>,
    t: Vec<f32>,
    mid: Vec<f32>,
    sdf: Vec<f32>,
    alpha: Vec<f32>,
}

const N_UNIFORM: usize = 64;
const N_INNER: usize = 128;

/// Rays from 2.5 units away aimed at points at lateral offsets 0 … 0.75 from the centre: the first four hit the
/// radius-0.5 sphere, the last two miss it.
const OFFSETS: [f32; 6] = [0.0, 0.15, 0.3, 0.4, 0.62, 0.75];

fn sphere_rays() -> SphereRays {
    let offsets = OFFSETS;
    let origins: Vec<[f32; 3]> = offsets.iter().map(|_| [0.0, 0.0, -2.5]).collect();
    let dirs: Vec<[f32; 3]> = offsets.iter().map(|&x| normalised([x, 0.0, 2.5])).collect();
    let (rays, n0) = (offsets.len(), N_UNIFORM);
    let (mut near, mut far) = (vec![0.0; rays], vec![0.0; rays]);
    near_far_unit_sphere(&origins, &dirs, &mut near, &mut far);
    let mut t0 = vec![0.0; rays * n0];
    let jitter: Vec<f32> = (0..rays).map(|r| (r as f32 * 0.37).fract()).collect();
    uniform_samples(n0, &near, &far, Some(&jitter), &mut t0);
    let mut p0 = vec![[0.0; 3]; rays * n0];
    sample_points(n0, &origins, &dirs, &t0, &mut p0);
    let f0: Vec<f32> = p0.iter().map(|&p| sphere_sdf(p)).collect();
    let mut sampler = HierarchicalSampler::default();
    let t = sampler
        .run(n0, 4, 16, &origins, &dirs, &t0, &f0, |p, out| {
            out.iter_mut().zip(p).for_each(|(o, &p)| *o = sphere_sdf(p));
        })
        .0
        .to_vec();
    let n = N_INNER;
    let (mut delta, mut mid) = (vec![0.0; rays * n], vec![0.0; rays * n]);
    sections(n, &t, last_section_length(n0), &mut delta, &mut mid);
    let mut points = vec![[0.0; 3]; rays * n];
    sample_points(n, &origins, &dirs, &mid, &mut points);
    let sdf: Vec<f32> = points.iter().map(|&p| sphere_sdf(p)).collect();
    let grads: Vec<[f32; 3]> = points.iter().map(|&p| normalised(p)).collect();
    let mut cos = vec![0.0; rays * n];
    true_cos_forward(n, &dirs, &grads, &mut cos);
    // v = 0.6 gives inv_s = e⁶ ≈ 403, a sharp but not degenerate surface.
    let inv_s = InvS::from_variance(0.6f32);
    let mut alpha = vec![0.0; rays * n];
    neus_alpha_forward(&sdf, &cos, &delta, inv_s.value, 1.0, &mut alpha);
    SphereRays {
        origins,
        dirs,
        far,
        t,
        mid,
        sdf,
        alpha,
    }
}

#[test]
fn analytic_sphere_renders_opaque_with_the_field_colour_and_misses_stay_empty() {
    let SphereRays {
        origins,
        dirs,
        mid,
        sdf,
        alpha,
        ..
    } = sphere_rays();
    let (rays, n) = (OFFSETS.len(), N_INNER);
    let colour = vec![FIELD_COLOUR; rays * n];
    let (mut trans, mut weights) = (vec![0.0; rays * n], vec![0.0; rays * n]);
    let (mut rendered, mut opacity) = (vec![[0.0; 3]; rays], vec![0.0; rays]);
    composite_forward(
        n,
        &alpha,
        &colour,
        &mut trans,
        &mut weights,
        &mut rendered,
        &mut opacity,
    );
    let mut inside = vec![0.0; rays * n];
    radius_mask(n, &origins, &dirs, &mid, ROI_RADIUS, &mut inside);
    let mut brackets = vec![None; rays];
    surface_brackets(n, &sdf, &inside, &mut brackets);
    let mut t_star = vec![None; rays];
    interpolated_crossing(n, &brackets, &mid, &sdf, &mut t_star);
    let bracket_colour = vec![FIELD_COLOUR; 2 * rays];
    let (mut trans_in, mut surface) = (vec![0.0; rays * n], vec![[0.0; 3]; rays]);
    surface_blend_forward(
        n,
        &brackets,
        &alpha,
        &inside,
        &bracket_colour,
        &mut trans_in,
        &mut surface,
    );
    for ray in 0..rays {
        let d = dirs[ray];
        // Distance from the centre to the ray (the origin is on the z axis, 2.5 from the centre).
        let closest = 2.5 * (d[0] * d[0] + d[1] * d[1]).sqrt();
        if closest < RADIUS {
            assert!(opacity[ray] > 0.99, "ray {ray}: opacity {}", opacity[ray]);
            for ch in 0..3 {
                assert!(
                    (rendered[ray][ch] - FIELD_COLOUR[ch]).abs() < 0.01,
                    "ray {ray}: colour {:?}",
                    rendered[ray]
                );
                assert!(
                    (surface[ray][ch] - FIELD_COLOUR[ch]).abs() < 1e-5,
                    "ray {ray}: surface {:?}",
                    surface[ray]
                );
            }
            let along = 2.5 * d[2];
            let exact = along - (RADIUS * RADIUS - closest * closest).sqrt();
            let found = t_star[ray].expect("a hitting ray has a bracket");
            assert!(
                (found - exact).abs() < 2e-3,
                "ray {ray}: t* {found} vs {exact}"
            );
        } else {
            assert!(
                opacity[ray] < 0.01,
                "ray {ray} misses but has opacity {}",
                opacity[ray]
            );
            assert_eq!(brackets[ray], None, "ray {ray} misses but has a bracket");
        }
    }
}

#[test]
fn womask_composition_shows_the_background_around_an_opaque_sphere() {
    let SphereRays {
        origins,
        dirs,
        far,
        t,
        mid,
        alpha,
        ..
    } = sphere_rays();
    let (rays, n_out) = (OFFSETS.len(), 32);
    let n_all = N_INNER + n_out;
    let mut t_out = vec![0.0; rays * n_out];
    outside_samples(n_out, N_UNIFORM, &far, None, &mut t_out);
    // Inner samples first, then the outside ones: the sorted merged list (see `background`).
    let t_all: Vec<f32> = (0..rays)
        .flat_map(|r| {
            t[r * N_INNER..(r + 1) * N_INNER]
                .iter()
                .chain(&t_out[r * n_out..(r + 1) * n_out])
        })
        .copied()
        .collect();
    let (mut delta_all, mut mid_all) = (vec![0.0; rays * n_all], vec![0.0; rays * n_all]);
    sections(
        n_all,
        &t_all,
        last_section_length(N_UNIFORM),
        &mut delta_all,
        &mut mid_all,
    );
    // A uniform background medium of density softplus(−4) ≈ 0.018 with a constant colour: thin over the few
    // hundredths of a unit of inner chord outside the ROI, opaque over the outside samples' ~1000 units.
    let background = [0.9f32, 0.1, 0.3];
    let mut bg_alpha = vec![0.0; rays * n_all];
    background_alpha_forward(&vec![-4.0; rays * n_all], &delta_all, &mut bg_alpha);
    let mut inside = vec![0.0; rays * N_INNER];
    radius_mask(N_INNER, &origins, &dirs, &mid, ROI_RADIUS, &mut inside);
    let (mut merged_alpha, mut merged_colour) =
        (vec![0.0; rays * n_all], vec![[0.0; 3]; rays * n_all]);
    merge_background_forward(
        N_INNER,
        n_out,
        &inside,
        &alpha,
        &vec![FIELD_COLOUR; rays * N_INNER],
        &bg_alpha,
        &vec![background; rays * n_all],
        &mut merged_alpha,
        &mut merged_colour,
    );
    let (mut trans, mut weights) = (vec![0.0; rays * n_all], vec![0.0; rays * n_all]);
    let (mut rendered, mut opacity) = (vec![[0.0; 3]; rays], vec![0.0; rays]);
    composite_forward(
        n_all,
        &merged_alpha,
        &merged_colour,
        &mut trans,
        &mut weights,
        &mut rendered,
        &mut opacity,
    );
    for ray in 0..rays {
        // The outside samples reach ~1000·far, so every ray ends up opaque.
        assert!(opacity[ray] > 0.999, "ray {ray}: opacity {}", opacity[ray]);
        let expected = if ray < 4 { FIELD_COLOUR } else { background };
        for ch in 0..3 {
            assert!(
                (rendered[ray][ch] - expected[ch]).abs() < 0.01,
                "ray {ray}: colour {:?}, expected {expected:?}",
                rendered[ray]
            );
        }
    }
}

/// Everything the chained loss depends on, in f64.
#[derive(Clone)]
struct Batch {
    sdf: Vec<f64>,
    grads: Vec<[f64; 3]>,
    v: f64,
}

const N: usize = 12;
const RAYS: usize = 3;

struct Fixed {
    dirs: Vec<[f64; 3]>,
    delta: Vec<f64>,
    inside: Vec<f64>,
    relax: Vec<f64>,
    colour: Vec<[f64; 3]>,
    bracket_colour: Vec<[f64; 3]>,
    target: Vec<[f64; 3]>,
    mask: Vec<f64>,
}

fn fixed() -> Fixed {
    let s = |k: usize| ((k * 7919) % 1000) as f64 / 1000.0;
    let mut inside = vec![1.0; RAYS * N];
    inside[0] = 0.0;
    inside[N - 1] = 0.0;
    let mut relax = vec![1.0; RAYS * N];
    relax[2 * N] = 0.0;
    Fixed {
        dirs: vec![[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, -0.8, 0.6]],
        delta: (0..RAYS * N).map(|k| 0.01 + 0.02 * s(k)).collect(),
        inside,
        relax,
        colour: (0..RAYS * N)
            .map(|k| [s(k + 1), s(k + 2), s(k + 3)])
            .collect(),
        bracket_colour: (0..2 * RAYS)
            .map(|k| [s(k + 11), s(k + 12), s(k + 13)])
            .collect(),
        target: (0..RAYS)
            .map(|k| [s(k + 21), s(k + 22), s(k + 23)])
            .collect(),
        mask: vec![1.0, 1.0, 0.0],
    }
}

/// L = L_vol + L_surf + 0.1·L_eik + 0.1·L_mask of one batch.
fn total_loss(x: &Fixed, b: &Batch) -> f64 {
    let mut cos = vec![0.0; RAYS * N];
    true_cos_forward(N, &x.dirs, &b.grads, &mut cos);
    let mut alpha = vec![0.0; RAYS * N];
    neus_alpha_forward(
        &b.sdf,
        &cos,
        &x.delta,
        InvS::from_variance(b.v).value,
        0.7,
        &mut alpha,
    );
    let (mut trans, mut w, mut c, mut op) = (
        vec![0.0; RAYS * N],
        vec![0.0; RAYS * N],
        vec![[0.0; 3]; RAYS],
        vec![0.0; RAYS],
    );
    composite_forward(N, &alpha, &x.colour, &mut trans, &mut w, &mut c, &mut op);
    let mut brackets = vec![None; RAYS];
    surface_brackets(N, &b.sdf, &x.inside, &mut brackets);
    let (mut trans_in, mut surf) = (vec![0.0; RAYS * N], vec![[0.0; 3]; RAYS]);
    surface_blend_forward(
        N,
        &brackets,
        &alpha,
        &x.inside,
        &x.bracket_colour,
        &mut trans_in,
        &mut surf,
    );
    colour_l1_loss(&c, &x.target, &x.mask)
        + surface_l1_loss(&surf, &x.target, &x.mask, &brackets)
        + EIKONAL_WEIGHT * eikonal_loss(&b.grads, &x.relax)
        + MASK_LOSS_WEIGHT * mask_bce_loss(&op, &x.mask)
}

#[test]
fn chained_backward_matches_finite_differences_of_the_total_loss() {
    let x = fixed();
    // SDF profiles crossing zero inside the chord, kept away from 0 so that no bracket moves under the step.
    let sdf: Vec<f64> = (0..RAYS * N)
        .map(|k| {
            let (ray, j) = (k / N, (k % N) as f64);
            let f = 0.05 - 0.012 * j * (1.0 + 0.2 * ray as f64) + 0.003 * (j * 1.3).sin();
            if f.abs() < 2e-3 { f + 4e-3 } else { f }
        })
        .collect();
    let grads: Vec<[f64; 3]> = (0..RAYS * N)
        .map(|k| {
            let d = x.dirs[k / N];
            let a = k as f64 * 0.7;
            [
                -d[0] * 1.1 + 0.2 * a.sin(),
                -d[1] * 0.9 + 0.2 * a.cos(),
                -d[2] * 1.05 + 0.1 * (2.0 * a).sin(),
            ]
        })
        .collect();
    let b = Batch {
        sdf,
        grads,
        v: 0.35,
    };

    // Forward, keeping what backward needs.
    let mut cos = vec![0.0; RAYS * N];
    true_cos_forward(N, &x.dirs, &b.grads, &mut cos);
    let inv_s = InvS::from_variance(b.v);
    let mut alpha = vec![0.0; RAYS * N];
    neus_alpha_forward(&b.sdf, &cos, &x.delta, inv_s.value, 0.7, &mut alpha);
    let (mut trans, mut w, mut c, mut op) = (
        vec![0.0; RAYS * N],
        vec![0.0; RAYS * N],
        vec![[0.0; 3]; RAYS],
        vec![0.0; RAYS],
    );
    composite_forward(N, &alpha, &x.colour, &mut trans, &mut w, &mut c, &mut op);
    let mut brackets = vec![None; RAYS];
    surface_brackets(N, &b.sdf, &x.inside, &mut brackets);
    assert!(
        brackets.iter().all(|b| b.is_some()),
        "every test ray should have a bracket: {brackets:?}"
    );
    let (mut trans_in, mut surf) = (vec![0.0; RAYS * N], vec![[0.0; 3]; RAYS]);
    surface_blend_forward(
        N,
        &brackets,
        &alpha,
        &x.inside,
        &x.bracket_colour,
        &mut trans_in,
        &mut surf,
    );

    // Backward, in the reverse order.
    let (mut d_c, mut d_surf, mut d_op) =
        (vec![[0.0; 3]; RAYS], vec![[0.0; 3]; RAYS], vec![0.0; RAYS]);
    colour_l1_backward(&c, &x.target, &x.mask, 1.0, &mut d_c);
    surface_l1_backward(&surf, &x.target, &x.mask, &brackets, 1.0, &mut d_surf);
    mask_bce_backward(&op, &x.mask, MASK_LOSS_WEIGHT, &mut d_op);
    let (mut d_alpha, mut d_colour, mut d_bracket_colour) = (
        vec![0.0; RAYS * N],
        vec![[0.0; 3]; RAYS * N],
        vec![[0.0; 3]; 2 * RAYS],
    );
    composite_backward(
        N,
        &alpha,
        &x.colour,
        &trans,
        &d_c,
        &d_op,
        &mut d_alpha,
        &mut d_colour,
    );
    let inside = &x.inside;
    surface_blend_backward(
        N,
        &brackets,
        &alpha,
        inside,
        &trans_in,
        &x.bracket_colour,
        &d_surf,
        &mut d_bracket_colour,
        &mut d_alpha,
    );
    let (mut d_sdf, mut d_cos, mut d_grads) = (
        vec![0.0; RAYS * N],
        vec![0.0; RAYS * N],
        vec![[0.0; 3]; RAYS * N],
    );
    let d_v = neus_alpha_backward(
        &b.sdf, &cos, &x.delta, inv_s, 0.7, &d_alpha, &mut d_sdf, &mut d_cos,
    );
    true_cos_backward(N, &x.dirs, &d_cos, &mut d_grads);
    eikonal_backward(&b.grads, &x.relax, EIKONAL_WEIGHT, &mut d_grads);

    let h = 1e-7;
    let fd = |perturb: &dyn Fn(&mut Batch, f64)| {
        let (mut plus, mut minus) = (b.clone(), b.clone());
        perturb(&mut plus, h);
        perturb(&mut minus, -h);
        (total_loss(&x, &plus) - total_loss(&x, &minus)) / (2.0 * h)
    };
    let close = |analytic: f64, numeric: f64, what: String| {
        let scale = 1.0f64.max(analytic.abs()).max(numeric.abs());
        assert!(
            (analytic - numeric).abs() <= 1e-5 * scale,
            "{what}: analytic {analytic} vs finite difference {numeric}"
        );
    };
    let mut nonzero = 0;
    for i in 0..RAYS * N {
        let numeric = fd(&|b, e| b.sdf[i] += e);
        close(d_sdf[i], numeric, format!("dL/df[{i}]"));
        nonzero += usize::from(d_sdf[i].abs() > 1e-6);
        for (ch, &analytic) in d_grads[i].iter().enumerate() {
            let numeric = fd(&|b, e| b.grads[i][ch] += e);
            close(analytic, numeric, format!("dL/dg[{i}][{ch}]"));
        }
    }
    assert!(
        nonzero > RAYS * N / 2,
        "the SDF gradient should reach most samples, reached {nonzero}"
    );
    close(d_v, fd(&|b, e| b.v += e), "dL/dv".into());
}
