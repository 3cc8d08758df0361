//! PLY meshes (ascii and binary little-endian headers and payloads) through `TriMesh::parse_with_colours`.
#![no_main]

use std::path::Path;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let path = Path::new("fuzz.ply");
    if let Err(e) = scene::mesh::TriMesh::parse_with_colours(path, data) {
        factored_neus_fuzz::assert_names(&e.to_string(), path);
    }
});
