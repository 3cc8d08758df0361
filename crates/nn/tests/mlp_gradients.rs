//! Central finite-difference checks (f64) of the MLP backward, for every activation, skip and weight norm.

use nn::{Activation, Mlp, MlpConfig, MlpInit, MlpWorkspace};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

const STEP: f64 = 1e-6;
const TOLERANCE: f64 = 1e-6;

/// Loss L = Σ c_i·y_i with fixed random weights c, so dL/dy = c.
fn loss(mlp: &Mlp, params: &[f64], x: &[f64], c: &[f64], ws: &mut MlpWorkspace<f64>) -> f64 {
    let mut y = vec![0.0; c.len()];
    mlp.forward(params, x, &mut y, ws);
    y.iter().zip(c).map(|(a, b)| a * b).sum()
}

fn check(config: MlpConfig, points: usize) {
    let mlp = Mlp::new(config.clone()).unwrap();
    let mut rng = Pcg64::seed_from_u64(7);
    let params: Vec<f64> = mlp
        .init_params(MlpInit::Default, &mut rng)
        .iter()
        .map(|&v| v as f64)
        .collect();
    let x: Vec<f64> = (0..points * mlp.input_dim())
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let c: Vec<f64> = (0..points * mlp.output_dim())
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let mut ws = MlpWorkspace::new();
    let mut y = vec![0.0; c.len()];
    mlp.forward(&params, &x, &mut y, &mut ws);
    let mut grads = vec![0.0; params.len()];
    let mut dx = vec![0.0; x.len()];
    mlp.backward(&params, &x, &c, &mut grads, Some(&mut dx), &mut ws);
    let fd = |v: &[f64], i: usize, is_param: bool, ws: &mut MlpWorkspace<f64>| {
        let mut plus = v.to_vec();
        let mut minus = v.to_vec();
        plus[i] += STEP;
        minus[i] -= STEP;
        let (lp, lm) = if is_param {
            (
                loss(&mlp, &plus, &x, &c, ws),
                loss(&mlp, &minus, &x, &c, ws),
            )
        } else {
            (
                loss(&mlp, &params, &plus, &c, ws),
                loss(&mlp, &params, &minus, &c, ws),
            )
        };
        (lp - lm) / (2.0 * STEP)
    };
    for i in (0..params.len())
        .step_by((params.len() / 40).max(1))
        .chain([params.len() - 1])
    {
        let want = fd(&params, i, true, &mut ws);
        assert!(
            (grads[i] - want).abs() < TOLERANCE * (1.0 + want.abs()),
            "{config:?}: param {i}: {} vs {want}",
            grads[i]
        );
    }
    for i in (0..x.len()).step_by((x.len() / 30).max(1)) {
        let want = fd(&x, i, false, &mut ws);
        assert!(
            (dx[i] - want).abs() < TOLERANCE * (1.0 + want.abs()),
            "{config:?}: input {i}: {} vs {want}",
            dx[i]
        );
    }
}

#[test]
fn every_activation_matches_finite_differences() {
    let activations = [
        Activation::None,
        Activation::Relu,
        Activation::LeakyRelu { slope: 0.1 },
        Activation::Softplus { beta: 10.0 },
        Activation::Sigmoid,
    ];
    for hidden in activations {
        for output in [Activation::None, Activation::Sigmoid] {
            let config = MlpConfig {
                input_dim: 5,
                layer_widths: vec![19, 7, 3],
                hidden_activation: hidden,
                output_activation: output,
                skip_layer: None,
                weight_norm: false,
            };
            check(config, 37);
        }
    }
}

#[test]
fn skip_and_weight_norm_match_finite_differences() {
    for weight_norm in [false, true] {
        let config = MlpConfig::neus(
            9,
            24,
            4,
            5,
            Some(2),
            Activation::Softplus { beta: 100.0 },
            weight_norm,
        );
        check(config, 300);
    }
}

