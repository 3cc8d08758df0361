//! `Mlp::forward_pairs` (the split first layer) against `Mlp::forward` on the gathered pairs.

use nn::{Activation, Mlp, MlpConfig, MlpInit, MlpWorkspace};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

fn check(weight_norm: bool, hidden: usize) {
    let (split, right_dim, n, m) = (5, 7, 37, 150);
    let mlp = Mlp::new(MlpConfig {
        input_dim: split + right_dim,
        layer_widths: vec![24; hidden].into_iter().chain([3]).collect(),
        hidden_activation: Activation::Relu,
        output_activation: Activation::Sigmoid,
        skip_layer: None,
        weight_norm,
    })
    .unwrap();
    let mut rng = Pcg64::seed_from_u64(11);
    let params = mlp.init_params(MlpInit::Default, &mut rng);
    let left: Vec<f32> = (0..n * split)
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let right: Vec<f32> = (0..m * right_dim)
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let keep: Vec<bool> = (0..n * m)
        .map(|_| rng.random_range(0.0..1.0) < 0.6)
        .collect();
    let sentinel = -7.0f32;
    let mut got = vec![sentinel; n * m * 3];
    let mut ws = MlpWorkspace::new();
    mlp.forward_pairs(&params, &left, &right, split, &keep, &mut got, &mut ws);

    let mut gathered = Vec::new();
    for (p, _) in keep.iter().enumerate().filter(|(_, k)| **k) {
        let (i, j) = (p / m, p % m);
        gathered.extend_from_slice(&left[i * split..(i + 1) * split]);
        gathered.extend_from_slice(&right[j * right_dim..(j + 1) * right_dim]);
    }
    let kept = gathered.len() / (split + right_dim);
    assert!(kept > n * m / 2 && kept < n * m, "{kept} kept");
    let mut want = vec![0.0f32; kept * 3];
    mlp.forward(&params, &gathered, &mut want, &mut MlpWorkspace::new());
    let mut next = want.chunks_exact(3);
    for (p, k) in keep.iter().enumerate() {
        let row = &got[p * 3..(p + 1) * 3];
        if *k {
            let w = next.next().unwrap();
            for (a, b) in row.iter().zip(w) {
                assert!(
                    (a - b).abs() < 1e-5,
                    "weight norm {weight_norm}, pair {p}: {row:?} vs {w:?}"
                );
            }
        } else {
            assert!(row.iter().all(|&v| v == sentinel), "pair {p} was written");
        }
    }
}

#[test]
fn split_first_layer_matches_the_gathered_forward() {
    check(false, 2);
    check(true, 1);
    check(false, 0);
}
