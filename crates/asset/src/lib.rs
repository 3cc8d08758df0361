//! Asset export: marching cubes, mesh cleaning, texture baking and PLY/OBJ/glTF/env-map writers.
#![warn(missing_docs)]

pub mod atlas;
pub mod bake;
pub mod cavities;
pub mod clean;
pub mod components;
pub mod frame;
pub mod glb;
pub mod marching_cubes;
mod mc_tables;
pub mod measure;
pub mod model;
pub mod raster;
pub mod sampling;
pub mod simplify;
pub mod tangents;
pub mod textures;
pub mod transform;
