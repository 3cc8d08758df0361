//! MikkTSpace tangents of an atlas (glTF 2.0 §3.7.2.1 names MikkTSpace as the tangent space of its normal maps)
//! and the tangent-space encoding of a normal against them.
//!
//! Tangents come from the `mikktspace` crate (a port of the reference implementation Blender and the glTF tools
//! use). Its input is given with v flipped, (u, 1 − v), the bottom-left origin MikkTSpace and Blender assume: then
//! the bitangent B = w · (N × T) points up the image, glTF's "+Y is up" of a normal map, as the Khronos sample
//! viewer's own fallback frame (T = ∂P/∂u, B = N × T) does for a chart that is not mirrored.
//!
//! MikkTSpace gives every corner of every triangle its own tangent; glTF stores one per vertex. Corners that share
//! a vertex almost always agree (the atlas's charts are flattened without flips); a vertex whose corners disagree
//! is split, so no corner is given a tangent MikkTSpace did not compute for it.
//!
//! A texel's frame is the one a renderer forms per pixel: N and T the interpolated vertex normal and tangent,
//! normalised, B = w · (N × T); the map stores the solution x of [T B N] · x = n (normalised) for the detail
//! normal n, so that the renderer's normalize(T·x + B·y + N·z) gives n back, also where interpolation leaves the
//! frame slightly skewed.

use glam::{DMat3, DVec3};

use crate::atlas::Atlas;

/// Largest difference (per component) between two corners' tangents that still counts as the same tangent.
const SAME_TANGENT: f32 = 1e-4;
/// A frame whose determinant is below this is degenerate (T parallel to N): the texel keeps the unperturbed
/// normal.
const MIN_FRAME_DETERMINANT: f64 = 1e-6;

/// Errors computing tangents.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TangentError {
    /// The normals do not match the atlas's vertices.
    #[error("{normals} vertex normals for {vertices} atlas vertices")]
    NormalCount {
        /// Normals given.
        normals: usize,
        /// Vertices of the atlas.
        vertices: usize,
    },
    /// MikkTSpace refused the mesh.
    #[error("MikkTSpace could not compute tangents for the {triangles}-triangle atlas")]
    Failed {
        /// Triangles of the atlas.
        triangles: usize,
    },
}

/// An atlas with one MikkTSpace tangent per vertex (vertices split where corners disagree).
#[derive(Clone, Debug, PartialEq)]
pub struct TangentAtlas {
    /// The atlas, its vertices split where needed; `source_vertex` still names the mesh's vertex.
    pub atlas: Atlas,
    /// Unit normal of each vertex (the input's, copied to split vertices).
    pub normals: Vec<DVec3>,
    /// glTF's TANGENT of each vertex: unit xyz orthogonal to the normal, w = ±1 the bitangent's sign.
    pub tangents: Vec<[f32; 4]>,
}

/// MikkTSpace's view of an atlas: corner (face, vert) is `triangles[face][vert]`.
struct Geometry<'a> {
    atlas: &'a Atlas,
    normals: &'a [DVec3],
    corner_tangents: Vec<[f32; 4]>,
}

impl mikktspace::Geometry for Geometry<'_> {
    fn num_faces(&self) -> usize {
        self.atlas.triangles.len()
    }

    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }

    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.atlas.positions[self.vertex(face, vert)]
            .as_vec3()
            .to_array()
    }

    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.normals[self.vertex(face, vert)].as_vec3().to_array()
    }

    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        let [u, v] = self.atlas.uvs[self.vertex(face, vert)];
        [u, 1.0 - v]
    }

    fn set_tangent_encoded(&mut self, tangent: [f32; 4], face: usize, vert: usize) {
        self.corner_tangents[3 * face + vert] = tangent;
    }
}

impl Geometry<'_> {
    fn vertex(&self, face: usize, vert: usize) -> usize {
        self.atlas.triangles[face][vert] as usize
    }
}

