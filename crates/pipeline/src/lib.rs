//! A factored-neus run: the layer between the method (`neus`) and the command line.
//!
//! [`layout`] names every file of a run folder, [`run_folder`] writes them (atomically) and appends the training
//! logs, [`run_meta`] and [`dataset_spec`] record how the run was made, [`training`] is the one loop that trains
//! each stage there (checkpoints, resume, a time budget, the NaN stop), and [`trained`] reopens a run with its
//! dataset and stage-1 model for the later stages, rendering and evaluation; [`stage3_pixels`] traces the surface
//! pixels stage 3 trains and renders on.

pub mod dataset_spec;
pub mod layout;
pub mod machine;
pub mod run_folder;
pub mod run_meta;
pub mod stage3_pixels;
pub mod trained;
pub mod training;

pub use dataset_spec::{DatasetSpec, MaskMode, roi_values};
pub use layout::{AssetLayout, RunLayout, Stage};
pub use run_folder::{JsonLog, RunFolder, check_resume, write_atomic};
pub use run_meta::{RunMeta, preset_with_overrides, read_config};
pub use trained::Trained;
pub use training::{Outcome, Progress, Schedule, train};
