//! `prepare` end to end: photos and a video of a synthetic scene posed by the real COLMAP (and ffmpeg), compared
//! with the scene's true cameras, and every kind of bad input refused with a message naming what failed.
//!
//! COLMAP and ffmpeg are Debian packages (`.ci/run` installs them). Without them these tests print a notice and
//! pass, unless `FACTORED_NEUS_REQUIRE_TOOLS` is set (CI sets it), when a missing program fails them.

mod common;

use std::path::Path;
use std::process::Command;

use common::{path, run};

/// True when `program` runs; a missing one fails the test when tools are required, and skips it otherwise.
fn have(program: &str) -> bool {
    let found = Command::new(program)
        .arg(if program == "ffmpeg" {
            "-version"
        } else {
            "help"
        })
        .output()
        .is_ok();
    if !found {
        assert!(
            std::env::var_os("FACTORED_NEUS_REQUIRE_TOOLS").is_none(),
            "{program} is not installed and FACTORED_NEUS_REQUIRE_TOOLS is set (Debian: apt-get install {program})"
        );
        eprintln!(
            "notice: {program} is not installed; skipping this test (apt-get install {program})"
        );
    }
    found
}

/// Renders the textured scene (checker albedo: SIFT needs texture) with `views` views at 192² into `dir`.
fn textured_scene(dir: &Path, views: u32) {
    let (ok, log) = run(&[
        "synth",
        "--preset",
        "textured-mid",
        "--views",
        &views.to_string(),
        "--test-views",
        "1",
        "--resolution",
        "192",
        "--spp",
        "4",
        "--out",
        path(dir),
    ]);
    assert!(ok, "{log}");
}

/// Copies the scene's training views (NeuS layout: sRGB composited on black) into `photos`, as a user's photos.
fn copy_photos(scene: &Path, photos: &Path, views: u32) {
    std::fs::create_dir_all(photos).unwrap();
    for i in 0..views {
        let name = format!("{i:03}.png");
        std::fs::copy(scene.join("image").join(&name), photos.join(&name)).unwrap();
    }
}

/// The `comparison` object of `inspect DATA --compare-to SCENE --compare-format neus --json`.
fn compare_with_truth(data: &Path, scene: &Path) -> serde_json::Value {
    let (ok, log) = run(&[
        "inspect",
        path(data),
        "--compare-to",
        path(scene),
        "--compare-format",
        "neus",
        "--json",
    ]);
    assert!(ok, "{log}");
    let json: serde_json::Value =
        serde_json::from_str(&log[..log.rfind('}').unwrap() + 1]).unwrap();
    json
}

/// Asserts a failed `prepare` left neither DATA nor its temporary folder behind.
fn assert_nothing_written(data: &Path) {
    assert!(!data.exists(), "{} was written", data.display());
    let parent = data.parent().unwrap();
    let partial = std::fs::read_dir(parent)
        .unwrap()
        .filter_map(|e| e.ok())
        .any(|e| e.file_name().to_string_lossy().contains(".partial-"));
    assert!(
        !partial,
        "a temporary folder was left in {}",
        parent.display()
    );
}

