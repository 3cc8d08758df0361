//! Latitude-longitude (equirectangular) HDR environment maps in the world frame (z up).
//!
//! The mapping is the one of METHOD.md §3.2 (Blender convention): rows cover the polar angle φ ∈ [0, π] measured
//! from +z (row 0 looks straight up), columns cover the azimuth θ from +π (left edge) to −π (right edge), and
//! the direction of (θ, φ) is (cos θ sin φ, sin θ sin φ, cos φ). With u ∈ [0, 1) across the width and
//! v ∈ [0, 1] down the height (pixel (col, row) has its centre at u = (col + ½)/W, v = (row + ½)/H):
//!
//! θ = π − 2πu, φ = πv; conversely u = (π − atan2(y, x)) / 2π, v = acos(z) / π.
//!
//! [`direction_to_uv`] and [`uv_to_direction`] are that pair and [`pixel_direction`] the direction through a pixel
//! centre; everything else (path tracer, SG light export and fit) uses them.

use std::f32::consts::PI;
use std::path::{Path, PathBuf};

use glam::{Vec2, Vec3};

/// Why an environment map could not be read or written; names the file.
#[derive(Debug, thiserror::Error)]
pub enum EnvMapError {
    /// The image could not be decoded or encoded.
    #[error("{path}: {message}")]
    Image {
        /// The file.
        path: PathBuf,
        /// What the image decoder said.
        message: String,
    },
}

/// Maps a unit direction to lat-long coordinates (u, v) ∈ [0, 1) × [0, 1] (see the module docs).
#[inline]
pub fn direction_to_uv(d: Vec3) -> Vec2 {
    let theta = d.y.atan2(d.x);
    let u = (PI - theta) / (2.0 * PI);
    let v = d.z.clamp(-1.0, 1.0).acos() / PI;
    Vec2::new(if u >= 1.0 { u - 1.0 } else { u }, v)
}

/// Maps lat-long coordinates (u, v) to the unit direction (cos θ sin φ, sin θ sin φ, cos φ), θ = π − 2πu, φ = πv.
#[inline]
pub fn uv_to_direction(uv: Vec2) -> Vec3 {
    let theta = PI - 2.0 * PI * uv.x;
    let phi = PI * uv.y;
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    Vec3::new(ct * sp, st * sp, cp)
}

/// Direction through the centre of pixel (col, row) of a `width` × `height` lat-long image.
#[inline]
pub fn pixel_direction(col: usize, row: usize, width: usize, height: usize) -> Vec3 {
    uv_to_direction(Vec2::new(
        (col as f32 + 0.5) / width as f32,
        (row as f32 + 0.5) / height as f32,
    ))
}

/// A linear-radiance RGB lat-long environment map, row-major from the top row.
#[derive(Clone, Debug, PartialEq)]
pub struct EnvMap {
    /// Width in pixels (azimuth samples).
    pub width: u32,
    /// Height in pixels (polar samples).
    pub height: u32,
    /// Linear RGB radiance, `width × height`, row 0 at the zenith.
    pub pixels: Vec<[f32; 3]>,
}

impl EnvMap {
    /// Builds a map by evaluating `radiance(direction)` at every pixel centre.
    pub fn from_fn(width: u32, height: u32, radiance: impl Fn(Vec3) -> [f32; 3]) -> EnvMap {
        let mut pixels = Vec::with_capacity((width * height) as usize);
        for row in 0..height {
            for col in 0..width {
                pixels.push(radiance(pixel_direction(
                    col as usize,
                    row as usize,
                    width as usize,
                    height as usize,
                )));
            }
        }
        EnvMap {
            width,
            height,
            pixels,
        }
    }

