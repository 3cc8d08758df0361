//! Area-uniform random points on a triangle mesh, deterministic for a seed.

use glam::DVec3;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use scene::mesh::TriMesh;

use crate::measure::{triangle_area, triangle_corners};

/// Errors sampling a surface.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SamplingError {
    /// The mesh has no triangle with positive area to sample.
    #[error("mesh has no surface area to sample ({triangles} triangles)")]
    NoArea {
        /// Triangles in the mesh.
        triangles: usize,
    },
}

/// `count` points distributed uniformly by area over the surface: a triangle is picked with probability
/// proportional to its area, then a point uniformly inside it (the square-root barycentric map).
pub fn sample_surface(
    mesh: &TriMesh,
    count: usize,
    seed: u64,
) -> Result<Vec<DVec3>, SamplingError> {
    Ok(sample_surface_triangles(mesh, count, seed)?
        .into_iter()
        .map(|(point, _)| point)
        .collect())
}

/// [`sample_surface`]'s points, each with the index of the triangle it lies on (for its normal).
pub fn sample_surface_triangles(
    mesh: &TriMesh,
    count: usize,
    seed: u64,
) -> Result<Vec<(DVec3, usize)>, SamplingError> {
    let mut cumulative = Vec::with_capacity(mesh.triangles.len());
    let mut total = 0.0;
    for t in 0..mesh.triangles.len() {
        total += triangle_area(mesh, t);
        cumulative.push(total);
    }
    if !(total > 0.0 && total.is_finite()) {
        return Err(SamplingError::NoArea {
            triangles: mesh.triangles.len(),
        });
    }
    let mut rng = Pcg64::seed_from_u64(seed);
    let points = (0..count)
        .map(|_| {
            let target = rng.random::<f64>() * total;
            // First triangle whose cumulative area exceeds the target; zero-area triangles are never chosen.
            let t = cumulative
                .partition_point(|&c| c <= target)
                .min(cumulative.len() - 1);
            let [a, b, c] = triangle_corners(mesh, t);
            let (u, v): (f64, f64) = (rng.random(), rng.random());
            let su = u.sqrt();
            (a * (1.0 - su) + b * (su * (1.0 - v)) + c * (su * v), t)
        })
        .collect();
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit square and a 3 × 1 rectangle side by side (areas 1 and 3).
    fn two_rectangles() -> TriMesh {
        TriMesh {
            positions: vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(1.0, 1.0, 0.0),
                DVec3::new(0.0, 1.0, 0.0),
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(4.0, 0.0, 0.0),
                DVec3::new(4.0, 1.0, 0.0),
                DVec3::new(1.0, 1.0, 0.0),
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]],
        }
    }

    #[test]
    fn samples_are_area_uniform_and_seeded() {
        let mesh = two_rectangles();
        let n = 40_000;
        let points = sample_surface(&mesh, n, 3).unwrap();
        assert_eq!(points, sample_surface(&mesh, n, 3).unwrap());
        assert_ne!(points, sample_surface(&mesh, n, 4).unwrap());
        let left = points.iter().filter(|p| p.x < 1.0).count() as f64 / n as f64;
        // Expect 1/4 on the left square; 5 standard deviations of a binomial at n = 40k is about 0.011.
        assert!(
            (left - 0.25).abs() < 0.011,
            "fraction on the left square {left}"
        );
        // Uniform over the left square: the mean is its centre, and each half-triangle gets half the samples.
        let in_left: Vec<&DVec3> = points.iter().filter(|p| p.x < 1.0).collect();
        let mean = in_left.iter().fold(DVec3::ZERO, |s, p| s + **p) / in_left.len() as f64;
        assert!(
            (mean - DVec3::new(0.5, 0.5, 0.0)).length() < 0.01,
            "mean {mean}"
        );
        let below_diagonal =
            in_left.iter().filter(|p| p.y < p.x).count() as f64 / in_left.len() as f64;
        assert!((below_diagonal - 0.5).abs() < 0.02, "{below_diagonal}");
        assert!(
            points
                .iter()
                .all(|p| p.z == 0.0 && (0.0..=4.0).contains(&p.x) && (0.0..=1.0).contains(&p.y))
        );
    }

    #[test]
    fn empty_surfaces_are_rejected() {
        let mut mesh = two_rectangles();
        mesh.triangles = vec![[0, 1, 4]];
        assert_eq!(
            sample_surface(&mesh, 10, 0).unwrap_err(),
            SamplingError::NoArea { triangles: 1 }
        );
        assert_eq!(
            sample_surface(&TriMesh::default(), 10, 0).unwrap_err(),
            SamplingError::NoArea { triangles: 0 }
        );
    }
}
