//! Every file and folder name inside a run folder, in one place: the commands that write a run and the ones that
//! read it (`render`, `eval`, `export`, the report, `--resume`) agree on them through this module only.
//!
//! ```text
//! RUN/
//!   run.json  config.toml            how the run was made (RunLayout::MARKER, RunLayout::CONFIG)
//!   log.jsonl  log_stage2.jsonl  log_stage3.jsonl   one JSON record per logged step (RunLayout::log)
//!   checkpoints/stage{1,2,3}.safetensors            parameters + Adam state (RunLayout::checkpoint)
//!   mesh.ply                          stage 1's surface
//!   envmap.exr  envmap_lobes.json  material.gltf    stage 3's light and mean material
//!   validation/  renders/test/  relit/test/  turntable/  plots/   images
//!   metrics.json  report.html         `eval` and the report
//!   asset/                            `export` (AssetLayout)
//! ```
//!
//! Stage 1's log keeps its first name, `log.jsonl`, so run folders made before the stages were numbered still
//! open.

use std::fmt;

/// One of the three stages of the method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Stage {
    /// The surface: SDF, colour and the surface branch (METHOD.md §1).
    One,
    /// Light transport: visibility and indirect light from the frozen surface (METHOD.md §2).
    Two,
    /// Materials and light (METHOD.md §3).
    Three,
}

impl Stage {
    /// All three, in training order.
    pub const ALL: [Stage; 3] = [Stage::One, Stage::Two, Stage::Three];

    /// 1, 2 or 3.
    pub fn number(self) -> u32 {
        match self {
            Stage::One => 1,
            Stage::Two => 2,
            Stage::Three => 3,
        }
    }

    /// The stage numbered `n`, if there is one.
    pub fn from_number(n: u32) -> Option<Stage> {
        Stage::ALL.into_iter().find(|s| s.number() == n)
    }
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "stage {}", self.number())
    }
}

/// The names inside a run folder (relative paths, `/`-separated).
pub struct RunLayout;

impl RunLayout {
    /// The file that marks a directory as a factored-neus run, and records how it was made.
    pub const MARKER: &'static str = "run.json";
    /// The resolved configuration.
    pub const CONFIG: &'static str = "config.toml";
    /// Stage 1's surface, from marching cubes.
    pub const MESH_PLY: &'static str = "mesh.ply";
    /// The learned environment light as a lat-long HDR image.
    pub const ENVMAP: &'static str = "envmap.exr";
    /// The learned light lobes.
    pub const ENVMAP_LOBES: &'static str = "envmap_lobes.json";
    /// The object's mean material over the training pixels, a glTF 2.0 document with that one material.
    pub const MATERIAL_GLTF: &'static str = "material.gltf";
    /// Stage 1's validation renders, one per validation step.
    pub const VALIDATION: &'static str = "validation";
    /// `eval`'s test renders and their stage-2 and stage-3 companions.
    pub const TEST_RENDERS: &'static str = "renders/test";
    /// `eval`'s relit test views and their ground truth.
    pub const RELIT_RENDERS: &'static str = "relit/test";
    /// `eval`'s turntable frames.
    pub const TURNTABLE: &'static str = "turntable";
    /// The report's plots and previews.
    pub const PLOTS: &'static str = "plots";
    /// The report's preview of the learned light.
    pub const LIGHT_PREVIEW: &'static str = "plots/envmap.png";
    /// The report's preview of the ground-truth light.
    pub const GT_LIGHT_PREVIEW: &'static str = "plots/envmap_gt.png";
    /// Every metric `eval` measured.
    pub const METRICS: &'static str = "metrics.json";
    /// The self-contained HTML report.
    pub const REPORT: &'static str = "report.html";
    /// `export`'s default output folder.
    pub const ASSET: &'static str = "asset";

    /// The checkpoint of `stage` (parameters and optimiser state).
    pub fn checkpoint(stage: Stage) -> &'static str {
        match stage {
            Stage::One => "checkpoints/stage1.safetensors",
            Stage::Two => "checkpoints/stage2.safetensors",
            Stage::Three => "checkpoints/stage3.safetensors",
        }
    }

    /// The training log of `stage`.
    pub fn log(stage: Stage) -> &'static str {
        match stage {
            Stage::One => "log.jsonl",
            Stage::Two => "log_stage2.jsonl",
            Stage::Three => "log_stage3.jsonl",
        }
    }

    /// The validation render of stage 1 after `step`.
    pub fn validation_image(step: u64) -> String {
        format!("{}/step_{step:06}.png", Self::VALIDATION)
    }
}

/// The names inside an exported asset folder (`RUN/asset/` or `export --out`).
pub struct AssetLayout;

impl AssetLayout {
    /// The description of the asset: frame, sizes, maps.
    pub const ASSET_JSON: &'static str = "asset.json";
    /// The binary glTF model.
    pub const GLB: &'static str = "model.glb";
    /// The OBJ model.
    pub const OBJ: &'static str = "model.obj";
    /// The OBJ model's material file.
    pub const MTL: &'static str = "model.mtl";
    /// The PLY model (vertex normals and colours).
    pub const PLY: &'static str = "model.ply";
    /// The base-colour map.
    pub const BASE_COLOUR: &'static str = "base_colour.png";
    /// glTF's metallic–roughness map (roughness in green, metalness in blue).
    pub const METALLIC_ROUGHNESS: &'static str = "metallic_roughness.png";
    /// The specular-colour map (KHR_materials_specular).
    pub const SPECULAR: &'static str = "specular.png";
    /// The tangent-space normal map.
    pub const NORMAL: &'static str = "normal.png";
    /// Grey roughness, for OBJ readers (MTL names one grey map per quantity).
    pub const ROUGHNESS: &'static str = "roughness.png";
    /// Grey metalness, for OBJ readers.
    pub const METALLIC: &'static str = "metallic.png";
    /// The self-contained viewer page (model and light inlined).
    pub const VIEWER: &'static str = "viewer.html";
    /// The learned light, Radiance HDR.
    pub const ENVIRONMENT: &'static str = "environment.hdr";
    /// The learned light's lobes.
    pub const ENVIRONMENT_LOBES: &'static str = "environment_lobes.json";
    /// Every name an export may write: an output folder holding anything else is refused.
    pub const FILES: [&'static str; 14] = [
        Self::ASSET_JSON,
        Self::GLB,
        Self::OBJ,
        Self::MTL,
        Self::PLY,
        Self::BASE_COLOUR,
        Self::METALLIC_ROUGHNESS,
        Self::SPECULAR,
        Self::NORMAL,
        Self::ROUGHNESS,
        Self::METALLIC,
        Self::VIEWER,
        Self::ENVIRONMENT,
        Self::ENVIRONMENT_LOBES,
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stages_number_one_to_three_and_name_distinct_files() {
        for stage in Stage::ALL {
            assert_eq!(Stage::from_number(stage.number()), Some(stage));
        }
        assert_eq!(Stage::from_number(4), None);
        let mut names: Vec<&str> = Stage::ALL
            .iter()
            .flat_map(|&s| [RunLayout::checkpoint(s), RunLayout::log(s)])
            .collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), 6);
        assert_eq!(
            RunLayout::validation_image(250),
            "validation/step_000250.png"
        );
        let mut files = AssetLayout::FILES.to_vec();
        files.sort_unstable();
        files.dedup();
        assert_eq!(files.len(), AssetLayout::FILES.len());
    }
}