#[test]
fn f32_kernels_agree_with_f64() {
    let config = MlpConfig::neus(
        39,
        64,
        4,
        17,
        Some(2),
        Activation::Softplus { beta: 100.0 },
        true,
    );
    let mlp = Mlp::new(config).unwrap();
    let mut rng = Pcg64::seed_from_u64(3);
    let p32 = mlp.init_params(
        MlpInit::Geometric {
            radius: 0.5,
            raw_dims: 3,
        },
        &mut rng,
    );
    let p64: Vec<f64> = p32.iter().map(|&v| v as f64).collect();
    let n = 333;
    let x32: Vec<f32> = (0..n * 39).map(|_| rng.random_range(-1.0..1.0)).collect();
    let x64: Vec<f64> = x32.iter().map(|&v| v as f64).collect();
    let (mut y32, mut y64) = (vec![0.0f32; n * 17], vec![0.0f64; n * 17]);
    mlp.forward(&p32, &x32, &mut y32, &mut MlpWorkspace::new());
    mlp.forward(&p64, &x64, &mut y64, &mut MlpWorkspace::new());
    for (a, b) in y32.iter().zip(&y64) {
        assert!((*a as f64 - b).abs() < 1e-4 * (1.0 + b.abs()), "{a} vs {b}");
    }
}

#[test]
fn geometric_init_is_a_sphere_sdf() {
    let config = MlpConfig::neus(
        39,
        256,
        8,
        1,
        Some(4),
        Activation::Softplus { beta: 100.0 },
        true,
    );
    let mlp = Mlp::new(config).unwrap();
    let params = mlp.init_params(
        MlpInit::Geometric {
            radius: 0.5,
            raw_dims: 3,
        },
        &mut Pcg64::seed_from_u64(1),
    );
    let mut ws = MlpWorkspace::new();
    let radii = [0.0f32, 0.3, 0.6, 0.9];
    let sdf_with_noise = |noise: f32, ws: &mut MlpWorkspace<f32>| {
        let mut points = vec![noise; radii.len() * 39];
        for (p, r) in radii.iter().enumerate() {
            points[p * 39..p * 39 + 3].copy_from_slice(&[0.0, -r, 0.0]);
        }
        let mut sdf = [0.0f32; 4];
        mlp.forward(&params, &points, &mut sdf, ws);
        sdf
    };
    let sdf = sdf_with_noise(0.0, &mut ws);
    // Encoding channels beyond xyz start switched off: their values must not change the output.
    assert_eq!(sdf, sdf_with_noise(0.3, &mut ws));
    assert!(
        sdf[0] < 0.0 && sdf[3] > 0.0,
        "inside negative, outside positive: {sdf:?}"
    );
    assert!(
        sdf.windows(2).all(|w| w[1] > w[0] + 0.05),
        "SDF grows with the radius: {sdf:?}"
    );
}

#[test]
fn backward_is_bit_identical_across_runs_for_a_thread_count() {
    let config = MlpConfig::neus(
        39,
        64,
        4,
        9,
        Some(2),
        Activation::Softplus { beta: 100.0 },
        true,
    );
    let mlp = Mlp::new(config).unwrap();
    let mut rng = Pcg64::seed_from_u64(17);
    let params = mlp.init_params(
        MlpInit::Geometric {
            radius: 0.5,
            raw_dims: 3,
        },
        &mut rng,
    );
    let n = 3000;
    let x: Vec<f32> = (0..n * 39).map(|_| rng.random_range(-1.0..1.0)).collect();
    let d_out: Vec<f32> = (0..n * 9).map(|_| rng.random_range(-1.0..1.0)).collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap();
    let run = || {
        pool.install(|| {
            let mut ws = MlpWorkspace::new();
            let mut y = vec![0.0f32; n * 9];
            let mut grads = vec![0.0f32; params.len()];
            mlp.forward(&params, &x, &mut y, &mut ws);
            mlp.backward(&params, &x, &d_out, &mut grads, None, &mut ws);
            // A second pass accumulates: the sum must be exactly twice the first (same order, same bits).
            let once = grads.clone();
            mlp.backward(&params, &x, &d_out, &mut grads, None, &mut ws);
            assert!(once.iter().zip(&grads).all(|(a, b)| 2.0 * a == *b));
            grads
        })
    };
    assert!(run() == run(), "gradients differ between identical runs");
}
