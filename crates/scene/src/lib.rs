//! Cameras, rays, images and dataset loaders.
//!
//! Every loader converts its format into one internal camera ([`camera::Camera`], OpenCV axes, camera-to-world);
//! see the module docs of [`camera`] for the pixel-centre convention. [`dataset::Dataset::load`] is the entry point.

pub mod camera;
pub mod capture;
pub mod colour;
pub mod dataset;
pub mod envmap;
pub mod error;
pub mod formats;
pub mod image;
pub mod mesh;
pub mod normalization;
pub mod projection;
pub mod rays;
pub mod roi;
