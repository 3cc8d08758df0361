//! End-to-end checks of the written dataset: cameras in every layout agree with the rendered alpha, and bad
//! input fails cleanly without leaving anything under the output name.

use std::path::Path;

use glam::{DMat3, DQuat, DVec2, DVec3, DVec4};
use scene::camera::{Camera, Intrinsics};
use scene::mesh::TriMesh;
use synth::SceneDesc;
use synth::desc::{EnvDesc, Shape};

fn tiny_scene(shape: Shape) -> SceneDesc {
    let mut desc = SceneDesc::preset("glossy-sphere-blob", None).unwrap();
    desc.geometry.shape = Some(shape);
    desc.geometry.tessellation = 48;
    desc.cameras.views = 3;
    desc.cameras.test_views = 2;
    desc.cameras.resolution = 96;
    desc.render.spp = 16;
    desc.lighting.train.width = 32;
    desc.lighting.relight.width = 32;
    desc
}

/// Pixels whose centre lies inside some projected triangle.
fn rasterise(
    mesh: &TriMesh,
    width: u32,
    height: u32,
    project: impl Fn(DVec3) -> Option<DVec2>,
) -> Vec<bool> {
    let mut inside = vec![false; (width * height) as usize];
    let projected: Vec<Option<DVec2>> = mesh.positions.iter().map(|&p| project(p)).collect();
    for t in &mesh.triangles {
        let [Some(a), Some(b), Some(c)] = t.map(|i| projected[i as usize]) else {
            continue;
        };
        let edge = |p: DVec2, q: DVec2, x: DVec2| (q - p).perp_dot(x - p);
        let area = edge(a, b, c);
        if area.abs() < 1e-12 {
            continue;
        }
        let lo = a.min(b).min(c).floor().max(DVec2::ZERO);
        let hi = a
            .max(b)
            .max(c)
            .ceil()
            .min(DVec2::new(f64::from(width - 1), f64::from(height - 1)));
        for y in lo.y as u32..=hi.y as u32 {
            for x in lo.x as u32..=hi.x as u32 {
                let p = DVec2::new(f64::from(x), f64::from(y));
                let (w0, w1, w2) = (
                    edge(b, c, p) / area,
                    edge(c, a, p) / area,
                    edge(a, b, p) / area,
                );
                if w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0 {
                    inside[(y * width + x) as usize] = true;
                }
            }
        }
    }
    inside
}

fn alpha_mask(path: &Path) -> (Vec<bool>, u32, u32) {
    let image = image::open(path).unwrap().into_rgba8();
    let (w, h) = image.dimensions();
    (image.pixels().map(|p| p.0[3] >= 128).collect(), w, h)
}

fn iou(a: &[bool], b: &[bool]) -> f64 {
    let inter = a.iter().zip(b).filter(|(x, y)| **x && **y).count();
    let union = a.iter().zip(b).filter(|(x, y)| **x || **y).count();
    inter as f64 / union.max(1) as f64
}

fn nerf_cameras(path: &Path) -> Vec<Camera> {
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let (w, h) = (
        doc["w"].as_u64().unwrap() as u32,
        doc["h"].as_u64().unwrap() as u32,
    );
    let focal = 0.5 * f64::from(w) / (0.5 * doc["camera_angle_x"].as_f64().unwrap()).tan();
    // NeRF pixel centres are at +½ and the principal point at W/2.
    let intrinsics = Intrinsics {
        fx: focal,
        fy: focal,
        cx: f64::from(w) / 2.0 - 0.5,
        cy: f64::from(h) / 2.0 - 0.5,
        width: w,
        height: h,
    };
    doc["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            let rows: Vec<Vec<f64>> =
                serde_json::from_value(f["transform_matrix"].clone()).unwrap();
            let col = |c: usize| DVec4::new(rows[0][c], rows[1][c], rows[2][c], rows[3][c]);
            // OpenGL → OpenCV: flip the camera's y and z axes.
            let camera_to_world = glam::DMat4::from_cols(col(0), -col(1), -col(2), col(3));
            Camera {
                intrinsics,
                distortion: None,
                camera_to_world,
            }
        })
        .collect()
}

