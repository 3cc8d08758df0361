//! Cameras, rays, images and dataset loaders.
//!
//! Every loader converts its format into one internal camera ([`camera::Camera`], OpenCV axes, camera-to-world);
//! see the module docs of [`camera`] for the pixel-centre convention.

pub mod camera;
pub mod colour;
pub mod envmap;
pub mod mesh;
