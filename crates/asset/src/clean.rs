//! Cleaning a mesh with the training masks: drop surface that some view sees over background.
//!
//! The rule: a vertex is **rejected** when at least one view sees it over background, i.e. it lies in front of
//! that camera, projects (with distortion, [`Camera::project`]) to a pixel inside the image (nearest pixel centre,
//! OpenCV convention) and that pixel is background in the view's mask **dilated** by `dilation_radius` pixels
//! (a disc: every pixel within that Euclidean distance of a foreground pixel counts as foreground). Views that do not
//! see a vertex (behind the camera, outside the image) say nothing about it. Every triangle with a rejected vertex is
//! removed, then unreferenced vertices. This is the DTU protocol's pre-clean (a 25 × 25 elliptical kernel is a disc
//! of radius 12); follow it with [`crate::components::keep_largest_component`] for the full protocol.

use glam::DVec3;
use rayon::prelude::*;
use scene::camera::Camera;
use scene::mesh::TriMesh;

use crate::components::retain_triangles;

/// Squared distance used for "no foreground pixel anywhere": larger than any image diagonal squared.
const FAR: f64 = 1e20;

/// Errors cleaning with masks.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum CleanError {
    /// The mask's pixel count does not match its stated size.
    #[error("mask of view {view} is {width}×{height} but has {got} pixels")]
    MaskLength {
        /// Index of the view in the list given.
        view: usize,
        /// Stated width.
        width: u32,
        /// Stated height.
        height: u32,
        /// Pixels given.
        got: usize,
    },
    /// The mask's size differs from its camera's image size.
    #[error(
        "mask of view {view} is {mask_width}×{mask_height} but its camera images are {image_width}×{image_height}"
    )]
    MaskSize {
        /// Index of the view in the list given.
        view: usize,
        /// Mask width.
        mask_width: u32,
        /// Mask height.
        mask_height: u32,
        /// Camera image width.
        image_width: u32,
        /// Camera image height.
        image_height: u32,
    },
    /// The dilation radius must be finite and not negative.
    #[error("mask dilation radius must be finite and >= 0, got {0}")]
    BadRadius(f64),
}

/// A borrowed boolean mask, row-major (`foreground[y * width + x]`), `true` on the object.
#[derive(Clone, Copy, Debug)]
pub struct MaskView<'a> {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// One flag per pixel, row-major.
    pub foreground: &'a [bool],
}

/// A camera with the foreground mask of its image.
#[derive(Clone, Copy, Debug)]
pub struct MaskedView<'a> {
    /// The view's camera (its intrinsics give the image size the mask must have).
    pub camera: &'a Camera,
    /// The view's mask.
    pub mask: MaskView<'a>,
}

/// The mask dilated by a disc of `radius` pixels (exact Euclidean distance transform, Felzenszwalb–Huttenlocher).
pub fn dilate_mask(mask: MaskView<'_>, radius: f64) -> Vec<bool> {
    let (w, h) = (mask.width as usize, mask.height as usize);
    let mut dist: Vec<f64> = mask
        .foreground
        .iter()
        .map(|&f| if f { 0.0 } else { FAR })
        .collect();
    let mut scratch = DistanceScratch::new(w.max(h));
    let mut column = vec![0.0; h];
    for x in 0..w {
        for y in 0..h {
            column[y] = dist[y * w + x];
        }
        scratch.transform(&mut column);
        for y in 0..h {
            dist[y * w + x] = column[y];
        }
    }
    for row in dist.chunks_exact_mut(w.max(1)) {
        scratch.transform(row);
    }
    let limit = radius * radius;
    dist.iter().map(|&d| d <= limit).collect()
}

