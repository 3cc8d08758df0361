//! Where synth, scene and asset meet: a dataset written by `factored-neus synth` loads in each of its three
//! layouts (NeRF-synthetic, NeuS/IDR, COLMAP text) with scene's own loaders, the three give the same cameras, and
//! `gt/mesh.ply` rasterised with every loaded camera covers that view's mask (silhouette IoU ≥ 0.98).

use std::path::Path;
use std::process::Command;

use scene::camera::Camera;
use scene::dataset::{Dataset, LoadOptions, Split};
use scene::formats::DatasetFormat;
use scene::mesh::TriMesh;

const TRAIN_VIEWS: usize = 4;
const TEST_VIEWS: usize = 2;
/// The bar for the rasterised mesh against the rendered coverage.
const MIN_IOU: f64 = 0.98;
/// Cameras from different layouts must agree to this (poses and intrinsics; text and npz round trips are exact to
/// far better).
const CAMERA_TOLERANCE: f64 = 1e-6;
/// Coverage at or above this is foreground (synth's own mask threshold).
const FOREGROUND: f32 = 0.5;

fn write_dataset(out: &Path) {
    let result = Command::new(env!("CARGO_BIN_EXE_factored-neus"))
        .args(["--quiet", "synth", "--preset", "glossy-sphere-blob"])
        .args(["--views", &TRAIN_VIEWS.to_string()])
        .args(["--test-views", &TEST_VIEWS.to_string()])
        .args(["--resolution", "48", "--spp", "32", "--out"])
        .arg(out)
        .output()
        .unwrap();
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
}

fn load(root: &Path, format: DatasetFormat) -> Dataset {
    let options = LoadOptions {
        format: Some(format),
        ..LoadOptions::default()
    };
    Dataset::load(root, &options).unwrap_or_else(|e| panic!("{format:?}: {e}"))
}

fn largest_difference(a: &Camera, b: &Camera) -> f64 {
    let (ka, kb) = (a.intrinsics, b.intrinsics);
    assert_eq!((ka.width, ka.height), (kb.width, kb.height));
    let pose = (a.camera_to_world - b.camera_to_world)
        .to_cols_array()
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    [ka.fx - kb.fx, ka.fy - kb.fy, ka.cx - kb.cx, ka.cy - kb.cy]
        .iter()
        .fold(pose, |m, x| m.max(x.abs()))
}

fn foreground(dataset: &Dataset, index: usize) -> Vec<bool> {
    let mask = dataset.frames[index].mask.as_ref().unwrap_or_else(|| {
        panic!(
            "{:?} frame {} has no mask",
            dataset.format, dataset.frames[index].name
        )
    });
    mask.data.iter().map(|&c| c >= FOREGROUND).collect()
}

#[test]
fn every_layout_loads_with_the_same_cameras_and_the_mesh_covers_each_mask() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path().join("dataset");
    write_dataset(&root);
    let mesh = TriMesh::load(&root.join("gt/mesh.ply")).unwrap();

    let nerf = load(&root, DatasetFormat::Blender);
    let neus = load(&root, DatasetFormat::Neus);
    let colmap = load(&root, DatasetFormat::Colmap);
    let n = TRAIN_VIEWS + TEST_VIEWS;

    // Same frames in the same order: NeRF lists r_i per split (train first), NeuS and COLMAP number them 000…
    let nerf_names: Vec<(Split, String)> = nerf
        .frames
        .iter()
        .map(|f| (f.split, f.name.clone()))
        .collect();
    let expected: Vec<(Split, String)> = (0..TRAIN_VIEWS)
        .map(|i| (Split::Train, format!("r_{i}")))
        .chain((0..TEST_VIEWS).map(|i| (Split::Test, format!("r_{i}"))))
        .collect();
    assert_eq!(nerf_names, expected);
    for dataset in [&neus, &colmap] {
        let names: Vec<&str> = dataset.frames.iter().map(|f| f.name.as_str()).collect();
        let numbered: Vec<String> = (0..n).map(|i| format!("{i:03}")).collect();
        assert_eq!(names, numbered, "{:?}", dataset.format);
    }

    for i in 0..n {
        let reference = &nerf.frames[i].camera;
        for dataset in [&neus, &colmap] {
            let difference = largest_difference(reference, &dataset.frames[i].camera);
            assert!(
                difference <= CAMERA_TOLERANCE,
                "frame {i}: {:?} camera differs from NeRF's by {difference}",
                dataset.format
            );
        }
    }

    for dataset in [&nerf, &neus, &colmap] {
        for (i, frame) in dataset.frames.iter().enumerate() {
            // A layout without masks is judged against the NeRF alpha of the same frame.
            let truth = if frame.mask.is_some() {
                foreground(dataset, i)
            } else {
                foreground(&nerf, i)
            };
            let silhouette = asset::raster::rasterise_silhouette(&mesh, &frame.camera);
            let covered = silhouette.iter().filter(|&&s| s).count();
            assert!(
                covered > silhouette.len() / 20,
                "{:?} frame {}: the mesh covers only {covered} pixels",
                dataset.format,
                frame.name
            );
            let iou = eval::image_metrics::mask_iou(&silhouette, &truth).unwrap();
            assert!(
                iou >= MIN_IOU,
                "{:?} frame {}: silhouette IoU {iou:.4} < {MIN_IOU}",
                dataset.format,
                frame.name
            );
        }
    }
    // NeRF carries alpha and NeuS mask/; COLMAP text has no masks, so it is judged by the fallback above.
    assert!(nerf.has_masks() && neus.has_masks());
}
