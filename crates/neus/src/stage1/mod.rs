//! Stage 1 of Factored-NeuS: the SDF with joint volume and surface rendering and a diffuse/specular split
//! (METHOD.md §1).

pub mod config;
pub mod image;
pub mod model;
pub mod rays;
pub mod trace;
pub mod train;

pub use image::{RenderedImage, render_image};
pub use model::Stage1Model;
pub use train::{StepRecord, TrainOptions, Trainer};
