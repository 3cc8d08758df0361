//! `factored-neus bench nn`: throughput of the compute engine's workloads and of the machine's own ceiling.
//!
//! FLOP counts (the same in `bench/torch_reference.py`): an MLP forward is 2·Σ in·out per point, its weight
//! gradient as much again, its input gradient as much again for every layer whose input gradient is needed. A hash
//! grid forward is L·8·F multiply-adds per point (2 FLOPs each), its table backward as many. The fan workload is
//! stage 3's cone visibility: the stage-2 visibility network on every (point, direction) pair of a batch, through
//! the split first layer (`Mlp::forward_pairs`) and, for comparison, on the gathered pair inputs.

use std::time::Instant;

use anyhow::{Context, Result};
use nn::{
    Activation, Adam, AdamConfig, FrequencyEncoding, HashGrid, HashGridConfig, HashGridWorkspace,
    LrSchedule, Mlp, MlpConfig, MlpInit, MlpWorkspace, Parameter,
};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use serde::Serialize;

/// Points per batch of workloads 1–3 (the batch).
const BATCH: usize = 65_536;
/// Points per batch of the paper's SDF network (its activations for 65536 points would not fit in memory twice).
const PAPER_BATCH: usize = 8_192;
/// Points and directions of the fan workload (stage 3: a batch of points, 128 lobes × 8 cone samples).
const FAN_POINTS: usize = 512;
const FAN_DIRECTIONS: usize = 1024;
/// Side of the square matrices of the sgemm ceiling, per thread.
const SGEMM_SIZE: usize = 1024;
/// Bytes copied per thread by the bandwidth probe.
const COPY_BYTES: usize = 64 << 20;

/// Options of `bench`.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    target: Target,
}

#[derive(clap::Subcommand)]
enum Target {
    /// The compute engine: MLP, hash grid, full step, paper SDF network, machine ceiling.
    Nn(NnArgs),
    /// Whole stage-1 training steps on a small rendered scene (rays/s, samples/s).
    Stage1(super::bench_stage1::Args),
}

#[derive(clap::Args)]
struct NnArgs {
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Timed repeats per workload (the median is reported).
    #[arg(long, default_value_t = 5)]
    repeats: usize,
}

/// Throughput of one workload.
#[derive(Serialize, Clone, Copy)]
struct Rate {
    points_per_s: f64,
    gflops: f64,
}

/// Pairs per second of the fan workload both ways.
#[derive(Serialize, Clone, Copy)]
struct FanRate {
    split_pairs_per_s: f64,
    gathered_pairs_per_s: f64,
}

#[derive(Serialize)]
struct Ceiling {
    sgemm_gflops: f64,
    copy_gbps: f64,
}

#[derive(Serialize)]
struct Report {
    cpu: String,
    threads: usize,
    mlp: Rate,
    grid: Rate,
    step: Rate,
    paper_sdf: Rate,
    fan: FanRate,
    ceiling: Ceiling,
}

/// Runs the benchmark.
pub fn run(args: Args) -> Result<()> {
    let args = match args.target {
        Target::Nn(args) => args,
        Target::Stage1(args) => return super::bench_stage1::run(args),
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads)
        .build()
        .context("building the thread pool")?;
    pool.install(|| run_nn(&args))
}

