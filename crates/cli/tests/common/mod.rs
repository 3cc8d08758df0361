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
