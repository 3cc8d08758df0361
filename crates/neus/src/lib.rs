//! Factored-NeuS: fields, ray sampling, volume and surface rendering, SG algebra and the three stage trainers.

pub mod config;
pub mod encoding;
pub mod error;
pub mod field;
pub mod occupancy;
pub mod render;
pub mod sg;
pub mod stage1;
pub mod stage2;
pub mod stage3;
pub mod stencil;
pub mod surface;
pub mod trainer;
