//! Writes the seed inputs of the fuzz targets (`fuzz/seeds/<target>/`) with this crate's own writers, so every
//! seed is a file the loaders accept. Run after a format change: `cargo test --release -p scene --test fuzz_seeds
//! -- --ignored`.

mod common;

use std::path::Path;

use common::*;
use scene::envmap::EnvMap;
use scene::formats::{self, DatasetFormat, colmap};
use scene::mesh::{PlyEncoding, TriMesh};

/// `from` copied to `fuzz/seeds/{to}`, prefixed with `prefix` (the selector byte of the COLMAP targets).
fn seed(from: &Path, to: &str, prefix: &[u8]) {
    let target = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/seeds")
        .join(to);
    std::fs::create_dir_all(target.parent().unwrap()).unwrap();
    let mut bytes = prefix.to_vec();
    bytes.extend(std::fs::read(from).unwrap());
    std::fs::write(target, bytes).unwrap();
}

#[test]
#[ignore = "writes fuzz/seeds; run with --ignored to regenerate them"]
fn write_fuzz_seeds() {
    let tmp = tempfile::tempdir().unwrap();
    let source = dataset(3, None);
    let written = |format: DatasetFormat| {
        let dir = tmp.path().join(format.name());
        formats::write(&source, &dir, format).unwrap();
        dir
    };
    let blender = written(DatasetFormat::Blender);
    seed(
        &blender.join("transforms_train.json"),
        "transforms/blender.json",
        &[],
    );
    let ngp = written(DatasetFormat::Ngp);
    seed(&ngp.join("transforms.json"), "transforms/ngp.json", &[]);
    let neus = written(DatasetFormat::Neus);
    seed(
        &neus.join("cameras_sphere.npz"),
        "neus_npz/cameras_sphere.npz",
        &[],
    );
    for (encoding, target, extension) in [
        (colmap::Encoding::Text, "colmap_text", "txt"),
        (colmap::Encoding::Binary, "colmap_binary", "bin"),
    ] {
        let dir = tmp.path().join(target);
        colmap::write(&source, &dir, encoding).unwrap();
        for (selector, name) in ["cameras", "images", "points3D"].into_iter().enumerate() {
            let file = dir.join("sparse/0").join(format!("{name}.{extension}"));
            seed(&file, &format!("{target}/{name}"), &[selector as u8]);
        }
    }

    let mesh = TriMesh {
        positions: vec![
            glam::DVec3::ZERO,
            glam::DVec3::X,
            glam::DVec3::Y,
            glam::DVec3::Z,
        ],
        triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    };
    for (name, encoding) in [
        ("ascii.ply", PlyEncoding::Ascii),
        ("binary.ply", PlyEncoding::BinaryLittleEndian),
    ] {
        let path = tmp.path().join(name);
        mesh.write_ply(&path, encoding).unwrap();
        seed(&path, &format!("mesh_ply/{name}"), &[]);
    }
    let obj = tmp.path().join("tetrahedron.obj");
    mesh.write_obj(&obj).unwrap();
    seed(&obj, "mesh_obj/tetrahedron.obj", &[]);

    let env = EnvMap::from_fn(8, 4, |d| [d.z.abs() * 3.0, 0.5, 10.0]);
    let exr = tmp.path().join("env.exr");
    env.save_exr(&exr).unwrap();
    seed(&exr, "envmap/env.exr", &[]);
    let hdr = tmp.path().join("env.hdr");
    let mut image = scene::image::RgbImage::new(env.width, env.height);
    image.data = env.pixels.iter().flatten().copied().collect();
    scene::image::write_hdr(&hdr, &image).unwrap();
    seed(&hdr, "envmap/env.hdr", &[]);
}
