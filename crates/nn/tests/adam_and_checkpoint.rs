//! Adam against a straightforward reference (dense and lazy sparse), the schedule, and exact resume.

use nn::checkpoint;
use nn::{Activation, TensorView};
use nn::{
    Adam, AdamConfig, HashGrid, HashGridConfig, HashGridWorkspace, LrSchedule, Mlp, MlpConfig,
    MlpInit, MlpWorkspace, Parameter,
};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

fn flat_view(len: usize) -> Vec<TensorView> {
    vec![TensorView {
        name: "values".into(),
        shape: vec![len],
        offset: 0,
    }]
}

/// Textbook Adam in f64, one row at a time, with per-row step counts when `sparse`.
struct Reference {
    m: Vec<f64>,
    v: Vec<f64>,
    t: Vec<u64>,
}

impl Reference {
    fn step(&mut self, p: &mut [f64], g: &[f64], rows: &[bool], lr: f64, width: usize) {
        let (b1, b2, eps) = (0.9f64, 0.999f64, 1e-8f64);
        for (r, &touched) in rows.iter().enumerate() {
            if !touched {
                continue;
            }
            self.t[r] += 1;
            let t = self.t[r] as i32;
            for i in r * width..(r + 1) * width {
                self.m[i] = b1 * self.m[i] + (1.0 - b1) * g[i];
                self.v[i] = b2 * self.v[i] + (1.0 - b2) * g[i] * g[i];
                let m_hat = self.m[i] / (1.0 - b1.powi(t));
                let v_hat = self.v[i] / (1.0 - b2.powi(t));
                p[i] -= lr * m_hat / (v_hat.sqrt() + eps);
            }
        }
    }
}

fn compare_with_reference(sparse: bool) {
    let (rows, width, steps) = (50, 2, 100);
    let mut rng = Pcg64::seed_from_u64(9);
    let init: Vec<f32> = (0..rows * width)
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let lr = 1e-2;
    let mut param = if sparse {
        Parameter::sparse_rows("table", init.clone(), flat_view(rows * width), lr, width)
    } else {
        Parameter::dense("mlp", init.clone(), flat_view(rows * width), lr)
    };
    let mut params = vec![param.clone()];
    let schedule = LrSchedule {
        warmup_steps: 10,
        total_steps: steps,
        alpha: 0.05,
    };
    let mut adam = Adam::new(AdamConfig::default(), schedule, &params);
    let mut reference = Reference {
        m: vec![0.0; init.len()],
        v: vec![0.0; init.len()],
        t: vec![0; rows],
    };
    let mut p_ref: Vec<f64> = init.iter().map(|&v| v as f64).collect();
    for it in 0..steps {
        let g: Vec<f32> = (0..init.len())
            .map(|_| rng.random_range(-1.0..1.0))
            .collect();
        let touched: Vec<bool> = (0..rows)
            .map(|r| !sparse || (r + it as usize).is_multiple_of(3))
            .collect();
        param = params.pop().unwrap();
        for r in 0..rows {
            if touched[r] {
                param.grad[r * width..(r + 1) * width]
                    .copy_from_slice(&g[r * width..(r + 1) * width]);
                if let Some(t) = &mut param.touched {
                    t.flags[r] = 1;
                }
            }
        }
        params.push(param);
        let g64: Vec<f64> = g.iter().map(|&v| v as f64).collect();
        reference.step(
            &mut p_ref,
            &g64,
            &touched,
            lr as f64 * schedule.factor(it),
            width,
        );
        adam.step(&mut params).unwrap();
        assert!(
            params[0].grad.iter().all(|&g| g == 0.0),
            "the step clears the gradient"
        );
    }
    let worst = params[0]
        .data
        .iter()
        .zip(&p_ref)
        .map(|(a, b)| (*a as f64 - b).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-6,
        "sparse={sparse}: largest difference from the reference {worst}"
    );
    let moved = params[0]
        .data
        .iter()
        .zip(&init)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f32::max);
    assert!(moved > 0.1, "parameters moved: {moved}");
}

#[test]
fn dense_adam_matches_reference() {
    compare_with_reference(false);
}

#[test]
fn sparse_adam_matches_reference() {
    compare_with_reference(true);
}