fn colmap_cameras(dir: &Path) -> Vec<Camera> {
    let cameras = std::fs::read_to_string(dir.join("cameras.txt")).unwrap();
    let line = cameras.lines().find(|l| !l.starts_with('#')).unwrap();
    let v: Vec<&str> = line.split_whitespace().collect();
    assert_eq!(v[1], "PINHOLE");
    let num = |i: usize| v[i].parse::<f64>().unwrap();
    let intrinsics = Intrinsics {
        fx: num(4),
        fy: num(5),
        cx: num(6) - 0.5,
        cy: num(7) - 0.5,
        width: v[2].parse().unwrap(),
        height: v[3].parse().unwrap(),
    };
    let images = std::fs::read_to_string(dir.join("images.txt")).unwrap();
    images
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let x: Vec<f64> = l
                .split_whitespace()
                .skip(1)
                .take(7)
                .map(|s| s.parse().unwrap())
                .collect();
            let r = DMat3::from_quat(DQuat::from_xyzw(x[1], x[2], x[3], x[0]));
            let t = DVec3::new(x[4], x[5], x[6]);
            let rt = r.transpose();
            let centre = -(rt * t);
            let camera_to_world = glam::DMat4::from_cols(
                rt.x_axis.extend(0.0),
                rt.y_axis.extend(0.0),
                rt.z_axis.extend(0.0),
                centre.extend(1.0),
            );
            Camera {
                intrinsics,
                distortion: None,
                camera_to_world,
            }
        })
        .collect()
}

fn neus_projections(path: &Path, count: usize) -> Vec<glam::DMat4> {
    let mut npz = npyz::npz::NpzArchive::open(path).unwrap();
    (0..count)
        .map(|i| {
            let data: Vec<f64> = npz
                .by_name(&format!("world_mat_{i}"))
                .unwrap()
                .unwrap()
                .into_vec()
                .unwrap();
            glam::DMat4::from_cols_array(&data.try_into().unwrap()).transpose()
        })
        .collect()
}

