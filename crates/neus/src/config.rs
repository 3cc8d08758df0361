//! Run configuration: TOML with named presets (`fast`, the default, and `paper`).
//!
//! A user file overrides any subset of a preset's keys; the merged document must name only known keys
//! (unknown keys are errors, so a typo never silently falls back to a default). docs/CONFIG.md documents each key.
//!
//! Each stage's keys are defined beside its trainer (`stage1::config`, `stage2::config`, `stage3::config`, each
//! with its own checks) and re-exported here; this module holds what they share: the whole [`Config`], its
//! presets, the merge of a user's file over one, and the hash-grid spec every field uses.

use serde::{Deserialize, Serialize};

use crate::error::{NeusError, Result};
pub use crate::stage1::config::{
    BackgroundConfig, ColourConfig, SamplerConfig, SdfConfig, Stage1Config, VolumeDirection,
};
pub use crate::stage2::config::{
    IndirectSpace, MarchKind, Stage2Config, Stage2FieldConfig, Stage2MarchConfig,
};
pub use crate::stage3::config::{MaterialConfig, MaterialParameterisation, Stage3Config};

/// The built-in presets, by name.
pub const PRESETS: [(&str, &str); 2] = [
    ("fast", include_str!("../presets/fast.toml")),
    ("paper", include_str!("../presets/paper.toml")),
];

/// The whole configuration of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Stage 1: surface reconstruction.
    pub stage1: Stage1Config,
    /// Stage 2: light visibility and indirect illumination.
    pub stage2: Stage2Config,
    /// Stage 3: environment light and materials.
    pub stage3: Stage3Config,
}

/// Which encoding of the position feeds a field's MLP (the SDF, the stage-2 fields, the material network).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EncodingKind {
    /// [x, multiresolution hash-grid features of x] (the `fast` preset; the SDF's levels switch on progressively).
    Hash,
    /// NeRF positional encoding γ_L(x) (the paper).
    Frequency,
}

/// A multiresolution hash grid over the unit sphere's bounding cube, the `hash` table of every field that has one
/// (METHOD.md §1.1): `levels` levels of `features` features, growing geometrically from `base_resolution` to
/// `finest_resolution` cells per edge, each level's table at most 2^`log2_table` rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HashGridSpec {
    /// Number of levels (0 only where a field may go without a grid).
    pub levels: usize,
    /// Features per level.
    pub features: usize,
    /// log2 of the largest table size per level.
    pub log2_table: u32,
    /// Resolution of the coarsest level.
    pub base_resolution: u32,
    /// Resolution of the finest level (sets the growth factor).
    pub finest_resolution: u32,
}

impl HashGridSpec {
    /// Half-width of the cube the grid covers: every field lives in the unit sphere of the normalised scene (the
    /// background field in its inverted coordinates, also inside it).
    pub const BOUND: f32 = 1.0;

    /// The grid's configuration for `nn::HashGrid`.
    pub fn grid_config(&self) -> nn::HashGridConfig {
        nn::HashGridConfig::from_resolutions(
            self.levels,
            self.features,
            self.log2_table,
            self.base_resolution,
            self.finest_resolution,
            Self::BOUND,
        )
    }

    /// The grid itself.
    pub fn build(&self) -> nn::Result<nn::HashGrid> {
        nn::HashGrid::new(self.grid_config())
    }

    /// Checks the spec found at `key` (such as `stage1.sdf.hash`); `levels = 0` passes only when `optional`.
    pub(crate) fn validate(&self, key: &str, optional: bool) -> std::result::Result<(), String> {
        if self.levels == 0 {
            return if optional {
                Ok(())
            } else {
                Err(format!("{key}.levels must be positive"))
            };
        }
        if self.features == 0 {
            return Err(format!("{key}.features must be positive"));
        }
        if !(1..=28).contains(&self.log2_table) {
            return Err(format!(
                "{key}.log2_table must be in 1..=28, got {}",
                self.log2_table
            ));
        }
        if self.base_resolution == 0 {
            return Err(format!("{key}.base_resolution must be positive"));
        }
        if self.finest_resolution < self.base_resolution {
            return Err(format!(
                "{key}.finest_resolution {} is below base_resolution {}",
                self.finest_resolution, self.base_resolution
            ));
        }
        Ok(())
    }
}