/// The MikkTSpace tangents of `atlas` with unit vertex normals `normals` (module docs).
pub fn mikktspace_tangents(atlas: &Atlas, normals: &[DVec3]) -> Result<TangentAtlas, TangentError> {
    if normals.len() != atlas.positions.len() {
        return Err(TangentError::NormalCount {
            normals: normals.len(),
            vertices: atlas.positions.len(),
        });
    }
    let mut geometry = Geometry {
        atlas,
        normals,
        corner_tangents: vec![[f32::NAN; 4]; 3 * atlas.triangles.len()],
    };
    if !mikktspace::generate_tangents(&mut geometry) {
        return Err(TangentError::Failed {
            triangles: atlas.triangles.len(),
        });
    }
    let corners = geometry.corner_tangents;
    let mut out = TangentAtlas {
        atlas: atlas.clone(),
        normals: normals.to_vec(),
        tangents: vec![[f32::NAN; 4]; atlas.positions.len()],
    };
    for (face, triangle) in out.atlas.triangles.iter_mut().enumerate() {
        for (vert, v) in triangle.iter_mut().enumerate() {
            let tangent = unit_tangent(corners[3 * face + vert], out.normals[*v as usize]);
            let slot = out.tangents[*v as usize];
            if slot[0].is_nan() {
                out.tangents[*v as usize] = tangent;
            } else if !same(slot, tangent) {
                // Split: a copy of the vertex carries this corner's tangent.
                let source = *v as usize;
                out.atlas.positions.push(out.atlas.positions[source]);
                out.atlas.uvs.push(out.atlas.uvs[source]);
                out.atlas
                    .source_vertex
                    .push(out.atlas.source_vertex[source]);
                out.normals.push(out.normals[source]);
                out.tangents.push(tangent);
                *v = (out.tangents.len() - 1) as u32;
            }
        }
    }
    // A vertex no triangle uses keeps a valid (if arbitrary) tangent, which glTF still requires.
    for (t, n) in out.tangents.iter_mut().zip(&out.normals) {
        if t[0].is_nan() {
            *t = unit_tangent([f32::NAN; 4], *n);
        }
    }
    Ok(out)
}

/// `tangent` with its xyz made unit length and orthogonal to `normal` and w exactly ±1; a degenerate one (zero,
/// parallel to the normal, not finite) becomes any unit vector orthogonal to the normal.
fn unit_tangent(tangent: [f32; 4], normal: DVec3) -> [f32; 4] {
    let t = DVec3::new(
        f64::from(tangent[0]),
        f64::from(tangent[1]),
        f64::from(tangent[2]),
    );
    let t = (t - normal * normal.dot(t))
        .try_normalize()
        .unwrap_or_else(|| normal.any_orthonormal_vector());
    let w = if tangent[3] < 0.0 { -1.0 } else { 1.0 };
    let t = t.as_vec3();
    [t.x, t.y, t.z, w]
}

fn same(a: [f32; 4], b: [f32; 4]) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= SAME_TANGENT)
}

/// The renderer's frame [T B N] at a texel from the interpolated normal and tangent (module docs).
fn frame(normal: [f32; 3], tangent: [f32; 4]) -> DMat3 {
    let n = DVec3::from_array(normal.map(f64::from)).normalize_or(DVec3::Z);
    let t = DVec3::new(
        f64::from(tangent[0]),
        f64::from(tangent[1]),
        f64::from(tangent[2]),
    )
    .normalize_or_zero();
    let b = n.cross(t).normalize_or_zero() * if tangent[3] < 0.0 { -1.0 } else { 1.0 };
    DMat3::from_cols(t, b, n)
}

