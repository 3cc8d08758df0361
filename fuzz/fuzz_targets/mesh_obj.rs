//! OBJ meshes (`v` with optional colours, `f` index forms and negative indices) through `TriMesh::parse_with_colours`.
#![no_main]

use std::path::Path;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let path = Path::new("fuzz.obj");
    if let Err(e) = scene::mesh::TriMesh::parse_with_colours(path, data) {
        factored_neus_fuzz::assert_names(&e.to_string(), path);
    }
});
