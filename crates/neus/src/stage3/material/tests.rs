//! The material field's gradient and initialisation tests.

use super::*;
use crate::config::Config;
use crate::sg::shade::SurfacePoint;
use crate::sg::testing::{assert_grad_close, central_diff};
use crate::sg::{Sg, V3};
use rand::SeedableRng;

fn field(
    preset: &str,
    parameterisation: MaterialParameterisation,
    view_independent: bool,
) -> (MaterialField, Vec<Parameter>) {
    let config = Config::preset(preset).unwrap();
    let mut material = config.stage3.material.clone();
    material.parameterisation = parameterisation;
    // not the default 0.08, so that a forgotten factor shows
    material.dielectric_f0_max = 0.3;
    material.initial_specular_albedo = None;
    // Small networks keep the finite-difference test fast; the code paths are those of the preset.
    material.brdf_hidden_width = 8;
    material.specular_hidden_width = 8;
    material.decoder_hidden_width = material.decoder_hidden_width.min(8);
    material.latent_dim = material.latent_dim.min(6);
    material.hash.log2_table = material.hash.log2_table.min(10);
    let mut params = Vec::new();
    let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
    let field = MaterialField::new(
        &material,
        view_independent,
        1e-3,
        1e-2,
        &mut params,
        &mut rng,
    )
    .unwrap();
    if let Some(g) = field.position.table() {
        for (i, v) in params[g].data.iter_mut().enumerate() {
            *v = ((i * 7919) % 1000) as f32 * 2e-4 - 0.1;
        }
    }
    (field, params)
}

/// Weights on a, r and the RGB specular albedo of each of `n` points, as shading adjoints.
fn weights(n: usize) -> Vec<MaterialGrad<f64>> {
    (0..n)
        .map(|i| {
            let w = |k: usize| 0.7 - 0.3 * ((3 * i + k) % 5) as f64;
            MaterialGrad {
                albedo: V3::new(w(0), w(1), w(2)),
                roughness: 0.5 - 0.8 * (i % 3) as f64,
                specular_albedo: V3::new(0.9 - 0.6 * (i % 4) as f64, w(4), -w(3)),
            }
        })
        .collect()
}

/// Σ w·(what the shading takes: a, r, RGB specular albedo) plus 0.3·KL, in f64.
fn weighted_loss(field: &MaterialField, data: &[&[f64]], points: &[f64], dirs: &[f64]) -> f64 {
    let mut ws = MaterialWorkspace::<f64>::default();
    field.forward_generic(data, points, dirs, &mut ws);
    let dot = |v: &[f64], w: &[f64]| v.iter().zip(w).map(|(a, b)| a * b).sum::<f64>();
    let w = weights(points.len() / 3);
    let flat = |f: fn(&MaterialGrad<f64>) -> V3<f64>| -> Vec<f64> {
        w.iter().flat_map(|g| f(g).to_array()).collect()
    };
    let wr: Vec<f64> = w.iter().map(|g| g.roughness).collect();
    0.3 * field.kl_loss(0.05, &ws)
        + dot(&ws.albedo, &flat(|g| g.albedo))
        + dot(&ws.roughness, &wr)
        + dot(&ws.specular_albedo, &flat(|g| g.specular_albedo))
}