/// Fails naming the first of `values` (key, value) that is not a positive number.
pub(crate) fn require_positive(values: &[(&str, f64)]) -> std::result::Result<(), String> {
    match values.iter().find(|(_, v)| v.is_nan() || *v <= 0.0) {
        Some((key, _)) => Err(format!("{key} must be positive")),
        None => Ok(()),
    }
}

/// The sections whose hash grid run folders made before [`HashGridSpec`] spell as five flat `hash_*` keys.
const FLAT_HASH_SECTIONS: [(&str, &str); 6] = [
    ("stage1", "sdf"),
    ("stage1", "colour"),
    ("stage1", "background"),
    ("stage2", "visibility"),
    ("stage2", "indirect"),
    ("stage3", "material"),
];

/// Moves the flat keys `hash_levels`, `hash_features`, `hash_log2_table`, `hash_base_resolution` and
/// `hash_finest_resolution` of the sections that have a grid into their `hash` table, so that the config files
/// of earlier run folders and users still read.
fn upgrade_flat_hash_keys(document: &mut toml::Table) {
    for (stage, section) in FLAT_HASH_SECTIONS {
        let Some(toml::Value::Table(table)) = document
            .get_mut(stage)
            .and_then(|v| v.as_table_mut())
            .and_then(|t| t.get_mut(section))
        else {
            continue;
        };
        for key in [
            "levels",
            "features",
            "log2_table",
            "base_resolution",
            "finest_resolution",
        ] {
            if let Some(value) = table.remove(&format!("hash_{key}")) {
                let hash = table
                    .entry("hash")
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()));
                if let Some(hash) = hash.as_table_mut() {
                    hash.insert(key.to_owned(), value);
                }
            }
        }
    }
}

impl Config {
    /// The named preset.
    pub fn preset(name: &str) -> Result<Self> {
        Self::from_toml(name, None)
    }

    /// The named preset with `overrides` (the text of a user's TOML file, named `source` in errors) merged over it.
    pub fn from_toml(preset: &str, overrides: Option<(&str, &str)>) -> Result<Self> {
        let base_text = PRESETS
            .iter()
            .find(|(n, _)| *n == preset)
            .map(|(_, t)| *t)
            .ok_or_else(|| {
                let names: Vec<&str> = PRESETS.iter().map(|(n, _)| *n).collect();
                NeusError::Config(format!(
                    "unknown preset `{preset}` (known: {})",
                    names.join(", ")
                ))
            })?;
        let mut base: toml::Table = toml::from_str(base_text)
            .map_err(|e| NeusError::Config(format!("built-in preset {preset}: {e}")))?;
        if let Some((source, text)) = overrides {
            let mut user: toml::Table =
                toml::from_str(text).map_err(|e| NeusError::Config(format!("{source}: {e}")))?;
            upgrade_flat_hash_keys(&mut user);
            merge(&mut base, user);
        }
        let source = overrides.map_or_else(|| format!("preset {preset}"), |(s, _)| s.to_owned());
        let config: Config = toml::Value::Table(base)
            .try_into()
            .map_err(|e: toml::de::Error| NeusError::Config(format!("{source}: {e}")))?;
        config
            .validate()
            .map_err(|m| NeusError::Config(format!("{source}: {m}")))?;
        Ok(config)
    }

    /// The configuration as TOML (written to the run folder).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a Config always serialises")
    }

    fn validate(&self) -> std::result::Result<(), String> {
        self.stage1.validate()?;
        self.stage2.validate()?;
        self.stage3.validate()
    }
}

