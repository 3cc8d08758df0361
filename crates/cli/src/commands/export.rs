//! `factored-neus export`: a trained run as a textured, relightable asset folder (`model.glb`, the maps, the light,
//! `asset.json`; see `asset_export`), or with `--mesh-only` the stage-1 mesh alone, re-extracted at any resolution.

use std::path::PathBuf;

use anyhow::{Result, bail};
use pipeline::{RunFolder, RunLayout, read_config};

use crate::asset_export::{AssetOptions, check_output_folder, export_asset};
use crate::asset_materials::MaterialSource;
use crate::choices::ModelFormat;
use crate::dataset_args::DatasetArgs;
use crate::mesh_export::MeshArgs;

/// The largest map size (textures beyond it are rarely loadable by viewers, and the maps would take gigabytes).
const MAX_TEXTURE_SIZE: u32 = 8192;
/// The smallest map size (a few charts need some texels each).
const MIN_TEXTURE_SIZE: u32 = 16;

/// Options of `export`.
#[derive(clap::Args)]
pub struct Args {
    /// The run folder.
    pub run: PathBuf,
    #[command(flatten)]
    pub dataset: DatasetArgs,
    /// Output folder (default: RUN/asset; with --mesh-only: the run folder). An existing folder must be empty or
    /// hold an earlier export, which is replaced.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write only the stage-1 mesh (mesh.ply and mesh.obj in world units), re-extracted with the mesh options.
    #[arg(long)]
    pub mesh_only: bool,
    /// The mesh to texture (default: RUN/mesh.ply, the stage-1 mesh `train` wrote).
    #[arg(long, conflicts_with = "mesh_only")]
    pub mesh: Option<PathBuf>,
    /// Triangle budget of the exported mesh (meshoptimizer's simplifier keeps the topology, so it may stay above).
    #[arg(long, default_value_t = 200_000, value_parser = clap::value_parser!(u64).range(1..), conflicts_with = "mesh_only")]
    pub triangles: u64,
    /// Width and height of every map: a power of two from 16 to 8192.
    #[arg(long, default_value_t = 2048, value_parser = texture_size, conflicts_with = "mesh_only")]
    pub texture_size: u32,
    /// Model files to write, comma-separated: glb (textures embedded), obj (with model.mtl), ply (vertex normals
    /// and colours).
    #[arg(
        long = "format",
        value_enum,
        value_delimiter = ',',
        default_value = "glb",
        conflicts_with = "mesh_only"
    )]
    pub formats: Vec<ModelFormat>,
    #[command(flatten)]
    pub mesh_options: MeshArgs,
}

/// Parses `--texture-size`.
fn texture_size(text: &str) -> std::result::Result<u32, String> {
    let size: u32 = text
        .parse()
        .map_err(|_| format!("{text} is not a whole number of texels"))?;
    if !size.is_power_of_two() {
        return Err(format!("{size} is not a power of two"));
    }
    if !(MIN_TEXTURE_SIZE..=MAX_TEXTURE_SIZE).contains(&size) {
        return Err(format!(
            "{size} lies outside {MIN_TEXTURE_SIZE}..={MAX_TEXTURE_SIZE}"
        ));
    }
    Ok(size)
}

/// Runs `export`.
pub fn run(args: Args, quiet: bool) -> Result<()> {
    if args.mesh_only {
        return mesh_only(args);
    }
    RunFolder::open(&args.run)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| args.run.join(RunLayout::ASSET));
    check_output_folder(&out)?;
    let mesh = args
        .mesh
        .clone()
        .unwrap_or_else(|| args.run.join(RunLayout::MESH_PLY));
    if !mesh.is_file() {
        bail!(
            "{}: no such mesh; train stage 1 first (it writes {}) or pass --mesh",
            mesh.display(),
            RunLayout::MESH_PLY
        );
    }
    let trained = args.dataset.open_run(&args.run)?;
    let config = read_config(&trained.run, &trained.meta)?;
    let materials = MaterialSource {
        stage1: &trained.model,
        stage3: crate::stage3_run::load_model(&trained, &config)?,
        normal_scale: config.stage3.shading_normal_scale,
    };
    if materials.stage3.is_none() && !quiet {
        eprintln!(
            "note: {} has no stage-3 checkpoint; the base colour is stage 1's diffuse colour and there is no light",
            args.run.display()
        );
    }
    let summary = export_asset(
        &trained,
        &materials,
        &AssetOptions {
            mesh: &mesh,
            out: &out,
            triangles: usize::try_from(args.triangles).unwrap_or(usize::MAX),
            texture_size: args.texture_size,
            formats: &args.formats,
        },
    )?;
    let glb = summary
        .glb_bytes
        .map(|b| format!(", model.glb {:.1} MB", b as f64 / 1e6))
        .unwrap_or_default();
    let source = if summary.stage3 {
        ""
    } else {
        " (no stage 3: base colour from stage 1)"
    };
    // The report embeds the viewer of RUN/asset: refresh one that exists when that is what was written.
    if args.out.is_none() && trained.run.path(RunLayout::REPORT).is_file() {
        crate::summary::write_report(&trained.run, &trained.dataset)?;
    }
    println!(
        "asset with {} triangles and {s}×{s} maps in {} ({}{glb}) in {:.1} s{source}",
        summary.triangles,
        out.display(),
        summary.files.join(", "),
        summary.seconds,
        s = args.texture_size,
    );
    Ok(())
}

/// `export --mesh-only`: the stage-1 mesh at the mesh options' resolution, in world units.
fn mesh_only(args: Args) -> Result<()> {
    let trained = args.dataset.open_run(&args.run)?;
    let out = args.out.unwrap_or_else(|| args.run.clone());
    std::fs::create_dir_all(&out)
        .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", out.display()))?;
    let mesh = args
        .mesh_options
        .export(&trained.model, &trained.dataset, &out)?;
    println!(
        "mesh with {} triangles in {}",
        mesh.triangles.len(),
        out.join(RunLayout::MESH_PLY).display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texture_sizes_are_powers_of_two_up_to_8192() {
        assert_eq!(texture_size("2048"), Ok(2048));
        assert_eq!(texture_size("16"), Ok(16));
        assert!(
            texture_size("1000")
                .unwrap_err()
                .contains("not a power of two")
        );
        assert!(texture_size("16384").unwrap_err().contains("16384"));
        assert!(texture_size("8").unwrap_err().contains("outside"));
        assert!(texture_size("big").unwrap_err().contains("big"));
    }
}