#[test]
fn backward_matches_finite_differences_in_f64() {
    use MaterialParameterisation::{Grey, MetallicRoughness};
    let points = [0.1, -0.3, 0.5, -0.6, 0.2, 0.1, 0.3, 0.3, -0.7];
    let dirs = [0.0, 0.0, 1.0, 0.6, 0.0, 0.8, 0.0, -0.8, 0.6];
    for (preset, parameterisation, view_independent) in [
        ("fast", Grey, false),
        ("fast", Grey, true),
        ("paper", Grey, false),
        ("fast", MetallicRoughness, false),
        ("fast", MetallicRoughness, true),
        ("paper", MetallicRoughness, false),
    ] {
        let what = format!("{preset} {parameterisation:?}");
        let (field, params) = field(preset, parameterisation, view_independent);
        let data64: Vec<Vec<f64>> = params
            .iter()
            .map(|p| p.data.iter().map(|&v| f64::from(v)).collect())
            .collect();
        let mut grads: Vec<Vec<f64>> = data64.iter().map(|d| vec![0.0; d.len()]).collect();
        let data: Vec<&[f64]> = data64.iter().map(Vec::as_slice).collect();
        let mut ws = MaterialWorkspace::<f64>::default();
        field.forward_generic(&data, &points, &dirs, &mut ws);
        assert!(
            ws.roughness.iter().all(|r| (0.09..=0.99).contains(r)),
            "{what}"
        );
        let mut output_grads = OutputGrads::default();
        field.chain_shading(&ws, &weights(3), &mut output_grads);
        assert_eq!(
            output_grads.metallic.len(),
            if parameterisation == Grey { 0 } else { 3 }
        );
        {
            let mut tensors: Vec<TensorRefs<'_, f64>> = data64
                .iter()
                .zip(grads.iter_mut())
                .map(|(d, g)| TensorRefs {
                    data: d,
                    grad: g,
                    touched: None,
                })
                .collect();
            field.backward_generic(&mut tensors, &output_grads, 0.3, 0.05, &mut ws);
        }
        for (p, grad) in grads.iter().enumerate() {
            // Check the largest few entries and some others: all of a hash table would be slow.
            let mut order: Vec<usize> = (0..grad.len()).collect();
            order.sort_by(|&a, &b| grad[b].abs().total_cmp(&grad[a].abs()));
            let picked: Vec<usize> = order[..4.min(order.len())]
                .iter()
                .copied()
                .chain([grad.len() / 3, grad.len() - 1])
                .collect();
            for &idx in &picked {
                let h = 1e-6 * data64[p][idx].abs().max(1.0);
                let eval = |delta: f64| {
                    let mut moved = data64.clone();
                    moved[p][idx] += delta;
                    let refs: Vec<&[f64]> = moved.iter().map(Vec::as_slice).collect();
                    weighted_loss(&field, &refs, &points, &dirs)
                };
                let numeric = (eval(h) - eval(-h)) / (2.0 * h);
                assert_grad_close(
                    &[grad[idx]],
                    &[numeric],
                    1e-6,
                    &format!("{what} {}[{idx}]", params[p].name),
                );
            }
        }
    }
}

#[test]
fn shading_through_the_metallic_mapping_matches_finite_differences_in_f64() {
    use crate::sg::light::{decode_lobes, init_light_raw};
    use crate::sg::vec3::normalize;
    use crate::stage3::shading::{ShadingModel, render_point, render_point_backward};
    // The lobe of metallic–roughness: F₀ = 1 with the specular albedo setting it.
    let model = ShadingModel {
        lobe: crate::sg::ggx::LobeModel {
            fresnel_f0: 1.0,
            specular_albedo_sets_f0: true,
            ..crate::sg::ggx::LobeModel::default()
        },
        ..ShadingModel::default()
    };
    let raw: Vec<f64> = init_light_raw(8, 21, crate::sg::light::LightEncoding::Absolute)
        .expect("valid count")
        .iter()
        .enumerate()
        .map(|(i, &v)| f64::from(v) * if i % 7 >= 4 { 0.2 } else { 1.0 })
        .collect();
    let lights = decode_lobes(&raw, crate::sg::light::LightEncoding::Absolute);
    let visibility = [1.0, 0.7, 0.4, 0.0, 1.0, 0.9, 0.2, 0.5];
    let indirect = [Sg::new(
        normalize(V3::new(0.2, 0.3, 0.9)),
        6.0,
        V3::new(0.05, 0.08, 0.04),
    )];
    let w = V3::new(0.8, -0.5, 0.6);
    // (b, r, m, s_d)
    let point = |x: &[f64]| {
        let (albedo, f0) = metallic_forward([x[0], x[1], x[2]], x[4], x[5]);
        SurfacePoint {
            normal: normalize(V3::new(0.1, -0.2, 0.95)),
            view: normalize(V3::new(-0.3, 0.2, 0.9)),
            albedo: V3::from_array(albedo),
            roughness: x[3],
            specular_albedo: V3::from_array(f0),
        }
    };
    let render =
        |x: &[f64]| render_point(&point(x), &lights, &visibility, &indirect, &[1.0], model);
    for x in [
        [0.9, 0.7, 0.3, 0.3, 0.9, 0.04],
        [0.4, 0.5, 0.6, 0.5, 0.2, 0.06],
    ] {
        let out = render(&x);
        assert!(
            out.linear.to_array().iter().all(|&c| c > 0.0 && c < 1.0),
            "clamped: {out:?}"
        );
        let g = render_point_backward(
            &point(&x),
            &lights,
            &visibility,
            &indirect,
            &[1.0],
            model,
            &out,
            w,
            &mut vec![Sg::ZERO; lights.len()],
            &mut [Sg::ZERO; 1],
        );
        let (d_b, d_m, d_s) = metallic_backward(
            [x[0], x[1], x[2]],
            x[4],
            x[5],
            g.albedo.to_array(),
            g.specular_albedo.to_array(),
        );
        let analytic = [d_b[0], d_b[1], d_b[2], g.roughness, d_m, d_s];
        let numeric = central_diff(&x, |x| render(x).linear.dot(w));
        assert_grad_close(&analytic, &numeric, 1e-6, "shading d/(b, r, m, s_d)");
    }
}

