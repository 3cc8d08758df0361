//! The command line's closed sets of words, as clap value enums: `--help` lists them, and a typo is refused
//! with the valid words before any file is read.

use pipeline::MaskMode;
use scene::dataset::Split;

/// A dataset split named by `--split`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SplitChoice {
    /// The training views.
    Train,
    /// NeRF-synthetic's validation views.
    Val,
    /// The test (or held-out) views.
    Test,
}

impl From<SplitChoice> for Split {
    fn from(choice: SplitChoice) -> Self {
        match choice {
            SplitChoice::Train => Split::Train,
            SplitChoice::Val => Split::Val,
            SplitChoice::Test => Split::Test,
        }
    }
}

/// A configuration preset named by `--preset` (crates/neus/presets/).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PresetChoice {
    /// Hash-grid fields and small networks: minutes on a CPU.
    Fast,
    /// The paper's networks, sample counts and schedules.
    Paper,
}

impl PresetChoice {
    /// The preset's name, as `neus::config::Config::preset` and `run.json` spell it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Fast => "fast",
            Self::Paper => "paper",
        }
    }
}

/// A model file of `export`, named by `--format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ModelFormat {
    /// `model.glb`: binary glTF with the textures embedded.
    Glb,
    /// `model.obj` and `model.mtl`, beside the texture PNGs.
    Obj,
    /// `model.ply`: vertex normals and base colours, no textures.
    Ply,
}

/// How `prepare` pairs images for matching, named by `--matcher`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MatcherChoice {
    /// Every pair of images (photos in any order).
    Exhaustive,
    /// Each image with its neighbours in name order (video frames).
    Sequential,
}

impl From<MatcherChoice> for scene::capture::colmap_run::Matcher {
    fn from(choice: MatcherChoice) -> Self {
        match choice {
            MatcherChoice::Exhaustive => Self::Exhaustive,
            MatcherChoice::Sequential => Self::Sequential,
        }
    }
}

#[cfg(test)]
mod tests {
    use clap::Parser;

    use super::*;

    #[derive(Parser)]
    struct Probe {
        #[arg(long, value_enum)]
        split: SplitChoice,
        #[arg(long, value_enum)]
        preset: PresetChoice,
    }

    #[test]
    fn the_words_parse_and_a_typo_is_refused_with_the_valid_ones() {
        let ok = Probe::try_parse_from(["x", "--split", "val", "--preset", "paper"]).unwrap();
        assert_eq!(Split::from(ok.split), Split::Val);
        assert_eq!(ok.preset.name(), "paper");
        let err = Probe::try_parse_from(["x", "--split", "tset", "--preset", "fast"])
            .err()
            .unwrap()
            .to_string();
        assert!(err.contains("[possible values: train, val, test]"), "{err}");
        let err = Probe::try_parse_from(["x", "--split", "test", "--preset", "papper"])
            .err()
            .unwrap()
            .to_string();
        assert!(err.contains("[possible values: fast, paper]"), "{err}");
    }
}

/// Whether to train with masks, as `--masks` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum MaskChoice {
    /// Use masks when every frame has one.
    Auto,
    /// Require masks.
    On,
    /// Ignore masks.
    Off,
}

impl From<MaskChoice> for MaskMode {
    fn from(choice: MaskChoice) -> Self {
        match choice {
            MaskChoice::Auto => MaskMode::Auto,
            MaskChoice::On => MaskMode::On,
            MaskChoice::Off => MaskMode::Off,
        }
    }
}
