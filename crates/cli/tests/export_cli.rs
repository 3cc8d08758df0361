//! `export` end to end on tiny trained runs: the textured asset folder (glb, OBJ + MTL, PLY, maps, light,
//! asset.json), the stage-1-only fallback, `--mesh-only`, and the refusals of bad input. When the Khronos validator
//! is installed (`bash bench/gltf_check.sh` installs it into bench/node_modules) the glb is validated too.

use std::path::Path;
mod common;

use common::{path, run, synth_scene, tiny_config};

/// Trains stages 1 (and with `all`, 2 and 3) of the tiny scene into `out`.
fn tiny_run(dir: &Path, out: &Path, all: bool) {
    let data = dir.join("data");
    if !data.exists() {
        synth_scene(&data, 4, 24);
        std::fs::write(dir.join("small.toml"), tiny_config("")).unwrap();
    }
    let config = dir.join("small.toml");
    let mut args = vec![
        "train",
        "--data",
        path(&data),
        "--out",
        path(out),
        "--config",
        path(&config),
        "--mesh-resolution",
        "32",
        "--iters",
        "4",
    ];
    if !all {
        args.extend(["--stage", "1"]);
    }
    let (ok, log) = run(&args);
    assert!(ok, "{log}");
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn export_writes_a_textured_asset_and_refuses_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let run_dir = dir.path().join("run");
    tiny_run(dir.path(), &run_dir, true);
    let asset = run_dir.join("asset");
    let (ok, log) = run(&[
        "export",
        path(&run_dir),
        "--texture-size",
        "256",
        "--triangles",
        "1000",
        "--format",
        "glb,obj,ply",
    ]);
    assert!(ok, "{log}");
    for file in [
        "asset.json",
        "model.glb",
        "model.obj",
        "model.mtl",
        "model.ply",
        "base_colour.png",
        "metallic_roughness.png",
        "specular.png",
        "normal.png",
        "roughness.png",
        "metallic.png",
        "environment.hdr",
        "environment_lobes.json",
    ] {
        assert!(asset.join(file).is_file(), "{file}: {log}");
    }
    let description = json(&asset.join("asset.json"));
    assert_eq!(description["stage3"], true, "{description}");
    assert_eq!(description["texture_size"], 256);
    let triangles = description["triangles"].as_u64().unwrap();
    assert!(triangles > 0 && triangles <= 1000, "{description}");
    let m = description["frame"]["world_to_asset"].as_array().unwrap();
    assert_eq!(m.len(), 4);
    assert_eq!(m[3], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
    assert_eq!(description["light"]["file"], "environment.hdr");
    let spaces: Vec<(&str, &str)> = description["maps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            (
                m["file"].as_str().unwrap(),
                m["colour_space"].as_str().unwrap(),
            )
        })
        .collect();
    assert!(spaces.contains(&("base_colour.png", "srgb")), "{spaces:?}");
    assert!(spaces.contains(&("metallic_roughness.png", "linear")));
    let env = image::open(asset.join("environment.hdr"))
        .unwrap()
        .into_rgb32f();
    assert_eq!(env.dimensions(), (512, 256));

    // The glb parses back with the mesh, the material, its four embedded textures and the specular extension.
    let glb = gltf::Gltf::open(asset.join("model.glb")).unwrap();
    let doc = &glb.document;
    assert_eq!(
        doc.extensions_used().collect::<Vec<_>>(),
        ["KHR_materials_specular"]
    );
    assert_eq!(doc.textures().count(), 4);
    let primitive = doc.meshes().next().unwrap().primitives().next().unwrap();
    assert_eq!(primitive.indices().unwrap().count() as u64, 3 * triangles);
    let vertices = primitive.get(&gltf::Semantic::Positions).unwrap().count();
    assert_eq!(description["vertices"].as_u64().unwrap(), vertices as u64);
    assert!(primitive.get(&gltf::Semantic::TexCoords(0)).is_some());
    assert!(primitive.material().specular().is_some());
    let tangents = primitive.get(&gltf::Semantic::Tangents).unwrap();
    assert_eq!(tangents.count(), vertices);
    assert!(primitive.material().normal_texture().is_some());
    // The SDF's normal stays close to the simplified mesh's: the tangent-space map is mostly (0.5, 0.5, 1).
    let normal = image::open(asset.join("normal.png")).unwrap().to_rgb8();
    let mean = |c: usize| {
        normal.pixels().map(|p| f64::from(p.0[c])).sum::<f64>() / f64::from(256 * 256) / 255.0
    };
    assert!(
        mean(2) > 0.9 && (mean(0) - 0.5).abs() < 0.05 && (mean(1) - 0.5).abs() < 0.05,
        "mean normal-map code ({}, {}, {})",
        mean(0),
        mean(1),
        mean(2)
    );
    let mtl = std::fs::read_to_string(asset.join("model.mtl")).unwrap();
    assert!(mtl.contains("map_Bump -bm 1 normal.png"), "{mtl}");
    for name in [
        "base_colour.png",
        "metallic_roughness.png",
        "specular.png",
        "normal.png",
    ] {
        let map = image::open(asset.join(name)).unwrap();
        assert_eq!((map.width(), map.height()), (256, 256), "{name}");
    }
    let obj = scene::mesh::TriMesh::load(&asset.join("model.obj")).unwrap();
    assert_eq!(obj.triangles.len() as u64, triangles);
    let (ply, colours) = scene::mesh::TriMesh::load_with_colours(&asset.join("model.ply")).unwrap();
    assert_eq!(ply.triangles.len() as u64, triangles);
    assert!(colours.is_some());
    validate_if_installed(&asset.join("model.glb"));

    // The viewer: a self-contained page in the asset, and `view` serving it on 127.0.0.1 only.
    let page = std::fs::read_to_string(asset.join("viewer.html")).unwrap();
    assert!(
        page.contains("data:model/gltf-binary;base64,") && page.contains("data:image/vnd.radiance")
    );
    check_view_server(&run_dir);

    // Turntables: N cameras around the object, their PNGs and a looping GIF of as many frames.
    let orbit = dir.path().join("orbit");
    let (ok, log) = run(&[
        "render",
        path(&run_dir),
        "--orbit",
        "4",
        "--out",
        path(&orbit),
    ]);
    assert!(ok, "{log}");
    let envmap = asset.join("environment.hdr");
    let relit = dir.path().join("relit");
    let (ok, log) = run(&[
        "relight",
        path(&run_dir),
        "--envmap",
        path(&envmap),
        "--orbit",
        "3",
        "--out",
        path(&relit),
    ]);
    assert!(ok, "{log}");
    for (folder, views) in [(&orbit, 4), (&relit, 3)] {
        for i in 0..views {
            assert!(folder.join(format!("orbit_{i:03}.png")).is_file(), "{i}");
        }
        let gif = std::fs::File::open(folder.join("orbit.gif")).unwrap();
        let decoder = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(gif)).unwrap();
        use image::AnimationDecoder;
        assert_eq!(decoder.into_frames().count(), views);
    }
    assert!(orbit.join("orbit_000_rerender.png").is_file());
    let (ok, log) = run(&[
        "render",
        path(&run_dir),
        "--orbit",
        "0",
        "--out",
        path(&orbit),
    ]);
    assert!(!ok && log.contains("--orbit 0"), "{log}");

    // A second export replaces the first; nothing temporary is left beside it.
    let (ok, log) = run(&["export", path(&run_dir), "--texture-size", "64"]);
    assert!(ok, "{log}");
    assert_eq!(json(&asset.join("asset.json"))["texture_size"], 64);
    assert!(
        !asset.join("model.obj").exists(),
        "the earlier export was replaced"
    );
    let leftovers: Vec<_> = std::fs::read_dir(&run_dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with('.'))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");

    // Refusals name the value or file, exit non-zero and write nothing.
    let never = dir.path().join("never");
    for (size, what) in [("1000", "not a power of two"), ("16384", "16384")] {
        let (ok, log) = run(&[
            "export",
            path(&run_dir),
            "--texture-size",
            size,
            "--out",
            path(&never),
        ]);
        assert!(
            !ok && log.contains(what) && log.contains("--texture-size"),
            "{log}"
        );
    }
    let crowded = dir.path().join("crowded");
    std::fs::create_dir(&crowded).unwrap();
    std::fs::write(crowded.join("notes.txt"), "mine").unwrap();
    let (ok, log) = run(&["export", path(&run_dir), "--out", path(&crowded)]);
    assert!(
        !ok && log.contains("notes.txt") && log.contains("other files"),
        "{log}"
    );
    assert_eq!(std::fs::read_dir(&crowded).unwrap().count(), 1);
    let missing = dir.path().join("missing.ply");
    let (ok, log) = run(&[
        "export",
        path(&run_dir),
        "--mesh",
        path(&missing),
        "--out",
        path(&never),
    ]);
    assert!(
        !ok && log.contains("missing.ply") && log.contains("no such mesh"),
        "{log}"
    );
    let (ok, log) = run(&[
        "export",
        path(&dir.path().join("data")),
        "--out",
        path(&never),
    ]);
    assert!(!ok && log.contains("not a factored-neus run"), "{log}");
    assert!(!never.exists());

    // --mesh-only is the mesh export of before, at any resolution.
    let mesh_dir = dir.path().join("mesh24");
    let (ok, log) = run(&[
        "export",
        path(&run_dir),
        "--mesh-only",
        "--mesh-resolution",
        "24",
        "--out",
        path(&mesh_dir),
    ]);
    assert!(ok, "{log}");
    assert!(mesh_dir.join("mesh.ply").is_file() && mesh_dir.join("mesh.obj").is_file());
    let (ok, log) = run(&[
        "export",
        path(&run_dir),
        "--mesh-only",
        "--texture-size",
        "64",
    ]);
    assert!(!ok && log.contains("--mesh-only"), "{log}");

    // A stage-3 checkpoint that is not this version's (here stage 2's tensors) is refused, naming the file and
    // what it lacks, and nothing is written.
    let checkpoints = run_dir.join("checkpoints");
    std::fs::copy(
        checkpoints.join("stage2.safetensors"),
        checkpoints.join("stage3.safetensors"),
    )
    .unwrap();
    let (ok, log) = run(&["export", path(&run_dir), "--out", path(&never)]);
    assert!(
        !ok && log.contains("stage3.safetensors") && log.contains("missing"),
        "{log}"
    );
    assert!(!never.exists());
}

