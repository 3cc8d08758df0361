//! Export of the learned light, a lat-long HDR image of the lobes (EXR) and the lobes themselves (JSON), and of the
//! object's mean material as a glTF 2.0 material (JSON, [`super::gltf_material`]).
//!
//! Direction ↔ pixel mapping: the project's one, [`scene::envmap`] (METHOD.md §3.2, Blender convention, z up):
//! pixel (col, row) of a W×H map has its centre at u = (col + ½)/W, v = (row + ½)/H and looks along
//! (cos θ sin φ, sin θ sin φ, cos φ) with θ = π − 2πu, φ = πv. Row 0 is the zenith, the centre column looks along
//! +x, a quarter from the left along +y. The path tracer of `synth` and [`scene::envmap::EnvMap`] use the same
//! functions, so an exported map lights a synthetic scene exactly as the lobes do. Directions are in the frame of
//! the normalised scene, which differs from the input's world frame only by scale and translation.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::gltf_material::{GltfMaterial, SPECULAR_EXTENSION};
use crate::error::{NeusError, Result};
use crate::sg::latlong::LatLongImage;
use crate::sg::{Sg, V3};

/// Default width of the exported lat-long map.
pub const DEFAULT_ENV_WIDTH: usize = 512;
/// Default height of the exported lat-long map.
pub const DEFAULT_ENV_HEIGHT: usize = 256;
/// The `convention` entry of the JSON file.
const JSON_CONVENTION: &str = "radiance(w) = sum amplitude * exp(sharpness * (dot(w, axis) - 1)); linear RGB; z up, normalised scene frame";

/// One lobe as written to JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LobeRecord {
    /// Unit axis ξ.
    pub axis: [f32; 3],
    /// Sharpness λ.
    pub sharpness: f32,
    /// Linear RGB amplitude μ.
    pub amplitude: [f32; 3],
}

/// The JSON file of a lobe set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LobeFile {
    /// How to evaluate the lobes.
    pub convention: String,
    /// The lobes.
    pub lobes: Vec<LobeRecord>,
}

fn output_error(path: &Path, message: impl Into<String>) -> NeusError {
    NeusError::Output {
        path: path.to_path_buf(),
        message: message.into(),
    }
}

/// Σ_k G_k(ω) of `lobes` at every pixel centre of a `width` × `height` lat-long map.
pub fn light_image(
    lobes: &[Sg<f32>],
    width: usize,
    height: usize,
) -> Result<scene::image::RgbImage> {
    let image = LatLongImage::from_lobes(lobes, width, height)
        .map_err(|e| NeusError::Config(format!("environment map size: {e}")))?;
    Ok(scene::image::RgbImage {
        width: width as u32,
        height: height as u32,
        data: image.rgb,
    })
}

/// Writes the lat-long HDR map of `lobes` as a linear float EXR (through a temporary file).
pub fn write_light_exr(path: &Path, lobes: &[Sg<f32>], width: usize, height: usize) -> Result<()> {
    let image = light_image(lobes, width, height)?;
    scene::image::write_exr(path, &image).map_err(|e| output_error(path, e.message))
}

/// Writes `lobes` as JSON (axis, sharpness, RGB amplitude per lobe; through a temporary file).
pub fn write_lobes_json(path: &Path, lobes: &[Sg<f32>]) -> Result<()> {
    let file = LobeFile {
        convention: JSON_CONVENTION.into(),
        lobes: lobes
            .iter()
            .map(|l| LobeRecord {
                axis: l.axis.to_array(),
                sharpness: l.sharpness,
                amplitude: l.amplitude.to_array(),
            })
            .collect(),
    };
    write_json(path, &file)
}

/// Name of the material in the glTF file of [`write_gltf_material`].
const GLTF_MATERIAL_NAME: &str = "factored-neus stage 3";

/// Writes `material` as a glTF 2.0 JSON document holding that one material (with `KHR_materials_specular` listed
/// as used), to merge into an asset that carries the mesh; through a temporary file.
pub fn write_gltf_material(path: &Path, material: &GltfMaterial) -> Result<()> {
    let document = serde_json::json!({
        "asset": { "version": "2.0" },
        "extensionsUsed": [SPECULAR_EXTENSION],
        "materials": [material.to_json(GLTF_MATERIAL_NAME)],
    });
    write_json(path, &document)
}

/// Writes `value` as pretty JSON through a temporary file.
fn write_json(path: &Path, value: &impl Serialize) -> Result<()> {
    let text =
        serde_json::to_string_pretty(value).map_err(|e| output_error(path, e.to_string()))?;
    scene::error::write_atomically(path, |tmp| {
        std::fs::write(tmp, &text).map_err(|e| e.to_string())
    })
    .map_err(|e| output_error(path, e.message))
}

