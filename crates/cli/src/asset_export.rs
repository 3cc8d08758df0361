//! `export`'s textured asset: the stage-1 mesh simplified, normals from the SDF, a UV atlas, the materials baked
//! into glTF's maps, the learned light as a y-up lat-long HDR, written as `model.glb` (and OBJ/PLY on request) with
//! `asset.json` describing it all.
//!
//! Everything is written into a temporary folder beside the output and renamed into place at the end, so an
//! interrupted export leaves either the previous folder or the complete new one, never a mix.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use asset::atlas::{build_atlas, default_padding};
use asset::bake::{BakeOptions, bake, rasterise};
use asset::frame::{LATLONG_MAPPING, normalised_to_asset, world_to_asset};
use asset::glb::{GlbTextures, SPECULAR_COLOR_FACTOR, SPECULAR_EXTENSION, write_glb};
use asset::model::{ObjMaterial, TexturedMesh, write_coloured_ply};
use asset::simplify::simplify;
use asset::tangents::mikktspace_tangents;
use asset::textures::{Encoding, grey_png, metallic_roughness_rgb, normal_rgb, rgb_png};
use asset::transform::Similarity;
use glam::DVec3;
use neus::stage3::export::{DEFAULT_ENV_HEIGHT, DEFAULT_ENV_WIDTH, light_image, write_lobes_json};
use pipeline::{AssetLayout, Trained};
use scene::image::write_hdr;
use scene::mesh::TriMesh;
use serde::Serialize;

use crate::asset_materials::MaterialSource;
use crate::choices::ModelFormat;
use crate::viewer_page::{ViewerSources, data_url, viewer_html};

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

/// `asset.json`.
#[derive(Serialize)]
struct AssetJson<'a> {
    generator: String,
    run: String,
    source_mesh: String,
    stage3: bool,
    base_colour_source: &'a str,
    triangles: usize,
    vertices: usize,
    source_triangles: usize,
    simplification_error: f32,
    texture_size: u32,
    charts: u32,
    atlas_utilization: f32,
    atlas_padding_texels: u32,
    dilation_texels: u32,
    frame: FrameJson,
    models: Vec<&'a str>,
    maps: Vec<MapJson>,
    specular: SpecularJson,
    light: Option<LightJson>,
    seconds: f64,
}

#[derive(Serialize)]
struct FrameJson {
    up: &'static str,
    units: &'static str,
    /// Row-major 4 × 4: asset = M · [world; 1].
    world_to_asset: [[f64; 4]; 4],
}

#[derive(Serialize)]
struct MapJson {
    file: &'static str,
    content: &'static str,
    colour_space: &'static str,
}

#[derive(Serialize)]
struct SpecularJson {
    extension: &'static str,
    specular_factor: f32,
    specular_color_factor: f32,
    meaning: &'static str,
}

#[derive(Serialize)]
struct LightJson {
    file: &'static str,
    width: usize,
    height: usize,
    frame: &'static str,
    mapping: &'static str,
    lobes: &'static str,
    lobes_frame: &'static str,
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
    let started = Instant::now();
    let n = trained.dataset.normalization;
    let to_world = Similarity::new(n.scale, n.center)
        .with_context(|| format!("the normalisation of {}", trained.dataset.root.display()))?;
    let world = TriMesh::load(options.mesh)
        .with_context(|| format!("cannot read the mesh {}", options.mesh.display()))?;
    let normalised = to_world.inverse().apply(&world);
    let simplified = simplify(&normalised, options.triangles)
        .with_context(|| format!("cannot simplify {}", options.mesh.display()))?;
    let mesh = &simplified.mesh;
    tracing::info!(
        "simplified {} triangles to {} (relative error {:.2e}) in {:.1} s",
        world.triangles.len(),
        mesh.triangles.len(),
        simplified.relative_error,
        started.elapsed().as_secs_f64()
    );
    let normals = vertex_normals(materials, mesh);
    let size = options.texture_size;
    let padding = default_padding(size);
    let atlas = build_atlas(mesh, size, padding)
        .with_context(|| format!("cannot build the UV atlas of {}", options.mesh.display()))?;
    tracing::info!(
        "{} charts, {:.0} % of the {size}² page, after {:.1} s",
        atlas.chart_count,
        100.0 * atlas.utilization,
        started.elapsed().as_secs_f64()
    );
    let atlas_normals: Vec<DVec3> = atlas
        .source_vertex
        .iter()
        .map(|&v| normals[v as usize])
        .collect();
    let tangent_atlas = mikktspace_tangents(&atlas, &atlas_normals)
        .with_context(|| format!("the atlas of {}", options.mesh.display()))?;
    let coverage = rasterise(&tangent_atlas)?;
    let dilation = 2 * padding;
    let sample = |p: &[[f32; 3]], n: &[[f32; 3]]| materials.samples(p, n);
    let maps = bake(&coverage, BakeOptions { dilation }, &sample)?;
    tracing::info!(
        "baked {} texels after {:.1} s",
        coverage.texels.len(),
        started.elapsed().as_secs_f64()
    );

