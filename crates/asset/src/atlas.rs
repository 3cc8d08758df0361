//! A texture atlas for a mesh: charts, their flattening and their packing into one square page, by the pure-Rust
//! `uvunwrap` crate (xatlas's pipeline: charts grown by normal deviation, LSCM then as-rigid-as-possible
//! flattening, shape packing with rotations). It was chosen over bindings to xatlas because it needs no C++
//! toolchain at link time and checks its own output (no flipped or overlapping triangles). Its sparse direct
//! solver is on: on a 200 000-triangle mesh it flattens the charts in about 10 s, its iterative one in minutes.
//!
//! Texel density is uniform: one scale for every chart, the largest that fits the page. Charts are at least
//! 2 × [`Atlas::padding`] texels apart and `padding` texels from the page's edges, room that the baker's dilation
//! fills so that mip-maps do not blend a chart with its neighbours.
//!
//! UV convention (glTF's): (0, 0) is the top-left corner of the image (texel row 0, column 0), v grows downwards,
//! and texel (x, y) covers [x, x + 1] × [y, y + 1] / size.

use glam::DVec3;
use scene::mesh::TriMesh;

/// Errors building an atlas.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum AtlasError {
    /// The page must be large enough to leave room inside the padding.
    #[error("texture size {size} is too small for {padding} texels of padding")]
    PageTooSmall {
        /// Page size in texels.
        size: u32,
        /// Padding in texels.
        padding: u32,
    },
    /// The charts did not fit one page at any density.
    #[error(
        "the {charts} charts do not fit one {size}×{size} page; use a larger texture size or fewer triangles"
    )]
    TooManyCharts {
        /// Charts found.
        charts: u32,
        /// Page size in texels.
        size: u32,
    },
    /// The unwrapper refused the mesh.
    #[error("UV unwrapping failed: {0}")]
    Unwrap(String),
}

/// A mesh with texture coordinates: the input's triangles in order, with vertices split along chart seams.
#[derive(Clone, Debug, PartialEq)]
pub struct Atlas {
    /// Page width and height in texels.
    pub size: u32,
    /// Empty texels kept around each chart.
    pub padding: u32,
    /// Vertex positions (copied from the input vertex each one came from).
    pub positions: Vec<DVec3>,
    /// Texture coordinates in [0, 1]² (module docs).
    pub uvs: Vec<[f32; 2]>,
    /// The input vertex each vertex was split from.
    pub source_vertex: Vec<u32>,
    /// Triangles, as in the input, indexing the new vertices.
    pub triangles: Vec<[u32; 3]>,
    /// Chart of each triangle; `None` for degenerate triangles the unwrapper leaves without texture space.
    pub triangle_chart: Vec<Option<u32>>,
    /// Number of charts.
    pub chart_count: u32,
    /// Fraction of the page's texels covered by charts.
    pub utilization: f32,
}

/// The padding used for a page of `size` texels: a 256th of the page (at least 2), so that the first few
/// mip levels of any page size keep charts apart.
pub fn default_padding(size: u32) -> u32 {
    (size / 256).max(2)
}

