//! From a folder of photos (or a video) to a posed, upright dataset: the steps `factored-neus prepare` chains.
//!
//! [`video`] takes frames from a video with ffmpeg and [`sharpness`] drops the blurred ones; [`colmap_run`] drives
//! the COLMAP command-line program (features, matching, the incremental mapper) and picks the largest model;
//! [`upright`] turns that model's arbitrary frame into the project's (+z up, the object inside the unit sphere);
//! [`output`] writes the dataset; [`prepare`] runs them in order under a temporary folder name.

pub mod colmap_run;
pub mod output;
pub mod prepare;
pub mod sharpness;
pub mod upright;
pub mod video;
