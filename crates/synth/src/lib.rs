//! A small physically based path tracer that renders datasets with full ground truth.
//!
//! [`synthesize`] turns a [`SceneDesc`] (a preset or a TOML file, see docs/SYNTH.md) into one folder holding
//! the same views in NeRF-synthetic, NeuS/IDR and COLMAP layouts plus ground-truth material maps, relit test
//! views, the world-frame mesh and both environment maps.

pub mod bsdf;
pub mod bvh;
pub mod cameras;
pub mod desc;
pub mod envlight;
pub mod fields;
pub mod lighting;
pub mod output;
pub mod render;
pub mod shapes;

use std::path::{Path, PathBuf};
use std::time::Instant;

use scene::camera::Camera;
use scene::colour::srgb_to_linear;
use scene::envmap::EnvMapError;
use scene::mesh::{MeshError, PlyEncoding, TriMesh};
use serde_json::json;

pub use desc::{PRESETS, SceneDesc};

use envlight::EnvLight;
use render::{RenderSettings, Strategy, TraceScene, ViewRender};

/// The NeuS region of interest (`scale_mat` radius) is the object radius times this margin.
const ROI_MARGIN: f64 = 1.1;
/// At most this many mesh vertices become COLMAP 3D points.
const COLMAP_MAX_POINTS: usize = 5000;

/// Everything that can go wrong; every variant names the file or option at fault.
#[derive(Debug, thiserror::Error)]
pub enum SynthError {
    /// A mesh could not be read or is invalid.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// An environment map could not be read or written.
    #[error(transparent)]
    EnvMap(#[from] EnvMapError),
    /// A file or folder operation failed.
    #[error("{path}: {error}")]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The OS error.
        error: std::io::Error,
    },
    /// An image could not be encoded.
    #[error("{path}: {message}")]
    Image {
        /// The file.
        path: PathBuf,
        /// What the encoder said.
        message: String,
    },
    /// The scene description is invalid.
    #[error("{origin}: {message}")]
    Config {
        /// The TOML file or command-line option.
        origin: String,
        /// What is wrong.
        message: String,
    },
    /// The output folder exists already.
    #[error("{0}: already exists; choose another output folder or remove it")]
    OutputExists(PathBuf),
}

/// What [`synthesize`] produced, for callers that go on using it (demo, tests).
#[derive(Clone, Debug)]
pub struct SynthReport {
    /// The output folder.
    pub out: PathBuf,
    /// Training cameras, in the order of `transforms_train.json` (and NeuS indices 0..).
    pub train_cameras: Vec<Camera>,
    /// Test cameras, in the order of `transforms_test.json` (NeuS indices after the training views).
    pub test_cameras: Vec<Camera>,
    /// The object in the world frame (as written to `gt/mesh.ply`).
    pub mesh: TriMesh,
    /// Wall-clock seconds of the whole run.
    pub seconds: f64,
}

/// Renders the scene into `out` (which must not exist): written under a temporary sibling name and renamed at
/// the end, so a failure leaves nothing under `out`. `progress` receives one line per phase.
pub fn synthesize(
    desc: &SceneDesc,
    out: &Path,
    progress: &dyn Fn(&str),
) -> Result<SynthReport, SynthError> {
    let start = Instant::now();
    desc.validate("scene")?;
    if out.exists() {
        return Err(SynthError::OutputExists(out.to_path_buf()));
    }
    let (mesh, colours) = shapes::build_geometry(&desc.geometry)?;
    let vertex_diffuse: Option<Vec<[f32; 3]>> = if desc.material.diffuse_from_mesh {
        let colours = colours.ok_or_else(|| SynthError::Config {
            origin: desc
                .geometry
                .mesh
                .as_ref()
                .map_or("mesh".into(), |p| p.display().to_string()),
            message: "material.diffuse_from_mesh is set but the mesh has no per-vertex colours"
                .into(),
        })?;
        Some(colours.iter().map(|c| c.map(srgb_to_linear)).collect())
    } else {
        None
    };
    let train_light = EnvLight::new(lighting::build_env_map(&desc.lighting.train)?);
    let relight_light = EnvLight::new(lighting::build_env_map(&desc.lighting.relight)?);
    let file_name = out.file_name().ok_or_else(|| SynthError::Config {
        origin: "--out".into(),
        message: format!("{} has no folder name", out.display()),
    })?;
    let tmp = out.with_file_name(format!(
        ".{}.partial-{}",
        file_name.to_string_lossy(),
        std::process::id()
    ));
    if tmp.exists() {
        std::fs::remove_dir_all(&tmp).map_err(|error| SynthError::Io {
            path: tmp.clone(),
            error,
        })?;
    }
    let job = DatasetJob {
        desc,
        dir: &tmp,
        mesh: &mesh,
        vertex_diffuse: vertex_diffuse.as_deref(),
        train_light: &train_light,
        relight_light: &relight_light,
    };
    let result = write_dataset(&job, progress, start);
    match result {
        Ok((train_cameras, test_cameras)) => {
            std::fs::rename(&tmp, out).map_err(|error| SynthError::Io {
                path: out.to_path_buf(),
                error,
            })?;
            Ok(SynthReport {
                out: out.to_path_buf(),
                train_cameras,
                test_cameras,
                mesh,
                seconds: start.elapsed().as_secs_f64(),
            })
        }
        Err(e) => {
            // Best effort: the error that matters is `e`.
            let _ = std::fs::remove_dir_all(&tmp);
            Err(e)
        }
    }
}

