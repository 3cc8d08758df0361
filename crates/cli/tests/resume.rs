//! `train --resume`: a resume with nothing to resume from is refused.

mod common;

use std::path::Path;

use common::{path, run, synth_scene, tiny_config};

/// The arguments of a stage-1 `train` of `data` into `out` with the shrunk configuration `config`.
fn train_args<'a>(data: &'a Path, out: &'a Path, config: &'a Path) -> Vec<&'a str> {
    vec![
        "train",
        "--stage",
        "1",
        "--data",
        path(data),
        "--out",
        path(out),
        "--config",
        path(config),
        "--mesh-resolution",
        "16",
    ]
}

/// The records of a run's `log.jsonl`.
fn log_records(run_dir: &Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(run_dir.join("log.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn resume_without_a_checkpoint_is_refused_and_a_fresh_start_takes_the_folder_over() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    synth_scene(&data, 4, 24);
    let config = dir.path().join("tiny.toml");
    std::fs::write(&config, tiny_config("")).unwrap();
    let run_dir = dir.path().join("run");
    let train = |extra: &[&str]| run(&[&train_args(&data, &run_dir, &config)[..], extra].concat());
    let (ok, log) = train(&["--iters", "2"]);
    assert!(ok, "{log}");

    // Stage 2 has no checkpoint yet.
    let (ok, log) = run(&["train", "--stage", "2", "--out", path(&run_dir), "--resume"]);
    let stage2 = run_dir.join("checkpoints/stage2.safetensors");
    assert!(
        !ok && log.contains(&format!(
            "{} has no stage-2 checkpoint ({}) to resume from; drop --resume to start stage 2 afresh",
            run_dir.display(),
            stage2.display()
        )),
        "{log}"
    );
    assert!(!run_dir.join("log_stage2.jsonl").exists());

    // A run killed before its first checkpoint: a log, no checkpoint.
    let stage1 = run_dir.join("checkpoints/stage1.safetensors");
    std::fs::remove_file(&stage1).unwrap();
    let before = std::fs::read(run_dir.join("log.jsonl")).unwrap();
    let (ok, log) = train(&["--iters", "2", "--resume"]);
    assert!(
        !ok && log.contains(&format!(
            "{} has no stage-1 checkpoint ({}) to resume from; drop --resume to start stage 1 afresh",
            run_dir.display(),
            stage1.display()
        )),
        "{log}"
    );
    assert_eq!(std::fs::read(run_dir.join("log.jsonl")).unwrap(), before);
    let (ok, log) = train(&["--iters", "2"]);
    assert!(ok, "{log}");
    let steps: Vec<u64> = log_records(&run_dir)
        .iter()
        .map(|r| r["step"].as_u64().unwrap())
        .collect();
    assert_eq!(steps, [1, 2], "the fresh start's log replaces the old one");
    assert!(stage1.is_file());

    // With several stages, --resume continues the first and starts a later one that has no checkpoint yet.
    let (ok, log) = run(&[
        "train",
        "--stages",
        "1,2",
        "--out",
        path(&run_dir),
        "--resume",
        "--iters",
        "2",
        "--mesh-resolution",
        "16",
    ]);
    assert!(ok && stage2.is_file(), "{log}");
}
