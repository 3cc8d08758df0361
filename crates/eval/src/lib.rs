//! Metrics: Chamfer distance, PSNR/SSIM, albedo scale alignment and env-map error.
//!
//! Inputs are plain slices and glam types so that any crate can call these without sharing types: point sets as
//! `&[DVec3]`, images as row-major `&[[f32; 3]]` pixels (see [`image_metrics::RgbImage`]), masks as `&[bool]`.
#![warn(missing_docs)]

pub mod albedo;
pub mod bounding_sphere;
pub mod chamfer;
pub mod envmap;
pub mod error;
pub mod image_metrics;
pub mod normals;
pub mod poses;
pub mod ssim;