/// Median wall time in seconds of `repeats` runs of `f` after one warm-up run.
fn median_seconds(repeats: usize, mut f: impl FnMut()) -> f64 {
    f();
    let mut times: Vec<f64> = (0..repeats.max(1))
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

fn rate(points: usize, flops_per_point: f64, seconds: f64) -> Rate {
    Rate {
        points_per_s: points as f64 / seconds,
        gflops: points as f64 * flops_per_point / seconds / 1e9,
    }
}

fn uniform(n: usize, lo: f32, hi: f32, rng: &mut Pcg64) -> Vec<f32> {
    (0..n).map(|_| rng.random_range(lo..hi)).collect()
}

/// Workload 1's and 3's network: 32 → 64 → 64 → 16, ReLU.
fn small_mlp() -> Result<Mlp> {
    Ok(Mlp::new(MlpConfig {
        input_dim: 32,
        layer_widths: vec![64, 64, 16],
        hidden_activation: Activation::Relu,
        output_activation: Activation::None,
        skip_layer: None,
        weight_norm: false,
    })?)
}

/// Workload 2's and 3's grid: 16 levels × 2 features, 2^19 rows, base 16, growth 1.447.
fn grid() -> Result<HashGrid> {
    Ok(HashGrid::new(HashGridConfig {
        levels: 16,
        features_per_level: 2,
        log2_table_size: 19,
        base_resolution: 16,
        growth_factor: 1.447,
        bound: 1.0,
    })?)
}

/// FLOPs per point of MLP forward + backward; the input gradient of layer 0 only `with_input_grad`.
fn mlp_flops(mlp: &Mlp, first_in: usize, first_out: usize, with_input_grad: bool) -> f64 {
    let macs = mlp.macs_per_point() as f64;
    let skipped = if with_input_grad {
        0.0
    } else {
        (first_in * first_out) as f64
    };
    2.0 * (3.0 * macs - skipped)
}

fn grid_flops(grid: &HashGrid) -> f64 {
    let c = grid.config();
    2.0 * 2.0 * (c.levels * 8 * c.features_per_level) as f64
}

/// Runs every workload and prints the report, as a table or (`--json`) one JSON object.
fn run_nn(args: &NnArgs) -> Result<()> {
    let mut rng = Pcg64::seed_from_u64(0);
    let repeats = args.repeats;
    let mut kernels = Vec::new();
    let (mlp, mlp_rate) = MlpWorkload::time(repeats, &mut rng, &mut kernels)?;
    let (grid, grid_rate) = GridWorkload::time(repeats, &mut rng, &mut kernels)?;
    let step = step_rate(repeats, &mut rng, mlp, grid, &mut kernels);
    let paper_sdf = paper_sdf_rate(repeats, &mut rng)?;
    let fan = fan_rate(repeats, &mut rng)?;
    let ceiling = Ceiling {
        sgemm_gflops: sgemm_ceiling(repeats),
        copy_gbps: copy_bandwidth(repeats),
    };
    let report = Report {
        cpu: format!(
            "{} [{}]",
            pipeline::machine::cpu_name(),
            nn::isa::current().name()
        ),
        threads: rayon::current_num_threads(),
        mlp: mlp_rate,
        grid: grid_rate,
        step,
        paper_sdf,
        fan,
        ceiling,
    };
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        print_table(&report, repeats, &kernels);
    }
    Ok(())
}

