//! A `transforms*.json` loaded both as NeRF-synthetic `transforms_train.json` and as instant-ngp
//! `transforms.json`, beside the images the seed lists.
#![no_main]

use factored_neus_fuzz::{load_dataset, put, scratch};
use scene::formats::DatasetFormat;

/// The images the seed's frames name, for each layout.
const IMAGES: [&str; 6] = [
    "blender/train/f00.png",
    "blender/train/f01.png",
    "blender/train/f02.png",
    "ngp/images/f00.png",
    "ngp/images/f01.png",
    "ngp/images/f02.png",
];

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let root = scratch(&IMAGES);
    for (folder, file, format) in [
        ("blender", "transforms_train.json", DatasetFormat::Blender),
        ("ngp", "transforms.json", DatasetFormat::Ngp),
    ] {
        put(root, &format!("{folder}/{file}"), data);
        load_dataset(&root.join(folder), format);
    }
});
