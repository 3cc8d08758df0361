//! Built-in procedural meshes (closed, manifold, outward-facing) and loading/normalising mesh files.

use std::f64::consts::{PI, TAU};
use std::path::Path;

use glam::{DMat3, DVec3};
use scene::mesh::{TriMesh, VertexColours};

use crate::SynthError;
use crate::desc::{GeometryDesc, Shape, UpAxis};

/// Tube radius of the torus knot relative to its unit-scale curve.
const KNOT_TUBE_RADIUS: f64 = 0.28;

/// The object in the world frame (a procedural shape or the mesh file, oriented z-up and normalised) and the
/// mesh file's per-vertex colours as stored, when it has them.
pub fn build_geometry(desc: &GeometryDesc) -> Result<(TriMesh, Option<VertexColours>), SynthError> {
    let mut colours = None;
    let mut mesh = match (desc.shape, &desc.mesh) {
        (_, Some(path)) => {
            let (mut m, c) = TriMesh::load_with_colours(path)?;
            colours = c;
            if desc.up == UpAxis::Y {
                // y-up → z-up: (x, y, z) ↦ (x, −z, y), a +90° rotation about x.
                let r = DMat3::from_rotation_x(PI / 2.0);
                for p in &mut m.positions {
                    *p = r * *p;
                }
            }
            m
        }
        (Some(Shape::Blob), None) => uv_sphere(desc.tessellation as usize, blob_radius),
        (Some(Shape::Sphere), None) => uv_sphere(desc.tessellation as usize, |_| 1.0),
        (Some(Shape::TorusKnot), None) => torus_knot(
            desc.tessellation as usize * 2,
            desc.tessellation as usize / 4,
        ),
        (None, None) => unreachable!("validated: one of shape and mesh"),
    };
    orient_outward(&mut mesh);
    mesh.normalise_into_sphere(desc.radius);
    mesh.validate(Path::new("procedural mesh"))?;
    Ok((mesh, colours))
}

/// Radius of the blob along unit direction d: two bulges, a deep dimple and a ripple, always > 0.
fn blob_radius(d: DVec3) -> f64 {
    let lobe = |axis: DVec3, sharpness: f64| (sharpness * (d.dot(axis.normalize()) - 1.0)).exp();
    1.0 + 0.35 * lobe(DVec3::new(1.0, 0.3, 0.4), 6.0)
        + 0.25 * lobe(DVec3::new(-0.6, -0.8, 0.5), 10.0)
        - 0.45 * lobe(DVec3::new(-0.2, 0.9, 0.1), 8.0)
        - 0.3 * lobe(DVec3::new(0.2, -0.3, -1.0), 5.0)
        + 0.05 * (5.0 * d.x).sin() * (4.0 * d.y).sin()
}

/// A latitude-longitude sphere with `n` segments around and n/2 rings, radius `radius(direction)`.
fn uv_sphere(n: usize, radius: impl Fn(DVec3) -> f64) -> TriMesh {
    let rings = (n / 2).max(2);
    let mut positions = vec![DVec3::Z * radius(DVec3::Z)];
    for i in 1..rings {
        let phi = PI * i as f64 / rings as f64;
        for j in 0..n {
            let theta = TAU * j as f64 / n as f64;
            let d = DVec3::new(theta.cos() * phi.sin(), theta.sin() * phi.sin(), phi.cos());
            positions.push(d * radius(d));
        }
    }
    positions.push(-DVec3::Z * radius(-DVec3::Z));
    let south = (positions.len() - 1) as u32;
    let ring = |i: usize, j: usize| (1 + (i - 1) * n + j % n) as u32;
    let mut triangles = Vec::new();
    for j in 0..n {
        triangles.push([0, ring(1, j), ring(1, j + 1)]);
        triangles.push([south, ring(rings - 1, j + 1), ring(rings - 1, j)]);
    }
    for i in 1..rings - 1 {
        for j in 0..n {
            let (a, b, c, d) = (
                ring(i, j),
                ring(i, j + 1),
                ring(i + 1, j),
                ring(i + 1, j + 1),
            );
            triangles.push([a, c, d]);
            triangles.push([a, d, b]);
        }
    }
    TriMesh {
        positions,
        triangles,
    }
}

/// A tube of `around` segments swept along the (2, 3) torus knot sampled at `along` points.
fn torus_knot(along: usize, around: usize) -> TriMesh {
    let around = around.max(6);
    let curve = |t: f64| {
        let r = 2.0 + (3.0 * t).cos();
        DVec3::new(r * (2.0 * t).cos(), r * (2.0 * t).sin(), -(3.0 * t).sin()) / 3.0
    };
    let mut positions = Vec::with_capacity(along * around);
    for i in 0..along {
        let t = TAU * i as f64 / along as f64;
        let c = curve(t);
        let tangent = (curve(t + 1e-4) - curve(t - 1e-4)).normalize();
        // A frame from the radial direction: periodic in t, so the tube closes without a twist.
        let binormal = tangent.cross(DVec3::new(c.x, c.y, 0.0)).normalize();
        let normal = binormal.cross(tangent);
        for j in 0..around {
            let a = TAU * j as f64 / around as f64;
            positions.push(c + KNOT_TUBE_RADIUS / 3.0 * (a.cos() * normal + a.sin() * binormal));
        }
    }
    let index = |i: usize, j: usize| ((i % along) * around + j % around) as u32;
    let mut triangles = Vec::with_capacity(2 * along * around);
    for i in 0..along {
        for j in 0..around {
            triangles.push([index(i, j), index(i + 1, j), index(i + 1, j + 1)]);
            triangles.push([index(i, j), index(i + 1, j + 1), index(i, j + 1)]);
        }
    }
    TriMesh {
        positions,
        triangles,
    }
}

/// Flips every triangle when the signed volume is negative, so a closed mesh faces outward.
fn orient_outward(mesh: &mut TriMesh) {
    let volume: f64 = mesh
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            a.dot(b.cross(c))
        })
        .sum();
    if volume < 0.0 {
        for t in &mut mesh.triangles {
            t.swap(1, 2);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signed_volume(m: &TriMesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                a.dot(b.cross(c)) / 6.0
            })
            .sum()
    }

    #[test]
    fn procedural_shapes_are_closed_outward_and_normalised() {
        for shape in [Shape::Blob, Shape::Sphere, Shape::TorusKnot] {
            let desc = GeometryDesc {
                shape: Some(shape),
                mesh: None,
                radius: 0.8,
                up: UpAxis::Z,
                tessellation: 48,
            };
            let (mesh, _) = build_geometry(&desc).unwrap();
            let farthest = mesh
                .positions
                .iter()
                .map(|p| p.length())
                .fold(0.0, f64::max);
            assert!(
                farthest <= 0.8 + 1e-9 && farthest > 0.6,
                "{shape:?}: {farthest}"
            );
            assert!(signed_volume(&mesh) > 0.0, "{shape:?} faces inward");
            // Closed: every edge is used exactly twice.
            let mut edges = std::collections::HashMap::new();
            for t in &mesh.triangles {
                for k in 0..3 {
                    let (a, b) = (t[k], t[(k + 1) % 3]);
                    *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
                }
            }
            assert!(edges.values().all(|&c| c == 2), "{shape:?} is not closed");
        }
    }
}
