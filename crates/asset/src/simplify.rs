//! Triangle-count reduction with meshoptimizer's simplifier (edge collapses under a quadric error metric).
//!
//! meshoptimizer's default simplifier only collapses edges that keep the topology (no holes opened, no
//! components merged, a closed surface stays closed), which is what a watertight stage-1 mesh needs; its
//! "sloppy" mode would reach any count by welding vertices across the surface. Because of that rule it can stop
//! above the target on meshes whose topology has no room left (many tiny components, thin handles).

use glam::DVec3;
use scene::mesh::TriMesh;

/// Errors simplifying a mesh.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum SimplifyError {
    /// A target below one triangle cannot describe a surface.
    #[error("the target triangle count must be at least 1")]
    ZeroTarget,
    /// The mesh has no triangles to simplify.
    #[error("the mesh has no triangles")]
    Empty,
}

/// A simplified mesh with how far it moved.
#[derive(Clone, Debug, PartialEq)]
pub struct Simplified {
    /// The mesh, with the unused vertices dropped (the kept ones in their original order).
    pub mesh: TriMesh,
    /// meshoptimizer's error estimate: the largest distance a collapse moved the surface, as a fraction of the
    /// mesh's extent (0 when nothing was collapsed).
    pub relative_error: f32,
}

/// Reduces `mesh` to at most `target_triangles` triangles where the topology allows (module docs); a mesh that is
/// already small enough is returned unchanged. The simplifier works in f32, so pass a mesh in a frame of moderate
/// coordinates (e.g. the normalised unit sphere).
pub fn simplify(mesh: &TriMesh, target_triangles: usize) -> Result<Simplified, SimplifyError> {
    if target_triangles == 0 {
        return Err(SimplifyError::ZeroTarget);
    }
    if mesh.triangles.is_empty() {
        return Err(SimplifyError::Empty);
    }
    if mesh.triangles.len() <= target_triangles {
        return Ok(Simplified {
            mesh: mesh.clone(),
            relative_error: 0.0,
        });
    }
    let positions: Vec<[f32; 3]> = mesh
        .positions
        .iter()
        .map(|p| p.as_vec3().to_array())
        .collect();
    let indices: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
    let mut relative_error = 0.0;
    // The target error is the whole extent: the triangle count, not an error bound, is what the caller chose.
    let kept = meshopt::simplify_decoder(
        &indices,
        &positions,
        3 * target_triangles,
        1.0,
        meshopt::SimplifyOptions::None,
        Some(&mut relative_error),
    );
    Ok(Simplified {
        mesh: compact(&mesh.positions, &kept),
        relative_error,
    })
}

/// The mesh of the flat index list `indices` over `positions` with only the vertices it uses, in their order.
fn compact(positions: &[DVec3], indices: &[u32]) -> TriMesh {
    const UNUSED: u32 = u32::MAX;
    let mut remap = vec![UNUSED; positions.len()];
    let mut out = TriMesh::default();
    for &i in indices {
        let slot = &mut remap[i as usize];
        if *slot == UNUSED {
            *slot = out.positions.len() as u32;
            out.positions.push(positions[i as usize]);
        }
    }
    out.triangles = indices
        .chunks_exact(3)
        .map(|t| {
            [
                remap[t[0] as usize],
                remap[t[1] as usize],
                remap[t[2] as usize],
            ]
        })
        .collect();
    out
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::measure::enclosed_volume;

    /// A UV sphere of radius 1 with `rings` latitude bands and `2·rings` longitudes, outward wound and closed.
    pub(crate) fn uv_sphere(rings: usize) -> TriMesh {
        let segments = 2 * rings;
        let mut mesh = TriMesh::default();
        mesh.positions.push(DVec3::Z);
        for r in 1..rings {
            let phi = std::f64::consts::PI * r as f64 / rings as f64;
            for s in 0..segments {
                let theta = std::f64::consts::TAU * s as f64 / segments as f64;
                mesh.positions.push(DVec3::new(
                    phi.sin() * theta.cos(),
                    phi.sin() * theta.sin(),
                    phi.cos(),
                ));
            }
        }
        mesh.positions.push(-DVec3::Z);
        let ring = |r: usize, s: usize| (1 + (r - 1) * segments + s % segments) as u32;
        let south = mesh.positions.len() as u32 - 1;
        for s in 0..segments {
            mesh.triangles.push([0, ring(1, s), ring(1, s + 1)]);
            mesh.triangles
                .push([south, ring(rings - 1, s + 1), ring(rings - 1, s)]);
        }
        for r in 1..rings - 1 {
            for s in 0..segments {
                let (a, b, c, d) = (
                    ring(r, s),
                    ring(r, s + 1),
                    ring(r + 1, s),
                    ring(r + 1, s + 1),
                );
                mesh.triangles.push([a, c, d]);
                mesh.triangles.push([a, d, b]);
            }
        }
        mesh
    }

    #[test]
    fn a_sphere_keeps_its_shape_and_stays_closed_at_a_tenth_of_its_triangles() {
        let sphere = uv_sphere(40);
        let target = sphere.triangles.len() / 10;
        let out = simplify(&sphere, target).unwrap();
        let mesh = &out.mesh;
        assert!(mesh.triangles.len() <= target, "{}", mesh.triangles.len());
        assert!(
            mesh.triangles.len() > target / 2,
            "{}",
            mesh.triangles.len()
        );
        mesh.validate(std::path::Path::new("simplified")).unwrap();
        // Closed: every edge is shared by exactly two triangles, in opposite directions.
        let mut edges = std::collections::HashMap::new();
        for t in &mesh.triangles {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        assert!(
            edges
                .iter()
                .all(|(&(a, b), &n)| n == 1 && edges.get(&(b, a)) == Some(&1))
        );
        // Every kept vertex is used and still on the sphere; the volume stays close to the original's.
        assert!(
            mesh.positions
                .iter()
                .all(|p| (p.length() - 1.0).abs() < 1e-9)
        );
        let ratio = enclosed_volume(mesh) / enclosed_volume(&sphere);
        assert!((0.9..=1.0).contains(&ratio), "volume ratio {ratio}");
        assert!(out.relative_error > 0.0 && out.relative_error < 0.05);
    }

    #[test]
    fn small_meshes_pass_through_and_bad_targets_are_refused() {
        let sphere = uv_sphere(6);
        let out = simplify(&sphere, sphere.triangles.len()).unwrap();
        assert_eq!(out.mesh, sphere);
        assert_eq!(out.relative_error, 0.0);
        assert_eq!(simplify(&sphere, 0).unwrap_err(), SimplifyError::ZeroTarget);
        assert_eq!(
            simplify(&TriMesh::default(), 10).unwrap_err(),
            SimplifyError::Empty
        );
    }
}