#[test]
fn a_run_without_stage3_exports_the_stage1_colour_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let run_dir = dir.path().join("run1");
    tiny_run(dir.path(), &run_dir, false);
    // Without --quiet, so the notice on stderr shows.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_factored-neus"))
        .args(["export", path(&run_dir), "--texture-size", "64"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("no stage-3 checkpoint"), "{stderr}");
    let description = json(&run_dir.join("asset/asset.json"));
    assert_eq!(description["stage3"], false);
    assert!(
        description["base_colour_source"]
            .as_str()
            .unwrap()
            .contains("stage-1")
    );
    assert!(description["light"].is_null());
    assert!(!run_dir.join("asset/environment.hdr").exists());
    // A run without a stage-1 checkpoint is refused, naming it.
    std::fs::remove_file(run_dir.join("checkpoints/stage1.safetensors")).unwrap();
    let (ok, log) = run(&[
        "export",
        path(&run_dir),
        "--out",
        path(&dir.path().join("x")),
    ]);
    assert!(!ok && log.contains("stage1.safetensors"), "{log}");
}

/// Starts `view RUN --port 0`, fetches the page, the model and a path outside the asset, then stops it.
fn check_view_server(run_dir: &Path) {
    use std::io::{BufRead, Read, Write};
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_factored-neus"))
        .args(["view", path(run_dir), "--port", "0"])
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    std::io::BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let url = line
        .split_whitespace()
        .find(|w| w.starts_with("http://127.0.0.1:"));
    let address = url
        .unwrap()
        .trim_start_matches("http://")
        .trim_end_matches('/')
        .to_owned();
    let get = |target: &str| {
        let mut stream = std::net::TcpStream::connect(&address).unwrap();
        write!(stream, "GET {target} HTTP/1.1\r\nHost: x\r\n\r\n").unwrap();
        let mut reply = Vec::new();
        stream.read_to_end(&mut reply).unwrap();
        reply
    };
    let page = String::from_utf8_lossy(&get("/")).into_owned();
    let model = get("/model.glb");
    let outside = String::from_utf8_lossy(&get("/../run.json")).into_owned();
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        page.starts_with("HTTP/1.1 200") && page.contains(r#""model":"model.glb""#),
        "{line}"
    );
    assert!(model.starts_with(b"HTTP/1.1 200") && model.windows(4).any(|w| w == b"glTF"));
    assert!(outside.starts_with("HTTP/1.1 404"), "{outside}");
    // A run without an export is refused, naming the missing model.
    let (ok, log) = run(&["view", path(&run_dir.join("checkpoints"))]);
    assert!(
        !ok && log.contains("model.glb") && log.contains("export"),
        "{log}"
    );
}

/// Runs bench/gltf_validate.mjs on `glb` when node and the validator are installed; prints a notice otherwise.
fn validate_if_installed(glb: &Path) {
    let bench = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bench");
    if !bench.join("node_modules/gltf-validator").is_dir() {
        eprintln!(
            "notice: the Khronos glTF validator is not installed (bash bench/gltf_check.sh installs it); not validated"
        );
        return;
    }
    let Ok(out) = std::process::Command::new("node")
        .arg(bench.join("gltf_validate.mjs"))
        .arg(glb)
        .output()
    else {
        eprintln!("notice: node is not installed; the glb was not validated");
        return;
    };
    let report = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{report}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value = serde_json::from_str(&report).unwrap();
    assert_eq!(report["errors"], 0, "{report}");
}
