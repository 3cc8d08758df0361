//! Stage 3 of Factored-NeuS: the SG environment light and the materials (diffuse albedo, roughness, specular
//! albedo; grey or metallic–roughness), fitted to the photos by the closed-form SG rendering equation (METHOD.md §3).
//!
//! The caller supplies the training data as [`SurfacePixel`]s (the stage-1 surface points of the hit rays) and the
//! stage-2 fields through the [`LightTransport`] seam. Modules: [`transport`] (the seam), [`pixels`] (the data),
//! [`cone`] (per-lobe visibility), [`material`] (the networks), [`shading`] (the rendering equation),
//! [`smoothness`] (the material prior), [`model`], [`train`], [`gltf_material`] (the materials as glTF), [`export`]
//! (env map, lobes and the glTF material) and [`relight`].

pub mod cone;
pub mod config;
pub mod export;
pub mod gltf_material;
pub mod light_prior;
pub mod material;
pub mod model;
pub mod pixels;
pub mod relight;
pub mod shading;
pub mod smoothness;
pub mod train;
pub mod transport;

pub use model::{RenderSettings, RenderedPixels, Stage3Model};
pub use pixels::SurfacePixel;
pub use train::{StepRecord, TrainOptions, Trainer};
pub use transport::{INDIRECT_LOBES, LightTransport, Unoccluded};
