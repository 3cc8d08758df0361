//! The stage-1 mesh: marching cubes of the SDF over the region of interest, optional cleaning (space no training
//! view sees filled, surface the masks reject removed), largest component, world units.

use std::path::Path;

use anyhow::{Context, Result};
use asset::cavities::{DepthView, fill_unseen};
use asset::clean::{MaskView, MaskedView, clean_by_masks};
use asset::components::keep_largest_component;
use asset::marching_cubes::{GridSpec, ScalarGrid, marching_cubes};
use asset::raster::rasterise_depth;
use asset::transform::Similarity;
use glam::DVec3;
use neus::stage1::Stage1Model;
use pipeline::RunLayout;
use scene::dataset::{Dataset, Split};
use scene::mesh::{PlyEncoding, TriMesh};

/// SDF evaluations per batch while filling the grid.
const FIELD_BATCH: usize = 1 << 15;

/// Grid cells of slack in the carving depth test (see `asset::cavities`).
const CARVE_MARGIN_CELLS: f64 = 2.0;
/// Mask dilation before cleaning, as a fraction of the image diagonal. The DTU protocol dilates its 1600×1200
/// masks by a 25×25 disc (radius 12 px = 0.6 % of the diagonal); the same fraction carries it to any resolution.
const DILATION_PER_DIAGONAL: f64 = 0.006;
/// The smallest dilation in pixels, so that low-resolution masks still forgive a pixel of silhouette error.
const MIN_DILATION_PX: f64 = 1.5;

/// Which clean-ups follow marching cubes.
#[derive(Clone, Copy, Debug)]
pub struct MeshCleaning {
    /// Fill the space no training view sees (hidden inner shells go; the mesh stays watertight).
    pub carve: bool,
    /// Remove surface that a training view's dilated mask rejects (DTU-protocol style; can open holes where the
    /// reconstruction overshoots a silhouette by more than the dilation).
    pub masks: bool,
}

/// The mesh options `train` and `export` share.
#[derive(clap::Args, Clone, Debug)]
pub struct MeshArgs {
    /// Marching-cubes resolution over the region of interest's bounding cube.
    #[arg(long, default_value_t = 256)]
    pub mesh_resolution: usize,
    /// Keep the hidden inner surfaces that no training view sees (they are filled by default).
    #[arg(long)]
    pub no_mesh_cleaning: bool,
    /// Also remove surface that a training view sees over background in its (slightly dilated) mask.
    #[arg(long)]
    pub clean_with_masks: bool,
}

impl MeshArgs {
    /// The clean-ups these options ask for.
    pub fn cleaning(&self) -> MeshCleaning {
        MeshCleaning {
            carve: !self.no_mesh_cleaning,
            masks: self.clean_with_masks,
        }
    }

    /// Extracts the mesh of `model` with these options ([`extract_mesh`]) and writes it into `dir` ([`write_mesh`]).
    pub fn export(&self, model: &Stage1Model, dataset: &Dataset, dir: &Path) -> Result<TriMesh> {
        let mesh = extract_mesh(model, dataset, self.mesh_resolution, self.cleaning())?;
        write_mesh(dir, &mesh)?;
        Ok(mesh)
    }
}

/// Extracts the zero level set at `resolution`³ over the normalised cube [−1, 1]³ (the ROI's bounding cube) and
/// maps it back to the dataset's world units. Closed cavities are filled first (`asset::cavities`). With `clean_with_masks`, surface that a training view sees over
/// background (in its slightly dilated mask) is removed first — floaters and walls outside the object that the
/// colour loss alone leaves behind — then the largest connected component (by area) is kept.
fn extract_mesh(
    model: &Stage1Model,
    dataset: &Dataset,
    resolution: usize,
    cleaning: MeshCleaning,
) -> Result<TriMesh> {
    let spec = GridSpec::spanning(DVec3::splat(-1.0), DVec3::splat(1.0), resolution)?;
    let mut grid = ScalarGrid::from_batched_field(spec, FIELD_BATCH, |points| {
        let points: Vec<[f32; 3]> = points.iter().map(|p| p.as_vec3().to_array()).collect();
        model.sdf_values(&points)
    })?;
    let mut mesh = marching_cubes(&grid)?;
    if cleaning.carve {
        let filled = fill_space_no_view_sees(&mut grid, &mesh, dataset);
        tracing::debug!("filled {filled} grid samples that no training view sees");
        mesh = marching_cubes(&grid)?;
    }
    let n = dataset.normalization;
    mesh = Similarity::new(n.scale, n.center)?.apply(&mesh);
    if cleaning.masks && dataset.has_masks() {
        mesh = clean_with_training_masks(&mesh, dataset)?;
    }
    Ok(keep_largest_component(&mesh))
}

/// Space carving with a first marching-cubes mesh: see `asset::cavities`.
fn fill_space_no_view_sees(grid: &mut ScalarGrid, mesh: &TriMesh, dataset: &Dataset) -> usize {
    let cameras: Vec<_> = dataset
        .indices(Split::Train)
        .into_iter()
        .map(|i| dataset.normalized_camera(i))
        .collect();
    let depths: Vec<Vec<f32>> = cameras.iter().map(|c| rasterise_depth(mesh, c)).collect();
    let views: Vec<DepthView<'_>> = cameras
        .iter()
        .zip(&depths)
        .map(|(camera, depth)| DepthView { camera, depth })
        .collect();
    let margin = CARVE_MARGIN_CELLS * grid.spec.spacing.max_element();
    fill_unseen(grid, &views, margin)
}

/// Removes the triangles some training view's dilated mask rejects (see `asset::clean`); views without a mask
/// say nothing.
fn clean_with_training_masks(mesh: &TriMesh, dataset: &Dataset) -> Result<TriMesh> {
    let frames: Vec<_> = dataset
        .frames
        .iter()
        .filter(|f| f.split == Split::Train)
        .filter_map(|f| f.mask.as_ref().map(|m| (f, m)))
        .collect();
    let foreground: Vec<Vec<bool>> = frames
        .iter()
        .map(|(_, m)| {
            (0..m.height)
                .flat_map(|y| (0..m.width).map(move |x| m.is_foreground(x, y)))
                .collect()
        })
        .collect();
    let views: Vec<MaskedView<'_>> = frames
        .iter()
        .zip(&foreground)
        .map(|((frame, mask), flags)| MaskedView {
            camera: &frame.camera,
            mask: MaskView {
                width: mask.width,
                height: mask.height,
                foreground: flags,
            },
        })
        .collect();
    let Some(first) = frames.first() else {
        return Ok(mesh.clone());
    };
    let (w, h) = (f64::from(first.1.width), f64::from(first.1.height));
    let radius = (DILATION_PER_DIAGONAL * w.hypot(h)).max(MIN_DILATION_PX);
    clean_by_masks(mesh, &views, radius).with_context(|| {
        format!(
            "cleaning the mesh with the masks of {}",
            dataset.root.display()
        )
    })
}

/// Writes `mesh.ply` (binary) and `mesh.obj` into `dir`.
fn write_mesh(dir: &std::path::Path, mesh: &TriMesh) -> Result<()> {
    let ply = dir.join(RunLayout::MESH_PLY);
    mesh.write_ply(&ply, PlyEncoding::BinaryLittleEndian)
        .with_context(|| format!("writing {}", ply.display()))?;
    let obj = dir.join("mesh.obj");
    mesh.write_obj(&obj)
        .with_context(|| format!("writing {}", obj.display()))?;
    Ok(())
}
