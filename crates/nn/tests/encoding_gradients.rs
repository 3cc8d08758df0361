//! Central finite-difference checks (f64) of the frequency encoding and the hash grid.

use nn::{FrequencyEncoding, HashGrid, HashGridConfig, HashGridWorkspace, RowLayout};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

const STEP: f64 = 1e-6;
const TOLERANCE: f64 = 1e-6;

fn weighted_sum(a: &[f64], c: &[f64]) -> f64 {
    a.iter().zip(c).map(|(x, y)| x * y).sum()
}

#[test]
fn frequency_encoding_layout_and_gradient() {
    let enc = FrequencyEncoding::new(3, 6).unwrap();
    assert_eq!(enc.output_dim(), 39);
    let x = [0.3f64, -0.7, 0.1];
    let mut y = vec![0.0; 39];
    enc.forward(&x, &mut y);
    // Layout: [p, sin(2^0 p), cos(2^0 p), sin(2^1 p), ...], no π.
    assert_eq!(&y[..3], &x);
    assert!((y[3 + 1] - (-0.7f64).sin()).abs() < 1e-15);
    assert!((y[6 + 2] - (0.1f64).cos()).abs() < 1e-15);
    // sin(2^5·x₀) starts the last sin block, at 3 + 6·5.
    assert!((y[33] - (32.0 * 0.3f64).sin()).abs() < 1e-12);
    let mut rng = Pcg64::seed_from_u64(5);
    let n = 7;
    let xs: Vec<f64> = (0..n * 3).map(|_| rng.random_range(-1.0..1.0)).collect();
    let c: Vec<f64> = (0..n * 39).map(|_| rng.random_range(-1.0..1.0)).collect();
    let mut out = vec![0.0; n * 39];
    enc.forward(&xs, &mut out);
    let mut dx = vec![0.0; n * 3];
    enc.backward(&out, &c, &mut dx);
    for i in 0..xs.len() {
        let mut e = |s: f64| {
            let mut p = xs.clone();
            p[i] += s;
            enc.forward(&p, &mut out);
            weighted_sum(&out, &c)
        };
        let want = (e(STEP) - e(-STEP)) / (2.0 * STEP);
        assert!(
            (dx[i] - want).abs() < TOLERANCE * (1.0 + want.abs()),
            "input {i}: {} vs {want}",
            dx[i]
        );
    }
}

fn small_grid() -> HashGrid {
    // Levels 0–1 are dense, 2–3 hashed (2^8 rows < 17³ vertices).
    HashGrid::new(HashGridConfig {
        levels: 4,
        features_per_level: 2,
        log2_table_size: 8,
        base_resolution: 3,
        growth_factor: 1.8,
        bound: 1.0,
    })
    .unwrap()
}

#[test]
fn hash_grid_gradients_match_finite_differences() {
    let grid = small_grid();
    let mut rng = Pcg64::seed_from_u64(11);
    let table: Vec<f64> = (0..grid.table_len())
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let n = 40;
    let xs: Vec<f64> = (0..n * 3).map(|_| rng.random_range(-0.99..0.99)).collect();
    let c: Vec<f64> = (0..n * grid.output_dim())
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let mut out = vec![0.0; c.len()];
    let mut table_grad = vec![0.0; table.len()];
    let mut touched = vec![0u8; grid.rows()];
    let mut dx = vec![0.0; xs.len()];
    let mut ws = HashGridWorkspace::new();
    grid.backward(
        &table,
        &xs,
        &c,
        &mut table_grad,
        Some(&mut touched),
        Some(&mut dx),
        &mut ws,
    );
    let mut loss = |t: &[f64], x: &[f64], out: &mut Vec<f64>| {
        grid.forward(t, x, out, &mut ws);
        weighted_sum(out, &c)
    };
    let mut checked = 0;
    for i in 0..table.len() {
        let (mut tp, mut tm) = (table.clone(), table.clone());
        tp[i] += STEP;
        tm[i] -= STEP;
        let want = (loss(&tp, &xs, &mut out) - loss(&tm, &xs, &mut out)) / (2.0 * STEP);
        assert!(
            (table_grad[i] - want).abs() < TOLERANCE * (1.0 + want.abs()),
            "table {i}: {} vs {want}",
            table_grad[i]
        );
        if want != 0.0 {
            assert_eq!(
                touched[i / 2],
                1,
                "row {} has a gradient but is not flagged",
                i / 2
            );
        }
        checked += (want != 0.0) as usize;
    }
    assert!(
        checked > 50,
        "too few table entries received gradient: {checked}"
    );
    for i in 0..xs.len() {
        let (mut xp, mut xm) = (xs.clone(), xs.clone());
        xp[i] += STEP;
        xm[i] -= STEP;
        let want = (loss(&table, &xp, &mut out) - loss(&table, &xm, &mut out)) / (2.0 * STEP);
        assert!(
            (dx[i] - want).abs() < 1e-5 * (1.0 + want.abs()),
            "position {i}: {} vs {want}",
            dx[i]
        );
    }
}