    /// Reads an EXR or Radiance HDR (or any format the `image` crate decodes) as linear RGB.
    pub fn load(path: &Path) -> Result<EnvMap, EnvMapError> {
        let error = |message: String| EnvMapError::Image {
            path: path.to_path_buf(),
            message,
        };
        let image = image::open(path)
            .map_err(|e| error(e.to_string()))?
            .into_rgb32f();
        let (width, height) = image.dimensions();
        if width < 2 || height < 1 {
            return Err(error(format!(
                "environment map is too small ({width}×{height})"
            )));
        }
        let pixels: Vec<[f32; 3]> = image.pixels().map(|p| p.0).collect();
        if pixels.iter().flatten().any(|c| !c.is_finite() || *c < 0.0) {
            return Err(error(
                "environment map has negative or non-finite pixels".into(),
            ));
        }
        Ok(EnvMap {
            width,
            height,
            pixels,
        })
    }

    /// Writes the map as a linear RGB float EXR.
    pub fn save_exr(&self, path: &Path) -> Result<(), EnvMapError> {
        let flat: Vec<f32> = self.pixels.iter().flatten().copied().collect();
        let image = image::Rgb32FImage::from_raw(self.width, self.height, flat)
            .expect("pixel count matches size");
        image.save(path).map_err(|e| EnvMapError::Image {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
    }

    /// Pixel value at (col, row); columns wrap, rows clamp.
    #[inline]
    pub fn texel(&self, col: i64, row: i64) -> [f32; 3] {
        let w = i64::from(self.width);
        let c = col.rem_euclid(w);
        let r = row.clamp(0, i64::from(self.height) - 1);
        self.pixels[(r * w + c) as usize]
    }

    /// Bilinearly interpolated radiance in direction `d` (unit, world frame).
    #[inline]
    pub fn radiance(&self, d: Vec3) -> [f32; 3] {
        let uv = direction_to_uv(d);
        let x = uv.x * self.width as f32 - 0.5;
        let y = uv.y * self.height as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (c, r) = (x0 as i64, y0 as i64);
        let (a, b, e, f) = (
            self.texel(c, r),
            self.texel(c + 1, r),
            self.texel(c, r + 1),
            self.texel(c + 1, r + 1),
        );
        std::array::from_fn(|k| {
            let top = a[k] + (b[k] - a[k]) * fx;
            let bottom = e[k] + (f[k] - e[k]) * fx;
            top + (bottom - top) * fy
        })
    }

    /// The map rotated about +z by `angle` radians: the rotated map's radiance in d equals this map's radiance in
    /// R_z(−angle)·d. Rotations by whole columns (multiples of 2π/W) are exact shifts; others resample bilinearly.
    pub fn rotated_about_z(&self, angle: f32) -> EnvMap {
        let shift = angle / (2.0 * PI) * self.width as f32;
        if (shift - shift.round()).abs() < 1e-4 {
            // Increasing θ moves left (towards smaller u), so a rotation by +angle moves content left.
            let s = shift.round() as i64;
            let mut pixels = Vec::with_capacity(self.pixels.len());
            for row in 0..i64::from(self.height) {
                for col in 0..i64::from(self.width) {
                    pixels.push(self.texel(col + s, row));
                }
            }
            return EnvMap {
                width: self.width,
                height: self.height,
                pixels,
            };
        }
        let (s, c) = (-angle).sin_cos();
        EnvMap::from_fn(self.width, self.height, |d| {
            self.radiance(Vec3::new(c * d.x - s * d.y, s * d.x + c * d.y, d.z))
        })
    }

    /// Mean radiance over the sphere (solid-angle weighted), per channel.
    pub fn mean_radiance(&self) -> [f32; 3] {
        let mut sum = [0.0f64; 3];
        let mut weight = 0.0f64;
        for row in 0..self.height {
            let w = (PI * (row as f32 + 0.5) / self.height as f32).sin() as f64;
            for col in 0..self.width {
                let p = self.pixels[(row * self.width + col) as usize];
                for k in 0..3 {
                    sum[k] += w * f64::from(p[k]);
                }
                weight += w;
            }
        }
        sum.map(|s| (s / weight) as f32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mapping_pair_round_trips_and_matches_the_documented_axes() {
        assert!(uv_to_direction(Vec2::new(0.3, 0.0)).distance(Vec3::Z) < 1e-6);
        // u = ½ is θ = 0, the +x axis on the horizon; u = ¾ is θ = −π/2, the −y axis.
        assert!(uv_to_direction(Vec2::new(0.5, 0.5)).distance(Vec3::X) < 1e-6);
        assert!(uv_to_direction(Vec2::new(0.75, 0.5)).distance(-Vec3::Y) < 1e-6);
        for i in 0..50 {
            let uv = Vec2::new(
                0.01 + (i as f32 * 0.137) % 0.98,
                0.02 + (i as f32 * 0.071) % 0.96,
            );
            let back = direction_to_uv(uv_to_direction(uv));
            assert!(back.distance(uv) < 1e-4, "{uv} -> {back}");
        }
    }

    #[test]
    fn mapping_matches_the_documented_landmarks() {
        let close = |a: Vec3, b: Vec3| (a - b).length() < 1e-6;
        let direction = |u: f32, v: f32| uv_to_direction(Vec2::new(u, v));
        assert!(close(direction(0.5, 0.5), Vec3::X));
        assert!(close(direction(0.25, 0.5), Vec3::new(0.0, 1.0, 0.0)));
        assert!(close(direction(0.75, 0.5), -Vec3::Y));
        assert!(close(direction(0.0, 0.5), -Vec3::X));
        assert!(close(direction(0.3, 0.0), Vec3::Z));
        assert!(close(direction(0.3, 1.0), -Vec3::Z));
    }

    #[test]
    fn uv_inverts_direction_over_the_image() {
        for row in 0..16 {
            for col in 0..32 {
                let (u0, v0) = ((col as f32 + 0.5) / 32.0, (row as f32 + 0.5) / 16.0);
                let uv = direction_to_uv(pixel_direction(col, row, 32, 16));
                let (u, v) = (uv.x, uv.y);
                assert!(
                    (u - u0).abs() < 1e-5 && (v - v0).abs() < 1e-5,
                    "({col},{row}): {u},{v}"
                );
            }
        }
    }

    #[test]
    fn bilinear_lookup_reproduces_pixel_centres_and_rotation_moves_features() {
        let map = EnvMap::from_fn(16, 8, |d| [d.x.max(0.0), d.y.max(0.0), d.z.max(0.0)]);
        let centre = uv_to_direction(Vec2::new(4.5 / 16.0, 3.5 / 8.0));
        assert_eq!(map.radiance(centre), map.texel(4, 3));
        let quarter = map.rotated_about_z(PI / 2.0);
        // Rotating +x by +90° about z gives +y: the rotated map looks up there what the original has at +x.
        let probe = Vec3::new(0.0, 1.0, 0.2).normalize();
        let original = Vec3::new(1.0, 0.0, 0.2).normalize();
        let (a, b) = (quarter.radiance(probe), map.radiance(original));
        assert!((0..3).all(|k| (a[k] - b[k]).abs() < 1e-4), "{a:?} vs {b:?}");
    }

    #[test]
    fn exr_round_trip_and_unreadable_file_error() {
        let dir = tempfile::tempdir().unwrap();
        let map = EnvMap::from_fn(8, 4, |d| [d.z.abs() * 3.0, 0.5, 10.0]);
        let path = dir.path().join("env.exr");
        map.save_exr(&path).unwrap();
        assert_eq!(EnvMap::load(&path).unwrap(), map);
        let bad = dir.path().join("bad.exr");
        std::fs::write(&bad, b"not an image").unwrap();
        assert!(
            EnvMap::load(&bad)
                .unwrap_err()
                .to_string()
                .contains("bad.exr")
        );
    }
}
