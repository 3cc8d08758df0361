//! Stages 1 → 2 → 3 end to end on a tiny rendered scene: `train --stage 3`, the stage-3 render images, `relight`
//! (and its refusal of a bad map) and the stage-3 entries of `eval`.

use std::path::Path;
mod common;

use common::{path, run, synth_scene, tiny_config};

const RESOLUTION: u32 = 24;

#[test]
fn stage3_trains_after_stage2_and_renders_relights_and_evaluates() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    synth_scene(&data, 4, RESOLUTION);
    let config = dir.path().join("small.toml");
    std::fs::write(&config, tiny_config("")).unwrap();
    let run_dir = dir.path().join("run");
    let train = |stage: &str, extra: &[&str]| {
        run(&[
            &["train", "--stage", stage, "--out", path(&run_dir)][..],
            extra,
        ]
        .concat())
    };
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
    // Stage 3 refuses a run without stage 2, naming the missing checkpoint.
    let (ok, log) = train("3", &["--iters", "4"]);
    assert!(
        !ok && log.contains("no stage-2 checkpoint") && log.contains("stage2.safetensors"),
        "{log}"
    );
    let (ok, log) = train("2", &["--iters", "2"]);
    assert!(ok, "{log}");
    let (ok, log) = train("3", &["--iters", "4"]);
    assert!(ok, "{log}");
    assert!(run_dir.join("checkpoints/stage3.safetensors").is_file());
    let log_lines = |p: &Path| std::fs::read_to_string(p).unwrap().lines().count();
    assert_eq!(log_lines(&run_dir.join("log_stage3.jsonl")), 4);
    let (ok, log) = train("3", &["--iters", "4"]);
    assert!(!ok && log.contains("--resume"), "{log}");
    let (ok, log) = train("3", &["--resume", "--iters", "6"]);
    assert!(ok, "{log}");
    let records: Vec<serde_json::Value> = std::fs::read_to_string(run_dir.join("log_stage3.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(records.len(), 6);
    assert_eq!(records[5]["stage"], 3);
    assert_eq!(records[5]["step"], 6);
    assert!(records[5]["loss"].as_f64().unwrap() > 0.0);

    let env = image::open(run_dir.join("envmap.exr"))
        .unwrap()
        .into_rgb32f();
    assert_eq!(env.dimensions(), (512, 256));
    assert!(
        env.pixels()
            .all(|p| p.0.iter().all(|v| v.is_finite() && *v >= 0.0))
    );
    let lobes: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_dir.join("envmap_lobes.json")).unwrap())
            .unwrap();
    assert_eq!(lobes["lobes"].as_array().unwrap().len(), 16);
    // The fast preset's metallic–roughness material as one glTF material.
    let gltf: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_dir.join("material.gltf")).unwrap())
            .unwrap();
    let material = &gltf["materials"][0];
    let metallic = material["pbrMetallicRoughness"]["metallicFactor"]
        .as_f64()
        .unwrap();
    assert!((0.0..1.0).contains(&metallic), "{gltf}");
    let specular = material["extensions"]["KHR_materials_specular"]["specularColorFactor"][0]
        .as_f64()
        .unwrap();
    // f0 = k·(1 + (k − 1)m)·s_d with k = 2 (the code's lobe), m < 1 and s_d below the preset's bound (≤ 0.08).
    assert!((0.0..8.0).contains(&specular), "f0/0.04 below 8: {gltf}");

    let renders = dir.path().join("renders");
    let (ok, log) = run(&["render", path(&run_dir), "--out", path(&renders)]);
    assert!(ok, "{log}");
    for suffix in [
        "albedo",
        "roughness",
        "specular_albedo",
        "diffuse_shading",
        "specular_shading",
        "rerender",
        "base_color",
        "metallic",
    ] {
        let image = image::open(renders.join(format!("r_0_{suffix}.png")))
            .unwrap()
            .to_rgb8();
        assert_eq!(image.dimensions(), (RESOLUTION, RESOLUTION), "{suffix}");
        // The object covers some pixels and the background stays black.
        let black = image.pixels().filter(|p| p.0 == [0, 0, 0]).count();
        assert!(black > 0, "{suffix}: no background");
    }
    // Roughness lies in [0.09, 0.99]: every surface pixel is a grey of at least 0.09·255.
    let roughness = image::open(renders.join("r_0_roughness.png"))
        .unwrap()
        .to_rgb8();
    let lit: Vec<u8> = roughness
        .pixels()
        .filter(|p| p.0 != [0, 0, 0])
        .map(|p| p.0[0])
        .collect();
    assert!(!lit.is_empty() && lit.iter().all(|&v| v >= 22), "{lit:?}");

    // relight: under the dataset's relighting map (named by transforms_test_relight.json), and refusals.
    let relit = dir.path().join("relit");
    let (ok, log) = run(&["relight", path(&run_dir), "--out", path(&relit)]);
    assert!(ok, "{log}");
    let image = image::open(relit.join("r_0.png")).unwrap().to_rgb8();
    assert_eq!(image.dimensions(), (RESOLUTION, RESOLUTION));
    assert!(image.pixels().any(|p| p.0 != [0, 0, 0]));
    let (ok, log) = run(&[
        "relight",
        path(&run_dir),
        "--envmap",
        path(&data.join("gt/env_relight.exr")),
        "--rotate",
        "90",
        "--out",
        path(&dir.path().join("turned")),
    ]);
    assert!(ok, "{log}");
    let turned = image::open(dir.path().join("turned/r_0.png"))
        .unwrap()
        .to_rgb8();
    assert_ne!(
        turned.as_raw(),
        image.as_raw(),
        "turning the light changes the view"
    );
    let bad = dir.path().join("bad.exr");
    std::fs::write(&bad, b"not an image").unwrap();
    let square = dir.path().join("square.exr");
    image::Rgb32FImage::from_pixel(8, 8, image::Rgb([1.0, 1.0, 1.0]))
        .save(&square)
        .unwrap();
    for (map, what) in [(&bad, "bad.exr"), (&square, "width must be twice")] {
        let out = dir.path().join("never");
        let (ok, log) = run(&[
            "relight",
            path(&run_dir),
            "--envmap",
            path(map),
            "--out",
            path(&out),
        ]);
        assert!(
            !ok && log.contains(what) && log.contains(path(map)),
            "{log}"
        );
        assert!(!out.exists(), "nothing is written for a bad map");
    }

    let (ok, log) = run(&["eval", path(&run_dir)]);
    assert!(ok, "{log}");
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run_dir.join("metrics.json")).unwrap())
            .unwrap();
    let m = &metrics["materials"];
    eprintln!("stage-3 metrics: {m}");
    assert_eq!(m["albedo"]["colour_space"], "linear", "{metrics}");
    assert_eq!(m["relit"]["colour_space"], "srgb", "{metrics}");
    for value in [
        &m["albedo"]["psnr_unaligned"],
        &m["albedo"]["psnr_least_squares"],
        &m["albedo"]["psnr_median_ratio"],
        &m["roughness_mse"],
        &m["envmap"]["mse_aligned"],
        &m["envmap"]["psnr_aligned"],
        &m["relit"]["mean_psnr"],
        &m["relit"]["mean_ssim"],
        &m["relit"]["mean_psnr_albedo_aligned"],
    ] {
        let v = value.as_f64().unwrap_or(f64::NAN);
        assert!(v.is_finite(), "{value} in {m}");
    }
    // Least-squares alignment minimises the error it scores, so it cannot lose to the raw albedo.
    assert!(
        m["albedo"]["psnr_least_squares"].as_f64().unwrap()
            >= m["albedo"]["psnr_unaligned"].as_f64().unwrap() - 1e-9,
        "{m}"
    );
    let roughness = m["roughness_mse"].as_f64().unwrap();
    assert!((0.0..1.0).contains(&roughness), "{roughness}");

    // Without --stage or --stages, `train` runs 1, 2 and 3 into a new folder; a gap in a --stages list is refused
    // before anything runs.
    let all_dir = dir.path().join("all");
    let new_run = |stages: &[&str]| {
        let base = [
            "train",
            "--data",
            path(&data),
            "--out",
            path(&all_dir),
            "--config",
            path(&config),
            "--mesh-resolution",
            "16",
            "--iters",
            "2",
        ];
        run(&[&base[..], stages].concat())
    };
    let (ok, log) = new_run(&["--stages", "1,3"]);
    assert!(!ok && log.contains("--stages 1,3"), "{log}");
    assert!(!all_dir.exists());
    let (ok, log) = new_run(&[]);
    assert!(ok, "{log}");
    for file in [
        "checkpoints/stage1.safetensors",
        "checkpoints/stage2.safetensors",
        "checkpoints/stage3.safetensors",
        "envmap.exr",
    ] {
        assert!(all_dir.join(file).is_file(), "{file}: {log}");
    }
    assert_eq!(log_lines(&all_dir.join("log_stage3.jsonl")), 2);
}