fn render_all(
    scene: &TraceScene,
    cameras: &[Camera],
    light: &EnvLight,
    settings: &RenderSettings,
    first_index: u32,
    with_truth: bool,
) -> Vec<ViewRender> {
    cameras
        .iter()
        .enumerate()
        .map(|(i, c)| scene.render_view(c, light, settings, first_index + i as u32, with_truth))
        .collect()
}

/// The inputs every step of writing a dataset reads.
struct DatasetJob<'a> {
    desc: &'a SceneDesc,
    /// The (temporary) output folder.
    dir: &'a Path,
    mesh: &'a TriMesh,
    vertex_diffuse: Option<&'a [[f32; 3]]>,
    train_light: &'a EnvLight,
    relight_light: &'a EnvLight,
}

/// The three passes of rendered views, and how long each took (metadata.json reports it).
struct RenderedViews {
    train: Vec<ViewRender>,
    test: Vec<ViewRender>,
    relit: Vec<ViewRender>,
    /// Seconds for the training, test (with ground truth) and relit passes.
    seconds: [f64; 3],
}

/// Renders every view, then writes each layout, the ground truth and the metadata into `job.dir`; returns the
/// training and test cameras.
fn write_dataset(
    job: &DatasetJob,
    progress: &dyn Fn(&str),
    start: Instant,
) -> Result<(Vec<Camera>, Vec<Camera>), SynthError> {
    for sub in [
        "train",
        "test",
        "test_relight",
        "image",
        "mask",
        "images",
        "sparse/0",
        "gt/test",
    ] {
        output::create_dir(&job.dir.join(sub))?;
    }
    let (train_cameras, test_cameras) = cameras::rig(&job.desc.cameras);
    let views = render_views(job, &train_cameras, &test_cameras, progress);

    progress("writing the dataset");
    let t1 = Instant::now();
    write_nerf_layout(job.dir, &views, &train_cameras, &test_cameras)?;
    let all_cameras: Vec<Camera> = train_cameras.iter().chain(&test_cameras).copied().collect();
    let roi_radius = job.desc.geometry.radius * ROI_MARGIN;
    write_neus_and_colmap_layouts(job, &views, &all_cameras, roi_radius)?;
    let depth_scales = write_ground_truth(job, &views.test)?;
    let t_write = t1.elapsed().as_secs_f64();

    let metadata = metadata(
        job.desc,
        &RunFacts {
            n_train: train_cameras.len() as u32,
            n_test: test_cameras.len() as u32,
            roi_radius,
            depth_scales,
            seconds: [
                views.seconds[0],
                views.seconds[1],
                views.seconds[2],
                t_write,
            ],
            start,
        },
    );
    let path = job.dir.join("metadata.json");
    std::fs::write(
        &path,
        serde_json::to_string_pretty(&metadata).expect("json"),
    )
    .map_err(|error| SynthError::Io { path, error })?;
    Ok((train_cameras, test_cameras))
}

