//! `prepare` end to end: photos and a video of the shared fox capture posed by the real COLMAP (and ffmpeg),
//! compared with the poses shipped with it, and every kind of bad input refused with a message naming what failed.
//!
//! COLMAP and ffmpeg are Debian packages (`.ci/run` installs them). Without them these tests print a notice and
//! pass, unless `FACTORED_NEUS_REQUIRE_TOOLS` is set (CI sets it), when a missing program fails them. Like every
//! test of a real capture, the fox tests skip with a notice when ../shared/data is absent.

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

/// The shared fox capture (50 phone photos of one object, with instant-ngp's poses), or `None` with a notice.
/// Rendered synthetic views did not register: path-tracing noise and the repeated patterns of procedural textures
/// leave SIFT too few distinct features at test sizes (docs/NOTEBOOK.md, "prepare").
fn fox() -> Option<std::path::PathBuf> {
    // `../shared` beside the repository, or `$FACTORED_NEUS_SHARED`, as the other tests of real captures.
    let shared = std::env::var_os("FACTORED_NEUS_SHARED")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared"));
    let fox = shared.join("data").join("fox");
    if fox.join("images").is_dir() {
        Some(fox)
    } else {
        eprintln!("notice: {} is absent; skipping this test", fox.display());
        None
    }
}

/// The fox photos `first..first + count` in name order, each copied into `photos` scaled to half size (540 × 960:
/// COLMAP's time is the test's budget).
fn fox_photos(fox: &Path, photos: &Path, first: usize, count: usize) -> Vec<String> {
    std::fs::create_dir_all(photos).unwrap();
    let mut names: Vec<String> = std::fs::read_dir(fox.join("images"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    let names = names[first..first + count].to_vec();
    for name in &names {
        let image = image::open(fox.join("images").join(name)).unwrap();
        image
            .resize_exact(540, 960, image::imageops::FilterType::Triangle)
            .to_rgb8()
            .save(photos.join(name))
            .unwrap();
    }
    names
}

/// The `inspect DATA --compare-to REFERENCE --json` object.
fn compare(data: &Path, reference: &Path) -> serde_json::Value {
    let (ok, log) = run(&[
        "inspect",
        path(data),
        "--compare-to",
        path(reference),
        "--json",
    ]);
    assert!(ok, "{log}");
    serde_json::from_str(&log[log.find('{').unwrap()..log.rfind('}').unwrap() + 1]).unwrap()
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
fn photos_are_posed_upright_inside_the_unit_sphere_and_match_the_shipped_poses() {
    let Some(fox) = fox() else { return };
    if !have("colmap") {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (photos, data) = (tmp.path().join("photos"), tmp.path().join("data"));
    fox_photos(&fox, &photos, 0, 12);
    let (ok, log) = run(&[
        "prepare",
        path(&photos),
        "--out",
        path(&data),
        "--max-size",
        "480",
    ]);
    assert!(ok, "{log}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("prepare.json")).unwrap()).unwrap();
    let registered = summary["images_registered"].as_u64().unwrap();
    assert!(registered >= 11, "{summary}");
    assert!(
        log.contains(&format!("registered  {registered} of 12 images")),
        "{log}"
    );
    let error = summary["mean_reprojection_error_px"].as_f64().unwrap();
    assert!(error > 0.0 && error < 1.5, "{error}");
    assert_eq!(summary["image_size"], serde_json::json!([270, 480]));
    assert!(data.join("colmap.log").is_file() && data.join("sparse/0/points3D.txt").is_file());
    let json = compare(&data, &fox);
    // The loader finds the region the similarity made the unit sphere (its points were written with the poses).
    let scale = json["normalization"]["scale"].as_f64().unwrap();
    let centre: Vec<f64> = serde_json::from_value(json["normalization"]["center"].clone()).unwrap();
    assert!(
        (scale - 1.0).abs() < 1e-6 && centre.iter().all(|c| c.abs() < 1e-6),
        "{json}"
    );
    assert_eq!(json["roi_source"], "sparse_points");
    let c = &json["comparison"];
    assert_eq!(c["cameras"].as_u64(), Some(registered));
    let rotation = c["median_rotation_error_deg"].as_f64().unwrap();
    let centre_error = c["median_centre_error_fraction"].as_f64().unwrap();
    // 12 half-size photos give COLMAP a calibration (focal length, principal point, distortion) of its own,
    // unlike instant-ngp's from all 50 at full size, and an offset of the principal point turns every camera alike:
    // measured 1.09° median (0.34 % centre error) here, so the bound is 2°; the 50-photo figures are in
    // docs/RESULTS.md, "Prepare".
    assert!(rotation < 2.0 && centre_error < 0.02, "{c}");
    // instant-ngp's poses are z-up too; the cameras' agreed up must land near theirs.
    assert!(c["up_error_deg"].as_f64().unwrap() < 10.0, "{c}");
}

#[test]
fn a_video_goes_through_every_and_registers_its_frames() {
    let Some(fox) = fox() else { return };
    if !have("colmap") || !have("ffmpeg") {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let (frames, data) = (tmp.path().join("frames"), tmp.path().join("data"));
    let names = fox_photos(&fox, &frames, 0, 24);
    let list = tmp.path().join("frames.txt");
    let lines: Vec<String> = names
        .iter()
        .map(|n| format!("file '{}'\nduration 0.1", frames.join(n).display()))
        .collect();
    std::fs::write(&list, lines.join("\n") + "\n").unwrap();
    let video = tmp.path().join("orbit.mp4");
    let out = Command::new("ffmpeg")
        .args([
            "-hide_banner",
            "-loglevel",
            "error",
            "-f",
            "concat",
            "-safe",
            "0",
            "-i",
        ])
        .arg(&list)
        .args([
            "-r", "10", "-c:v", "libx264", "-crf", "12", "-pix_fmt", "yuv420p",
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
        "--matcher",
        "sequential",
        "--max-size",
        "480",
        "--out",
        path(&data),
    ]);
    assert!(ok, "{log}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("prepare.json")).unwrap()).unwrap();
    let taken = summary["video_frames"].as_u64().unwrap();
    let dropped = summary["dropped_blurred"].as_array().unwrap().len() as u64;
    assert!((12..=13).contains(&taken), "{summary}");
    assert_eq!(
        summary["images_found"].as_u64(),
        Some(taken - dropped),
        "{summary}"
    );
    let registered = summary["images_registered"].as_u64().unwrap();
    assert!(registered + 1 >= taken - dropped, "{summary}");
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