#[test]
fn inactive_levels_output_zero_and_get_no_gradient() {
    let mut grid = small_grid();
    grid.set_active_levels(2);
    let table = vec![0.5f64; grid.table_len()];
    let xs = [0.1f64, 0.2, -0.3];
    let mut out = vec![0.0; grid.output_dim()];
    let mut ws = HashGridWorkspace::new();
    grid.forward(&table, &xs, &mut out, &mut ws);
    assert!(
        out[..4].iter().all(|v| (v - 0.5).abs() < 1e-12),
        "active levels interpolate: {out:?}"
    );
    assert!(
        out[4..].iter().all(|v| *v == 0.0),
        "inactive levels are zero: {out:?}"
    );
    let mut grad = vec![0.0; table.len()];
    let mut touched = vec![0u8; grid.rows()];
    grid.backward(
        &table,
        &xs,
        &[1.0; 8],
        &mut grad,
        Some(&mut touched),
        None,
        &mut ws,
    );
    let first_hashed_row = (0..2)
        .map(|l| (grid.level_resolution(l) as usize + 1).pow(3))
        .sum::<usize>();
    assert!(
        touched[..first_hashed_row]
            .iter()
            .filter(|&&t| t == 1)
            .count()
            == 16
    );
    assert!(touched[first_hashed_row..].iter().all(|&t| t == 0));
    assert!(
        (grad.iter().sum::<f64>() - 4.0).abs() < 1e-12,
        "weights of 2 levels × 2 features sum to 4"
    );
}

#[test]
fn bad_grid_configuration_is_an_error() {
    let err = HashGrid::new(HashGridConfig {
        levels: 0,
        features_per_level: 2,
        log2_table_size: 8,
        base_resolution: 3,
        growth_factor: 1.5,
        bound: 1.0,
    })
    .unwrap_err();
    assert!(err.to_string().contains("levels and features > 0"), "{err}");
}

#[test]
fn empty_batches_are_no_ops() {
    let grid = small_grid();
    let table = vec![0.5f32; grid.table_len()];
    let mut grad = vec![0.0f32; grid.table_len()];
    let mut ws = HashGridWorkspace::new();
    grid.forward(&table, &[], &mut [], &mut ws);
    grid.backward(&table, &[], &[], &mut grad, None, None, &mut ws);
    assert!(grad.iter().all(|g| *g == 0.0));
    assert!((grid.finest_active_cell_size() - 2.0 / grid.level_resolution(3) as f64).abs() < 1e-12);
}

#[test]
fn features_in_wider_rows_match_the_packed_layout() {
    let grid = small_grid();
    let width = grid.output_dim();
    let layout = RowLayout {
        stride: width + 5,
        offset: 3,
    };
    let mut rng = Pcg64::seed_from_u64(17);
    // Over 1000 points, so the transposes run several blocks.
    let n = 1100;
    let table: Vec<f32> = (0..grid.table_len())
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let xs: Vec<f32> = (0..n * 3).map(|_| rng.random_range(-1.0..1.0)).collect();
    let d_packed: Vec<f32> = (0..n * width)
        .map(|_| rng.random_range(-1.0..1.0))
        .collect();
    let mut ws = HashGridWorkspace::new();
    let mut packed = vec![0.0; n * width];
    grid.forward(&table, &xs, &mut packed, &mut ws);
    let mut rows = vec![7.0; n * layout.stride];
    grid.forward_into_rows(&table, &xs, &mut rows, layout, &mut ws);
    let mut d_rows = vec![f32::NAN; n * layout.stride];
    for p in 0..n {
        let row = &rows[p * layout.stride..(p + 1) * layout.stride];
        assert!(
            row[..3].iter().chain(&row[3 + width..]).all(|&v| v == 7.0),
            "other columns untouched"
        );
        assert_eq!(&row[3..3 + width], &packed[p * width..(p + 1) * width]);
        d_rows[p * layout.stride + 3..p * layout.stride + 3 + width]
            .copy_from_slice(&d_packed[p * width..(p + 1) * width]);
    }
    let (mut grad_packed, mut grad_rows) = (vec![0.0; table.len()], vec![0.0; table.len()]);
    let (mut dx_packed, mut dx_rows) = (vec![0.0; n * 3], vec![0.0; n * 3]);
    grid.backward(
        &table,
        &xs,
        &d_packed,
        &mut grad_packed,
        None,
        Some(&mut dx_packed),
        &mut ws,
    );
    grid.backward_from_rows(
        &table,
        &xs,
        &d_rows,
        layout,
        &mut grad_rows,
        None,
        Some(&mut dx_rows),
        &mut ws,
    );
    assert_eq!(
        grad_rows, grad_packed,
        "table gradient (the NaN columns are never read)"
    );
    assert_eq!(dx_rows, dx_packed, "position gradient");
}