/// The three render passes; the test views are rendered with more samples, so that as the references of every
/// metric their noise stays below the models' errors.
fn render_views(
    job: &DatasetJob,
    train_cameras: &[Camera],
    test_cameras: &[Camera],
    progress: &dyn Fn(&str),
) -> RenderedViews {
    let desc = job.desc;
    let scene = TraceScene::new(job.mesh, desc.material.clone(), job.vertex_diffuse);
    let settings = RenderSettings {
        spp: desc.render.spp,
        max_bounces: desc.render.max_bounces,
        roulette_depth: desc.render.roulette_depth,
        strategy: Strategy::Mis,
        seed: desc.seed,
    };
    let n_train = train_cameras.len() as u32;
    let n_test = test_cameras.len() as u32;
    let t0 = Instant::now();
    progress(&format!("rendering {n_train} training views"));
    let train = render_all(&scene, train_cameras, job.train_light, &settings, 0, false);
    let t_train = t0.elapsed().as_secs_f64();
    progress(&format!("rendering {n_test} test views with ground truth"));
    let test_settings = RenderSettings {
        spp: desc.render.test_spp(),
        ..settings
    };
    let test = render_all(
        &scene,
        test_cameras,
        job.train_light,
        &test_settings,
        n_train,
        true,
    );
    let t_test = t0.elapsed().as_secs_f64() - t_train;
    progress(&format!("rendering {n_test} relit test views"));
    let relit = render_all(
        &scene,
        test_cameras,
        job.relight_light,
        &test_settings,
        n_train + n_test,
        false,
    );
    let t_relight = t0.elapsed().as_secs_f64() - t_train - t_test;
    RenderedViews {
        train,
        test,
        relit,
        seconds: [t_train, t_test, t_relight],
    }
}

/// The NeRF-synthetic layout: RGBA views of the three passes and their `transforms_*.json`.
fn write_nerf_layout(
    dir: &Path,
    views: &RenderedViews,
    train_cameras: &[Camera],
    test_cameras: &[Camera],
) -> Result<(), SynthError> {
    let stems = |split: &str, n: usize| {
        (0..n)
            .map(|i| format!("./{split}/r_{i}"))
            .collect::<Vec<_>>()
    };
    let train_stems = stems("train", views.train.len());
    let test_stems = stems("test", views.test.len());
    let relit_stems = stems("test_relight", views.relit.len());
    for (views, names) in [
        (&views.train, &train_stems),
        (&views.test, &test_stems),
        (&views.relit, &relit_stems),
    ] {
        for (view, stem) in views.iter().zip(names) {
            output::write_rgba_view(view, &dir.join(stem))?;
        }
    }
    output::write_nerf_json(
        &dir.join("transforms_train.json"),
        train_cameras,
        &train_stems,
        None,
    )?;
    output::write_nerf_json(
        &dir.join("transforms_test.json"),
        test_cameras,
        &test_stems,
        None,
    )?;
    output::write_nerf_json(
        &dir.join("transforms_test_relight.json"),
        test_cameras,
        &relit_stems,
        Some(("envmap", "gt/env_relight.exr")),
    )
}

/// The NeuS/IDR and COLMAP layouts, which share one numbering of the training then test views (`all_cameras`).
fn write_neus_and_colmap_layouts(
    job: &DatasetJob,
    views: &RenderedViews,
    all_cameras: &[Camera],
    roi_radius: f64,
) -> Result<(), SynthError> {
    let dir = job.dir;
    let neus_names: Vec<String> = (0..all_cameras.len())
        .map(|i| format!("{i:03}.png"))
        .collect();
    for (view, name) in views.train.iter().chain(&views.test).zip(&neus_names) {
        output::write_neus_view(
            view,
            &dir.join("image").join(name),
            &dir.join("mask").join(name),
        )?;
    }
    // COLMAP readers look for the photos in `images/` beside `sparse/`.
    for name in &neus_names {
        let (from, to) = (dir.join("image").join(name), dir.join("images").join(name));
        std::fs::copy(&from, &to).map_err(|error| SynthError::Io { path: to, error })?;
    }
    output::write_neus_npz(&dir.join("cameras_sphere.npz"), all_cameras, roi_radius)?;
    let vertex_colours: Vec<[f32; 3]> = match job.vertex_diffuse {
        Some(c) => c.to_vec(),
        None => job
            .mesh
            .positions
            .iter()
            .map(|p| job.desc.material.diffuse.at(p.as_vec3()))
            .collect(),
    };
    output::write_colmap(
        &dir.join("sparse/0"),
        all_cameras,
        &neus_names,
        job.mesh,
        &vertex_colours,
        COLMAP_MAX_POINTS,
    )
}

