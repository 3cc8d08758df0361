//! `factored-neus demo`: the README's main job.

use anyhow::{Result, bail};

/// Options of `demo`.
#[derive(clap::Args)]
pub struct Args {
    /// Run folder to write.
    #[arg(long, default_value = "runs/demo")]
    pub out: std::path::PathBuf,
}

/// Runs the demo.
pub fn run(_args: Args) -> Result<()> {
    bail!("demo needs the synthetic renderer, which is not built yet")
}
