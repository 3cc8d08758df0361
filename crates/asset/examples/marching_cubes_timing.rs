//! Times marching cubes on an analytic sphere: `cargo run -p asset --release --example marching_cubes_timing [N]`.

use asset::marching_cubes::{GridSpec, ScalarGrid, marching_cubes};
use glam::DVec3;
use std::time::Instant;

const DEFAULT_RESOLUTION: usize = 256;
const RADIUS: f64 = 0.7;
const BATCH: usize = 1 << 16;

fn main() {
    let resolution = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(DEFAULT_RESOLUTION);
    let spec =
        GridSpec::spanning(DVec3::splat(-1.0), DVec3::splat(1.0), resolution).expect("valid grid");
    let start = Instant::now();
    let grid = ScalarGrid::from_batched_field(spec, BATCH, |p| {
        p.iter().map(|q| (q.length() - RADIUS) as f32).collect()
    })
    .expect("field returns one value per point");
    let filled = start.elapsed();
    let start = Instant::now();
    let mesh = marching_cubes(&grid).expect("grid is valid");
    let meshed = start.elapsed();
    println!(
        "{resolution}^3 on {} threads: field {:.1} ms, marching cubes {:.1} ms, {} vertices, {} triangles",
        rayon::current_num_threads(),
        filled.as_secs_f64() * 1e3,
        meshed.as_secs_f64() * 1e3,
        mesh.positions.len(),
        mesh.triangles.len()
    );
}
