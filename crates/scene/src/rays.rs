//! Fast normalised-space rays for integer pixels of every frame, for the trainers.
//!
//! Pinhole frames compute K⁻¹ on the fly; distorted frames look up a per-intrinsics table of undistorted camera-space
//! directions (one table shared by all frames with the same intrinsics: the fox needs one 1080×1920 table, 25 MB).

use std::collections::HashMap;

use glam::{DMat3, DVec2, DVec3, Vec3};
use rayon::prelude::*;

use crate::camera::{Camera, Intrinsics, Ray};
use crate::dataset::Dataset;

/// Per-frame data needed to form rays quickly.
#[derive(Clone, Debug)]
struct FrameRays {
    rotation: DMat3,
    origin: DVec3,
    intrinsics: Intrinsics,
    /// Index into `PixelRays::tables` for distorted cameras.
    table: Option<usize>,
}

/// Precomputed ray generator for a dataset, in NORMALISED space (ROI = unit sphere).
#[derive(Clone, Debug)]
pub struct PixelRays {
    frames: Vec<FrameRays>,
    tables: Vec<Vec<Vec3>>,
}

impl PixelRays {
    /// Prepares rays for every frame of `dataset` (undistortion tables are built in parallel).
    pub fn new(dataset: &Dataset) -> Self {
        let mut tables = Vec::new();
        let mut table_of: HashMap<[u64; 11], usize> = HashMap::new();
        let frames = (0..dataset.frames.len())
            .map(|i| {
                let camera = dataset.normalized_camera(i);
                let table = camera.distortion.map(|d| {
                    let k = camera.intrinsics;
                    let key = [
                        k.fx,
                        k.fy,
                        k.cx,
                        k.cy,
                        f64::from(k.width),
                        f64::from(k.height),
                        d.k1,
                        d.k2,
                        d.p1,
                        d.p2,
                        d.k3,
                    ]
                    .map(f64::to_bits);
                    *table_of.entry(key).or_insert_with(|| {
                        tables.push(direction_table(&camera));
                        tables.len() - 1
                    })
                });
                FrameRays {
                    rotation: camera.rotation(),
                    origin: camera.centre(),
                    intrinsics: camera.intrinsics,
                    table,
                }
            })
            .collect();
        Self { frames, tables }
    }

    /// The normalised ray through the centre of pixel (x, y) of frame `frame` (unit direction).
    pub fn ray(&self, frame: usize, x: u32, y: u32) -> Ray {
        let f = &self.frames[frame];
        let k = &f.intrinsics;
        let local = match f.table {
            Some(t) => self.tables[t][y as usize * k.width as usize + x as usize].as_dvec3(),
            None => DVec3::new(
                (f64::from(x) - k.cx) / k.fx,
                (f64::from(y) - k.cy) / k.fy,
                1.0,
            )
            .normalize(),
        };
        Ray {
            origin: f.origin,
            direction: f.rotation * local,
        }
    }
}

/// Undistorted camera-space unit directions of every pixel centre, row-major.
fn direction_table(camera: &Camera) -> Vec<Vec3> {
    let (w, h) = (
        camera.intrinsics.width as usize,
        camera.intrinsics.height as usize,
    );
    (0..w * h)
        .into_par_iter()
        .map(|i| {
            camera
                .camera_direction(DVec2::new((i % w) as f64, (i / w) as f64))
                .as_vec3()
        })
        .collect()
}
