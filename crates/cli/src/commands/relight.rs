//! `factored-neus relight`: render a split's cameras with the trained materials under a new HDR environment.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use pipeline::{RunLayout, Stage};
use scene::image::write_png;

use crate::choices::SplitChoice;
use crate::dataset_args::DatasetArgs;
use crate::orbit::{orbit_frames, write_orbit_gif};
use crate::relight_lights::{RELIGHT_TRANSFORMS, dataset_relight_map, load_lights};
use crate::stage3_images::{RelitScale, Stage3Renderer, relit_image};

/// Options of `relight`.
#[derive(clap::Args)]
pub struct Args {
    /// The run folder (with stages 1 to 3).
    pub run: PathBuf,
    /// Lat-long HDR environment map (EXR or Radiance HDR, width = 2 × height); default: the `envmap` named by the
    /// dataset's transforms_test_relight.json.
    #[arg(long)]
    pub envmap: Option<PathBuf>,
    /// Turn the map about the up axis by this many degrees.
    #[arg(long, default_value_t = 0.0)]
    pub rotate: f32,
    #[command(flatten)]
    pub dataset: DatasetArgs,
    /// Which cameras: train, val or test.
    #[arg(long, value_enum, default_value = "test")]
    pub split: SplitChoice,
    /// Output folder for `<frame>.png`.
    #[arg(long)]
    pub out: PathBuf,
    /// Instead of the split's cameras, N cameras on a circle around the object (as `render --orbit`):
    /// orbit_000.png … and the animated orbit.gif.
    #[arg(long, value_name = "N")]
    pub orbit: Option<usize>,
}

/// Runs `relight`.
pub fn run(args: Args) -> Result<()> {
    let split = scene::dataset::Split::from(args.split);
    let mut trained = args.dataset.open_run(&args.run)?;
    let orbit = match args.orbit {
        Some(views) => Some(orbit_frames(&mut trained, split, views)?),
        None => None,
    };
    let Some(renderer) = Stage3Renderer::open(&trained)? else {
        bail!(
            "{} has no stage-3 checkpoint ({}); run `train --stage 3 --out {}` first",
            args.run.display(),
            trained
                .run
                .path(RunLayout::checkpoint(Stage::Three))
                .display(),
            args.run.display()
        );
    };
    let envmap = match &args.envmap {
        Some(path) => path.clone(),
        None => dataset_relight_map(&trained.dataset.root)?.with_context(|| {
            format!(
                "no --envmap given and {} has no {RELIGHT_TRANSFORMS} naming one",
                trained.dataset.root.display()
            )
        })?,
    };
    let lights = load_lights(&envmap, args.rotate, renderer.model.config.light_lobes)?;
    let indices = orbit.unwrap_or_else(|| trained.dataset.indices(split));
    if indices.is_empty() {
        bail!(
            "{} has no {} frames",
            trained.dataset.root.display(),
            split.name()
        );
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    for &index in &indices {
        let frame = &trained.dataset.frames[index];
        let (view, out) = renderer.relit_view(&trained, index, &lights);
        let image = relit_image(&view, &out, RelitScale::NONE);
        write_png(&args.out.join(format!("{}.png", frame.name)), &image, None)?;
        tracing::info!("relit {}", frame.name);
    }
    if args.orbit.is_some() {
        write_orbit_gif(&args.out, &trained.dataset.frames)?;
    }
    println!(
        "wrote {} views lit by {} to {}",
        indices.len(),
        envmap.display(),
        args.out.display()
    );
    Ok(())
}
