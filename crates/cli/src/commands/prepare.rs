//! `factored-neus prepare INPUT --out DATA`: photos (or a video) → COLMAP → an upright, posed dataset
//! (`scene::capture`), with a progress bar over COLMAP's steps and a short summary.

use std::path::PathBuf;

use anyhow::Result;
use glam::DVec3;
use indicatif::{ProgressBar, ProgressStyle};
use scene::capture::prepare::{self, Event, PrepareOptions, PrepareSummary};

use crate::choices::MatcherChoice;

/// Options of `prepare`.
#[derive(clap::Args)]
pub struct Args {
    /// A folder of photos (.jpg, .jpeg, .png; one camera) or a video file.
    pub input: PathBuf,
    /// The dataset folder to write (must not exist).
    #[arg(long)]
    pub out: PathBuf,
    /// Longest side of the written images, pixels (smaller images are copied as they are).
    #[arg(long, default_value_t = 1600)]
    pub max_size: u32,
    /// How COLMAP pairs images: every pair, or neighbours in name order (video).
    #[arg(long, value_enum, default_value_t = MatcherChoice::Exhaustive)]
    pub matcher: MatcherChoice,
    /// The COLMAP program.
    #[arg(long, default_value = "colmap")]
    pub colmap: PathBuf,
    /// The ffmpeg program (for a video).
    #[arg(long, default_value = "ffmpeg")]
    pub ffmpeg: PathBuf,
    /// Keep every N-th frame of a video.
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..))]
    pub every: u32,
    /// The up direction in COLMAP's frame, `x,y,z`, instead of the one the cameras' up vectors agree on.
    #[arg(long, value_parser = parse_direction, allow_hyphen_values = true)]
    pub up: Option<DVec3>,
}

/// Parses `x,y,z`.
fn parse_direction(text: &str) -> std::result::Result<DVec3, String> {
    let v: Vec<f64> = text
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| format!("`{v}` is not a number"))
        })
        .collect::<std::result::Result<_, _>>()?;
    match v[..] {
        [x, y, z] if DVec3::new(x, y, z).length() > 0.0 => Ok(DVec3::new(x, y, z)),
        _ => Err(format!("`{text}` is not a direction x,y,z")),
    }
}

/// Runs `prepare`.
pub fn run(args: Args, quiet: bool) -> Result<()> {
    let options = PrepareOptions {
        input: args.input,
        out: args.out,
        max_size: args.max_size,
        matcher: args.matcher.into(),
        colmap: args.colmap,
        ffmpeg: args.ffmpeg,
        every: args.every,
        up: args.up,
    };
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(1)
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{msg:28} {bar:30} {pos}/{len} [{elapsed_precise} < {eta_precise}]",
        )
        .expect("the template is valid"),
    );
    let on_event = |event: Event| match event {
        Event::ExtractingFrames => bar.set_message("ffmpeg: frames"),
        Event::ScoringSharpness => bar.set_message("sharpness"),
        Event::Colmap(p) => {
            if bar.message() != p.step {
                bar.reset();
                bar.set_message(p.step);
            }
            bar.set_length(p.total);
            bar.set_position(p.done);
        }
        Event::Writing => bar.set_message("writing the dataset"),
    };
    let summary = prepare::prepare(&options, &on_event);
    bar.finish_and_clear();
    let summary = summary?;
    println!("{}", describe(&summary));
    Ok(())
}

/// The summary printed at the end.
fn describe(s: &PrepareSummary) -> String {
    let mut lines = vec![format!(
        "registered  {} of {} images ({} model{}, the largest kept)",
        s.images_registered,
        s.images_found,
        s.models,
        if s.models == 1 { "" } else { "s" }
    )];
    if s.video_frames > 0 {
        lines.push(format!(
            "video       {} frames taken, {} dropped as blurred{}",
            s.video_frames,
            s.dropped_blurred.len(),
            s.dropped_blurred
                .iter()
                .map(|d| format!(
                    " {} ({:.0} vs {:.0})",
                    d.name, d.sharpness, d.neighbourhood_median
                ))
                .collect::<String>()
        ));
    }
    if !s.unregistered.is_empty() {
        lines.push(format!("not posed   {}", s.unregistered.join(", ")));
    }
    lines.push(format!(
        "sparse      {} points, mean reprojection error {:.2} px, mean track length {:.1}",
        s.points, s.mean_reprojection_error_px, s.mean_track_length
    ));
    lines.push(format!(
        "frame       +z = up ({}, {:.3} {:.3} {:.3} in COLMAP's frame); unit sphere from {} points the cameras look at",
        match s.up_source {
            scene::capture::upright::UpSource::Cameras => "the cameras' mean up",
            scene::capture::upright::UpSource::User => "--up",
        },
        s.up[0],
        s.up[1],
        s.up[2],
        s.region_points
    ));
    lines.push(format!(
        "wrote       {} ({}×{} images, transforms.json, sparse/0, {}, colmap.log)",
        s.out.display(),
        s.image_size[0],
        s.image_size[1],
        prepare::SUMMARY_FILE
    ));
    lines.join("\n")
}
