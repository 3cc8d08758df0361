//! Factored-NeuS: fields, ray sampling, volume and surface rendering, SG algebra and the three stage trainers.

pub mod sg;
