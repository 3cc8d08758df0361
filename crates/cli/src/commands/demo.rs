//! `factored-neus demo`: the README's main job. Renders a built-in glossy scene with the path tracer, reconstructs
//! it (stage 1), exports the mesh, evaluates it against the ground truth and writes `report.html`.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use neus::config::Config;
use neus::stage1::TrainOptions;
use synth::SceneDesc;

use crate::commands::eval::evaluate;
use crate::dataset_args::{DatasetSpec, MaskMode};
use crate::mesh_export::{MeshCleaning, extract_mesh, write_mesh};
use crate::run_folder::RunFolder;
use crate::run_meta::{CONFIG, RunMeta};
use crate::stage1_run::{self, Stage1Run};
use crate::summary;
use crate::trained::Trained;

/// Options of `demo`.
#[derive(clap::Args)]
pub struct Args {
    /// Run folder; when it exists, the first free `<out>-2`, `<out>-3`, … is used.
    #[arg(long, default_value = "runs/demo")]
    pub out: PathBuf,
    /// Built-in scene to render: glossy-sphere-blob, textured-mid, diffuse, metal.
    #[arg(long, default_value = "glossy-sphere-blob")]
    pub scene: String,
    /// Training views.
    #[arg(long, default_value_t = 40)]
    pub views: usize,
    /// Test views.
    #[arg(long, default_value_t = 6)]
    pub test_views: usize,
    /// Image size in pixels.
    #[arg(long, default_value_t = 160)]
    pub resolution: u32,
    /// Path-tracing samples per pixel.
    #[arg(long, default_value_t = 32)]
    pub spp: u32,
    /// Seconds of stage-1 optimisation.
    #[arg(long, default_value_t = 300.0)]
    pub time_budget: f64,
    /// Seed of the scene and of training.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

/// Runs the demo.
pub fn run(args: Args, quiet: bool) -> Result<()> {
    let out = free_folder(&args.out);
    let data = out.join("data");
    let spec = DatasetSpec {
        data: std::path::absolute(&data)?,
        format: Some("blender".into()),
        downscale: 1,
        holdout: Vec::new(),
        masks: MaskMode::Auto,
        roi: None,
    };
    let meta = RunMeta::new("fast", args.seed, true, spec.clone());
    let run = RunFolder::create(&out, &meta.to_json(), false)?;
    println!(
        "demo: rendering the `{}` scene ({} + {} views at {}², {} spp) into {}",
        args.scene,
        args.views,
        args.test_views,
        args.resolution,
        args.spp,
        data.display()
    );
    let mut desc = SceneDesc::preset(&args.scene, None)?;
    desc.cameras.views = args.views;
    desc.cameras.test_views = args.test_views;
    desc.cameras.resolution = args.resolution;
    desc.render.spp = args.spp;
    desc.seed = args.seed;
    let synth = synth::synthesize(&desc, &data, &|line| tracing::info!("{line}"))
        .context("rendering the demo scene")?;
    println!("demo: scene rendered in {:.0} s", synth.seconds);

    let config = Config::preset("fast")?;
    run.write_bytes(CONFIG, config.to_toml().as_bytes())?;
    let dataset = spec.load()?;
    let options = Stage1Run {
        train: TrainOptions {
            seed: args.seed,
            surface_branch: true,
            use_masks: spec.use_masks(&dataset),
        },
        time_budget: Some(args.time_budget),
        resume: false,
        quiet,
    };
    println!(
        "demo: stage 1 (surface reconstruction) for {:.0} s",
        args.time_budget
    );
    let outcome = stage1_run::train(&run, &dataset, &config, &options)?;
    let cleaning = MeshCleaning {
        carve: true,
        masks: false,
    };
    let mesh = extract_mesh(&outcome.trainer.model, &dataset, 256, cleaning)?;
    write_mesh(run.root(), &mesh)?;
    println!(
        "demo: {} steps in {:.0} s; mesh with {} triangles",
        outcome.steps,
        outcome.seconds,
        mesh.triangles.len()
    );

    let trained = Trained::open(run.root(), &crate::dataset_args::DatasetArgs::default())?;
    let metrics = evaluate(&trained, None)?;
    run.write_json("metrics.json", &metrics)?;
    summary::write_report(&run, &dataset)?;
    let get = |path: &[&str]| {
        path.iter()
            .fold(&metrics, |v, k| &v[*k])
            .as_f64()
            .unwrap_or(f64::NAN)
    };
    println!(
        "demo: test PSNR {:.2} dB (masked {:.2} dB), Chamfer {:.4} of the object's radius, silhouette IoU ≥ {:.3}",
        get(&["mean_psnr"]),
        get(&["mean_masked_psnr"]),
        get(&["chamfer", "fraction_of_gt_radius", "chamfer"]),
        get(&["silhouette_iou", "min"])
    );
    println!(
        "demo: the report covers stage 1; `factored-neus train --stages all` adds lighting and materials (stages 2 and 3)"
    );
    println!("report: {}", run.path("report.html").display());
    Ok(())
}

/// `out`, or the first `out-N` that does not exist yet.
fn free_folder(out: &Path) -> PathBuf {
    if !out.exists() {
        return out.to_path_buf();
    }
    (2..)
        .map(|n| PathBuf::from(format!("{}-{n}", out.display())))
        .find(|p| !p.exists())
        .expect("some name is free")
}