/// Rates of single kernels by name (GFLOP/s, or milliseconds where the name says "ms"), for the table only.
type Kernels = Vec<(&'static str, f64)>;

/// Workload 1: the small MLP with its parameters, buffers and workspace, which the full step reuses.
struct MlpWorkload {
    mlp: Mlp,
    param: Parameter,
    y: Vec<f32>,
    ws: MlpWorkspace<f32>,
}

impl MlpWorkload {
    /// Times MLP forward + backward (with input gradient) on `BATCH` points, and the forward alone.
    fn time(repeats: usize, rng: &mut Pcg64, kernels: &mut Kernels) -> Result<(Self, Rate)> {
        let mlp = small_mlp()?;
        let mut param = Parameter::dense(
            "mlp",
            mlp.init_params(MlpInit::Default, rng),
            mlp.tensor_views(),
            1e-3,
        );
        let x = uniform(BATCH * 32, -1.0, 1.0, rng);
        let d_out = uniform(BATCH * 16, -1.0, 1.0, rng);
        let (mut y, mut dx) = (vec![0.0f32; BATCH * 16], vec![0.0f32; BATCH * 32]);
        let mut ws = MlpWorkspace::new();
        let mlp_s = median_seconds(repeats, || {
            let p = param.split();
            mlp.forward(p.data, &x, &mut y, &mut ws);
            mlp.backward(p.data, &x, &d_out, p.grad, Some(&mut dx), &mut ws);
        });
        let fwd_s = median_seconds(repeats, || mlp.forward(&param.data, &x, &mut y, &mut ws));
        kernels.push((
            "mlp forward",
            BATCH as f64 * 2.0 * mlp.macs_per_point() as f64 / fwd_s / 1e9,
        ));
        kernels.push((
            "mlp backward",
            BATCH as f64 * 4.0 * mlp.macs_per_point() as f64 / (mlp_s - fwd_s) / 1e9,
        ));
        let rate = rate(BATCH, mlp_flops(&mlp, 32, 64, true), mlp_s);
        Ok((Self { mlp, param, y, ws }, rate))
    }
}

/// Workload 2: the hash grid with its table, positions, features and workspace, which the full step reuses.
struct GridWorkload {
    grid: HashGrid,
    table: Parameter,
    pos: Vec<f32>,
    feat: Vec<f32>,
    ws: HashGridWorkspace<f32>,
}

impl GridWorkload {
    /// Times the hash grid's forward + table backward on `BATCH` points, and the forward alone.
    fn time(repeats: usize, rng: &mut Pcg64, kernels: &mut Kernels) -> Result<(Self, Rate)> {
        let grid = grid()?;
        let mut table =
            Parameter::sparse_rows("grid", grid.init_table(rng), grid.tensor_views(), 1e-2, 2);
        let pos = uniform(BATCH * 3, -1.0, 1.0, rng);
        let mut feat = vec![0.0f32; BATCH * grid.output_dim()];
        let d_feat = uniform(BATCH * grid.output_dim(), -1.0, 1.0, rng);
        let mut ws = HashGridWorkspace::new();
        let grid_s = median_seconds(repeats, || {
            grid.forward(&table.data, &pos, &mut feat, &mut ws);
            let t = table.split();
            grid.backward(t.data, &pos, &d_feat, t.grad, t.touched, None, &mut ws);
        });
        let gfwd_s = median_seconds(repeats, || {
            grid.forward(&table.data, &pos, &mut feat, &mut ws)
        });
        kernels.push((
            "grid forward",
            BATCH as f64 * grid_flops(&grid) / 2.0 / gfwd_s / 1e9,
        ));
        kernels.push((
            "grid backward",
            BATCH as f64 * grid_flops(&grid) / 2.0 / (grid_s - gfwd_s) / 1e9,
        ));
        let rate = rate(BATCH, grid_flops(&grid), grid_s);
        Ok((
            Self {
                grid,
                table,
                pos,
                feat,
                ws,
            },
            rate,
        ))
    }
}

/// Workload 3: the full step grid → MLP → MLP backward → grid backward → Adam (sparse table, dense MLP).
fn step_rate(
    repeats: usize,
    rng: &mut Pcg64,
    mlp: MlpWorkload,
    grid: GridWorkload,
    kernels: &mut Kernels,
) -> Rate {
    let MlpWorkload {
        mlp,
        param: mut mlp_param,
        mut y,
        mut ws,
    } = mlp;
    let GridWorkload {
        grid,
        mut table,
        pos,
        mut feat,
        ws: mut grid_ws,
    } = grid;
    table.zero_grad();
    mlp_param.zero_grad();
    let mut params = vec![table, mlp_param];
    let mut adam = Adam::new(AdamConfig::default(), LrSchedule::constant(), &params);
    let mut d_grid = vec![0.0f32; BATCH * 32];
    let target = uniform(BATCH * 16, -1.0, 1.0, rng);
    let mut d_y = vec![0.0f32; BATCH * 16];
    let mut adam_s = 0.0;
    let step_s = median_seconds(repeats, || {
        let (g, m) = params.split_at_mut(1);
        grid.forward(&g[0].data, &pos, &mut feat, &mut grid_ws);
        mlp.forward(&m[0].data, &feat, &mut y, &mut ws);
        d_y.iter_mut()
            .zip(y.iter().zip(&target))
            .for_each(|(d, (a, b))| *d = (a - b) / BATCH as f32);
        let ms = m[0].split();
        mlp.backward(ms.data, &feat, &d_y, ms.grad, Some(&mut d_grid), &mut ws);
        let gs = g[0].split();
        grid.backward(
            gs.data,
            &pos,
            &d_grid,
            gs.grad,
            gs.touched,
            None,
            &mut grid_ws,
        );
        let t = Instant::now();
        adam.step(&mut params)
            .expect("optimiser state matches its parameters");
        adam_s = t.elapsed().as_secs_f64();
    });
    kernels.push(("adam step (ms)", adam_s * 1e3));
    rate(
        BATCH,
        grid_flops(&grid) + mlp_flops(&mlp, 32, 64, true),
        step_s,
    )
}

/// Workload 4: the paper's SDF network, γ₆ → 8×256 Softplus(100), skip at 4, weight norm → 257, forward +
/// backward without input gradient on `PAPER_BATCH` points.
fn paper_sdf_rate(repeats: usize, rng: &mut Pcg64) -> Result<Rate> {
    let enc = FrequencyEncoding::new(3, 6)?;
    let paper = Mlp::new(MlpConfig::neus(
        39,
        256,
        8,
        257,
        Some(4),
        Activation::Softplus { beta: 100.0 },
        true,
    ))?;
    let mut paper_param = Parameter::dense(
        "sdf",
        paper.init_params(
            MlpInit::Geometric {
                radius: 0.5,
                raw_dims: 3,
            },
            rng,
        ),
        paper.tensor_views(),
        5e-4,
    );
    let pts = uniform(PAPER_BATCH * 3, -1.0, 1.0, rng);
    let mut code = vec![0.0f32; PAPER_BATCH * 39];
    let mut sdf = vec![0.0f32; PAPER_BATCH * 257];
    let d_sdf = uniform(PAPER_BATCH * 257, -1.0, 1.0, rng);
    let mut paper_ws = MlpWorkspace::new();
    let paper_s = median_seconds(repeats, || {
        enc.forward(&pts, &mut code);
        let p = paper_param.split();
        paper.forward(p.data, &code, &mut sdf, &mut paper_ws);
        paper.backward(p.data, &code, &d_sdf, p.grad, None, &mut paper_ws);
    });
    Ok(rate(
        PAPER_BATCH,
        mlp_flops(&paper, 39, 256, false),
        paper_s,
    ))
}

/// Prints `report` and the single kernels' rates as the human-readable table.
fn print_table(report: &Report, repeats: usize, kernels: &Kernels) {
    println!(
        "cpu {}, {} threads, median of {} repeats",
        report.cpu, report.threads, repeats
    );
    for (name, r) in [
        ("mlp", report.mlp),
        ("grid", report.grid),
        ("step", report.step),
        ("paper_sdf", report.paper_sdf),
    ] {
        println!(
            "{name:<10} {:>12.0} points/s {:>8.1} GFLOP/s",
            r.points_per_s, r.gflops
        );
    }
    let fan = report.fan;
    println!(
        "fan        {:>12.0} pairs/s split first layer, {:.0} pairs/s gathered ({:.2}×)",
        fan.split_pairs_per_s,
        fan.gathered_pairs_per_s,
        fan.split_pairs_per_s / fan.gathered_pairs_per_s
    );
    println!(
        "ceiling    sgemm {:.1} GFLOP/s, copy {:.1} GB/s",
        report.ceiling.sgemm_gflops, report.ceiling.copy_gbps
    );
    for &(name, v) in kernels {
        println!(
            "  kernel {name:<16} {v:>8.1}{}",
            if name.contains("ms") { "" } else { " GFLOP/s" }
        );
    }
}

/// Workload 5: the `fast` preset's stage-2 visibility network (hash features 3 + 16 and γ₄(ω) 27 → 64 → 64 → 1,
/// sigmoid) on `FAN_POINTS` × `FAN_DIRECTIONS` pairs, half of them above the horizon, forward only.
fn fan_rate(repeats: usize, rng: &mut Pcg64) -> Result<FanRate> {
    let (p, e) = (19, 27);
    let mlp = Mlp::new(MlpConfig {
        input_dim: p + e,
        layer_widths: vec![64, 64, 1],
        hidden_activation: Activation::Relu,
        output_activation: Activation::Sigmoid,
        skip_layer: None,
        weight_norm: false,
    })?;
    let params = mlp.init_params(MlpInit::Default, rng);
    let points = uniform(FAN_POINTS * p, -1.0, 1.0, rng);
    let dirs = uniform(FAN_DIRECTIONS * e, -1.0, 1.0, rng);
    let keep: Vec<bool> = (0..FAN_POINTS * FAN_DIRECTIONS)
        .map(|_| rng.random_range(0.0..1.0) < 0.5)
        .collect();
    let kept = keep.iter().filter(|k| **k).count();
    let mut out = vec![0.0f32; FAN_POINTS * FAN_DIRECTIONS];
    let mut ws = MlpWorkspace::new();
    let split_s = median_seconds(repeats, || {
        mlp.forward_pairs(&params, &points, &dirs, p, &keep, &mut out, &mut ws)
    });
    let (mut gathered, mut values) = (Vec::new(), vec![0.0f32; kept]);
    let gathered_s = median_seconds(repeats, || {
        gathered.clear();
        for (i, point) in points.chunks_exact(p).enumerate() {
            for (dir, _) in dirs
                .chunks_exact(e)
                .zip(&keep[i * FAN_DIRECTIONS..(i + 1) * FAN_DIRECTIONS])
                .filter(|(_, k)| **k)
            {
                gathered.extend_from_slice(point);
                gathered.extend_from_slice(dir);
            }
        }
        mlp.forward(&params, &gathered, &mut values, &mut ws);
    });
    Ok(FanRate {
        split_pairs_per_s: kept as f64 / split_s,
        gathered_pairs_per_s: kept as f64 / gathered_s,
    })
}

/// One `SGEMM_SIZE`³ sgemm per thread, all threads at once, through `matrixmultiply`.
fn sgemm_ceiling(repeats: usize) -> f64 {
    let n = SGEMM_SIZE;
    let threads = rayon::current_num_threads();
    let a = vec![1.0f32; n * n];
    let b = vec![0.5f32; n * n];
    let mut cs = vec![vec![0.0f32; n * n]; threads];
    let s = median_seconds(repeats, || {
        use rayon::prelude::*;
        cs.par_iter_mut().for_each(|c| {
            // SAFETY: a, b and c are n×n row-major buffers of the stated strides.
            unsafe {
                matrixmultiply::sgemm(
                    n,
                    n,
                    n,
                    1.0,
                    a.as_ptr(),
                    n as isize,
                    1,
                    b.as_ptr(),
                    n as isize,
                    1,
                    0.0,
                    c.as_mut_ptr(),
                    n as isize,
                    1,
                )
            };
        });
    });
    2.0 * (n * n * n * threads) as f64 / s / 1e9
}

/// Bytes copied per second by all threads, each copying its own `COPY_BYTES` buffer.
fn copy_bandwidth(repeats: usize) -> f64 {
    use rayon::prelude::*;
    let threads = rayon::current_num_threads();
    let len = COPY_BYTES / 4;
    let src: Vec<Vec<f32>> = (0..threads).map(|t| vec![t as f32; len]).collect();
    let mut dst: Vec<Vec<f32>> = (0..threads).map(|_| vec![0.0f32; len]).collect();
    let s = median_seconds(repeats, || {
        dst.par_iter_mut()
            .zip(&src)
            .for_each(|(d, s)| d.copy_from_slice(s));
    });
    (COPY_BYTES * threads) as f64 / s / 1e9
}
