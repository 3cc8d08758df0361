//! Environment maps through `EnvMap::load`: Radiance HDR when the bytes start with its `#?` signature, else EXR.
#![no_main]

use factored_neus_fuzz::{assert_names, put, scratch};

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let name = if data.starts_with(b"#?") {
        "env.hdr"
    } else {
        "env.exr"
    };
    let path = put(scratch(&[]), name, data);
    if let Err(e) = scene::envmap::EnvMap::load(&path) {
        assert_names(&e.to_string(), &path);
    }
});