/// For each vertex, whether it survives the mask rule of the module docs.
pub fn vertices_inside_masks(
    positions: &[DVec3],
    views: &[MaskedView<'_>],
    dilation_radius: f64,
) -> Result<Vec<bool>, CleanError> {
    if !(dilation_radius.is_finite() && dilation_radius >= 0.0) {
        return Err(CleanError::BadRadius(dilation_radius));
    }
    for (view, v) in views.iter().enumerate() {
        let (width, height) = (v.mask.width, v.mask.height);
        if v.mask.foreground.len() != width as usize * height as usize {
            return Err(CleanError::MaskLength {
                view,
                width,
                height,
                got: v.mask.foreground.len(),
            });
        }
        let k = &v.camera.intrinsics;
        if (k.width, k.height) != (width, height) {
            return Err(CleanError::MaskSize {
                view,
                mask_width: width,
                mask_height: height,
                image_width: k.width,
                image_height: k.height,
            });
        }
    }
    let dilated: Vec<Vec<bool>> = views
        .par_iter()
        .map(|v| dilate_mask(v.mask, dilation_radius))
        .collect();
    Ok(positions
        .par_iter()
        .map(|&p| {
            views
                .iter()
                .zip(&dilated)
                .all(|(view, mask)| match nearest_pixel(view.camera, p) {
                    Some(pixel) => mask[pixel],
                    None => true,
                })
        })
        .collect())
}

/// Removes every triangle with a vertex rejected by the masks (see the module docs), then unreferenced vertices.
pub fn clean_by_masks(
    mesh: &TriMesh,
    views: &[MaskedView<'_>],
    dilation_radius: f64,
) -> Result<TriMesh, CleanError> {
    let inside = vertices_inside_masks(&mesh.positions, views, dilation_radius)?;
    let keep: Vec<bool> = mesh
        .triangles
        .iter()
        .map(|t| t.iter().all(|&v| inside[v as usize]))
        .collect();
    Ok(retain_triangles(mesh, &keep))
}

/// Row-major index of the pixel whose centre is nearest the projection of `p`; `None` when not seen.
fn nearest_pixel(camera: &Camera, p: DVec3) -> Option<usize> {
    let uv = camera.project(p)?;
    let (x, y) = (uv.x.round(), uv.y.round());
    let k = &camera.intrinsics;
    if x >= 0.0 && y >= 0.0 && x < f64::from(k.width) && y < f64::from(k.height) {
        Some(y as usize * k.width as usize + x as usize)
    } else {
        None
    }
}

/// Buffers of the 1-D squared distance transform (lower envelope of parabolas), reused across rows and columns.
struct DistanceScratch {
    sites: Vec<usize>,
    bounds: Vec<f64>,
    out: Vec<f64>,
}

impl DistanceScratch {
    fn new(n: usize) -> Self {
        Self {
            sites: vec![0; n],
            bounds: vec![0.0; n + 1],
            out: vec![0.0; n],
        }
    }

    /// Replaces `f` by `d(q) = min_p (q − p)² + f(p)`.
    fn transform(&mut self, f: &mut [f64]) {
        let n = f.len();
        if n == 0 {
            return;
        }
        let (v, z) = (&mut self.sites, &mut self.bounds);
        let mut k = 0;
        v[0] = 0;
        z[0] = f64::NEG_INFINITY;
        z[1] = f64::INFINITY;
        let parabola_crossing = |f: &[f64], q: usize, p: usize| {
            ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q - p) as f64)
        };
        for q in 1..n {
            let mut s = parabola_crossing(f, q, v[k]);
            // z[0] = −∞ stops the walk back at the first parabola.
            while s <= z[k] {
                k -= 1;
                s = parabola_crossing(f, q, v[k]);
            }
            k += 1;
            v[k] = q;
            z[k] = s;
            z[k + 1] = f64::INFINITY;
        }
        let mut k = 0;
        for q in 0..n {
            while z[k + 1] < q as f64 {
                k += 1;
            }
            let p = v[k];
            self.out[q] = ((q as f64) - p as f64).powi(2) + f[p];
        }
        f.copy_from_slice(&self.out[..n]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DMat4;
    use scene::camera::Intrinsics;

    #[test]
    fn dilation_matches_brute_force_disc() {
        let (w, h) = (23u32, 17u32);
        let mut foreground = vec![false; (w * h) as usize];
        for &(x, y) in &[(3usize, 4usize), (15, 12), (16, 12), (22, 0)] {
            foreground[y * w as usize + x] = true;
        }
        let mask = MaskView {
            width: w,
            height: h,
            foreground: &foreground,
        };
        for radius in [0.0, 1.0, 2.5, 6.0] {
            let dilated = dilate_mask(mask, radius);
            for y in 0..h as usize {
                for x in 0..w as usize {
                    let expected = (0..h as usize).any(|sy| {
                        (0..w as usize).any(|sx| {
                            foreground[sy * w as usize + sx]
                                && ((sx as f64 - x as f64).powi(2) + (sy as f64 - y as f64).powi(2))
                                    <= radius * radius
                        })
                    });
                    assert_eq!(
                        dilated[y * w as usize + x],
                        expected,
                        "pixel ({x},{y}) at radius {radius}"
                    );
                }
            }
        }
        assert!(
            dilate_mask(
                MaskView {
                    width: 4,
                    height: 3,
                    foreground: &[false; 12]
                },
                5.0
            )
            .iter()
            .all(|&d| !d)
        );
    }

    /// A camera at the origin looking along +z with a 20×20 image and focal length 10.
    fn camera() -> Camera {
        Camera {
            intrinsics: Intrinsics {
                fx: 10.0,
                fy: 10.0,
                cx: 9.5,
                cy: 9.5,
                width: 20,
                height: 20,
            },
            distortion: None,
            camera_to_world: DMat4::IDENTITY,
        }
    }

    #[test]
    fn triangles_over_background_are_removed() {
        let cam = camera();
        // Foreground: the left half of the image (x < 10).
        let foreground: Vec<bool> = (0..400).map(|i| i % 20 < 10).collect();
        let views = [MaskedView {
            camera: &cam,
            mask: MaskView {
                width: 20,
                height: 20,
                foreground: &foreground,
            },
        }];
        // At depth 1, x = (u − 9.5) / 10: u = 5 is foreground, u = 15 background, u = 11 within 2 px of it.
        let at = |u: f64, v: f64| DVec3::new((u - 9.5) / 10.0, (v - 9.5) / 10.0, 1.0);
        let mesh = TriMesh {
            positions: vec![
                at(5.0, 5.0),
                at(6.0, 5.0),
                at(5.0, 6.0),
                at(15.0, 5.0),
                at(11.0, 6.0),
                at(0.0, 0.0),
            ],
            triangles: vec![[0, 1, 2], [0, 3, 2], [0, 4, 2]],
        };
        let mut behind = mesh.clone();
        behind.positions[3].z = -1.0;
        let strict = clean_by_masks(&mesh, &views, 0.0).unwrap();
        assert_eq!(strict.triangles, vec![[0, 1, 2]]);
        assert_eq!(strict.positions, mesh.positions[..3].to_vec());
        let dilated = clean_by_masks(&mesh, &views, 2.0).unwrap();
        assert_eq!(
            dilated.triangles.len(),
            2,
            "vertex 4 is within 2 px of the foreground"
        );
        // A vertex behind the camera is not judged by it.
        assert_eq!(
            clean_by_masks(&behind, &views, 0.0)
                .unwrap()
                .triangles
                .len(),
            2
        );
        let wrong = [MaskedView {
            camera: &cam,
            mask: MaskView {
                width: 10,
                height: 40,
                foreground: &foreground,
            },
        }];
        assert!(matches!(
            clean_by_masks(&mesh, &wrong, 0.0),
            Err(CleanError::MaskSize { view: 0, .. })
        ));
        let short = [MaskedView {
            camera: &cam,
            mask: MaskView {
                width: 20,
                height: 20,
                foreground: &foreground[1..],
            },
        }];
        assert!(matches!(
            clean_by_masks(&mesh, &short, 0.0),
            Err(CleanError::MaskLength {
                view: 0,
                got: 399,
                ..
            })
        ));
        assert_eq!(
            clean_by_masks(&mesh, &views, -1.0).unwrap_err(),
            CleanError::BadRadius(-1.0)
        );
    }
}
