//! A NeuS/IDR `cameras_sphere.npz` (zip of `world_mat_i`/`scale_mat_i` arrays) beside three images.
#![no_main]

use factored_neus_fuzz::{load_dataset, put, scratch};
use scene::formats::DatasetFormat;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let root = scratch(&["image/000000.png", "image/000001.png", "image/000002.png"]);
    put(root, "cameras_sphere.npz", data);
    load_dataset(root, DatasetFormat::Neus);
});
