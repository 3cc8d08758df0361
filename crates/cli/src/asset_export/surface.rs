//! The export's first steps: the mesh simplified, unwrapped into an atlas with tangents, and baked.

use anyhow::{Context, Result};
use asset::atlas::{build_atlas, default_padding};
use asset::bake::{BakeOptions, bake, rasterise};
use asset::simplify::{Simplified, simplify};
use asset::tangents::mikktspace_tangents;
use asset::transform::Similarity;
use glam::DVec3;
use scene::mesh::TriMesh;

use super::{Export, Surface};
use crate::asset_materials::MaterialSource;

impl Export<'_> {
    /// Reads the mesh into the normalised frame and simplifies it to the triangle budget; also returns the
    /// normalised → world map and the source's triangle count.
    fn simplified(&self) -> Result<(Similarity, usize, Simplified)> {
        let path = self.options.mesh;
        let n = self.trained.dataset.normalization;
        let to_world = Similarity::new(n.scale, n.center).with_context(|| {
            format!(
                "the normalisation of {}",
                self.trained.dataset.root.display()
            )
        })?;
        let world = TriMesh::load(path)
            .with_context(|| format!("cannot read the mesh {}", path.display()))?;
        let normalised = to_world.inverse().apply(&world);
        let simplified = simplify(&normalised, self.options.triangles)
            .with_context(|| format!("cannot simplify {}", path.display()))?;
        tracing::info!(
            "simplified {} triangles to {} (relative error {:.2e}) in {:.1} s",
            world.triangles.len(),
            simplified.mesh.triangles.len(),
            simplified.relative_error,
            self.started.elapsed().as_secs_f64()
        );
        Ok((to_world, world.triangles.len(), simplified))
    }

    /// Simplifies the mesh, unwraps it into one atlas page with tangents and bakes the materials into it.
    pub(super) fn surface(&self) -> Result<Surface> {
        let path = self.options.mesh;
        let (to_world, source_triangles, simplified) = self.simplified()?;
        let mesh = &simplified.mesh;
        let normals = vertex_normals(self.materials, mesh);
        let size = self.options.texture_size;
        let padding = default_padding(size);
        let atlas = build_atlas(mesh, size, padding)
            .with_context(|| format!("cannot build the UV atlas of {}", path.display()))?;
        tracing::info!(
            "{} charts, {:.0} % of the {size}² page, after {:.1} s",
            atlas.chart_count,
            100.0 * atlas.utilization,
            self.started.elapsed().as_secs_f64()
        );
        let atlas_normals: Vec<DVec3> = atlas
            .source_vertex
            .iter()
            .map(|&v| normals[v as usize])
            .collect();
        let tangent_atlas = mikktspace_tangents(&atlas, &atlas_normals)
            .with_context(|| format!("the atlas of {}", path.display()))?;
        let coverage = rasterise(&tangent_atlas)?;
        let dilation = 2 * padding;
        let sample = |p: &[[f32; 3]], n: &[[f32; 3]]| self.materials.samples(p, n);
        let maps = bake(&coverage, BakeOptions { dilation }, &sample)?;
        tracing::info!(
            "baked {} texels after {:.1} s",
            coverage.texels.len(),
            self.started.elapsed().as_secs_f64()
        );
        Ok(Surface {
            to_world,
            source_triangles,
            simplified,
            normals,
            charts: atlas.chart_count,
            utilization: atlas.utilization,
            padding,
            dilation,
            tangent_atlas,
            maps,
        })
    }
}

/// Unit normals of the SDF at the vertices of `mesh` (normalised frame, [`MaterialSource::sdf_normals`]); where
/// the SDF's gradient vanishes, the faces' area-weighted normal.
fn vertex_normals(materials: &MaterialSource<'_>, mesh: &TriMesh) -> Vec<DVec3> {
    let as_f32 = |v: &DVec3| v.as_vec3().to_array();
    let points: Vec<[f32; 3]> = mesh.positions.iter().map(as_f32).collect();
    let mut faces = vec![DVec3::ZERO; mesh.positions.len()];
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|v| mesh.positions[v as usize]);
        let n = (b - a).cross(c - a);
        for &v in t {
            faces[v as usize] += n;
        }
    }
    let faces: Vec<[f32; 3]> = faces
        .iter()
        .map(|f| as_f32(&f.normalize_or(DVec3::Z)))
        .collect();
    materials
        .sdf_normals(&points, &faces)
        .into_iter()
        .map(|n| DVec3::from_array(n.map(f64::from)).normalize_or(DVec3::Z))
        .collect()
}
