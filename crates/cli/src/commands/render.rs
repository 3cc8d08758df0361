//! `factored-neus render`: render a run's views of a dataset split with every auxiliary image, or a turntable
//! around the object (`--orbit N`).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use scene::dataset::Split;

use crate::choices::SplitChoice;
use crate::dataset_args::DatasetArgs;
use crate::images::{render_view, write_view_set};
use crate::orbit::{orbit_frames, write_orbit_gif};
use crate::stage_renderers::StageRenderers;

/// Options of `render`.
#[derive(clap::Args)]
pub struct Args {
    /// The run folder.
    pub run: PathBuf,
    #[command(flatten)]
    pub dataset: DatasetArgs,
    /// Which views: train, val or test.
    #[arg(long, value_enum, default_value = "test")]
    pub split: SplitChoice,
    /// Output folder for `<frame>.png` and its `_normal`, `_diffuse`, `_specular`, `_opacity` companions (and
    /// `_visibility`, `_indirect` when the run has stage 2; `_albedo`, `_roughness`, `_specular_albedo`,
    /// `_diffuse_shading`, `_specular_shading`, `_rerender` when it has stage 3, and `_base_color`, `_metallic`
    /// when its materials are metallic–roughness).
    #[arg(long)]
    pub out: PathBuf,
    /// Instead of the split's cameras, N cameras on a circle around the object (25° up, at the dataset cameras'
    /// mean distance, the split's first camera's intrinsics): orbit_000.png … and the animated orbit.gif.
    #[arg(long, value_name = "N")]
    pub orbit: Option<usize>,
}

/// Runs `render`.
pub fn run(args: Args) -> Result<()> {
    let split = Split::from(args.split);
    let mut trained = args.dataset.open_run(&args.run)?;
    let indices = match args.orbit {
        Some(views) => orbit_frames(&mut trained, split, views)?,
        None => trained.dataset.indices(split),
    };
    if indices.is_empty() {
        bail!(
            "{} has no {} frames",
            trained.dataset.root.display(),
            split.name()
        );
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let stages = StageRenderers::open(&trained)?;
    for &index in &indices {
        let frame = &trained.dataset.frames[index];
        let view = render_view(
            &trained.model,
            trained.grid.as_ref(),
            &trained.dataset,
            index,
            trained.meta.surface_branch,
            u32::MAX,
        );
        write_view_set(&args.out, &frame.name, &view, &trained.dataset)?;
        stages.write_view(&trained, index, &args.out, &frame.name)?;
        tracing::info!("rendered {}", frame.name);
    }
    if args.orbit.is_some() {
        let gif = write_orbit_gif(&args.out, &trained.dataset.frames)?;
        println!(
            "wrote {} turntable views and {}",
            indices.len(),
            gif.display()
        );
    } else {
        println!("wrote {} views to {}", indices.len(), args.out.display());
    }
    Ok(())
}
