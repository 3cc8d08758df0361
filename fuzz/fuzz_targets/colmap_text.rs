//! A COLMAP text model: one of `cameras.txt`, `images.txt`, `points3D.txt` (picked by the first byte) beside
//! the seed's other two and three images.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    factored_neus_fuzz::load_colmap(
        data,
        "txt",
        [
            include_bytes!("../seeds/colmap_text/cameras"),
            include_bytes!("../seeds/colmap_text/images"),
            include_bytes!("../seeds/colmap_text/points3D"),
        ],
    );
});