#[test]
fn photos_are_posed_upright_inside_the_unit_sphere_and_match_the_true_cameras() {
    if !have("colmap") {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (scene, photos, data) = (
        tmp.path().join("scene"),
        tmp.path().join("photos"),
        tmp.path().join("data"),
    );
    textured_scene(&scene, 16);
    copy_photos(&scene, &photos, 16);
    let (ok, log) = run(&["prepare", path(&photos), "--out", path(&data)]);
    assert!(ok, "{log}");
    assert!(log.contains("registered  16 of 16 images"), "{log}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("prepare.json")).unwrap()).unwrap();
    assert_eq!(summary["images_registered"], 16);
    let error = summary["mean_reprojection_error_px"].as_f64().unwrap();
    assert!(error > 0.0 && error < 1.5, "{error}");
    assert!(data.join("colmap.log").is_file() && data.join("sparse/0/points3D.txt").is_file());
    let json = compare_with_truth(&data, &scene);
    // The loader finds the region the similarity made the unit sphere (the region's points were written with it).
    let scale = json["normalization"]["scale"].as_f64().unwrap();
    let centre: Vec<f64> = serde_json::from_value(json["normalization"]["center"].clone()).unwrap();
    assert!(
        (scale - 1.0).abs() < 1e-6 && centre.iter().all(|c| c.abs() < 1e-6),
        "{json}"
    );
    assert_eq!(json["roi_source"], "sparse_points");
    let c = &json["comparison"];
    assert_eq!(c["cameras"], 16);
    let rotation = c["median_rotation_error_deg"].as_f64().unwrap();
    let centre_error = c["median_centre_error_fraction"].as_f64().unwrap();
    let up = c["up_error_deg"].as_f64().unwrap();
    assert!(rotation < 1.0 && centre_error < 0.02, "{c}");
    // The scene is z-up; the cameras' agreed up must land on it.
    assert!(up < 5.0, "{c}");
}

#[test]
fn a_video_of_an_orbit_goes_through_every_and_registers_its_frames() {
    if !have("colmap") || !have("ffmpeg") {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (scene, data) = (tmp.path().join("scene"), tmp.path().join("data"));
    textured_scene(&scene, 24);
    let video = tmp.path().join("orbit.mp4");
    let out = Command::new("ffmpeg")
        .args([
            "-hide_banner",
            "-loglevel",
            "error",
            "-framerate",
            "10",
            "-i",
        ])
        .arg(scene.join("image").join("%03d.png"))
        .args([
            "-frames:v",
            "24",
            "-c:v",
            "libx264",
            "-crf",
            "10",
            "-pix_fmt",
            "yuv420p",
        ])
        .arg(&video)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (ok, log) = run(&[
        "prepare",
        path(&video),
        "--every",
        "2",
        "--out",
        path(&data),
    ]);
    assert!(ok, "{log}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("prepare.json")).unwrap()).unwrap();
    assert_eq!(summary["video_frames"], 12, "{summary}");
    let found = summary["images_found"].as_u64().unwrap();
    let registered = summary["images_registered"].as_u64().unwrap();
    // Synthetic frames are all equally sharp: none is dropped, and at most one fails to register.
    assert_eq!(found, 12, "{summary}");
    assert!(registered >= 11, "{summary}");
}

#[test]
fn a_folder_without_images_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let (photos, data) = (tmp.path().join("photos"), tmp.path().join("data"));
    std::fs::create_dir(&photos).unwrap();
    std::fs::write(photos.join("notes.txt"), "no photos here").unwrap();
    let (ok, log) = run(&["prepare", path(&photos), "--out", path(&data)]);
    assert!(!ok);
    assert!(
        log.contains(&format!("{}: no images in this folder", photos.display())),
        "{log}"
    );
    assert_nothing_written(&data);
}

/// Writes a `width` × `height` PNG of random grey noise.
fn noise_png(file: &Path, width: u32, height: u32, seed: u32) {
    let mut state = seed.wrapping_mul(2_654_435_761).max(1);
    let pixels = (0..width * height)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            (state >> 24) as u8
        })
        .collect();
    image::GrayImage::from_raw(width, height, pixels)
        .unwrap()
        .save(file)
        .unwrap();
}

#[test]
fn photos_of_two_sizes_are_refused_before_colmap_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let (photos, data) = (tmp.path().join("photos"), tmp.path().join("data"));
    std::fs::create_dir(&photos).unwrap();
    noise_png(&photos.join("a.png"), 64, 48, 1);
    noise_png(&photos.join("b.png"), 64, 48, 2);
    noise_png(&photos.join("c.png"), 40, 40, 3);
    let (ok, log) = run(&[
        "prepare",
        path(&photos),
        "--out",
        path(&data),
        "--colmap",
        "/nonexistent/colmap",
    ]);
    assert!(!ok);
    assert!(
        log.contains(
            "the images have 2 different sizes (40×40: 1 (e.g. c.png); 64×48: 2 (e.g. a.png))"
        ),
        "{log}"
    );
    assert_nothing_written(&data);
}

#[test]
fn a_missing_or_failing_colmap_is_named_with_its_log() {
    let tmp = tempfile::tempdir().unwrap();
    let (photos, data) = (tmp.path().join("photos"), tmp.path().join("data"));
    std::fs::create_dir(&photos).unwrap();
    for i in 0..3 {
        noise_png(&photos.join(format!("{i}.png")), 32, 32, i + 1);
    }
    let (ok, log) = run(&[
        "prepare",
        path(&photos),
        "--out",
        path(&data),
        "--colmap",
        "/nonexistent/colmap",
    ]);
    assert!(!ok);
    assert!(
        log.contains("/nonexistent/colmap: cannot run COLMAP: not found; install COLMAP"),
        "{log}"
    );
    assert_nothing_written(&data);
    let (ok, log) = run(&[
        "prepare",
        path(&photos),
        "--out",
        path(&data),
        "--colmap",
        "false",
    ]);
    assert!(!ok);
    let log_file = tmp.path().join("data.prepare.log");
    assert!(
        log.contains(&format!(
            "{}: COLMAP feature_extractor failed (exit status: 1)",
            log_file.display()
        )),
        "{log}"
    );
    assert!(log_file.is_file());
    assert_nothing_written(&data);
}

#[test]
fn photos_that_do_not_register_are_refused() {
    if !have("colmap") {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (photos, data) = (tmp.path().join("photos"), tmp.path().join("data"));
    std::fs::create_dir(&photos).unwrap();
    // Unrelated noise: features, but no geometry that ties any two images together.
    for i in 0..4 {
        noise_png(&photos.join(format!("{i}.png")), 96, 96, i + 1);
    }
    let (ok, log) = run(&["prepare", path(&photos), "--out", path(&data)]);
    assert!(!ok);
    let log_file = tmp.path().join("data.prepare.log");
    assert!(
        log.contains(&format!(
            "{}: COLMAP's mapper made no model",
            log_file.display()
        )) || log.contains("(at least 3 are needed)"),
        "{log}"
    );
    assert_nothing_written(&data);
}

#[test]
fn a_video_ffmpeg_cannot_read_is_refused() {
    if !have("ffmpeg") {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (video, data) = (tmp.path().join("clip.mp4"), tmp.path().join("data"));
    std::fs::write(&video, "not a video").unwrap();
    let (ok, log) = run(&["prepare", path(&video), "--out", path(&data)]);
    assert!(!ok);
    assert!(
        log.contains(&format!(
            "{}: ffmpeg could not read frames from this video (exit status: 1); its output is in {}",
            video.display(),
            tmp.path().join("data.prepare.log").display()
        )),
        "{log}"
    );
    assert_nothing_written(&data);
}
