//! `factored-neus export`: write a trained run's asset files (the stage-1 mesh, at any resolution).

use std::path::PathBuf;

use anyhow::{Context, Result};

use crate::dataset_args::DatasetArgs;
use crate::mesh_export::MeshArgs;
use crate::trained::Trained;

/// Options of `export`.
#[derive(clap::Args)]
pub struct Args {
    /// The run folder.
    pub run: PathBuf,
    #[command(flatten)]
    pub dataset: DatasetArgs,
    /// Output folder for mesh.ply and mesh.obj (default: the run folder).
    #[arg(long)]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub mesh: MeshArgs,
}

/// Runs `export`.
pub fn run(args: Args) -> Result<()> {
    let trained = Trained::open(&args.run, &args.dataset)?;
    let out = args.out.unwrap_or_else(|| args.run.clone());
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    let mesh = args.mesh.export(&trained.model, &trained.dataset, &out)?;
    println!(
        "mesh with {} triangles in {}",
        mesh.triangles.len(),
        out.join("mesh.ply").display()
    );
    Ok(())
}
