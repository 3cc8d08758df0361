//! Helpers the end-to-end CLI tests share: running the binary and naming paths.

use std::path::Path;
use std::process::Command;

/// Runs `factored-neus --quiet ARGS`; returns whether it succeeded and its stdout followed by its stderr.
pub fn run(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_factored-neus"))
        .arg("--quiet")
        .args(args)
        .output()
        .unwrap();
    (
        out.status.success(),
        format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ),
    )
}

/// The path as a command-line argument.
pub fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Renders the tiny `glossy-sphere-blob` scene the end-to-end tests train on (`views` training views and one test
/// view at `resolution`², 2 samples per pixel) into `out`; fails the test when `synth` fails.
#[allow(
    dead_code,
    reason = "prepare's tests use real photos, not this scene; each test binary compiles this module"
)]
pub fn synth_scene(out: &Path, views: u32, resolution: u32) {
    let (views, resolution) = (views.to_string(), resolution.to_string());
    let (ok, log) = run(&[
        "synth",
        "--preset",
        "glossy-sphere-blob",
        "--views",
        &views,
        "--test-views",
        "1",
        "--resolution",
        &resolution,
        "--spp",
        "2",
        "--out",
        path(out),
    ]);
    assert!(ok, "{log}");
}

/// A configuration (TOML over the `fast` preset) with every stage's networks, batches and pools shrunk so that a
/// step takes milliseconds; `stage1_extra` adds keys to its `[stage1]` table (e.g. `"iterations = 4\n"`).
#[allow(
    dead_code,
    reason = "only the tests that run stages 2 and 3 shrink them; each test binary compiles this module"
)]
pub fn tiny_config(stage1_extra: &str) -> String {
    format!(
        "[stage1]\n{stage1_extra}batch_rays = 64\ncheckpoint_every = 2\nvalidate_every = 0\nlog_every = 1\neikonal_random_points = 16\n\
         [stage1.sdf]\nhash_levels = 4\nhash_log2_table = 12\nhash_finest_resolution = 64\n\
         [stage1.sampler]\ncoarse_samples = 16\noccupancy_resolution = 16\noccupancy_update_every = 1\n\
         [stage2]\npool_rays = 1024\nbatch_points = 32\ncheckpoint_every = 2\nlog_every = 1\n\
         [stage2.visibility]\nhash_log2_table = 10\nhidden_width = 16\n\
         [stage2.indirect]\nhash_log2_table = 10\nhidden_width = 16\n\
         [stage3]\nbatch_pixels = 64\nlight_lobes = 16\ncone_samples = 2\nwarmup_iterations = 1\ncheckpoint_every = 2\nlog_every = 1\n\
         [stage3.material]\nhash_levels = 4\nhash_log2_table = 10\nhash_finest_resolution = 64\nbrdf_hidden_width = 16\nspecular_hidden_width = 16\n"
    )
}
