//! Round trips through the writers and readers, and the files the readers must refuse.

use super::*;

fn tetrahedron() -> TriMesh {
    TriMesh {
        positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z],
        triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    }
}

#[test]
fn ply_and_obj_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = tetrahedron();
    let writers: [(&str, PlyEncoding, bool); 3] = [
        ("a.ply", PlyEncoding::Ascii, false),
        ("b.ply", PlyEncoding::BinaryLittleEndian, false),
        ("c.obj", PlyEncoding::Ascii, true),
    ];
    for (name, encoding, obj) in writers {
        let path = dir.path().join(name);
        if obj {
            mesh.write_obj(&path).unwrap()
        } else {
            mesh.write_ply(&path, encoding).unwrap()
        }
        assert_eq!(TriMesh::load(&path).unwrap(), mesh, "{name}");
    }
}

#[test]
fn obj_polygons_and_index_forms() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("quad.obj");
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3//1 -1\n";
    fs::write(&path, text).unwrap();
    let mesh = TriMesh::load(&path).unwrap();
    assert_eq!(mesh.triangles, vec![[0, 1, 2], [0, 2, 3]]);
}

#[test]
fn bad_meshes_are_rejected_with_the_file_named() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"),
        (
            "nan.obj",
            "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
            "not finite",
        ),
        (
            "range.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
            "out of range",
        ),
        (
            "fin.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 -1 0\nf 1 2 3\nf 1 2 4\nf 1 2 5\n",
            "non-manifold",
        ),
    ];
    for (name, text, expected) in cases {
        let path = dir.path().join(name);
        fs::write(&path, text).unwrap();
        let message = TriMesh::load(&path).unwrap_err().to_string();
        assert!(
            message.contains(expected) && message.contains(name),
            "{name}: {message}"
        );
    }
    let missing = TriMesh::load(&dir.path().join("missing.ply"))
        .unwrap_err()
        .to_string();
    assert!(missing.contains("missing.ply"), "{missing}");
}

#[test]
fn ply_counts_the_payload_cannot_hold_are_refused_at_once() {
    let header = |vertices: &str, extra: &str| {
        format!(
            "ply\nformat binary_little_endian 1.0\nelement vertex {vertices}\nproperty float x\n\
             property float y\nproperty float z\n{extra}element face 1\n\
             property list uchar int vertex_indices\nend_header\n"
        )
    };
    let path = Path::new("huge.ply");
    // A vertex count far beyond the 12 payload bytes: refused before reading (or allocating) anything.
    let bytes = [header("4000000000000", "").as_bytes(), &[0; 12]].concat();
    let message = TriMesh::parse_with_colours(path, &bytes)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("huge.ply") && message.contains("announces 4000000000000 records"),
        "{message}"
    );
    // An element without properties takes no bytes: a huge count of it is skipped, not looped over.
    let mut bytes = header("3", "element note 18446744073709551615\n").into_bytes();
    for v in [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
        v.iter().for_each(|c| bytes.extend(c.to_le_bytes()));
    }
    bytes.push(3);
    [0i32, 1, 2]
        .iter()
        .for_each(|i| bytes.extend(i.to_le_bytes()));
    let (mesh, _) = TriMesh::parse_with_colours(path, &bytes).unwrap();
    assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
}

#[test]
fn vertex_colours_are_read_from_ply_and_obj() {
    let dir = tempfile::tempdir().unwrap();
    let ply = dir.path().join("c.ply");
    let header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n\
                  property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n\
                  property list uchar int vertex_indices\nend_header\n";
    fs::write(
        &ply,
        format!("{header}0 0 0 255 0 51\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n"),
    )
    .unwrap();
    let (mesh, colours) = TriMesh::load_with_colours(&ply).unwrap();
    assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
    assert_eq!(colours.unwrap()[0], [1.0, 0.0, 0.2]);
    let obj = dir.path().join("c.obj");
    fs::write(
        &obj,
        "v 0 0 0 0.5 0.25 1\nv 1 0 0 0 0 0\nv 0 1 0 1 1 1\nf 1 2 3\n",
    )
    .unwrap();
    assert_eq!(
        TriMesh::load_with_colours(&obj).unwrap().1.unwrap()[0],
        [0.5, 0.25, 1.0]
    );
    let plain = dir.path().join("p.obj");
    fs::write(&plain, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert_eq!(TriMesh::load_with_colours(&plain).unwrap().1, None);
}

#[test]
fn normalise_puts_the_farthest_vertex_on_the_sphere() {
    let mut mesh = tetrahedron();
    mesh.normalise_into_sphere(2.0);
    let (_, r) = mesh.bounding_sphere();
    let farthest = mesh
        .positions
        .iter()
        .map(|p| p.length())
        .fold(0.0, f64::max);
    assert!((farthest - 2.0).abs() < 1e-12 && (r - 2.0).abs() < 1e-12);
}