#[test]
fn schedule_warms_up_then_decays_to_alpha() {
    let s = LrSchedule {
        warmup_steps: 5000,
        total_steps: 300_000,
        alpha: 0.05,
    };
    assert_eq!(s.factor(0), 0.0);
    assert!((s.factor(2500) - 0.5).abs() < 1e-12);
    assert!((s.factor(5000) - 1.0).abs() < 1e-12);
    assert!((s.factor(152_500) - 0.525).abs() < 1e-12);
    assert!((s.factor(300_000) - 0.05).abs() < 1e-12);
}

/// A tiny grid → MLP model trained on a fixed target; returns all parameter values after `steps` more steps.
struct Model {
    grid: HashGrid,
    mlp: Mlp,
    params: Vec<Parameter>,
    adam: Adam,
}

fn model() -> Model {
    let grid = HashGrid::new(HashGridConfig {
        levels: 4,
        features_per_level: 2,
        log2_table_size: 10,
        base_resolution: 4,
        growth_factor: 2.0,
        bound: 1.0,
    })
    .unwrap();
    let config = MlpConfig {
        input_dim: grid.output_dim(),
        layer_widths: vec![16, 3],
        hidden_activation: Activation::Relu,
        output_activation: Activation::None,
        skip_layer: None,
        weight_norm: true,
    };
    let mlp = Mlp::new(config).unwrap();
    let mut rng = Pcg64::seed_from_u64(21);
    let params = vec![
        Parameter::sparse_rows(
            "grid",
            grid.init_table(&mut rng),
            grid.tensor_views(),
            1e-2,
            2,
        ),
        Parameter::dense(
            "mlp",
            mlp.init_params(MlpInit::Default, &mut rng),
            mlp.tensor_views(),
            1e-3,
        ),
    ];
    let adam = Adam::new(
        AdamConfig::default(),
        LrSchedule {
            warmup_steps: 3,
            total_steps: 20,
            alpha: 0.1,
        },
        &params,
    );
    Model {
        grid,
        mlp,
        params,
        adam,
    }
}

fn train(m: &mut Model, from: u64, to: u64) {
    let n = 500;
    let (mut feat, mut out) = (vec![0.0f32; n * 8], vec![0.0f32; n * 3]);
    let mut d_feat = vec![0.0f32; n * 8];
    let mut ws = MlpWorkspace::new();
    let mut grid_ws = HashGridWorkspace::new();
    for it in from..to {
        let mut rng = Pcg64::seed_from_u64(1000 + it);
        let x: Vec<f32> = (0..n * 3).map(|_| rng.random_range(-1.0..1.0)).collect();
        let (grid_p, mlp_p) = m.params.split_at_mut(1);
        m.grid.forward(&grid_p[0].data, &x, &mut feat, &mut grid_ws);
        m.mlp.forward(&mlp_p[0].data, &feat, &mut out, &mut ws);
        let d_out: Vec<f32> = out.iter().zip(&x).map(|(o, t)| o - t.sin()).collect();
        let mlp_s = mlp_p[0].split();
        m.mlp.backward(
            mlp_s.data,
            &feat,
            &d_out,
            mlp_s.grad,
            Some(&mut d_feat),
            &mut ws,
        );
        let g = grid_p[0].split();
        m.grid
            .backward(g.data, &x, &d_feat, g.grad, g.touched, None, &mut grid_ws);
        m.adam.step(&mut m.params).unwrap();
    }
}

#[test]
fn save_load_continue_equals_uninterrupted() {
    let mut straight = model();
    train(&mut straight, 0, 12);
    let mut first = model();
    train(&mut first, 0, 6);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("ckpt.safetensors");
    checkpoint::save(&path, &first.params, &first.adam).unwrap();
    let names = checkpoint::tensor_names(&path).unwrap();
    for p in &first.params {
        assert!(
            names.iter().any(|n| n.starts_with(&format!("{}.", p.name))),
            "{} is not listed in {names:?}",
            p.name
        );
    }
    assert!(names.iter().any(|n| n.starts_with("adam.exp_avg.")));
    let mut resumed = model();
    checkpoint::load(&path, &mut resumed.params, &mut resumed.adam).unwrap();
    assert_eq!(resumed.adam.step, 6);
    train(&mut resumed, 6, 12);
    for (a, b) in straight.params.iter().zip(&resumed.params) {
        assert!(a.data == b.data, "{} differs after resume", a.name);
    }
    assert!(
        straight.params[0].data != model().params[0].data,
        "training changed the table"
    );
}

