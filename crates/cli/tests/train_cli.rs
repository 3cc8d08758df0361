//! `train`, `render` and `eval` end to end on a tiny rendered scene, and their refusals of bad input.

mod common;

use common::{path, run, synth_scene};

#[test]
fn train_render_eval_write_a_complete_run_folder_and_refuse_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    synth_scene(&data, 6, 24);
    let config = dir.path().join("small.toml");
    std::fs::write(
        &config,
        "[stage1]\nbatch_rays = 64\ncheckpoint_every = 2\nvalidate_every = 2\nlog_every = 1\neikonal_random_points = 16\n\
         [stage1.sdf]\nhash_levels = 4\nhash_log2_table = 12\nhash_finest_resolution = 64\n\
         [stage1.sampler]\ncoarse_samples = 16\noccupancy_resolution = 16\noccupancy_update_every = 1\n",
    )
    .unwrap();
    let run_dir = dir.path().join("run");
    let train = |extra: &[&str]| {
        let base = [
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
            "24",
        ];
        run(&[&base[..], extra].concat())
    };
    let (ok, log) = train(&["--iters", "4"]);
    assert!(ok, "{log}");
    for file in [
        "run.json",
        "config.toml",
        "log.jsonl",
        "checkpoints/stage1.safetensors",
        "mesh.ply",
        "mesh.obj",
        "report.html",
    ] {
        assert!(
            run_dir.join(file).is_file(),
            "{file} missing after train: {log}"
        );
    }
    assert!(
        run_dir.join("validation/step_000002.png").is_file(),
        "validation render missing"
    );
    let steps = std::fs::read_to_string(run_dir.join("log.jsonl"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(steps, 4, "one log record per step");
    // The run records the region of interest it was normalised with (here the masks' visual hull).
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_dir.join("run.json")).unwrap()).unwrap();
    let roi = meta["dataset"]["roi"]
        .as_array()
        .expect("run.json records the ROI");
    assert!(roi.len() == 4 && roi[3].as_f64().unwrap() > 0.0, "{meta}");

    // A second train into the same folder is refused; --resume continues to the new iteration count.
    let (ok, log) = train(&["--iters", "4"]);
    assert!(!ok && log.contains("--resume"), "{log}");
    let (ok, log) = train(&["--resume", "--iters", "6"]);
    assert!(ok, "{log}");
    assert_eq!(
        std::fs::read_to_string(run_dir.join("log.jsonl"))
            .unwrap()
            .lines()
            .count(),
        6
    );

    let renders = dir.path().join("renders");
    let (ok, log) = run(&[
        "render",
        path(&run_dir),
        "--split",
        "test",
        "--out",
        path(&renders),
    ]);
    assert!(ok, "{log}");
    for suffix in ["", "_normal", "_diffuse", "_specular", "_opacity"] {
        assert!(
            renders.join(format!("r_0{suffix}.png")).is_file(),
            "r_0{suffix}.png missing"
        );
    }
    let (ok, log) = run(&["eval", path(&run_dir)]);
    assert!(ok, "{log}");
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_dir.join("metrics.json")).unwrap())
            .unwrap();
    assert!(metrics["mean_psnr"].as_f64().unwrap() > 5.0, "{metrics}");
    assert!(
        metrics["chamfer"]["fraction_of_gt_radius"]["chamfer"]
            .as_f64()
            .unwrap()
            > 0.0,
        "{metrics}"
    );
    assert!(
        metrics["silhouette_iou"]["min"].as_f64().is_some(),
        "{metrics}"
    );
    // Without the masks the ROI would come from the cameras instead; the recorded one keeps the model's frame.
    let (ok, log) = run(&["eval", path(&run_dir), "--masks", "off"]);
    assert!(ok, "{log}");
    let unmasked: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_dir.join("metrics.json")).unwrap())
            .unwrap();
    let (with, without) = (
        metrics["mean_psnr"].as_f64().unwrap(),
        unmasked["mean_psnr"].as_f64().unwrap(),
    );
    assert!((with - without).abs() < 1e-6, "{with} vs {without} dB");
    // The same ROI given by hand, in the documented cx,cy,cz,r form.
    let given: Vec<String> = roi.iter().map(|v| v.to_string()).collect();
    let (ok, log) = run(&[
        "eval",
        path(&run_dir),
        &format!("--roi={}", given.join(",")),
    ]);
    assert!(ok, "{log}");
    let (ok, log) = run(&["eval", path(&run_dir), "--roi", "1,2,3"]);
    assert!(!ok && log.contains("expected cx,cy,cz,r"), "{log}");

    // Bad input: a holdout index out of range, a corrupted checkpoint, a run folder that is not one.
    let (ok, log) = run(&[
        "train",
        "--data",
        path(&data),
        "--out",
        path(&dir.path().join("r2")),
        "--holdout",
        "99",
        "--iters",
        "1",
    ]);
    assert!(!ok && log.contains("holdout index 99"), "{log}");
    std::fs::write(
        run_dir.join("checkpoints/stage1.safetensors"),
        b"not a checkpoint",
    )
    .unwrap();
    let (ok, log) = train(&["--resume", "--iters", "8"]);
    assert!(!ok && log.contains("stage1.safetensors"), "{log}");
    let (ok, log) = run(&["render", path(&data), "--out", path(&renders)]);
    assert!(
        !ok && log.contains("not a factored-neus run folder"),
        "{log}"
    );
    let (ok, log) = run(&[
        "train",
        "--data",
        path(&data),
        "--out",
        path(&data),
        "--iters",
        "1",
    ]);
    assert!(
        !ok && log.contains("is not a factored-neus run folder"),
        "{log}"
    );
}
