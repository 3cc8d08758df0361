//! `prepare` end to end: photos of the shared fox capture posed by the real COLMAP, compared with the poses shipped
//! with it; a video of a `synth` orbit (made with ffmpeg) through `--every`, compared with the rendered poses; and
//! every kind of bad input refused with a message naming what failed.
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

/// The first `count` fox photos in name order, each copied into `photos` scaled to half size (540 × 960: COLMAP's
/// time is the test's budget).
fn fox_photos(fox: &Path, photos: &Path, count: usize) {
    std::fs::create_dir_all(photos).unwrap();
    let mut names: Vec<String> = std::fs::read_dir(fox.join("images"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    for name in &names[..count] {
        let image = image::open(fox.join("images").join(name)).unwrap();
        image
            .resize_exact(540, 960, image::imageops::FilterType::Triangle)
            .to_rgb8()
            .save(photos.join(name))
            .unwrap();
    }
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
    fox_photos(&fox, &photos, 12);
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

/// The scene of the video test: a sphere with a high-contrast value-noise albedo, diffuse, under a constant light
/// (for a convex diffuse object the path tracer's estimate then has little noise), seen from a ring of `views`
/// cameras at 20° elevation filling most of the frame.
fn orbit_scene(views: usize) -> String {
    format!(
        r#"seed = 5
[geometry]
shape = "sphere"
[material]
diffuse = {{ noise = {{ a = [0.02, 0.02, 0.02], b = [0.95, 0.9, 0.85], scale = 9.0 }} }}
specular = {{ constant = [0.0, 0.0, 0.0] }}
roughness = {{ constant = 1.0 }}
[lighting.train]
constant = [1.0, 1.0, 1.0]
[lighting.relight]
constant = [1.0, 1.0, 1.0]
[cameras]
views = {views}
test_views = 1
radius = 3.0
elevation_min_deg = 20.0
elevation_max_deg = 20.0
resolution = 256
[render]
spp = 16
test_spp = 8
"#
    )
}

#[test]
fn a_video_of_a_synthetic_orbit_goes_through_every_and_registers_its_frames() {
    if !have("colmap") || !have("ffmpeg") {
        return;
    }
    // 72 views 5° apart on average (golden-angle azimuths, 2.9–7.7° gaps); every 2nd frame leaves 36 about 10°
    // apart. Fewer pixels, fewer samples or wider steps failed: at 192² and 8 samples, or 20° apart, the mapper
    // found no initial pair; with the sequential matcher it registered 24 of 36.
    const VIEWS: usize = 72;
    const EVERY: usize = 2;
    let tmp = tempfile::tempdir().unwrap();
    let (scene, rendered, data) = (
        tmp.path().join("orbit.toml"),
        tmp.path().join("rendered"),
        tmp.path().join("data"),
    );
    std::fs::write(&scene, orbit_scene(VIEWS)).unwrap();
    let (ok, log) = run(&["synth", "--scene", path(&scene), "--out", path(&rendered)]);
    assert!(ok, "{log}");
    // The frames of a turntable video: the views in order of azimuth.
    let transforms: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(rendered.join("transforms_train.json")).unwrap(),
    )
    .unwrap();
    let mut frames: Vec<(f64, &str)> = transforms["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            let m = &f["transform_matrix"];
            let (x, y) = (m[0][3].as_f64().unwrap(), m[1][3].as_f64().unwrap());
            let file = f["file_path"].as_str().unwrap();
            (y.atan2(x).rem_euclid(std::f64::consts::TAU), file)
        })
        .collect();
    frames.sort_by(|a, b| a.0.total_cmp(&b.0));
    let list = tmp.path().join("frames.txt");
    let lines: Vec<String> = frames
        .iter()
        .map(|(_, file)| {
            let png = rendered.join(format!("{file}.png"));
            format!("file '{}'\nduration 0.1", png.display())
        })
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
    let every = EVERY.to_string();
    let (ok, log) = run(&[
        "prepare",
        path(&video),
        "--every",
        &every,
        "--out",
        path(&data),
    ]);
    assert!(ok, "{log}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(data.join("prepare.json")).unwrap()).unwrap();
    let taken = summary["video_frames"].as_u64().unwrap();
    let dropped = summary["dropped_blurred"].as_array().unwrap().len() as u64;
    assert_eq!(taken, (VIEWS / EVERY) as u64, "{summary}");
    assert_eq!(
        summary["images_found"].as_u64(),
        Some(taken - dropped),
        "{summary}"
    );
    // 36 of 36 in each of four runs. Their poses are not asserted: on a level orbit COLMAP's OPENCV camera leaves
    // the vertical focal length free (f_y 552 px against f_x 351, the truth 352, in one run), and the median
    // rotation error against the rendered cameras went from 0.36° to 15° between runs of the same video
    // (docs/NOTEBOOK.md, "prepare"). The fox test holds the poses of real photos.
    let registered = summary["images_registered"].as_u64().unwrap();
    assert!(registered + 2 >= taken - dropped, "{summary}");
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
