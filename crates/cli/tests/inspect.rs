//! `factored-neus inspect` end to end on a tiny instant-ngp dataset written by the test, and the dataset warnings
//! and refusals it shares with `train`.

#[allow(dead_code, reason = "these tests only need the shrunk configuration")]
mod common;

use std::path::Path;
use std::process::Command;

use glam::DVec3;
use scene::camera::{Camera, Intrinsics, look_at_pose};
use scene::image::{RgbImage, write_png};

const WIDTH: u32 = 24;
const HEIGHT: u32 = 16;

/// Writes a 3-frame transforms.json (OpenGL poses, corner pixel convention) and its images; returns the cameras.
fn write_dataset(dir: &Path) -> Vec<Camera> {
    std::fs::create_dir_all(dir.join("images")).unwrap();
    let mut frames = Vec::new();
    let mut cameras = Vec::new();
    for i in 0..3 {
        let a = i as f64 * 2.0;
        let pose = look_at_pose(
            DVec3::new(3.0 * a.cos(), 3.0 * a.sin(), 1.0),
            DVec3::ZERO,
            DVec3::Z,
        );
        let gl = glam::DMat4::from_cols(pose.x_axis, -pose.y_axis, -pose.z_axis, pose.w_axis);
        frames.push(serde_json::json!({
            "file_path": format!("images/{i}.png"),
            "transform_matrix": gl.transpose().to_cols_array_2d(),
        }));
        write_png(
            &dir.join(format!("images/{i}.png")),
            &RgbImage::new(WIDTH, HEIGHT),
            None,
        )
        .unwrap();
        cameras.push(Camera {
            intrinsics: Intrinsics {
                fx: 20.0,
                fy: 21.0,
                cx: 11.5,
                cy: 7.25,
                width: WIDTH,
                height: HEIGHT,
            },
            distortion: None,
            camera_to_world: pose,
        });
    }
    let json = serde_json::json!({ "fl_x": 20.0, "fl_y": 21.0, "cx": 12.0, "cy": 7.75, "w": WIDTH, "h": HEIGHT, "frames": frames });
    std::fs::write(dir.join("transforms.json"), json.to_string()).unwrap();
    cameras
}

/// Runs `factored-neus ARGS` without `--quiet`, so that its warnings are on stderr.
fn factored_neus(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_factored-neus"))
        .args(args)
        .output()
        .unwrap()
}

fn inspect(args: &[&str]) -> std::process::Output {
    factored_neus(&[&["inspect"], args].concat())
}

#[test]
fn json_output_is_one_object_with_opencv_cameras_in_world_units() {
    let dir = tempfile::tempdir().unwrap();
    let cameras = write_dataset(dir.path());
    let out_dir = dir.path().join("diag");
    let output = inspect(&[
        dir.path().to_str().unwrap(),
        "--json",
        "--out",
        out_dir.to_str().unwrap(),
        "--roi",
        "0,0,0,0.5",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let value: serde_json::Value =
        serde_json::from_slice(&output.stdout).expect("stdout is exactly one JSON object");
    assert_eq!(value["format"], "ngp");
    assert_eq!(value["normalization"]["scale"], 0.5);
    let frames = value["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 3);
    for (frame, camera) in frames.iter().zip(&cameras) {
        assert_eq!(
            (frame["width"].as_u64(), frame["height"].as_u64()),
            (Some(24), Some(16))
        );
        assert_eq!(
            (frame["cx"].as_f64(), frame["cy"].as_f64()),
            (Some(11.5), Some(7.25))
        );
        assert!(
            frame["distortion"].is_null()
                && frame["has_mask"] == false
                && frame["split"] == "train"
        );
        let rows = camera.camera_to_world.transpose().to_cols_array_2d();
        for (r, row) in rows.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                let got = frame["camera_to_world"][r][c].as_f64().unwrap();
                assert!((got - v).abs() < 1e-12, "row {r} col {c}: {got} vs {v}");
            }
        }
    }
    let ply = std::fs::read_to_string(out_dir.join("cameras.ply")).unwrap();
    assert!(ply.contains("element vertex 15\n") && ply.contains("element edge 24\n"));
    let roi = image::open(out_dir.join("roi.png")).unwrap().to_rgb8();
    assert_eq!(roi.dimensions(), (WIDTH, HEIGHT));
    assert!(
        roi.pixels().any(|p| p.0 == [255, 0, 0]),
        "the ROI outline is drawn in red"
    );
}

#[test]
fn summary_and_errors_go_where_they_belong() {
    let dir = tempfile::tempdir().unwrap();
    write_dataset(dir.path());
    let output = inspect(&[dir.path().to_str().unwrap()]);
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        text.contains("frames      3 (train 3, val 0, test 0)")
            && text.contains("resolution  24×16"),
        "{text}"
    );
    let missing = dir.path().join("nothing-here");
    let output = inspect(&[missing.to_str().unwrap(), "--json"]);
    assert!(!output.status.success() && output.stdout.is_empty());
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains("nothing-here") && err.contains("does not exist"),
        "{err}"
    );
}

#[test]
fn odd_cameras_are_warned_of_and_degenerate_ones_refused_by_inspect_and_train() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    write_dataset(&data);
    let json_path = data.join("transforms.json");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).unwrap();
    let write_with = |key: &str, value: f64| {
        let mut edited = json.clone();
        edited[key] = value.into();
        std::fs::write(&json_path, edited.to_string()).unwrap();
    };
    let config = dir.path().join("tiny.toml");
    std::fs::write(&config, common::tiny_config("")).unwrap();
    let data = data.to_str().unwrap();
    let train = |out: &str| {
        let out = dir.path().join(out);
        factored_neus(&[
            "train",
            "--stage",
            "1",
            "--data",
            data,
            "--out",
            out.to_str().unwrap(),
            "--config",
            config.to_str().unwrap(),
            "--iters",
            "1",
            "--mesh-resolution",
            "8",
        ])
    };

    // cx 20.5 in the corner convention puts the principal point 8.5 px right of the centre of a 24-px-wide image.
    write_with("cx", 20.5);
    let warning = "the principal point lies more than a quarter of the image from its centre in 3 of 3 frames \
                   (0: cx 20, cy 7.25 px in a 24×16 image, OpenCV pixel centres)";
    let output = inspect(&[data]);
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success() && text.contains(warning), "{text}");
    let output = train("run");
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success() && err.contains(warning), "{err}");

    write_with("camera_angle_x", 0.0);
    let refusal =
        "transforms.json: frame 0 (images/0.png): camera_angle_x = 0 is not a field of view";
    for output in [inspect(&[data]), train("refused")] {
        let err = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success() && err.contains(refusal), "{err}");
    }
    assert!(!dir.path().join("refused").exists());
}