    let staging = Staging::new(options.out)?;
    let mut output = Output {
        dir: staging.path().to_path_buf(),
        files: Vec::new(),
        maps: Vec::new(),
    };
    let base_colour = output.map(
        AssetLayout::BASE_COLOUR,
        "base colour (glTF baseColorTexture; map_Kd)",
        Encoding::Srgb,
        rgb_png(&maps.base_colour, size, Encoding::Srgb),
    )?;
    let metallic_roughness = output.map(
        AssetLayout::METALLIC_ROUGHNESS,
        "glTF metallicRoughnessTexture: G = roughness (GGX alpha = roughness²), B = metalness, R unused (0)",
        Encoding::Linear,
        rgb_png(&metallic_roughness_rgb(&maps), size, Encoding::Linear),
    )?;
    let specular = output.map(
        AssetLayout::SPECULAR,
        "specular F0 at normal incidence (KHR_materials_specular specularColorTexture)",
        Encoding::Srgb,
        rgb_png(&maps.specular_f0, size, Encoding::Srgb),
    )?;
    let normal = output.map(
        AssetLayout::NORMAL,
        "tangent-space normal of the SDF against the mesh's MikkTSpace frame (glTF normalTexture; norm / map_Bump): \
         RGB = (x, y, z)/2 + 1/2, x along the tangent, y up the image",
        Encoding::Linear,
        rgb_png(&normal_rgb(&maps), size, Encoding::Linear),
    )?;

    let to_asset = |v: DVec3| normalised_to_asset(v).as_vec3().to_array();
    let textured = TexturedMesh {
        positions: tangent_atlas
            .atlas
            .positions
            .iter()
            .map(|&p| to_asset(p))
            .collect(),
        normals: tangent_atlas.normals.iter().map(|&n| to_asset(n)).collect(),
        tangents: tangent_atlas
            .tangents
            .iter()
            .map(|t| {
                let [x, y, z] = to_asset(DVec3::new(t[0].into(), t[1].into(), t[2].into()));
                [x, y, z, t[3]]
            })
            .collect(),
        uvs: tangent_atlas.atlas.uvs.clone(),
        triangles: tangent_atlas.atlas.triangles.clone(),
    };
    let generator = format!("factored-neus {}", env!("CARGO_PKG_VERSION"));
    let mut glb_bytes = None;
    let mut models = Vec::new();
    for format in dedup(options.formats) {
        match format {
            ModelFormat::Glb => {
                let path = output.dir.join(AssetLayout::GLB);
                let textures = GlbTextures {
                    base_colour: &base_colour,
                    metallic_roughness: &metallic_roughness,
                    specular: &specular,
                    normal: &normal,
                };
                write_glb(&path, &textured, textures, &generator)?;
                glb_bytes = Some(std::fs::metadata(&path)?.len());
                models.push(AssetLayout::GLB);
            }
            ModelFormat::Obj => {
                let channel = |c: usize| maps.roughness_metallic.iter().map(move |v| v[c]);
                output.map(
                    AssetLayout::ROUGHNESS,
                    "roughness, grey (map_Pr)",
                    Encoding::Linear,
                    grey_png(channel(0), size),
                )?;
                output.map(
                    AssetLayout::METALLIC,
                    "metalness, grey (map_Pm)",
                    Encoding::Linear,
                    grey_png(channel(1), size),
                )?;
                let material = ObjMaterial {
                    base_colour: AssetLayout::BASE_COLOUR,
                    roughness: AssetLayout::ROUGHNESS,
                    metallic: AssetLayout::METALLIC,
                    normal: AssetLayout::NORMAL,
                    comment: &generator,
                };
                textured.write_obj(
                    &output.dir.join(AssetLayout::OBJ),
                    &output.dir.join(AssetLayout::MTL),
                    &material,
                )?;
                models.extend([AssetLayout::OBJ, AssetLayout::MTL]);
            }
            ModelFormat::Ply => {
                let as_f32 = |v: &DVec3| v.as_vec3().to_array();
                let points: Vec<[f32; 3]> = mesh.positions.iter().map(as_f32).collect();
                let unit: Vec<[f32; 3]> = normals.iter().map(as_f32).collect();
                let colours: Vec<[u8; 3]> = materials
                    .samples(&points, &unit)
                    .iter()
                    .map(|s| s.base_colour.map(|c| Encoding::Srgb.byte(c)))
                    .collect();
                let positions: Vec<[f32; 3]> =
                    mesh.positions.iter().map(|&p| to_asset(p)).collect();
                let turned: Vec<[f32; 3]> = normals.iter().map(|&n| to_asset(n)).collect();
                write_coloured_ply(
                    &output.dir.join(AssetLayout::PLY),
                    &positions,
                    &turned,
                    &colours,
                    &mesh.triangles,
                )?;
                models.push(AssetLayout::PLY);
            }
        }
    }
    output.files.extend(&models);

