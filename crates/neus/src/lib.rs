//! Factored-NeuS: fields, ray sampling, volume and surface rendering, SG algebra and the three stage trainers.

pub mod occupancy;
pub mod render;
pub mod stencil;
