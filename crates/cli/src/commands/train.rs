//! `factored-neus train`: reconstruct from a dataset into a run folder, one stage or several in order.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use neus::stage1::TrainOptions;

use pipeline::{
    RunFolder, RunLayout, RunMeta, Stage, check_resume, preset_with_overrides, read_config,
};

use crate::choices::PresetChoice;
use crate::dataset_args::DatasetArgs;
use crate::mesh_export::MeshArgs;
use crate::stage1_run::{self, Stage1Run};
use crate::summary;

/// Options of `train`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub dataset: DatasetArgs,
    /// Run folder to create (or to continue with --resume).
    #[arg(long)]
    pub out: PathBuf,
    /// Stage to run: 1, 2 (continues the stage-1 run in --out) or 3 (continues the stage-2 run in --out).
    /// Without --stage or --stages, all three run in order.
    #[arg(long)]
    pub stage: Option<u32>,
    /// Stages to run one after the other, e.g. `1,2,3` (a new run through stage 3) or `2,3`; `all` is 1,2,3.
    /// --iters then applies to every stage, --config and --time-budget to stage 1 only.
    #[arg(long, conflicts_with = "stage")]
    pub stages: Option<String>,
    /// Named configuration: fast (hash grid, minutes on a CPU) or paper (the original networks).
    #[arg(long, value_enum, default_value = "fast")]
    pub preset: PresetChoice,
    /// A TOML file whose keys override the preset's (see docs/CONFIG.md).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Optimisation steps (overrides stage1.iterations).
    #[arg(long)]
    pub iters: Option<u64>,
    /// Wall-clock budget for the optimisation in seconds; the schedule is shortened to fit.
    #[arg(long)]
    pub time_budget: Option<f64>,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Continue the run in --out from its last checkpoint.
    #[arg(long)]
    pub resume: bool,
    /// Plain NeuS colour only (no diffuse/specular surface branch), for the ablation.
    #[arg(long)]
    pub no_surface_branch: bool,
    #[command(flatten)]
    pub mesh: MeshArgs,
}

/// Parses `--stages`: `all`, or a comma-separated list of consecutive stages in ascending order.
fn parse_stages(text: &str) -> Result<Vec<u32>> {
    if text == "all" {
        return Ok(vec![1, 2, 3]);
    }
    let stages: Vec<u32> = text
        .split(',')
        .map(|s| s.trim().parse::<u32>())
        .collect::<std::result::Result<_, _>>()
        .with_context(|| format!("--stages {text}: expected `all` or a list such as 1,2,3"))?;
    let consecutive = stages.windows(2).all(|w| w[1] == w[0] + 1);
    if stages.is_empty() || !consecutive || stages.iter().any(|s| !(1..=3).contains(s)) {
        bail!(
            "--stages {text}: give consecutive stages from 1 to 3 in order, such as 1,2,3 or 2,3"
        );
    }
    Ok(stages)
}

/// Runs `train`.
pub fn run(args: Args, quiet: bool) -> Result<()> {
    let stages = match (&args.stages, args.stage) {
        (Some(text), _) => parse_stages(text)?,
        (None, Some(stage)) => vec![stage],
        (None, None) => vec![1, 2, 3],
    };
    let first = stages[0];
    for stage in stages {
        run_stage(&args, stage, stage == first, quiet)?;
    }
    Ok(())
}