#[test]
fn written_cameras_in_every_layout_match_the_rendered_alpha() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("blob");
    let report = synth::synthesize(&tiny_scene(Shape::Blob), &out, &|_| {}).unwrap();
    for file in [
        "transforms_train.json",
        "transforms_test.json",
        "transforms_test_relight.json",
        "train/r_0.png",
        "train/r_0.exr",
        "test_relight/r_1.exr",
        "image/004.png",
        "mask/004.png",
        "cameras_sphere.npz",
        "sparse/0/points3D.txt",
        "gt/test/001_diffuse_albedo.exr",
        "gt/test/001_depth.png",
        "gt/test/000_roughness.png",
        "gt/env_train.exr",
        "gt/env_relight.exr",
        "metadata.json",
    ] {
        assert!(out.join(file).is_file(), "missing {file}");
    }
    let mesh = TriMesh::load(&out.join("gt/mesh.ply")).unwrap();
    assert_eq!(mesh.triangles, report.mesh.triangles);

    let all: Vec<Camera> = report
        .train_cameras
        .iter()
        .chain(&report.test_cameras)
        .copied()
        .collect();
    let images: Vec<String> = (0..report.train_cameras.len())
        .map(|i| format!("train/r_{i}.png"))
        .chain((0..report.test_cameras.len()).map(|i| format!("test/r_{i}.png")))
        .collect();
    let layouts: Vec<(&str, Vec<Camera>)> = vec![
        ("written", all.clone()),
        (
            "nerf",
            nerf_cameras(&out.join("transforms_train.json"))
                .into_iter()
                .chain(nerf_cameras(&out.join("transforms_test.json")))
                .collect(),
        ),
        ("colmap", colmap_cameras(&out.join("sparse/0"))),
    ];
    for (name, cameras) in &layouts {
        assert_eq!(cameras.len(), all.len(), "{name}");
        for (camera, image) in cameras.iter().zip(&images) {
            let (alpha, w, h) = alpha_mask(&out.join(image));
            let silhouette = rasterise(&mesh, w, h, |p| camera.project(p));
            let score = iou(&silhouette, &alpha);
            assert!(score >= 0.98, "{name} {image}: IoU {score}");
        }
    }
    // NeuS: d·[x, y, 1] = world_mat·[X, 1] lands on the same silhouette.
    for (p, image) in neus_projections(&out.join("cameras_sphere.npz"), all.len())
        .iter()
        .zip(&images)
    {
        let (alpha, w, h) = alpha_mask(&out.join(image));
        let silhouette = rasterise(&mesh, w, h, |x| {
            let q = *p * x.extend(1.0);
            (q.z > 0.0).then(|| DVec2::new(q.x / q.z, q.y / q.z))
        });
        let score = iou(&silhouette, &alpha);
        assert!(score >= 0.98, "neus {image}: IoU {score}");
        let mask = image::open(out.join("mask").join(format!(
            "{:03}.png",
            images.iter().position(|i| i == image).unwrap()
        )))
        .unwrap()
        .into_luma8();
        let mask: Vec<bool> = mask.pixels().map(|m| m.0[0] > 127).collect();
        assert!(
            iou(&mask, &alpha) > 0.999,
            "mask/ disagrees with the alpha of {image}"
        );
    }
    let metadata: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metadata.json")).unwrap()).unwrap();
    assert_eq!(metadata["seed"], 0);
    // The references of the metrics get eight times the training views' samples (16 in tiny_scene).
    assert_eq!(metadata["counts"]["spp"], 16);
    assert_eq!(metadata["counts"]["test_spp"], 128);
    assert!(metadata["timing_s"]["total"].as_f64().unwrap() > 0.0);
    let relight: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("transforms_test_relight.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(relight["envmap"], "gt/env_relight.exr");
}

/// Runs `synthesize` on a scene that must fail and checks the message and that nothing is left behind.
fn assert_fails_cleanly(desc: &SceneDesc, expected: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let message = synth::synthesize(desc, &out, &|_| {})
        .unwrap_err()
        .to_string();
    assert!(
        message.contains(expected),
        "expected {expected:?} in {message:?}"
    );
    assert!(!out.exists(), "output left behind for {expected}");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "partial folder left behind for {expected}"
    );
}

#[test]
fn bad_input_fails_with_a_clear_error_and_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let tetra_with_fin =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 -1 0\nf 1 2 3\nf 1 2 4\nf 1 2 5\n";
    let cases = [
        (write("fin.obj", tetra_with_fin), "non-manifold"),
        (write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces"),
        (
            write(
                "nan.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
            ),
            "not finite",
        ),
        (dir.path().join("absent.obj"), "absent.obj"),
    ];
    for (mesh, expected) in cases {
        let mut desc = tiny_scene(Shape::Blob);
        desc.geometry.shape = None;
        desc.geometry.mesh = Some(mesh);
        assert_fails_cleanly(&desc, expected);
    }
    let mut desc = tiny_scene(Shape::Blob);
    desc.lighting.relight = EnvDesc {
        exr: Some(write("broken.exr", "not an exr")),
        ..EnvDesc::default()
    };
    assert_fails_cleanly(&desc, "broken.exr");

    let toml = write(
        "scene.toml",
        "[geometry]\nshape = \"blob\"\n[render]\nspp = 4\nbounces = 3\n",
    );
    let message = SceneDesc::from_toml_file(&toml).unwrap_err().to_string();
    assert!(
        message.contains("scene.toml") && message.contains("bounces"),
        "{message}"
    );
    assert!(
        SceneDesc::preset("chrome", None)
            .unwrap_err()
            .to_string()
            .contains("unknown preset")
    );
}

#[test]
fn an_existing_output_folder_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let message = synth::synthesize(&tiny_scene(Shape::Sphere), dir.path(), &|_| {})
        .unwrap_err()
        .to_string();
    assert!(message.contains("already exists"), "{message}");
}