#[test]
fn saving_the_same_state_twice_writes_the_same_bytes() {
    let mut m = model();
    train(&mut m, 0, 3);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("ckpt.safetensors");
    checkpoint::save(&path, &m.params, &m.adam).unwrap();
    let first = std::fs::read(&path).unwrap();
    // A header built from a hash map would come out in another order now and then: one save in two for two
    // metadata entries, so twenty identical saves leave it a chance of one in a million.
    for save in 1..20 {
        checkpoint::save(&path, &m.params, &m.adam).unwrap();
        assert!(
            std::fs::read(&path).unwrap() == first,
            "save {save} differs from the first"
        );
    }
    let mut loaded = model();
    checkpoint::load(&path, &mut loaded.params, &mut loaded.adam).unwrap();
    assert_eq!(loaded.adam.step, 3);
    for (a, b) in m.params.iter().zip(&loaded.params) {
        assert!(a.data == b.data, "{} differs after loading", a.name);
    }
}

#[test]
fn loading_a_mismatched_checkpoint_names_the_tensor() {
    let m = model();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("ckpt.safetensors");
    checkpoint::save(&path, &m.params, &m.adam).unwrap();
    let mut other = model();
    other.params[1].name = "colour".into();
    let err = checkpoint::load(&path, &mut other.params, &mut other.adam)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("ckpt.safetensors") && err.contains("colour.layers.0.weight_v is missing"),
        "{err}"
    );
    std::fs::write(&path, b"garbage").unwrap();
    let err = checkpoint::load(&path, &mut other.params, &mut other.adam)
        .unwrap_err()
        .to_string();
    assert!(err.contains("not a safetensors file"), "{err}");
}

#[test]
fn a_non_finite_gradient_is_reported_naming_the_parameter() {
    let (rows, width) = (300, 2);
    let schedule = LrSchedule {
        warmup_steps: 0,
        total_steps: 10,
        alpha: 1.0,
    };
    // (parameter, value): the sparse table and the dense MLP, each after a healthy first step.
    for (target, bad_value) in [(1, f32::NAN), (2, f32::INFINITY), (1, f32::NEG_INFINITY)] {
        let mut params = vec![
            Parameter::dense("healthy", vec![0.5; 40], flat_view(40), 1e-2),
            Parameter::sparse_rows(
                "table",
                vec![0.5; rows * width],
                flat_view(rows * width),
                1e-2,
                width,
            ),
            Parameter::dense("mlp", vec![0.5; 40], flat_view(40), 1e-2),
        ];
        let mut adam = Adam::new(AdamConfig::default(), schedule, &params);
        for p in &mut params {
            p.grad.iter_mut().for_each(|g| *g = 0.25);
            if let Some(t) = &mut p.touched {
                t.flags.iter_mut().for_each(|f| *f = 1);
            }
        }
        adam.step(&mut params).unwrap();
        // Row 257 of the table lies in the second lane group; value 33 of the MLP in the dense tail.
        let index = if target == 1 { 257 * width + 1 } else { 33 };
        params[target].grad[index] = bad_value;
        if let Some(t) = &mut params[target].touched {
            t.flags[257] = 1;
        }
        let err = adam.step(&mut params).unwrap_err().to_string();
        let name = params[target].name.clone();
        assert!(
            err.contains(&format!("non-finite gradient of {name}")),
            "{bad_value}: {err}"
        );
        assert!(!err.contains("healthy"), "{err}");
    }
}

/// Writes the seed of the checkpoint fuzz target, `fuzz/seeds/checkpoint/model.safetensors`, from the model that
/// target loads into (`checkpoint_model` in `fuzz/src/lib.rs`: a dense 2×3 `mlp.weight`, a sparse 4×2
/// `grid.table`). Run after a format change: `cargo test --release -p nn --test adam_and_checkpoint -- --ignored`.
#[test]
#[ignore = "writes fuzz/seeds; run with --ignored to regenerate it"]
fn write_fuzz_seed() {
    let view = |name: &str, shape: Vec<usize>| TensorView {
        name: name.into(),
        shape,
        offset: 0,
    };
    let params = vec![
        Parameter::dense("mlp", vec![0.5; 6], vec![view("weight", vec![2, 3])], 1e-2),
        Parameter::sparse_rows(
            "grid",
            vec![0.25; 8],
            vec![view("table", vec![4, 2])],
            1e-2,
            2,
        ),
    ];
    let adam = Adam::new(AdamConfig::default(), LrSchedule::constant(), &params);
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/seeds/checkpoint");
    std::fs::create_dir_all(&dir).unwrap();
    checkpoint::save(&dir.join("model.safetensors"), &params, &adam).unwrap();
}