#[test]
fn f32_forward_matches_the_generic_pass_and_stays_in_range() {
    let points = [[0.1f32, -0.3, 0.5], [-0.6, 0.2, 0.1]];
    let dirs = [[0.0f32, 0.0, 1.0], [0.6, 0.0, 0.8]];
    for parameterisation in [
        MaterialParameterisation::Grey,
        MaterialParameterisation::MetallicRoughness,
    ] {
        let (field, params) = field("fast", parameterisation, false);
        let mut out = MaterialSamples::default();
        let mut ws = MaterialWorkspace::default();
        field.forward(&params, &points, &dirs, &mut out, &mut ws);
        assert!(out.roughness.iter().all(|r| (0.09..=0.99).contains(r)));
        assert!(
            out.albedo
                .iter()
                .chain(&out.specular_albedo)
                .chain(&out.base_color)
                .flatten()
                .chain(&out.specular)
                .chain(&out.metallic)
                .all(|v| (0.0..1.0).contains(v))
        );
        let k = brdf_outputs(parameterisation);
        for (i, r) in out.roughness.iter().enumerate() {
            let row = &ws.brdf_out[k * i..k * (i + 1)];
            assert!((r - (0.9 * row[3] + 0.09)).abs() < 1e-7);
            assert_eq!(out.base_color[i], [row[0], row[1], row[2]]);
            let s = ws.specular_out[i];
            match parameterisation {
                MaterialParameterisation::Grey => {
                    assert_eq!(out.albedo[i], out.base_color[i]);
                    assert_eq!((out.specular[i], out.specular_albedo[i]), (s, [s; 3]));
                    assert!(out.metallic.is_empty());
                }
                MaterialParameterisation::MetallicRoughness => {
                    let (m, s_d) = (row[4], field.dielectric_f0_max * s);
                    assert_eq!((out.metallic[i], out.specular[i]), (m, s_d));
                    for (c, &b) in row[..3].iter().enumerate() {
                        assert!((out.albedo[i][c] - b * (1.0 - m)).abs() < 1e-7);
                        let f0 = (1.0 - m) * s_d + m * b;
                        assert!((out.specular_albedo[i][c] - f0).abs() < 1e-7);
                    }
                }
            }
        }
    }
}

#[test]
fn initial_roughness_and_specular_albedo_set_where_the_outputs_start() {
    let points: Vec<[f32; 3]> = (0..200)
        .map(|i| {
            let t = i as f32 * 0.37;
            [0.8 * t.sin(), 0.8 * (1.3 * t).cos(), 0.6 * (0.7 * t).sin()]
        })
        .collect();
    let dirs = vec![[0.0f32, 0.0, 1.0]; points.len()];
    let median = |v: &[f32]| {
        let mut v = v.to_vec();
        v.sort_by(f32::total_cmp);
        v[v.len() / 2]
    };
    for (preset, parameterisation) in [
        ("fast", MaterialParameterisation::Grey),
        ("paper", MaterialParameterisation::Grey),
        ("fast", MaterialParameterisation::MetallicRoughness),
        ("paper", MaterialParameterisation::MetallicRoughness),
    ] {
        let what = format!("{preset} {parameterisation:?}");
        let mut material = Config::preset(preset).unwrap().stage3.material;
        material.parameterisation = parameterisation;
        // the specular output's range: s ∈ (0, 1), s_d ∈ (0, 0.08)
        let range = match parameterisation {
            MaterialParameterisation::Grey => 1.0,
            MaterialParameterisation::MetallicRoughness => material.dielectric_f0_max,
        };
        let start = |material: &MaterialConfig| {
            let mut params = Vec::new();
            let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
            let field =
                MaterialField::new(material, false, 1e-3, 1e-2, &mut params, &mut rng).unwrap();
            let (mut out, mut ws) = (MaterialSamples::default(), MaterialWorkspace::default());
            field.forward(&params, &points, &dirs, &mut out, &mut ws);
            (
                median(&out.roughness),
                median(&out.specular) / range,
                out.metallic,
            )
        };
        material.initial_roughness = None;
        material.initial_specular_albedo = None;
        let (r_drawn, s_drawn, metallic) = start(&material);
        material.initial_roughness = Some(0.3);
        material.initial_specular_albedo = Some(0.1 * range);
        let (r, s, _) = start(&material);
        assert!((r - 0.3).abs() < 0.1, "{what}: roughness starts at {r}");
        assert!(
            (s - 0.1).abs() < 0.05,
            "{what}: specular output starts at {s} of its range"
        );
        assert!(
            r_drawn > 0.4 && s_drawn > 0.3,
            "{what}: drawn {r_drawn}, {s_drawn}"
        );
        if parameterisation == MaterialParameterisation::MetallicRoughness {
            let m = median(&metallic);
            assert!((m - INITIAL_METALLIC).abs() < 0.05, "{what}: metallic {m}");
        }
    }
}