    let light = match &materials.stage3 {
        Some(model) => {
            let lobes = model.lights();
            let image = light_image(&lobes, DEFAULT_ENV_WIDTH, DEFAULT_ENV_HEIGHT)?;
            write_hdr(&output.dir.join(AssetLayout::ENVIRONMENT), &image)?;
            write_lobes_json(&output.dir.join(AssetLayout::ENVIRONMENT_LOBES), &lobes)?;
            output
                .files
                .extend([AssetLayout::ENVIRONMENT, AssetLayout::ENVIRONMENT_LOBES]);
            Some(LightJson {
                file: AssetLayout::ENVIRONMENT,
                width: DEFAULT_ENV_WIDTH,
                height: DEFAULT_ENV_HEIGHT,
                frame: "asset (y up)",
                mapping: LATLONG_MAPPING,
                lobes: AssetLayout::ENVIRONMENT_LOBES,
                lobes_frame: "the normalised scene's axes (z up): an asset direction (X, Y, Z) is the lobes' (X, −Z, Y)",
            })
        }
        None => None,
    };
    if glb_bytes.is_some() {
        let read = |name: &str| {
            let path = output.dir.join(name);
            std::fs::read(&path).with_context(|| format!("cannot read {}", path.display()))
        };
        let sources = ViewerSources {
            model: data_url("model/gltf-binary", &read(AssetLayout::GLB)?),
            environment: match light {
                Some(_) => Some(data_url(
                    "image/vnd.radiance",
                    &read(AssetLayout::ENVIRONMENT)?,
                )),
                None => None,
            },
            user_environment: None,
        };
        let title = format!("{} — factored-neus asset", trained.run.root().display());
        output.write(
            AssetLayout::VIEWER,
            viewer_html(&title, &sources).as_bytes(),
        )?;
    }
    let m = world_to_asset(&to_world);
    let description = AssetJson {
        generator,
        run: trained.run.root().display().to_string(),
        source_mesh: options.mesh.display().to_string(),
        stage3: materials.stage3.is_some(),
        base_colour_source: materials.base_colour_source(),
        triangles: mesh.triangles.len(),
        vertices: textured.positions.len(),
        source_triangles: world.triangles.len(),
        simplification_error: simplified.relative_error,
        texture_size: size,
        charts: atlas.chart_count,
        atlas_utilization: atlas.utilization,
        atlas_padding_texels: padding,
        dilation_texels: dilation,
        frame: FrameJson {
            up: "+Y",
            units: "the normalised scene: the region of interest is the unit sphere",
            world_to_asset: [0, 1, 2, 3].map(|r| m.row(r).to_array()),
        },
        models,
        maps: std::mem::take(&mut output.maps),
        specular: SpecularJson {
            extension: SPECULAR_EXTENSION,
            specular_factor: 1.0,
            specular_color_factor: SPECULAR_COLOR_FACTOR,
            meaning: "glTF's dielectric F0 = min(0.04 · specularColorFactor · specularColorTexture, 1) · specularFactor; \
                      with the factor 1/0.04 the renderer's F0 is the texture's value",
        },
        light,
        seconds: started.elapsed().as_secs_f64(),
    };
    let text = serde_json::to_string_pretty(&description)?;
    output.write(AssetLayout::ASSET_JSON, text.as_bytes())?;
    let files = output.files.iter().map(|f| f.to_string()).collect();
    staging.commit()?;
    Ok(AssetSummary {
        triangles: mesh.triangles.len(),
        files,
        glb_bytes,
        seconds: started.elapsed().as_secs_f64(),
        stage3: materials.stage3.is_some(),
    })
}

