//! Cameras, rays, images and dataset loaders.
//!
//! Every loader converts its format into one internal camera ([`camera::Camera`], OpenCV axes, camera-to-world)
//! and one [`Dataset`](crate) type; see the module docs of [`camera`] for the pixel-centre convention.

pub mod camera;
