//! `train --resume`: a stage-1 process killed after a checkpoint and resumed ends with the very checkpoint of an
//! uninterrupted run, and a resume with nothing to resume from is refused.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{path, run, synth_scene, tiny_config};

/// Steps of the killed run: enough that the kill after the first checkpoint (step 2) lands mid-run.
const ITERATIONS: u64 = 60;
/// How long the killed run may take to write its first checkpoint.
const CHECKPOINT_WAIT: Duration = Duration::from_secs(120);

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
fn a_run_killed_after_a_checkpoint_and_resumed_ends_as_an_uninterrupted_one() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    synth_scene(&data, 4, 24);
    let config = dir.path().join("tiny.toml");
    std::fs::write(&config, tiny_config("")).unwrap();
    let iterations = ITERATIONS.to_string();
    let with_iterations = |out: &Path, extra: &[&str]| {
        let mut args = train_args(&data, out, &config);
        args.extend(["--iters", iterations.as_str()]);
        args.extend(extra);
        run(&args)
    };

    let straight = dir.path().join("straight");
    let (ok, log) = with_iterations(&straight, &[]);
    assert!(ok, "{log}");

    let killed = dir.path().join("killed");
    let checkpoint = killed.join("checkpoints/stage1.safetensors");
    let mut child = Command::new(env!("CARGO_BIN_EXE_factored-neus"))
        .arg("--quiet")
        .args(train_args(&data, &killed, &config))
        .args(["--iters", &iterations])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while !checkpoint.exists() {
        if let Some(status) = child.try_wait().unwrap() {
            panic!(
                "the run ended ({status}) before writing {}",
                checkpoint.display()
            );
        }
        assert!(
            started.elapsed() < CHECKPOINT_WAIT,
            "no {} after {CHECKPOINT_WAIT:?}",
            checkpoint.display()
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    // Child::kill sends SIGKILL on Unix: no handler runs, as when the machine goes down.
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        !killed.join("mesh.ply").exists(),
        "the run finished before it was killed; give it more steps"
    );

    let (ok, log) = with_iterations(&killed, &["--resume"]);
    assert!(ok, "{log}");
    assert!(
        std::fs::read(&checkpoint).unwrap()
            == std::fs::read(straight.join("checkpoints/stage1.safetensors")).unwrap(),
        "the resumed run's checkpoint differs from the uninterrupted run's"
    );
    // The log holds every step once, with the uninterrupted run's losses: the steps the killed run logged after
    // its last checkpoint were cut before they were logged again.
    let (resumed, uninterrupted) = (log_records(&killed), log_records(&straight));
    let steps: Vec<u64> = resumed
        .iter()
        .map(|r| r["step"].as_u64().unwrap())
        .collect();
    assert_eq!(steps, (1..=ITERATIONS).collect::<Vec<_>>());
    for (a, b) in resumed.iter().zip(&uninterrupted) {
        assert_eq!(a["loss"], b["loss"], "step {}", a["step"]);
    }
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
