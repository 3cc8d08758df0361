//! `export`'s textured asset: the stage-1 mesh simplified, normals from the SDF, a UV atlas, the materials baked
//! into glTF's maps, the learned light as a y-up lat-long HDR, written as `model.glb` (and OBJ/PLY on request) with
//! `asset.json` describing it all.
//!
//! Everything is written into a temporary folder beside the output and renamed into place at the end, so an
//! interrupted export leaves either the previous folder or the complete new one, never a mix.

mod description;
mod files;
mod staging;
mod surface;

use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use asset::bake::MaterialMaps;
use asset::model::TexturedMesh;
use asset::simplify::Simplified;
use asset::tangents::TangentAtlas;
use asset::transform::Similarity;
use glam::DVec3;
use pipeline::{AssetLayout, Trained};

use crate::asset_materials::MaterialSource;
use crate::choices::ModelFormat;
use files::{asset_mesh, write_light, write_viewer};
use staging::{Output, Staging};

/// What to export.
pub struct AssetOptions<'a> {
    /// The mesh to texture (world units).
    pub mesh: &'a Path,
    /// The folder to write.
    pub out: &'a Path,
    /// Triangle budget of the simplified mesh.
    pub triangles: usize,
    /// Width and height of every map.
    pub texture_size: u32,
    /// Model files to write.
    pub formats: &'a [ModelFormat],
}

/// What an export did, for the closing line.
pub struct AssetSummary {
    /// Triangles of the exported mesh.
    pub triangles: usize,
    /// Files written, in the output folder.
    pub files: Vec<String>,
    /// Size of `model.glb` in bytes, when written.
    pub glb_bytes: Option<u64>,
    /// Seconds from start to the renamed folder.
    pub seconds: f64,
    /// Whether the materials came from stage 3.
    pub stage3: bool,
}

/// Refuses an output folder that holds anything an export does not write (a typo must not scatter files into,
/// or later replace, a user's folder); a missing or empty folder, or an earlier export, is fine.
pub fn check_output_folder(out: &Path) -> Result<()> {
    if !out.exists() {
        return Ok(());
    }
    if !out.is_dir() {
        bail!(
            "{} exists and is not a folder; choose another --out",
            out.display()
        );
    }
    let entries =
        std::fs::read_dir(out).with_context(|| format!("cannot read {}", out.display()))?;
    for entry in entries {
        let entry = entry.with_context(|| format!("cannot read {}", out.display()))?;
        let name = entry.file_name();
        if !AssetLayout::FILES.iter().any(|f| name == *f) || !entry.path().is_file() {
            bail!(
                "{} holds other files ({}); choose an empty or new --out",
                out.display(),
                entry.path().display()
            );
        }
    }
    Ok(())
}

/// Exports the asset of `trained` (module docs) with the materials of `materials`; vertex normals come from the
/// SDF as the materials' are.
pub fn export_asset(
    trained: &Trained,
    materials: &MaterialSource<'_>,
    options: &AssetOptions<'_>,
) -> Result<AssetSummary> {
    let export = Export {
        trained,
        materials,
        options,
        started: Instant::now(),
    };
    let surface = export.surface()?;
    let staging = Staging::new(options.out)?;
    let mut output = Output {
        dir: staging.path().to_path_buf(),
        files: Vec::new(),
        maps: Vec::new(),
    };
    let pngs = MapPngs::write(&mut output, &surface.maps, options.texture_size)?;
    let generator = format!("factored-neus {}", env!("CARGO_PKG_VERSION"));
    let models = Models {
        export: &export,
        surface: &surface,
        textured: asset_mesh(&surface.tangent_atlas),
        pngs: &pngs,
        generator: &generator,
    };
    let (written, glb_bytes) = models.write(&mut output)?;
    output.files.extend(&written);
    let light = write_light(&mut output, materials)?;
    if glb_bytes.is_some() {
        write_viewer(&mut output, trained, light.is_some())?;
    }
    let maps = std::mem::take(&mut output.maps);
    let text = serde_json::to_string_pretty(&models.describe(written, maps, light))?;
    output.write(AssetLayout::ASSET_JSON, text.as_bytes())?;
    let files = output.files.iter().map(|f| f.to_string()).collect();
    staging.commit()?;
    Ok(AssetSummary {
        triangles: surface.simplified.mesh.triangles.len(),
        files,
        glb_bytes,
        seconds: export.started.elapsed().as_secs_f64(),
        stage3: materials.stage3.is_some(),
    })
}

/// The inputs of one export, shared by its steps; `started` times the log lines and `asset.json`.
struct Export<'a> {
    trained: &'a Trained,
    materials: &'a MaterialSource<'a>,
    options: &'a AssetOptions<'a>,
    started: Instant,
}

/// The simplified mesh, its atlas and its baked maps, with the figures `asset.json` reports of each step.
struct Surface {
    /// The dataset's normalised → world map.
    to_world: Similarity,
    /// Triangles of the mesh before simplification.
    source_triangles: usize,
    /// The simplified mesh (normalised frame).
    simplified: Simplified,
    /// SDF normals at its vertices.
    normals: Vec<DVec3>,
    /// Charts of the atlas.
    charts: u32,
    /// Fraction of the page the charts cover.
    utilization: f32,
    /// Empty texels around each chart.
    padding: u32,
    /// Texels the maps are grown by beyond the charts.
    dilation: u32,
    /// The atlas with MikkTSpace tangents, the mesh that is written.
    tangent_atlas: TangentAtlas,
    /// The baked materials.
    maps: MaterialMaps,
}

/// The encoded maps every export writes, kept for embedding in `model.glb`.
struct MapPngs {
    base_colour: Vec<u8>,
    metallic_roughness: Vec<u8>,
    specular: Vec<u8>,
    normal: Vec<u8>,
}

/// What the model files are written from.
struct Models<'a> {
    export: &'a Export<'a>,
    surface: &'a Surface,
    /// The atlas mesh in the asset frame.
    textured: TexturedMesh,
    pngs: &'a MapPngs,
    /// `asset.generator` of the glTF, the comment of the MTL.
    generator: &'a str,
}