/// The tangent-space coordinates (x right, y up, z out; unit length) of the unit normal `detail` at a texel whose
/// interpolated vertex normal and tangent are `normal` and `tangent` (module docs). A detail normal facing away
/// from the surface is clamped onto its horizon (a normal map cannot point inwards); a degenerate frame gives
/// (0, 0, 1).
pub fn tangent_space_normal(normal: [f32; 3], tangent: [f32; 4], detail: [f32; 3]) -> [f32; 3] {
    let frame = frame(normal, tangent);
    if frame.determinant().abs() < MIN_FRAME_DETERMINANT {
        return [0.0, 0.0, 1.0];
    }
    let mut x = frame.inverse() * DVec3::from_array(detail.map(f64::from));
    x.z = x.z.max(0.0);
    x.try_normalize().unwrap_or(DVec3::Z).as_vec3().to_array()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atlas::build_atlas;
    use crate::simplify::tests::uv_sphere;

    /// What a renderer does with a stored tangent-space normal: normalize(T·x + B·y + N·z).
    fn decode(normal: [f32; 3], tangent: [f32; 4], stored: [f32; 3]) -> DVec3 {
        (frame(normal, tangent) * DVec3::from_array(stored.map(f64::from))).normalize()
    }

    /// A flat square in the xy plane facing +z, u along +x, v (glTF's, downwards) along −y.
    fn flat_atlas() -> Atlas {
        Atlas {
            size: 16,
            padding: 2,
            positions: vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(1.0, 1.0, 0.0),
                DVec3::new(0.0, 1.0, 0.0),
            ],
            uvs: vec![[0.1, 0.9], [0.9, 0.9], [0.9, 0.1], [0.1, 0.1]],
            source_vertex: vec![0, 1, 2, 3],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            triangle_chart: vec![Some(0); 2],
            chart_count: 1,
            utilization: 0.64,
        }
    }

    #[test]
    fn a_flat_square_gets_tangent_x_and_a_bitangent_up_the_image() {
        let atlas = flat_atlas();
        let t = mikktspace_tangents(&atlas, &[DVec3::Z; 4]).unwrap();
        assert_eq!(t.atlas.positions.len(), 4, "no vertex needed splitting");
        for tangent in &t.tangents {
            for (got, want) in tangent.iter().zip([1.0, 0.0, 0.0, 1.0]) {
                assert!((got - want).abs() < 1e-6, "{tangent:?}");
            }
        }
        // B = w · (N × T) = +y, towards smaller v: up the image, glTF's +Y of a normal map.
        let b = frame([0.0, 0.0, 1.0], t.tangents[0]).y_axis;
        assert!((b - DVec3::Y).length() < 1e-6, "{b}");
        // The SDF's own normal on its own flat surface is the unperturbed (0, 0, 1), PNG code (0.5, 0.5, 1).
        let stored = tangent_space_normal([0.0, 0.0, 1.0], t.tangents[0], [0.0, 0.0, 1.0]);
        assert_eq!(stored, [0.0, 0.0, 1.0]);
        // A detail normal leaning towards +x (growing u) has a positive red channel, towards +y a positive green.
        let lean = tangent_space_normal([0.0, 0.0, 1.0], t.tangents[0], [0.6, 0.0, 0.8]);
        assert!((lean[0] - 0.6).abs() < 1e-6 && lean[1].abs() < 1e-6);
        let lean = tangent_space_normal([0.0, 0.0, 1.0], t.tangents[0], [0.0, 0.6, 0.8]);
        assert!((lean[1] - 0.6).abs() < 1e-6);
    }

    #[test]
    fn sphere_tangents_are_unit_orthogonal_to_the_normals_and_decode_back_to_the_detail() {
        let sphere = uv_sphere(16);
        let atlas = build_atlas(&sphere, 256, 2).unwrap();
        let normals: Vec<DVec3> = atlas.positions.iter().map(|p| p.normalize()).collect();
        let t = mikktspace_tangents(&atlas, &normals).unwrap();
        assert_eq!(t.tangents.len(), t.atlas.positions.len());
        assert_eq!(t.normals.len(), t.atlas.positions.len());
        assert_eq!(t.atlas.triangles.len(), atlas.triangles.len());
        for (v, (tangent, n)) in t.tangents.iter().zip(&t.normals).enumerate() {
            let xyz = DVec3::new(tangent[0].into(), tangent[1].into(), tangent[2].into());
            assert!((xyz.length() - 1.0).abs() < 1e-5, "{tangent:?}");
            assert!(
                xyz.dot(*n).abs() < 1e-5,
                "vertex {v}: {tangent:?} against {n}"
            );
            assert!(tangent[3] == 1.0 || tangent[3] == -1.0);
        }
        // Split vertices are copies of the atlas's.
        for (v, &source) in t.atlas.source_vertex.iter().enumerate() {
            assert_eq!(
                t.atlas.positions[v], sphere.positions[source as usize],
                "{v}"
            );
        }
        // Any detail normal in the upper hemisphere survives encode → decode, in a skewed frame too.
        let normal = [0.0, 0.0, 1.0];
        let skewed = [0.8, 0.0, 0.6, -1.0];
        for detail in [[0.0, 0.0, 1.0], [0.3, -0.4, 0.866], [-0.5, 0.5, 0.707]] {
            let d = DVec3::from_array(detail.map(f64::from)).normalize();
            let stored = tangent_space_normal(normal, skewed, d.as_vec3().to_array());
            assert!(stored[2] > 0.0);
            assert!(
                (decode(normal, skewed, stored) - d).length() < 1e-5,
                "{detail:?}"
            );
        }
    }

    #[test]
    fn mismatched_normals_are_refused() {
        assert_eq!(
            mikktspace_tangents(&flat_atlas(), &[DVec3::Z]).unwrap_err(),
            TangentError::NormalCount {
                normals: 1,
                vertices: 4
            }
        );
    }
}
