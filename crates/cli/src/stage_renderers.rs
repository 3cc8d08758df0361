//! The renderers of a run's later stages, opened once and asked for each view's stage-2 and stage-3 images
//! (`render`, `eval`).

use anyhow::Result;
use pipeline::Trained;

use crate::stage2_images::Stage2Renderer;
use crate::stage3_images::Stage3Renderer;

/// The renderers of a run's later stages, each present when the run has that stage: they add the stage-2 and
/// stage-3 companions to a view's stage-1 images.
pub struct StageRenderers {
    /// Visibility and indirect light (stage 2).
    pub stage2: Option<Stage2Renderer>,
    /// Materials and light (stage 3).
    pub stage3: Option<Stage3Renderer>,
}

impl StageRenderers {
    /// The renderers of the stages `trained` has.
    pub fn open(trained: &Trained) -> Result<Self> {
        Ok(Self {
            stage2: Stage2Renderer::open(trained)?,
            stage3: Stage3Renderer::open(trained)?,
        })
    }

    /// Writes the stage-2 and stage-3 images `<stem>_*.png` of frame `index` into `dir` (none for a stage-1 run).
    pub fn write_view(
        &self,
        trained: &Trained,
        index: usize,
        dir: &std::path::Path,
        stem: &str,
    ) -> Result<()> {
        if let Some(stage2) = &self.stage2 {
            stage2.write_view(trained, index, dir, stem)?;
        }
        if let Some(stage3) = &self.stage3 {
            stage3.write_view(trained, index, dir, stem)?;
        }
        Ok(())
    }
}
