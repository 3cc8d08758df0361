//! What the fuzz targets share: one scratch folder per process, where the fuzzed file is written beside fixed
//! valid companions (the images a camera file lists), and the check that a refusal names the file.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use scene::dataset::{Dataset, LoadOptions};
use scene::formats::DatasetFormat;

/// Width and height of the companion images: the size the seeds' cameras were written for.
const IMAGE_SIZE: (u32, u32) = (40, 30);

static SCRATCH: OnceLock<tempfile::TempDir> = OnceLock::new();

/// The process's scratch folder; the first call also writes a blank PNG at each of `images` (relative paths).
pub fn scratch(images: &[&str]) -> &'static Path {
    SCRATCH
        .get_or_init(|| {
            let dir = tempfile::Builder::new()
                .prefix("factored-neus-fuzz")
                .tempdir()
                .expect("cannot create the scratch folder");
            let image = scene::image::RgbImage::new(IMAGE_SIZE.0, IMAGE_SIZE.1);
            for name in images {
                let path = put(dir.path(), name, &[]);
                scene::image::write_png(&path, &image, None)
                    .expect("cannot write a companion image");
            }
            dir
        })
        .path()
}

/// Writes `bytes` to `relative` under `dir` (creating folders) and returns its path.
pub fn put(dir: &Path, relative: &str, bytes: &[u8]) -> PathBuf {
    let path = dir.join(relative);
    std::fs::create_dir_all(path.parent().expect("a relative file path has a parent"))
        .expect("cannot create a scratch sub-folder");
    std::fs::write(&path, bytes).expect("cannot write a scratch file");
    path
}

/// Panics (a finding) unless `message`, the text of an error, names `file`.
pub fn assert_names(message: &str, file: &Path) {
    let name = file.to_string_lossy();
    assert!(
        message.contains(name.as_ref()),
        "the error does not name {name}: {message}"
    );
}

/// Loads the dataset in `dir` as `format`, sizes only and without masks (the fastest the loader goes); a refusal
/// must name a file or folder inside `dir`.
pub fn load_dataset(dir: &Path, format: DatasetFormat) {
    let options = LoadOptions {
        format: Some(format),
        pixels: false,
        masks: false,
        ..LoadOptions::default()
    };
    if let Err(e) = Dataset::load(dir, &options) {
        assert_names(&e.to_string(), dir);
    }
}

/// The small model the checkpoint target loads into: a dense 2×3 parameter and a sparse 4×2 table, with Adam.
/// `crates/nn/tests/adam_and_checkpoint.rs` writes the seed checkpoint from the same model.
pub fn checkpoint_model() -> (Vec<nn::Parameter>, nn::Adam) {
    let view = |name: &str, shape: Vec<usize>| nn::TensorView {
        name: name.into(),
        shape,
        offset: 0,
    };
    let params = vec![
        nn::Parameter::dense("mlp", vec![0.0; 6], vec![view("weight", vec![2, 3])], 1e-2),
        nn::Parameter::sparse_rows(
            "grid",
            vec![0.0; 8],
            vec![view("table", vec![4, 2])],
            1e-2,
            2,
        ),
    ];
    let adam = nn::Adam::new(
        nn::AdamConfig::default(),
        nn::LrSchedule::constant(),
        &params,
    );
    (params, adam)
}

/// COLMAP model files, in the order a COLMAP target's first input byte picks them.
pub const COLMAP_FILES: [&str; 3] = ["cameras", "images", "points3D"];

/// Writes a COLMAP model (`sparse/0/*.{extension}`) beside three images and loads it. The input's first byte
/// (mod 3) picks the file of [`COLMAP_FILES`] the rest of it becomes; the other two are taken from `seeds`, three
/// inputs of that form (selector byte, valid file) in [`COLMAP_FILES`] order.
pub fn load_colmap(data: &[u8], extension: &str, seeds: [&[u8]; 3]) {
    let Some((&selector, file)) = data.split_first() else {
        return;
    };
    let root = scratch(&["images/f00.png", "images/f01.png", "images/f02.png"]);
    let fuzzed = usize::from(selector) % COLMAP_FILES.len();
    for (i, (name, seed)) in COLMAP_FILES.iter().zip(seeds).enumerate() {
        let bytes = if i == fuzzed { file } else { &seed[1..] };
        put(root, &format!("sparse/0/{name}.{extension}"), bytes);
    }
    load_dataset(root, DatasetFormat::Colmap);
}