/// Unwraps `mesh` into one `size` × `size` page with `padding` texels around each chart (module docs).
pub fn build_atlas(mesh: &TriMesh, size: u32, padding: u32) -> Result<Atlas, AtlasError> {
    if size <= 2 * padding + 1 {
        return Err(AtlasError::PageTooSmall { size, padding });
    }
    let positions: Vec<[f32; 3]> = mesh
        .positions
        .iter()
        .map(|p| p.as_vec3().to_array())
        .collect();
    let indices: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
    let options = uvunwrap::Options {
        density: uvunwrap::Density::Auto { page_size: size },
        padding,
        ..uvunwrap::Options::default()
    };
    let input = uvunwrap::MeshInput::new(&positions, &indices);
    let atlas =
        uvunwrap::generate(&[input], &options).map_err(|e| AtlasError::Unwrap(e.to_string()))?;
    if atlas.page_count > 1 {
        return Err(AtlasError::TooManyCharts {
            charts: atlas.chart_count,
            size,
        });
    }
    let Some(out) = atlas.meshes.first() else {
        return Err(AtlasError::Unwrap("no output mesh".into()));
    };
    // The page may come back cropped to the rows it uses; the texture stays square, so UVs scale to `size`.
    let (su, sv) = (
        atlas.width as f32 / size as f32,
        atlas.height as f32 / size as f32,
    );
    let triangles: Vec<[u32; 3]> = out
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    let triangle_chart = triangles
        .iter()
        .map(|t| t.iter().find_map(|&v| out.vertices[v as usize].chart))
        .collect();
    Ok(Atlas {
        size,
        padding,
        positions: out
            .vertices
            .iter()
            .map(|v| mesh.positions[v.xref as usize])
            .collect(),
        uvs: out
            .vertices
            .iter()
            .map(|v| [v.uv[0] * su, v.uv[1] * sv])
            .collect(),
        source_vertex: out.vertices.iter().map(|v| v.xref).collect(),
        triangles,
        triangle_chart,
        chart_count: atlas.chart_count,
        utilization: atlas.utilization * sv.min(1.0),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simplify::tests::uv_sphere;

    /// The texels (x, y) whose square [x, x+1] × [y, y+1] the triangle `t` (in texel units) touches: the
    /// separating-axis test of a box and a triangle on the box's axes and the triangle's edge normals.
    fn conservative_texels(t: [[f64; 2]; 3]) -> Vec<(i64, i64)> {
        let min = |a: usize| t.iter().map(|p| p[a]).fold(f64::INFINITY, f64::min);
        let max = |a: usize| t.iter().map(|p| p[a]).fold(f64::NEG_INFINITY, f64::max);
        let mut out = Vec::new();
        for y in min(1).floor() as i64..max(1).ceil() as i64 {
            for x in min(0).floor() as i64..max(0).ceil() as i64 {
                let corners = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]
                    .map(|c: [f64; 2]| [x as f64 + c[0], y as f64 + c[1]]);
                let separated = (0..3).any(|k| {
                    let (a, b) = (t[k], t[(k + 1) % 3]);
                    let normal = [b[1] - a[1], a[0] - b[0]];
                    let project = |p: [f64; 2]| normal[0] * p[0] + normal[1] * p[1];
                    let third = project(t[(k + 2) % 3]);
                    let edge = project(a);
                    let sign = (third - edge).signum();
                    // Strictly on the far side of the edge from the triangle's third corner, for every corner.
                    corners.iter().all(|&c| (project(c) - edge) * sign < -1e-9)
                });
                if !separated {
                    out.push((x, y));
                }
            }
        }
        out
    }

    #[test]
    fn every_triangle_gets_a_chart_inside_the_page_and_charts_never_share_a_texel() {
        let sphere = uv_sphere(24);
        let size = 256;
        let atlas = build_atlas(&sphere, size, 2).unwrap();
        assert_eq!(atlas.triangles.len(), sphere.triangles.len());
        assert!(atlas.chart_count >= 2, "a sphere needs seams");
        assert!(atlas.utilization > 0.3 && atlas.utilization <= 1.0);
        assert!(atlas.triangle_chart.iter().all(Option::is_some));
        assert!(atlas.uvs.iter().flatten().all(|c| (0.0..=1.0).contains(c)));
        for (v, &source) in atlas.source_vertex.iter().enumerate() {
            assert_eq!(atlas.positions[v], sphere.positions[source as usize]);
        }
        // The triangles are the input's, through the split vertices.
        for (t, original) in atlas.triangles.iter().zip(&sphere.triangles) {
            assert_eq!(t.map(|v| atlas.source_vertex[v as usize]), *original);
        }
        let mut owner: Vec<Option<u32>> = vec![None; (size * size) as usize];
        let s = f64::from(size);
        for (t, chart) in atlas.triangles.iter().zip(&atlas.triangle_chart) {
            let chart = chart.unwrap();
            let corners = t.map(|v| {
                let uv = atlas.uvs[v as usize];
                [f64::from(uv[0]) * s, f64::from(uv[1]) * s]
            });
            for (x, y) in conservative_texels(corners) {
                assert!((0..i64::from(size)).contains(&x) && (0..i64::from(size)).contains(&y));
                let slot = &mut owner[(y * i64::from(size) + x) as usize];
                assert!(
                    slot.is_none_or(|c| c == chart),
                    "texel ({x}, {y}) belongs to charts {slot:?} and {chart}"
                );
                *slot = Some(chart);
            }
        }
    }

    #[test]
    fn a_page_smaller_than_its_padding_is_refused() {
        assert_eq!(
            build_atlas(&uv_sphere(6), 4, 2).unwrap_err(),
            AtlasError::PageTooSmall {
                size: 4,
                padding: 2
            }
        );
        assert_eq!(default_padding(64), 2);
        assert_eq!(default_padding(2048), 8);
    }
}
