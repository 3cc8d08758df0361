//! A factored-neus run: the layer between the method (`neus`) and the command line.
//!
//! [`layout`] names every file of a run folder, [`run_folder`] writes them (atomically) and appends the training
//! logs, and [`training`] is the one loop that trains each stage there, with checkpoints, resume, a time budget
//! and the NaN stop.

pub mod layout;
pub mod run_folder;
pub mod training;

pub use layout::{AssetLayout, RunLayout, Stage};
pub use run_folder::{JsonLog, RunFolder, check_resume, write_atomic};
pub use training::{Outcome, Progress, Schedule, train};
