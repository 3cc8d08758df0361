//! Triangle meshes: the one mesh type every crate passes around.

use glam::DVec3;

/// An indexed triangle mesh. Positions are in whatever frame the owner documents (world or normalised).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub positions: Vec<DVec3>,
    /// Triangles as indices into `positions`, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}
