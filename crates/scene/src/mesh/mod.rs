//! Triangle meshes: the one mesh type every crate passes around, with OBJ/PLY readers and writers and validation.
//!
//! Readers accept OBJ (`v`, `f` with `i`, `i/t`, `i//n`, `i/t/n` and negative indices; polygons are fan
//! triangulated) and PLY (`ascii 1.0` and `binary_little_endian 1.0`; a `vertex` element with `x y z` and a `face`
//! element with a `vertex_indices`/`vertex_index` list; optional `red green blue` vertex colours, also read from
//! OBJ `v x y z r g b` lines by [`TriMesh::load_with_colours`]). [`TriMesh::load`] validates what it read, so a mesh that
//! comes out of it has faces, finite positions, in-range indices and no edge shared by more than two triangles.

mod obj;
mod ply;
#[cfg(test)]
mod tests;
mod write;

use std::collections::HashMap;
use std::fs;
use std::path::{Path, PathBuf};

use glam::DVec3;

/// An indexed triangle mesh. Positions are in whatever frame the owner documents (world or normalised).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub positions: Vec<DVec3>,
    /// Triangles as indices into `positions`, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

/// Why a mesh could not be read, written or accepted. Every variant names the file.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file could not be opened, read or written.
    #[error("{path}: {error}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        error: std::io::Error,
    },
    /// The file extension is neither `.obj` nor `.ply`.
    #[error("{path}: unsupported mesh format (expected .obj or .ply)")]
    UnsupportedFormat {
        /// The file.
        path: PathBuf,
    },
    /// The file is not well formed.
    #[error("{path}: line {line}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line (0 for binary payloads).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The mesh was read but is unusable.
    #[error("{path}: invalid mesh: {message}")]
    Invalid {
        /// The file (or a description of the mesh's origin).
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// One RGB colour per vertex, as stored in the file (values in [0, 1]).
pub type VertexColours = Vec<[f32; 3]>;

/// PLY payload encodings this module reads and writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlyEncoding {
    /// `format ascii 1.0`.
    Ascii,
    /// `format binary_little_endian 1.0`.
    BinaryLittleEndian,
}

impl TriMesh {
    /// Reads an OBJ or PLY file (by extension) and validates it (see [`TriMesh::validate`]).
    pub fn load(path: &Path) -> Result<TriMesh, MeshError> {
        Self::load_with_colours(path).map(|(mesh, _)| mesh)
    }

    /// Like [`TriMesh::load`], plus per-vertex colours when the file has them for every vertex: PLY `red green
    /// blue` properties (integers scaled to [0, 1], floats as stored) or OBJ `v x y z r g b` lines. The values
    /// are returned as stored (usually sRGB-encoded).
    pub fn load_with_colours(path: &Path) -> Result<(TriMesh, Option<VertexColours>), MeshError> {
        let bytes = fs::read(path).map_err(|error| MeshError::Io {
            path: path.to_path_buf(),
            error,
        })?;
        Self::parse_with_colours(path, &bytes)
    }

    /// [`TriMesh::load_with_colours`] on a file's content already in memory: `path` picks the format by its
    /// extension and is named in errors.
    pub fn parse_with_colours(
        path: &Path,
        bytes: &[u8],
    ) -> Result<(TriMesh, Option<VertexColours>), MeshError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let (mesh, colours) = match ext.as_deref() {
            Some("obj") => obj::parse_obj(path, bytes)?,
            Some("ply") => ply::parse_ply(path, bytes)?,
            _ => {
                return Err(MeshError::UnsupportedFormat {
                    path: path.to_path_buf(),
                });
            }
        };
        mesh.validate(path)?;
        let colours =
            (!colours.is_empty() && colours.len() == mesh.positions.len()).then_some(colours);
        Ok((mesh, colours))
    }

    /// Checks that the mesh has faces, finite positions, in-range indices, no degenerate index triples and no
    /// edge shared by more than two triangles; `origin` names the mesh in the error.
    pub fn validate(&self, origin: &Path) -> Result<(), MeshError> {
        let invalid = |message: String| MeshError::Invalid {
            path: origin.to_path_buf(),
            message,
        };
        if self.triangles.is_empty() {
            return Err(invalid("the mesh has no faces".into()));
        }
        if let Some(i) = self.positions.iter().position(|p| !p.is_finite()) {
            return Err(invalid(format!(
                "vertex {i} is not finite ({:?})",
                self.positions[i]
            )));
        }
        let n = self.positions.len() as u64;
        let mut edge_uses: HashMap<(u32, u32), u32> =
            HashMap::with_capacity(self.triangles.len() * 3 / 2);
        for (f, t) in self.triangles.iter().enumerate() {
            if let Some(&i) = t.iter().find(|&&i| u64::from(i) >= n) {
                return Err(invalid(format!(
                    "face {f} uses vertex {i} but there are only {n} vertices"
                )));
            }
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                return Err(invalid(format!("face {f} repeats a vertex ({t:?})")));
            }
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let count = edge_uses.entry((a.min(b), a.max(b))).or_insert(0);
                *count += 1;
                if *count > 2 {
                    return Err(invalid(format!(
                        "non-manifold edge ({}, {}): shared by more than two faces (face {f} is the third)",
                        a.min(b),
                        a.max(b)
                    )));
                }
            }
        }
        Ok(())
    }

    /// Centre and radius of the axis-aligned bounding box's circumscribed sphere.
    pub fn bounding_sphere(&self) -> (DVec3, f64) {
        let (lo, hi) = self.positions.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        let centre = 0.5 * (lo + hi);
        let radius = self
            .positions
            .iter()
            .map(|p| p.distance(centre))
            .fold(0.0, f64::max);
        (centre, radius)
    }

    /// Translates and scales the mesh so that it fits in the sphere of `radius` about the origin (bounding-box
    /// centre to the origin, farthest vertex at `radius`).
    pub fn normalise_into_sphere(&mut self, radius: f64) {
        let (centre, r) = self.bounding_sphere();
        let scale = if r > 0.0 { radius / r } else { 1.0 };
        for p in &mut self.positions {
            *p = (*p - centre) * scale;
        }
    }

    /// Fan-triangulates one face polygon read from a file, refusing faces that cannot form a triangle; `line` is
    /// where the face stands in `path` (0 in binary payloads).
    fn push_polygon(&mut self, path: &Path, line: usize, polygon: &[u32]) -> Result<(), MeshError> {
        if polygon.len() < 3 {
            return Err(parse_error(path, line, "face needs at least 3 vertices"));
        }
        for k in 1..polygon.len() - 1 {
            self.triangles
                .push([polygon[0], polygon[k], polygon[k + 1]]);
        }
        Ok(())
    }
}

/// Every reader's parse failure names the file and line the same way.
fn parse_error(path: &Path, line: usize, message: impl Into<String>) -> MeshError {
    MeshError::Parse {
        path: path.to_path_buf(),
        line,
        message: message.into(),
    }
}

/// A parsed mesh and the per-vertex colours found (possibly fewer than the vertices).
type Parsed = (TriMesh, Vec<[f32; 3]>);