/// The staging folder's files as they are written, and the maps among them for `asset.json`.
struct Output {
    dir: PathBuf,
    files: Vec<&'static str>,
    maps: Vec<MapJson>,
}

impl Output {
    /// Writes `bytes` as `name`.
    fn write(&mut self, name: &'static str, bytes: &[u8]) -> Result<()> {
        let path = self.dir.join(name);
        std::fs::write(&path, bytes).with_context(|| format!("cannot write {}", path.display()))?;
        self.files.push(name);
        Ok(())
    }

    /// Writes the encoded map `png` as `name` and records what it holds; returns its bytes.
    fn map(
        &mut self,
        name: &'static str,
        content: &'static str,
        encoding: Encoding,
        png: std::result::Result<Vec<u8>, String>,
    ) -> Result<Vec<u8>> {
        let png = png
            .map_err(anyhow::Error::msg)
            .with_context(|| format!("encoding {name}"))?;
        self.write(name, &png)?;
        self.maps.push(MapJson {
            file: name,
            content,
            colour_space: encoding.name(),
        });
        Ok(png)
    }
}

/// `formats` without repeats, in their order.
fn dedup(formats: &[ModelFormat]) -> Vec<ModelFormat> {
    let mut out = Vec::new();
    for &f in formats {
        if !out.contains(&f) {
            out.push(f);
        }
    }
    out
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

/// A temporary folder beside the output that becomes the output on [`Staging::commit`] and is removed otherwise.
struct Staging {
    path: PathBuf,
    out: PathBuf,
    committed: bool,
}

impl Staging {
    fn new(out: &Path) -> Result<Self> {
        let name = out
            .file_name()
            .with_context(|| format!("{} has no folder name", out.display()))?
            .to_string_lossy()
            .into_owned();
        let parent = out
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        std::fs::create_dir_all(parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
        let path = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if path.exists() {
            std::fs::remove_dir_all(&path)
                .with_context(|| format!("cannot clear {}", path.display()))?;
        }
        std::fs::create_dir(&path).with_context(|| format!("cannot create {}", path.display()))?;
        Ok(Self {
            path,
            out: out.to_path_buf(),
            committed: false,
        })
    }

    fn path(&self) -> &Path {
        &self.path
    }

    /// Puts the staged folder in the output's place (an earlier export there is moved aside, then removed).
    fn commit(mut self) -> Result<()> {
        let old = self.path.with_file_name(format!(
            "{}.old",
            self.path.file_name().unwrap_or_default().to_string_lossy()
        ));
        let replacing = self.out.exists();
        if replacing {
            std::fs::rename(&self.out, &old)
                .with_context(|| format!("cannot move the earlier {} aside", self.out.display()))?;
        }
        std::fs::rename(&self.path, &self.out).with_context(|| {
            format!(
                "cannot rename {} to {}",
                self.path.display(),
                self.out.display()
            )
        })?;
        self.committed = true;
        if replacing {
            std::fs::remove_dir_all(&old)
                .with_context(|| format!("cannot remove {}", old.display()))?;
        }
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            // Best effort: an export that failed leaves no partial folder behind.
            let _ = std::fs::remove_dir_all(&self.path);
        }
    }
}