/// The test views' material maps, the world-frame mesh and both environment maps; returns each test view's
/// depth PNG scale.
fn write_ground_truth(job: &DatasetJob, test: &[ViewRender]) -> Result<Vec<f32>, SynthError> {
    let dir = job.dir;
    let mut depth_scales = Vec::with_capacity(test.len());
    for (i, view) in test.iter().enumerate() {
        let truth = view.truth.as_ref().expect("test views carry ground truth");
        depth_scales.push(output::write_truth(
            truth,
            view,
            &dir.join(format!("gt/test/{i:03}")),
        )?);
    }
    job.mesh
        .write_ply(&dir.join("gt/mesh.ply"), PlyEncoding::BinaryLittleEndian)?;
    job.train_light
        .map
        .save_exr(&dir.join("gt/env_train.exr"))?;
    job.relight_light
        .map
        .save_exr(&dir.join("gt/env_relight.exr"))?;
    Ok(depth_scales)
}

/// What metadata.json reports beyond the scene description: numbers known only once the views are written.
struct RunFacts {
    n_train: u32,
    n_test: u32,
    roi_radius: f64,
    depth_scales: Vec<f32>,
    /// Seconds for the training, test and relit render passes and for writing.
    seconds: [f64; 4],
    /// When the run began (the total is taken as the metadata is built).
    start: Instant,
}

/// metadata.json: how the folder's layouts, ground truth and frames relate, for readers of the dataset.
fn metadata(desc: &SceneDesc, facts: &RunFacts) -> serde_json::Value {
    let RunFacts {
        n_train,
        n_test,
        roi_radius,
        ref depth_scales,
        seconds: [t_train, t_test, t_relight, t_write],
        start,
    } = *facts;
    json!({
        "generator": concat!("factored-neus synth ", env!("CARGO_PKG_VERSION")),
        "scene": desc,
        "seed": desc.seed,
        "world": "z up; gt/mesh.ply, every transform_matrix, world_mat and COLMAP pose share this frame",
        "object_radius": desc.geometry.radius,
        "neus": {
            "scale_mat_radius": roi_radius,
            "train_indices": [0, n_train],
            "test_indices": [n_train, n_train + n_test],
            "note": "image/ and mask/ hold the training views then the test views; images are composited on black",
        },
        "colmap": { "images": "images/ (copies of image/)", "pixel_centres": "+0.5 (cx = cx_opencv + 0.5)" },
        "ground_truth": {
            "maps": ["diffuse_albedo", "specular_albedo", "roughness", "normal", "depth", "mask"],
            "pattern": "gt/test/{index:03}_{map}.{exr,png}",
            "depth": "camera z (OpenCV optical axis), world units; PNG is 16-bit with 65535 = depth_png_max",
            "depth_png_max": depth_scales,
            "normal": "world frame; PNG stores (n + 1) / 2",
            "albedo_png": "sRGB-encoded; EXR linear",
            "mask_threshold": output::MASK_THRESHOLD,
        },
        "envmaps": {
            "train": "gt/env_train.exr",
            "relight": "gt/env_relight.exr",
            "mapping": "rows φ ∈ [0, π] from +z, columns θ from π to −π, d = (cos θ sin φ, sin θ sin φ, cos φ)",
        },
        "counts": { "train": n_train, "test": n_test, "resolution": desc.cameras.resolution, "spp": desc.render.spp, "test_spp": desc.render.test_spp() },
        "timing_s": {
            "render_train": t_train,
            "render_test_with_truth": t_test,
            "render_relight": t_relight,
            "write": t_write,
            "total": start.elapsed().as_secs_f64(),
        },
        "threads": rayon::current_num_threads(),
    })
}
