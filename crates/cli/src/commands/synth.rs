//! `factored-neus synth`: render a ground-truth scene into one dataset folder.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use synth::SceneDesc;

/// Options of `synth`.
#[derive(clap::Args)]
pub struct Args {
    /// A built-in scene: glossy-sphere-blob, glossy-mesh, textured-mid, diffuse, metal.
    #[arg(long, conflicts_with = "scene")]
    pub preset: Option<String>,
    /// A TOML scene description (see docs/SYNTH.md).
    #[arg(long)]
    pub scene: Option<PathBuf>,
    /// Mesh file (OBJ or PLY) for the glossy-mesh preset.
    #[arg(long)]
    pub mesh: Option<PathBuf>,
    /// Number of training views.
    #[arg(long)]
    pub views: Option<usize>,
    /// Number of test views.
    #[arg(long)]
    pub test_views: Option<usize>,
    /// Image width and height in pixels.
    #[arg(long)]
    pub resolution: Option<u32>,
    /// Samples per pixel of the training views.
    #[arg(long)]
    pub spp: Option<u32>,
    /// Samples per pixel of the test and relit test views, the evaluation's references (default: 8 × --spp).
    #[arg(long)]
    pub test_spp: Option<u32>,
    /// Random seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Output folder (must not exist).
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `synth`.
pub fn run(args: Args) -> Result<()> {
    let mut desc = match (&args.preset, &args.scene) {
        (Some(name), None) => SceneDesc::preset(name, args.mesh.as_deref())?,
        (None, Some(path)) => {
            if args.mesh.is_some() {
                bail!(
                    "--mesh goes with --preset glossy-mesh; a scene file names its mesh under [geometry]"
                );
            }
            SceneDesc::from_toml_file(path)?
        }
        _ => bail!("give exactly one of --preset NAME and --scene FILE.toml"),
    };
    if let Some(v) = args.views {
        desc.cameras.views = v;
    }
    if let Some(v) = args.test_views {
        desc.cameras.test_views = v;
    }
    if let Some(v) = args.resolution {
        desc.cameras.resolution = v;
    }
    if let Some(v) = args.spp {
        desc.render.spp = v;
    }
    if let Some(v) = args.test_spp {
        desc.render.test_spp = Some(v);
    }
    if let Some(v) = args.seed {
        desc.seed = v;
    }
    let report = synth::synthesize(&desc, &args.out, &|line| tracing::info!("{line}"))
        .with_context(|| format!("synth into {}", args.out.display()))?;
    tracing::info!(
        "wrote {} training + {} test views to {} in {:.1} s",
        report.train_cameras.len(),
        report.test_cameras.len(),
        report.out.display(),
        report.seconds
    );
    Ok(())
}