/// Runs one stage; `first` says whether it is the first of the command (later stages continue what the
/// earlier ones made, so stage 1's --config and --time-budget are not theirs).
fn run_stage(args: &Args, stage: u32, first: bool, quiet: bool) -> Result<()> {
    let (config, time_budget) = if first {
        (args.config.as_deref(), args.time_budget)
    } else {
        (None, None)
    };
    // --resume continues the first stage of the command; a later one continues its own checkpoint when the run
    // has one and otherwise starts, as it would have after an uninterrupted run of the stage before.
    let resume = args.resume
        && (first
            || Stage::from_number(stage)
                .is_some_and(|s| args.out.join(RunLayout::checkpoint(s)).exists()));
    if stage == 2 {
        return crate::stage2_run::run(&crate::stage2_run::Stage2Run {
            root: &args.out,
            dataset: &args.dataset,
            iterations: args.iters,
            resume,
            config,
            time_budget,
            quiet,
        });
    }
    if stage == 3 {
        if let Some(path) = config {
            bail!(
                "--config {}: stage 3 continues the run with its own {}; edit its [stage3] section instead",
                path.display(),
                args.out.join(RunLayout::CONFIG).display()
            );
        }
        if time_budget.is_some() {
            bail!("--time-budget applies to stage 1 only; use --iters for stage 3");
        }
        return crate::stage3_run::run(&crate::stage3_run::Stage3Run {
            root: &args.out,
            dataset: &args.dataset,
            iterations: args.iters,
            resume,
            quiet,
        });
    }
    if stage != 1 {
        bail!(
            "--stage {stage}: the stages are 1 (surface reconstruction), 2 (visibility and indirect light) and 3 (light and materials)"
        );
    }
    let (run, meta, config, dataset) = if resume {
        let run = RunFolder::open(&args.out)?;
        check_resume(&args.out, Stage::One, true)?;
        let meta = RunMeta::read(&run)?;
        let mut config = read_config(&run, &meta)?;
        if let Some(iters) = args.iters {
            config.stage1.iterations = iters;
        }
        let spec = args.dataset.resolve(Some(&meta.dataset))?;
        let dataset = spec.load()?;
        (
            run,
            RunMeta {
                dataset: spec,
                ..meta
            },
            config,
            dataset,
        )
    } else {
        // A run stopped before its first checkpoint holds nothing to continue: a fresh start takes its folder over
        // (any other run is refused by `RunFolder::create`).
        let restart = args.out.join(RunLayout::MARKER).is_file()
            && !args.out.join(RunLayout::checkpoint(Stage::One)).exists();
        let mut config = preset_with_overrides(args.preset.name(), args.config.as_deref())?;
        if let Some(iters) = args.iters {
            config.stage1.iterations = iters;
        }
        let mut spec = args.dataset.resolve(None)?;
        let dataset = spec.load()?;
        spec.pin_roi(&dataset);
        let meta = RunMeta::new(args.preset.name(), args.seed, !args.no_surface_branch, spec);
        let run = RunFolder::create(&args.out, &meta.to_json(), restart)?;
        if restart {
            run.write_json(RunLayout::MARKER, &meta.to_json())?;
        }
        run.write_bytes(RunLayout::CONFIG, config.to_toml().as_bytes())?;
        (run, meta, config, dataset)
    };
    let use_masks = meta.dataset.use_masks(&dataset);
    if !use_masks {
        tracing::info!(
            "training without masks: a background field takes what lies outside the unit sphere"
        );
    }
    let options = Stage1Run {
        train: TrainOptions {
            seed: meta.seed,
            surface_branch: meta.surface_branch,
            use_masks,
        },
        time_budget: args.time_budget,
        resume,
        quiet,
    };
    let outcome = stage1_run::train(&run, &dataset, &config, &options)?;
    let mesh = args
        .mesh
        .export(&outcome.trainer.model, &dataset, run.root())?;
    summary::write_report(&run, &dataset)?;
    println!(
        "stage 1 done: {} steps in {:.0} s; mesh with {} triangles in {}",
        outcome.steps,
        outcome.seconds,
        mesh.triangles.len(),
        run.path("mesh.ply").display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::parse_stages;

    #[test]
    fn stage_lists_must_be_consecutive_stages_in_order() {
        assert_eq!(parse_stages("all").unwrap(), [1, 2, 3]);
        assert_eq!(parse_stages("2, 3").unwrap(), [2, 3]);
        assert_eq!(parse_stages("3").unwrap(), [3]);
        for bad in ["1,3", "2,1", "0,1", "1,2,3,4", "one", ""] {
            let err = parse_stages(bad).unwrap_err().to_string();
            assert!(err.contains(&format!("--stages {bad}")), "{bad}: {err}");
        }
    }
}