/// Recursively overwrites `base` with `user` (tables merge key by key; other values replace).
fn merge(base: &mut toml::Table, user: toml::Table) {
    for (key, value) in user {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(b)), toml::Value::Table(u)) => merge(b, u),
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_parse_and_differ_where_the_paper_does() {
        let fast = Config::preset("fast").unwrap();
        let paper = Config::preset("paper").unwrap();
        assert_eq!(fast.stage1.sdf.encoding, EncodingKind::Hash);
        assert_eq!(paper.stage1.sdf.encoding, EncodingKind::Frequency);
        assert_eq!(
            (
                paper.stage1.sdf.hidden_layers,
                paper.stage1.sdf.hidden_width
            ),
            (8, 256)
        );
        assert_eq!(paper.stage1.iterations, 300_000);
        assert_eq!(
            paper.stage1.sampler.upsample_steps * paper.stage1.sampler.samples_per_step as u32,
            64
        );
    }

    #[test]
    fn a_hash_grid_is_one_table_and_the_flat_keys_of_older_files_still_read() {
        let new = "[stage1.sdf]\nhash.levels = 12\nhash.finest_resolution = 1024\n\n[stage3.material]\nhash = { levels = 4, features = 4, log2_table = 15, base_resolution = 8, finest_resolution = 64 }\n";
        let old = "[stage1.sdf]\nhash_levels = 12\nhash_finest_resolution = 1024\n\n[stage3.material]\nhash_levels = 4\nhash_features = 4\nhash_log2_table = 15\nhash_base_resolution = 8\nhash_finest_resolution = 64\n";
        let a = Config::from_toml("fast", Some(("new.toml", new))).unwrap();
        let b = Config::from_toml("fast", Some(("old.toml", old))).unwrap();
        assert_eq!(a, b);
        let fast = Config::preset("fast").unwrap();
        assert_eq!(
            a.stage1.sdf.hash,
            HashGridSpec {
                levels: 12,
                finest_resolution: 1024,
                ..fast.stage1.sdf.hash
            }
        );
        assert_eq!(a.stage3.material.hash.features, 4);
        // What a run folder holds reads back to the same configuration.
        let again = Config::from_toml("fast", Some(("config.toml", &a.to_toml()))).unwrap();
        assert_eq!(again, a);
        let grid = a.stage1.sdf.hash.build().unwrap();
        assert_eq!(
            (grid.config().levels, grid.config().bound),
            (12, HashGridSpec::BOUND)
        );
        for (text, message) in [
            (
                "[stage2.visibility]\nhash.finest_resolution = 4\n",
                "stage2.visibility.hash.finest_resolution 4 is below base_resolution 16",
            ),
            (
                "[stage1.sdf]\nhash.levels = 0\n",
                "stage1.sdf.hash.levels must be positive",
            ),
            (
                "[stage3.material]\nhash.log2_table = 40\n",
                "stage3.material.hash.log2_table must be in 1..=28, got 40",
            ),
            ("[stage1.sdf]\nhash.level = 3\n", "unknown field `level`"),
        ] {
            let err = Config::from_toml("fast", Some(("my.toml", text)))
                .unwrap_err()
                .to_string();
            assert!(err.contains("my.toml") && err.contains(message), "{err}");
        }
        // The colour heads may go without a grid of their own.
        assert_eq!(fast.stage1.colour.hash.levels, 0);
    }

    #[test]
    fn overrides_merge_and_unknown_keys_are_rejected() {
        let c =
            Config::from_toml("fast", Some(("my.toml", "[stage1]\niterations = 77\n"))).unwrap();
        assert_eq!(c.stage1.iterations, 77);
        assert_eq!(
            c.stage1.batch_rays,
            Config::preset("fast").unwrap().stage1.batch_rays
        );
        let err =
            Config::from_toml("fast", Some(("my.toml", "[stage1]\niteratons = 77\n"))).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.contains("my.toml") && msg.contains("iteratons"),
            "{msg}"
        );
        let err = Config::preset("slow").unwrap_err().to_string();
        assert!(err.contains("unknown preset `slow`"), "{err}");
        let err =
            Config::from_toml("fast", Some(("b.toml", "[stage1]\nbatch_rays = 0\n"))).unwrap_err();
        assert!(
            err.to_string().contains("batch_rays must be positive"),
            "{err}"
        );
        let err = Config::from_toml(
            "fast",
            Some(("c.toml", "[stage1.background]\nlearning_rate_scale = 0\n")),
        )
        .unwrap_err();
        assert!(
            err.to_string()
                .contains("stage1.background.learning_rate_scale must be positive"),
            "{err}"
        );
        for (key, value, message) in [
            (
                "initial_roughness",
                "0.05",
                "must lie in (0.09, 0.99), got 0.05",
            ),
            (
                "initial_specular_albedo",
                "0.1",
                "must lie in (0, 0.04), got 0.1",
            ),
        ] {
            let text = format!("[stage3.material]\n{key} = {value}\n");
            let err = Config::from_toml("fast", Some(("m.toml", &text)))
                .unwrap_err()
                .to_string();
            assert!(
                err.contains(&format!("stage3.material.{key} {message}")),
                "{err}"
            );
        }
    }

    #[test]
    fn the_shipped_example_configs_merge_over_both_presets() {
        // (file, its text, normal-consistency weight, volume direction, linear volume, rays a step)
        for (name, text, consistency, direction, linear, rays) in [
            (
                "configs/smooth-glossy.toml",
                include_str!("../../../configs/smooth-glossy.toml"),
                2.0,
                VolumeDirection::Both,
                false,
                512,
            ),
            (
                "configs/glossy-surface.toml",
                include_str!("../../../configs/glossy-surface.toml"),
                2.0,
                VolumeDirection::Both,
                true,
                2048,
            ),
            (
                "configs/real-capture.toml",
                include_str!("../../../configs/real-capture.toml"),
                0.0,
                VolumeDirection::View,
                true,
                1024,
            ),
            (
                "configs/real-capture-unmasked.toml",
                include_str!("../../../configs/real-capture-unmasked.toml"),
                0.0,
                VolumeDirection::View,
                true,
                2048,
            ),
        ] {
            for preset in ["fast", "paper"] {
                let c = Config::from_toml(preset, Some((name, text))).unwrap();
                assert_eq!(c.stage1.normal_consistency_weight, consistency, "{name}");
                assert_eq!(c.stage1.colour.volume_direction, direction, "{name}");
                assert_eq!(c.stage1.colour.linear_volume, linear, "{name}");
                assert_eq!(c.stage1.batch_rays, rays, "{name}");
            }
        }
    }

    #[test]
    fn stage2_presets_follow_the_paper_where_they_say_so() {
        let paper = Config::preset("paper").unwrap().stage2;
        assert_eq!(paper.march.kind, MarchKind::Paper);
        assert_eq!(
            (paper.march.coarse_samples, paper.march.importance_samples),
            (512, 32)
        );
        assert_eq!((paper.iterations, paper.warmup_iterations), (10_000, 1000));
        assert_eq!(
            (paper.indirect.hidden_layers, paper.indirect.hidden_width),
            (4, 512)
        );
        let fast = Config::preset("fast").unwrap().stage2;
        assert_eq!(fast.march.kind, MarchKind::Fast);
        let err = Config::from_toml(
            "fast",
            Some(("s2.toml", "[stage2.march]\nkind = \"slow\"\n")),
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("s2.toml") && err.contains("slow"), "{err}");
        let err = Config::from_toml("fast", Some(("s2.toml", "[stage2]\nbatch_point = 3\n")))
            .unwrap_err()
            .to_string();
        assert!(err.contains("batch_point"), "{err}");
    }

    #[test]
    fn resolved_config_round_trips_through_toml() {
        let c = Config::preset("fast").unwrap();
        let again: Config = toml::from_str(&c.to_toml()).unwrap();
        assert_eq!(c, again);
    }

    #[test]
    fn stage3_presets_follow_the_paper_and_bad_stage3_keys_are_named() {
        let paper = Config::preset("paper").unwrap().stage3;
        assert_eq!((paper.iterations, paper.warmup_iterations), (40_000, 5000));
        assert_eq!((paper.light_lobes, paper.cone_samples), (128, 32));
        assert_eq!(
            (paper.material.latent_dim, paper.material.brdf_hidden_width),
            (32, 512)
        );
        assert!(paper.sai_on_direct && !paper.view_independent_specular_albedo);
        assert_eq!(paper.kl_weight, 0.01);
        let err = Config::from_toml(
            "fast",
            Some(("s3.toml", "[stage3]\nsai_on_directt = false\n")),
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("s3.toml") && err.contains("sai_on_directt"),
            "{err}"
        );
        let err = Config::from_toml("fast", Some(("s3.toml", "[stage3]\nlight_lobes = 7\n")))
            .unwrap_err()
            .to_string();
        assert!(err.contains("stage3.light_lobes"), "{err}");
        let c = Config::from_toml(
            "fast",
            Some((
                "s3.toml",
                "[stage3]\nview_independent_specular_albedo = true\n",
            )),
        )
        .unwrap();
        assert!(c.stage3.view_independent_specular_albedo);
    }

    #[test]
    fn the_material_parameterisation_defaults_to_grey_and_metallic_needs_its_lobe() {
        let fast = Config::preset("fast").unwrap().stage3;
        let paper = Config::preset("paper").unwrap().stage3;
        assert_eq!(
            fast.material.parameterisation,
            MaterialParameterisation::MetallicRoughness
        );
        assert_eq!(
            paper.material.parameterisation,
            MaterialParameterisation::Grey
        );
        // A configuration written before the keys existed reads as grey, with the bound of then (0.08).
        let mut table: toml::Table =
            toml::from_str(&toml::to_string(&fast.material).unwrap()).unwrap();
        assert!(table.remove("parameterisation").is_some());
        assert!(table.remove("dielectric_f0_max").is_some());
        let old: MaterialConfig = toml::from_str(&toml::to_string(&table).unwrap()).unwrap();
        assert_eq!(old.parameterisation, MaterialParameterisation::Grey);
        assert_eq!(old.dielectric_f0_max, 0.08);
        let grey =
            "[stage3.material]\nparameterisation = \"grey\"\ninitial_specular_albedo = 0.5\n";
        assert!(Config::from_toml("fast", Some(("g.toml", grey))).is_ok());
        let err = Config::from_toml(
            "paper",
            Some((
                "p.toml",
                "[stage3.material]\nparameterisation = \"metallic_roughness\"\n",
            )),
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains(
                "needs stage3.specular_albedo = true, stage3.specular_albedo_sets_f0 = true"
            ),
            "{err}"
        );
        let err = Config::from_toml(
            "fast",
            Some((
                "p.toml",
                "[stage3.material]\nparameterisation = \"metal\"\n",
            )),
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("p.toml") && err.contains("metal"), "{err}");
        let wide = "[stage3.material]\ndielectric_f0_max = 1.0\ninitial_specular_albedo = 0.3\n";
        assert!(Config::from_toml("fast", Some(("w.toml", wide))).is_ok());
        let err = Config::from_toml(
            "fast",
            Some(("w.toml", "[stage3.material]\ndielectric_f0_max = 1.5\n")),
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("stage3.material.dielectric_f0_max must lie in (0, 1], got 1.5"),
            "{err}"
        );
    }
}
