//! Areas and volumes of triangle meshes.

use glam::DVec3;
use scene::mesh::TriMesh;

/// The three corner positions of triangle `triangle`.
pub fn triangle_corners(mesh: &TriMesh, triangle: usize) -> [DVec3; 3] {
    mesh.triangles[triangle].map(|v| mesh.positions[v as usize])
}

/// Area of one triangle.
pub fn triangle_area(mesh: &TriMesh, triangle: usize) -> f64 {
    let [a, b, c] = triangle_corners(mesh, triangle);
    0.5 * (b - a).cross(c - a).length()
}

/// Signed volume enclosed by a closed, outward-wound mesh (divergence theorem); negative when wound inward.
pub fn enclosed_volume(mesh: &TriMesh) -> f64 {
    (0..mesh.triangles.len())
        .map(|t| {
            let [a, b, c] = triangle_corners(mesh, t);
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}
