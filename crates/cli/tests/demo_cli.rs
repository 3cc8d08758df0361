//! `demo` end to end on a tiny scene: all three stages, the relit test views, the stage-2 and stage-3 metrics and
//! the report's sections for them; `--stages 1` keeps the stage-1 report.

#[allow(
    dead_code,
    reason = "the dataset helper serves the tests that train on one; the demo renders its own scene"
)]
mod common;

use common::{path, run, tiny_config};

const RESOLUTION: u32 = 24;

/// Runs `demo` on the tiny scene with `extra` arguments into `out`.
fn demo(out: &std::path::Path, config: &std::path::Path, extra: &[&str]) -> (bool, String) {
    let resolution = RESOLUTION.to_string();
    run(&[
        &[
            "demo",
            "--out",
            path(out),
            "--views",
            "4",
            "--test-views",
            "1",
            "--resolution",
            &resolution,
            "--spp",
            "2",
            "--config",
            path(config),
            "--mesh-resolution",
            "16",
        ][..],
        extra,
    ]
    .concat())
}

#[test]
fn demo_runs_every_stage_relights_and_reports_them() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("tiny.toml");
    // four stage-1 steps
    std::fs::write(&config, tiny_config("iterations = 4\n")).unwrap();
    let out = dir.path().join("demo");
    let (ok, log) = demo(
        &out,
        &config,
        &["--stage2-iters", "2", "--stage3-iters", "3"],
    );
    assert!(ok, "{log}");
    for line in [
        "demo: stage 1: test PSNR",
        "demo: stage 2: visibility MAE",
        "demo: stage 3: albedo PSNR",
        "demo: relit test PSNR",
        "report: ",
    ] {
        assert!(log.contains(line), "`{line}` missing from:\n{log}");
    }
    let lines = |p: &str| {
        std::fs::read_to_string(out.join(p))
            .unwrap()
            .lines()
            .count()
    };
    assert_eq!(lines("log_stage2.jsonl"), 2);
    assert_eq!(lines("log_stage3.jsonl"), 3);
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("run.json")).unwrap()).unwrap();
    assert!(
        meta["dataset"]["roi"]
            .as_array()
            .is_some_and(|r| r.len() == 4),
        "the demo records its ROI: {meta}"
    );

    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    let number = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    let mae = number(&metrics["visibility"]["mae_learned"]);
    assert!((0.0..=1.0).contains(&mae), "{metrics}");
    let m = &metrics["materials"];
    assert!(
        number(&m["albedo"]["psnr_least_squares"]) >= number(&m["albedo"]["psnr_unaligned"]) - 1e-9,
        "{m}"
    );
    assert!((0.0..1.0).contains(&number(&m["roughness_mse"])), "{m}");
    let relit_psnr = number(&m["relit"]["views"][0]["raw"]["psnr"]);
    assert!(relit_psnr.is_finite() && relit_psnr > 0.0, "{m}");
    assert_eq!(m["relit"]["views"][0]["frame"], "r_0", "{m}");

    // The relit view and its ground truth on black, the size of the test view; the truth shows the object.
    for file in ["relit/test/r_0.png", "relit/test/r_0_gt.png"] {
        let image = image::open(out.join(file)).unwrap().to_rgb8();
        assert_eq!(image.dimensions(), (RESOLUTION, RESOLUTION), "{file}");
        assert!(image.pixels().any(|p| p.0 != [0, 0, 0]), "{file} is black");
        assert!(
            image.pixels().any(|p| p.0 == [0, 0, 0]),
            "{file}: no black background"
        );
    }
    let env = image::open(out.join("plots/envmap.png")).unwrap().to_rgb8();
    assert_eq!(env.dimensions(), (512, 256));
    assert!(out.join("plots/envmap_gt.png").is_file());

    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    for needle in [
        "Training curves: stage 2",
        "Training curves: stage 3",
        "Stage 2: light visibility and indirect light",
        "renders/test/r_0_visibility.png",
        "Stage 3: materials and shading of the test views",
        "renders/test/r_0_albedo.png",
        "data/gt/test/000_diffuse_albedo.png",
        "renders/test/r_0_rerender.png",
        "Stage 3: environment light",
        "plots/envmap_gt.png",
        "Relighting: the test views under a new light",
        "relit/test/r_0_gt.png",
        &format!("r_0: relit render, PSNR {relit_psnr:.2} dB"),
        "stage 3: roughness MSE",
    ] {
        assert!(html.contains(needle), "report.html lacks `{needle}`");
    }
    for src in html
        .split("src=\"")
        .skip(1)
        .map(|s| &s[..s.find('"').unwrap()])
    {
        assert!(out.join(src).is_file(), "report.html links a missing {src}");
    }

    // A bad --config is refused, naming the file, before anything is rendered.
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "[stage3]\nlight_lobes = 7\n").unwrap();
    let never = dir.path().join("never");
    let (ok, log) = demo(&never, &bad, &[]);
    assert!(
        !ok && log.contains("bad.toml") && log.contains("light_lobes"),
        "{log}"
    );
    assert!(!never.exists());

    // Stage 1 only: no later stage runs and the report has none of their sections.
    let first = dir.path().join("first");
    let (ok, log) = demo(&first, &config, &["--stages", "1"]);
    assert!(ok, "{log}");
    assert!(
        log.contains("demo: stage 1: test PSNR") && !log.contains("demo: stage 2"),
        "{log}"
    );
    assert!(!first.join("checkpoints/stage2.safetensors").exists());
    let html = std::fs::read_to_string(first.join("report.html")).unwrap();
    assert!(html.contains("Test views: ground truth, render"), "{html}");
    for section in ["Stage 2", "Stage 3", "Relighting", "stage 2"] {
        assert!(!html.contains(section), "a stage-1 report with `{section}`");
    }
}