#[test]
fn an_exr_environment_is_rotated_into_the_world_frame_and_written_back() {
    use scene::envmap::EnvMap;
    let dir = tempfile::tempdir().unwrap();
    let source = EnvMap::from_fn(32, 16, |d| {
        [d.x.max(0.0) * 4.0, d.y.max(0.0), 0.2 + d.z.max(0.0)]
    });
    let path = dir.path().join("studio.exr");
    source.save_exr(&path).unwrap();
    let mut desc = tiny_scene(Shape::Sphere);
    desc.cameras.resolution = 16;
    desc.render.spp = 2;
    desc.lighting.train = EnvDesc {
        exr: Some(path),
        rotation_deg: 90.0,
        ..EnvDesc::default()
    };
    let out = dir.path().join("out");
    synth::synthesize(&desc, &out, &|_| {}).unwrap();
    let written = EnvMap::load(&out.join("gt/env_train.exr")).unwrap();
    // A quarter turn about +z takes the bright +x side to +y.
    let (plus_y, plus_x) = (
        written.radiance(glam::Vec3::Y),
        written.radiance(glam::Vec3::X),
    );
    assert!(
        (plus_y[0] - 4.0).abs() < 0.1 && plus_x[0] < 0.5,
        "+y {plus_y:?}, +x {plus_x:?}"
    );
    assert_eq!(written, source.rotated_about_z(std::f32::consts::FRAC_PI_2));
}

#[test]
fn per_vertex_colours_become_the_diffuse_albedo() {
    use scene::colour::srgb_to_linear;
    use synth::desc::{GeometryDesc, UpAxis};
    let dir = tempfile::tempdir().unwrap();
    let geometry = GeometryDesc {
        shape: Some(Shape::Sphere),
        mesh: None,
        radius: 1.0,
        up: UpAxis::Z,
        tessellation: 24,
    };
    let (sphere, _) = synth::shapes::build_geometry(&geometry).unwrap();
    let mut ply = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         property uchar red\nproperty uchar green\nproperty uchar blue\nelement face {}\n\
         property list uchar int vertex_indices\nend_header\n",
        sphere.positions.len(),
        sphere.triangles.len()
    );
    for p in &sphere.positions {
        ply += &format!("{} {} {} 200 100 50\n", p.x, p.y, p.z);
    }
    for t in &sphere.triangles {
        ply += &format!("3 {} {} {}\n", t[0], t[1], t[2]);
    }
    let path = dir.path().join("coloured.ply");
    std::fs::write(&path, ply).unwrap();
    let mut desc = tiny_scene(Shape::Sphere);
    desc.geometry.shape = None;
    desc.geometry.mesh = Some(path);
    desc.material.diffuse_from_mesh = true;
    desc.cameras.resolution = 24;
    desc.render.spp = 2;
    let out = dir.path().join("out");
    synth::synthesize(&desc, &out, &|_| {}).unwrap();
    let albedo = image::open(out.join("gt/test/000_diffuse_albedo.exr"))
        .unwrap()
        .into_rgb32f();
    let mask = image::open(out.join("gt/test/000_mask.png"))
        .unwrap()
        .into_luma8();
    let expected = [200.0f32, 100.0, 50.0].map(|c| srgb_to_linear(c / 255.0));
    let mut checked = 0;
    for (a, m) in albedo.pixels().zip(mask.pixels()) {
        if m.0[0] == 255 {
            assert!(
                (0..3).all(|k| (a.0[k] - expected[k]).abs() < 1e-4),
                "{:?} vs {expected:?}",
                a.0
            );
            checked += 1;
        }
    }
    assert!(checked > 20);

    let mut plain = tiny_scene(Shape::Sphere);
    let obj = dir.path().join("plain.obj");
    sphere.write_obj(&obj).unwrap();
    plain.geometry.shape = None;
    plain.geometry.mesh = Some(obj);
    plain.material.diffuse_from_mesh = true;
    assert_fails_cleanly(&plain, "no per-vertex colours");
}
