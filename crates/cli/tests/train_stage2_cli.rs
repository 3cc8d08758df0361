//! `train --stage 2` and the stage-2 render outputs end to end on a tiny rendered scene, and the refusals.

use std::path::Path;
mod common;

use common::{path, run, synth_scene};

fn lines(p: &Path) -> usize {
    std::fs::read_to_string(p).unwrap().lines().count()
}

#[test]
fn stage2_continues_a_stage1_run_resumes_renders_and_refuses_bad_runs() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    synth_scene(&data, 4, 24);
    let config = dir.path().join("small.toml");
    std::fs::write(
        &config,
        "[stage1]\nbatch_rays = 64\ncheckpoint_every = 2\nvalidate_every = 0\nlog_every = 1\neikonal_random_points = 16\n\
         [stage1.sdf]\nhash_levels = 4\nhash_log2_table = 12\nhash_finest_resolution = 64\n\
         [stage1.sampler]\ncoarse_samples = 16\noccupancy_resolution = 16\noccupancy_update_every = 1\n\
         [stage2]\npool_rays = 1024\nbatch_points = 32\ncheckpoint_every = 2\nlog_every = 1\n\
         [stage2.visibility]\nhash_log2_table = 10\nhidden_width = 16\n\
         [stage2.indirect]\nhash_log2_table = 10\nhidden_width = 16\n",
    )
    .unwrap();
    let run_dir = dir.path().join("run");
    let stage2 = |extra: &[&str]| {
        run(&[
            &["train", "--stage", "2", "--out", path(&run_dir)][..],
            extra,
        ]
        .concat())
    };
    let (ok, log) = stage2(&["--iters", "4"]);
    assert!(
        !ok && log.contains("not a factored-neus run folder"),
        "{log}"
    );
    let (ok, log) = run(&[
        "train",
        "--stage",
        "1",
        "--data",
        path(&data),
        "--out",
        path(&run_dir),
        "--config",
        path(&config),
        "--mesh-resolution",
        "16",
        "--iters",
        "4",
    ]);
    assert!(ok, "{log}");

    // Without the stage-1 checkpoint stage 2 refuses, naming it.
    let stage1 = run_dir.join("checkpoints/stage1.safetensors");
    let aside = dir.path().join("stage1.safetensors");
    std::fs::rename(&stage1, &aside).unwrap();
    let (ok, log) = stage2(&["--iters", "4"]);
    assert!(
        !ok && log.contains("no stage-1 checkpoint") && log.contains("stage1.safetensors"),
        "{log}"
    );
    std::fs::rename(&aside, &stage1).unwrap();

    let (ok, log) = stage2(&["--iters", "4"]);
    assert!(ok, "{log}");
    assert!(run_dir.join("checkpoints/stage2.safetensors").is_file());
    assert_eq!(lines(&run_dir.join("log_stage2.jsonl")), 4);
    let record: serde_json::Value = serde_json::from_str(
        std::fs::read_to_string(run_dir.join("log_stage2.jsonl"))
            .unwrap()
            .lines()
            .last()
            .unwrap(),
    )
    .unwrap();
    assert_eq!(record["stage"], 2);
    assert!(record["loss"].as_f64().unwrap() > 0.0, "{record}");

    let (ok, log) = stage2(&["--iters", "4"]);
    assert!(!ok && log.contains("--resume"), "{log}");
    let (ok, log) = stage2(&["--resume", "--iters", "6"]);
    assert!(ok, "{log}");
    assert_eq!(lines(&run_dir.join("log_stage2.jsonl")), 6);
    let (ok, log) = stage2(&["--resume", "--config", path(&config)]);
    assert!(!ok && log.contains("[stage2]"), "{log}");

    let renders = dir.path().join("renders");
    let (ok, log) = run(&["render", path(&run_dir), "--out", path(&renders)]);
    assert!(ok, "{log}");
    for suffix in ["_visibility", "_indirect"] {
        let image = image::open(renders.join(format!("r_0{suffix}.png")))
            .unwrap()
            .to_rgb8();
        assert_eq!(image.width(), 24);
        // The object covers some pixels (non-zero) and the background stays black.
        let lit = image.pixels().filter(|p| p.0 != [0, 0, 0]).count();
        assert!(lit > 0 && lit < 24 * 24, "{suffix}: {lit} lit pixels");
    }

    // eval compares the learned and the marched visibility with ray casts against the ground-truth mesh.
    let (ok, log) = run(&["eval", path(&run_dir)]);
    assert!(ok, "{log}");
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_dir.join("metrics.json")).unwrap())
            .unwrap();
    let vis = &metrics["visibility"];
    assert_eq!(vis["pairs"].as_u64(), Some(100_000), "{metrics}");
    for key in [
        "mae_learned",
        "mae_marched_targets",
        "occluded_fraction_gt",
        "indirect_mae_learned_vs_marched",
        "indirect_mean_marched",
    ] {
        let v = vis[key].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&v), "{key} = {v}");
    }
    // A run made by another version is refused.
    let meta_path = run_dir.join("run.json");
    let mut meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&meta_path).unwrap()).unwrap();
    meta["version"] = "0.0.0-elsewhere".into();
    std::fs::write(&meta_path, meta.to_string()).unwrap();
    let (ok, log) = stage2(&["--resume"]);
    assert!(!ok && log.contains("0.0.0-elsewhere"), "{log}");
}
