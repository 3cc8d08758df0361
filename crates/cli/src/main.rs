//! `factored-neus`: photos of a (possibly glossy) object in, a relightable 3D asset out.

mod asset_export;
mod asset_materials;
mod choices;
mod commands;
mod curves;
mod dataset_args;
mod envmap_preview;
mod evaluation;
mod ground_truth;
mod images;
mod mesh_export;
mod orbit;
mod plot;
mod progress;
mod relight_lights;
mod report;
mod stage1_run;
mod stage2_eval;
mod stage2_images;
mod stage2_run;
mod stage3_eval;
mod stage3_images;
mod stage3_run;
mod stage_renderers;
mod summary;
mod summary_stages;
mod viewer_page;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Reconstruct a relightable asset (mesh, albedo, roughness, specular albedo, HDR lighting) from posed photos.
#[derive(Parser)]
#[command(name = "factored-neus", version, propagate_version = true)]
struct Cli {
    /// Print only errors and the final result.
    #[arg(long, global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a built-in glossy scene and run the pipeline on it.
    Demo(commands::demo::Args),
    /// Measure kernel throughput on this machine.
    Bench(commands::bench::Args),
    /// Render a ground-truth scene (views in three dataset layouts, material maps, relit views).
    Synth(commands::synth::Args),
    /// Pose a folder of photos (or a video) with COLMAP into an upright dataset.
    Prepare(commands::prepare::Args),
    /// Load a dataset and print its cameras, region of interest and warnings.
    Inspect(commands::inspect::Args),
    /// Reconstruct a dataset into a run folder (stage 1: mesh with a diffuse/specular split; 2: visibility and
    /// indirect light; 3: environment light and materials).
    Train(commands::train::Args),
    /// Render a run's views of a dataset split (colour, normal, diffuse, specular, opacity; stage-2 and stage-3
    /// maps when the run has them).
    Render(commands::render::Args),
    /// Render a split's cameras with the trained materials under a new HDR environment map (needs stage 3).
    Relight(commands::relight::Args),
    /// Write a trained run as a textured asset (model.glb, maps, light, asset.json), or its mesh alone.
    Export(commands::export::Args),
    /// Show an exported asset in the browser: serves it on 127.0.0.1 and prints the URL (orbit, zoom, switch and
    /// turn the light).
    View(commands::view::Args),
    /// Measure a run against ground truth (PSNR/SSIM, Chamfer, silhouette IoU) into metrics.json.
    Eval(commands::eval::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let filter = if cli.quiet { "error" } else { "info" };
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env()
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new(filter)),
        )
        .with_writer(std::io::stderr)
        .without_time()
        .with_target(false)
        .init();
    let result = match cli.command {
        Command::Demo(args) => commands::demo::run(args, cli.quiet),
        Command::Train(args) => commands::train::run(args, cli.quiet),
        Command::Render(args) => commands::render::run(args),
        Command::Eval(args) => commands::eval::run(args),
        Command::Relight(args) => commands::relight::run(args),
        Command::Export(args) => commands::export::run(args, cli.quiet),
        Command::View(args) => commands::view::run(args),
        Command::Bench(args) => commands::bench::run(args),
        Command::Synth(args) => commands::synth::run(args),
        Command::Inspect(args) => commands::inspect::run(args),
        Command::Prepare(args) => commands::prepare::run(args, cli.quiet),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