/// Reads a file written by [`write_lobes_json`]; every lobe needs a non-zero finite axis (renormalised), a positive
/// sharpness and a non-negative amplitude.
pub fn read_lobes_json(path: &Path) -> Result<Vec<Sg<f32>>> {
    let bad = |m: String| NeusError::Dataset(format!("{}: {m}", path.display()));
    let text = std::fs::read_to_string(path).map_err(|e| bad(e.to_string()))?;
    let file: LobeFile = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
    file.lobes
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let axis = V3::from_array(l.axis);
            let len = axis.length();
            let finite = l
                .axis
                .iter()
                .chain(&l.amplitude)
                .chain([&l.sharpness])
                .all(|v| v.is_finite());
            if !finite || len == 0.0 || l.sharpness <= 0.0 || l.amplitude.iter().any(|&a| a < 0.0) {
                return Err(bad(format!(
                    "lobe {i} needs a finite non-zero axis, sharpness > 0 and amplitude ≥ 0"
                )));
            }
            Ok(Sg::new(
                axis * (1.0 / len),
                l.sharpness,
                V3::from_array(l.amplitude),
            ))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use scene::envmap::{EnvMap, direction_to_uv};

    #[test]
    fn exported_map_peaks_where_the_env_map_convention_puts_the_axis() {
        let dir = tempfile::tempdir().unwrap();
        let axis = glam::Vec3::new(0.3, -0.5, 0.6).normalize();
        let lobe = Sg::new(V3::from(axis), 200.0, V3::new(5.0, 2.0, 1.0));
        let path = dir.path().join("env.exr");
        write_light_exr(&path, &[lobe], 64, 32).unwrap();
        let map = EnvMap::load(&path).unwrap();
        assert_eq!((map.width, map.height), (64, 32));
        let brightest = (0..map.pixels.len())
            .max_by(|&a, &b| map.pixels[a][0].total_cmp(&map.pixels[b][0]))
            .unwrap();
        let uv = direction_to_uv(axis);
        let (col, row) = ((uv.x * 64.0) as usize, (uv.y * 32.0) as usize);
        assert_eq!((brightest % 64, brightest / 64), (col, row));
        // The map's radiance along the axis is the lobe's own (to within the half-pixel offset of the centre).
        let r = map.radiance(axis);
        assert!(r[0] > 0.5 * 5.0 && r[0] <= 5.0 + 1e-3, "{r:?}");
    }

    #[test]
    fn the_gltf_material_file_is_a_gltf_document_with_its_extension() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("material.gltf");
        let material = GltfMaterial {
            base_color_factor: [1.0, 0.77, 0.34],
            metallic_factor: 0.9,
            roughness_factor: 0.3,
            specular_factor: 1.0,
            specular_color_factor: [1.0; 3],
        };
        write_gltf_material(&path, &material).unwrap();
        let doc: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(doc["asset"]["version"], "2.0");
        assert_eq!(doc["extensionsUsed"][0], SPECULAR_EXTENSION);
        let m = &doc["materials"][0];
        assert_eq!(m["name"], GLTF_MATERIAL_NAME);
        let pbr = &m["pbrMetallicRoughness"];
        assert!((pbr["baseColorFactor"][1].as_f64().unwrap() - 0.77).abs() < 1e-6);
        assert!((pbr["roughnessFactor"].as_f64().unwrap() - 0.3).abs() < 1e-6);
        assert_eq!(m["extensions"][SPECULAR_EXTENSION]["specularFactor"], 1.0);
    }

    #[test]
    fn lobes_round_trip_through_json_and_bad_files_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let lobes = vec![
            Sg::new(V3::new(0.0, 0.0, 1.0), 12.5, V3::new(1.0, 0.5, 0.25)),
            Sg::new(V3::new(0.6, 0.8, 0.0), 3.0, V3::new(0.0, 2.0, 0.1)),
        ];
        let path = dir.path().join("lobes.json");
        write_lobes_json(&path, &lobes).unwrap();
        assert_eq!(read_lobes_json(&path).unwrap(), lobes);
        let bad = dir.path().join("bad.json");
        std::fs::write(
            &bad,
            r#"{"convention":"x","lobes":[{"axis":[0,0,0],"sharpness":1,"amplitude":[1,1,1]}]}"#,
        )
        .unwrap();
        let err = read_lobes_json(&bad).unwrap_err().to_string();
        assert!(err.contains("bad.json") && err.contains("lobe 0"), "{err}");
    }
}
