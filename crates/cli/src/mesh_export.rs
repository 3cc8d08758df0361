//! The stage-1 mesh: marching cubes of the SDF over the region of interest, largest component, world units.

use anyhow::{Context, Result};
use asset::components::keep_largest_component;
use asset::marching_cubes::{GridSpec, ScalarGrid, marching_cubes};
use asset::transform::Similarity;
use glam::DVec3;
use neus::stage1::Stage1Model;
use scene::dataset::Dataset;
use scene::mesh::{PlyEncoding, TriMesh};

/// SDF evaluations per batch while filling the grid.
const FIELD_BATCH: usize = 1 << 15;

/// Extracts the zero level set at `resolution`³ over the normalised cube [−1, 1]³ (the ROI's bounding cube) and
/// maps it back to the dataset's world units.
pub fn extract_mesh(model: &Stage1Model, dataset: &Dataset, resolution: usize) -> Result<TriMesh> {
    let spec = GridSpec::spanning(DVec3::splat(-1.0), DVec3::splat(1.0), resolution)?;
    let grid = ScalarGrid::from_batched_field(spec, FIELD_BATCH, |points| {
        let points: Vec<[f32; 3]> = points.iter().map(|p| p.as_vec3().to_array()).collect();
        model.sdf_values(&points)
    })?;
    let mesh = keep_largest_component(&marching_cubes(&grid)?);
    let n = dataset.normalization;
    Ok(Similarity::new(n.scale, n.center)?.apply(&mesh))
}

/// Writes `mesh.ply` (binary) and `mesh.obj` into `dir`.
pub fn write_mesh(dir: &std::path::Path, mesh: &TriMesh) -> Result<()> {
    let ply = dir.join("mesh.ply");
    mesh.write_ply(&ply, PlyEncoding::BinaryLittleEndian)
        .with_context(|| format!("writing {}", ply.display()))?;
    let obj = dir.join("mesh.obj");
    mesh.write_obj(&obj)
        .with_context(|| format!("writing {}", obj.display()))?;
    Ok(())
}
