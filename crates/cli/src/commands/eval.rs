//! `factored-neus eval`: metrics of a run against its dataset's ground truth (`crate::evaluation`), written to
//! `RUN/metrics.json`, and the report.

use std::path::PathBuf;

use anyhow::Result;
use pipeline::RunLayout;

use crate::dataset_args::DatasetArgs;
use crate::evaluation::evaluate;
use crate::summary;

/// Options of `eval`.
#[derive(clap::Args)]
pub struct Args {
    /// The run folder.
    pub run: PathBuf,
    #[command(flatten)]
    pub dataset: DatasetArgs,
    /// Ground-truth mesh in the dataset's world units (default: DATA/gt/mesh.ply when it exists).
    #[arg(long)]
    pub gt_mesh: Option<PathBuf>,
}

/// Runs `eval`.
pub fn run(args: Args) -> Result<()> {
    let trained = args.dataset.open_run(&args.run)?;
    let metrics = evaluate(&trained, args.gt_mesh)?;
    trained.run.write_json(RunLayout::METRICS, &metrics)?;
    summary::write_report(&trained.run, &trained.dataset)?;
    println!("{}", serde_json::to_string_pretty(&metrics)?);
    println!("wrote {}", trained.run.path(RunLayout::METRICS).display());
    Ok(())
}
