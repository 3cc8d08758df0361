//! A COLMAP binary model: one of `cameras.bin`, `images.bin`, `points3D.bin` (picked by the first byte) beside
//! the seed's other two and three images.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    factored_neus_fuzz::load_colmap(
        data,
        "bin",
        [
            include_bytes!("../seeds/colmap_binary/cameras"),
            include_bytes!("../seeds/colmap_binary/images"),
            include_bytes!("../seeds/colmap_binary/points3D"),
        ],
    );
});
