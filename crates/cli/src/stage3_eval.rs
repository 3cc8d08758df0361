//! Stage-3 metrics against the ground truth `synth` writes (docs/SYNTH.md), for `eval`'s `metrics.json`:
//!
//! * albedo: PSNR over the ground-truth masks of all test views together, unaligned and after one per-channel
//!   scale (least squares and median ratio) for the whole test set, on **linear** albedo;
//! * roughness: MSE over the masks (the BRDF parameter r, no encoding);
//! * light: solid-angle-weighted error of the learned lat-long map against `gt/env_train.exr` after per-channel
//!   scale alignment, linear radiance;
//! * relighting: PSNR/SSIM of the test cameras relit under the map of `transforms_test_relight.json` against
//!   `test_relight/`, sRGB-encoded, composited on black: raw; with the least-squares albedo scale applied (the
//!   diffuse radiance is linear in the albedo, so the scale multiplies it); and with the light's scale ambiguity
//!   removed (`light_aligned`: diffuse and specular both divided by the learned light's alignment scale, which is
//!   what rescaling every material by the factor the light took from it does — albedo and s trade brightness with
//!   the light in the same way). The relit views (raw) and their ground truth on black are written as
//!   `<frame>.png` and `<frame>_gt.png` for the report.
//!
//! Pixels the learned surface misses inside a mask count with zero albedo and radiance.

use std::path::Path;

use anyhow::{Context, Result, bail};
use eval::albedo::{albedo_metrics, roughness_mse};
use eval::envmap::envmap_error;
use eval::image_metrics::{ColourSpace as MetricSpace, RgbImage as MetricImage, image_metrics};
use neus::stage3::export::light_image;
use scene::colour::linear_to_srgb;
use scene::dataset::Split;
use scene::envmap::EnvMap;
use scene::image::{RgbImage, read_image, write_png};
use serde_json::json;

use crate::commands::relight::{RELIGHT_TRANSFORMS, dataset_relight_map, load_lights};
use crate::images::display_image;
use crate::stage3_images::{RelitScale, Stage3Renderer, relit_image};
use crate::stage3_pixels::ViewPixels;
use crate::trained::Trained;

/// Ground-truth mask values above this are foreground.
const MASK_THRESHOLD: f32 = 0.5;

/// The stage-3 entry of `metrics.json`, or `None` when the dataset has no `gt/test` maps; the relit test views go
/// to `relit_dir`.
pub fn material_metrics(
    trained: &Trained,
    renderer: &Stage3Renderer,
    relit_dir: &Path,
) -> Result<Option<serde_json::Value>> {
    let root = &trained.dataset.root;
    let gt = root.join("gt/test");
    if !gt.is_dir() {
        return Ok(None);
    }
    let tests = trained.dataset.indices(Split::Test);
    let (mut albedo, mut albedo_gt, mut rough, mut rough_gt, mut mask) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut masks = Vec::with_capacity(tests.len());
    for (k, &index) in tests.iter().enumerate() {
        let read = |map: &str| read_sized(&gt.join(format!("{k:03}_{map}.exr")), trained, index);
        let (a, r, m) = (read("diffuse_albedo")?, read("roughness")?, read("mask")?);
        let view = ViewPixels::trace(
            trained,
            &renderer.rays,
            index,
            renderer.model.config.shading_normal_scale,
        );
        let materials = renderer.model.materials(&view.pixels);
        albedo.extend(view.scatter(materials.albedo.into_iter(), [0.0; 3]));
        rough.extend(view.scatter(materials.roughness.into_iter(), 0.0));
        albedo_gt.extend(pixels_of(&a));
        rough_gt.extend(a_channel(&r));
        let view_mask: Vec<bool> = a_channel(&m).map(|v| v > MASK_THRESHOLD).collect();
        mask.extend_from_slice(&view_mask);
        masks.push(view_mask);
    }
    let report = albedo_metrics(&albedo, &albedo_gt, Some(&mask), MetricSpace::Linear)
        .context("albedo metrics")?;
    let mut metrics = json!({
        "albedo": report,
        "albedo_views": tests.len(),
        "roughness_mse": roughness_mse(&rough, &rough_gt, Some(&mask)).context("roughness MSE")?,
        "roughness_colour_space": "none (the BRDF roughness r)",
    });
    let env_gt = root.join("gt/env_train.exr");
    let mut light_scale = None;
    if env_gt.is_file() {
        let truth = EnvMap::load(&env_gt)?;
        let (w, h) = (truth.width as usize, truth.height as usize);
        let predicted = light_image(&renderer.model.lights(), w, h)?;
        let predicted: Vec<[f32; 3]> = pixels_of(&predicted).collect();
        let report = envmap_error(
            MetricImage::new(w, h, &predicted)?,
            MetricImage::new(w, h, &truth.pixels)?,
        )?;
        light_scale = Some(report.scale.map(|s| s as f32));
        let mut env = serde_json::to_value(report)?;
        env["colour_space"] = "linear".into();
        env["gt"] = env_gt.display().to_string().into();
        metrics["envmap"] = env;
    }
    if let Some(map) = dataset_relight_map(root)? {
        let scale = report.least_squares_scale.map(|s| s as f32);
        let relit = RelitViews {
            map: &map,
            tests: &tests,
            masks: &masks,
            dir: relit_dir,
        };
        let mut variants = vec![
            ("raw", RelitScale::NONE),
            (
                "albedo_aligned",
                RelitScale {
                    diffuse: scale,
                    specular: [1.0; 3],
                },
            ),
        ];
        if let Some(light) = light_scale.filter(|l| l.iter().all(|&v| v > 0.0)) {
            let inverse = light.map(|v| 1.0 / v);
            variants.push((
                "light_aligned",
                RelitScale {
                    diffuse: inverse,
                    specular: inverse,
                },
            ));
        }
        metrics["relit"] = relit_metrics(trained, renderer, &relit, &variants)?;
    }
    Ok(Some(metrics))
}

/// What the relit test views are compared over and where they are written.
struct RelitViews<'a> {
    /// The relighting map.
    map: &'a Path,
    /// The test frames, in the order of `transforms_test_relight.json`.
    tests: &'a [usize],
    /// Their ground-truth masks.
    masks: &'a [Vec<bool>],
    /// Folder for `<frame>.png` (relit, raw albedo) and `<frame>_gt.png` (ground truth on black).
    dir: &'a Path,
}

/// PSNR/SSIM of the relit test views against `test_relight/` for each named scaling of the rendering (the first
/// is the raw one); writes the raw views.
fn relit_metrics(
    trained: &Trained,
    renderer: &Stage3Renderer,
    relit: &RelitViews,
    variants: &[(&str, RelitScale)],
) -> Result<serde_json::Value> {
    let RelitViews {
        map,
        tests,
        masks,
        dir,
    } = *relit;
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let root = &trained.dataset.root;
    let lights = load_lights(map, 0.0, renderer.model.config.light_lobes)?;
    let names = relit_frame_paths(&root.join(RELIGHT_TRANSFORMS))?;
    if names.len() != tests.len() {
        bail!(
            "{}: {} frames, but the dataset has {} test views",
            root.join(RELIGHT_TRANSFORMS).display(),
            names.len(),
            tests.len()
        );
    }
    let mut views = Vec::new();
    // PSNR, SSIM, masked PSNR of each variant.
    let mut sums = vec![[0.0f64; 3]; variants.len()];
    for ((&index, name), mask) in tests.iter().zip(&names).zip(masks) {
        let truth_path = relit_image_path(root, name, trained, index)?;
        let decoded = read_image(&truth_path)?;
        let truth = composite_on_black(&decoded.rgb, decoded.alpha.as_ref().map(|m| &m.data[..]));
        let (view, out) = renderer.relit_view(trained, index, &lights);
        let (w, h) = (view.width as usize, view.height as usize);
        if decoded.rgb.width as usize != w || decoded.rgb.height as usize != h {
            bail!(
                "{}: {}×{}, but the view renders at {w}×{h}",
                truth_path.display(),
                decoded.rgb.width,
                decoded.rgb.height
            );
        }
        let stem = &trained.dataset.frames[index].name;
        write_png(
            &dir.join(format!("{stem}.png")),
            &relit_image(&view, &out, RelitScale::NONE),
            None,
        )?;
        write_png(
            &dir.join(format!("{stem}_gt.png")),
            &display_image(view.width, view.height, truth.iter().copied()),
            None,
        )?;
        let mut entry = json!({ "name": name, "frame": stem });
        for (sum, &(key, s)) in sums.iter_mut().zip(variants) {
            let predicted: Vec<[f32; 3]> = pixels_of(&relit_image(&view, &out, s))
                .map(|c| c.map(encode))
                .collect();
            let m = image_metrics(
                MetricImage::new(w, h, &predicted)?,
                MetricImage::new(w, h, &truth)?,
                Some(mask),
                MetricSpace::Srgb,
            )?;
            sum[0] += m.psnr;
            sum[1] += m.ssim;
            sum[2] += m.masked_psnr.unwrap_or(f64::NAN);
            entry[key] = serde_json::to_value(m)?;
        }
        views.push(entry);
    }
    let n = views.len().max(1) as f64;
    let mut out = json!({
        "colour_space": "srgb",
        "envmap": map.display().to_string(),
        "views": views,
    });
    for (sum, &(key, s)) in sums.iter().zip(variants) {
        let suffix = if key == "raw" {
            String::new()
        } else {
            format!("_{key}")
        };
        out[format!("mean_psnr{suffix}")] = (sum[0] / n).into();
        out[format!("mean_ssim{suffix}")] = (sum[1] / n).into();
        out[format!("mean_masked_psnr{suffix}")] = (sum[2] / n).into();
        if key != "raw" {
            out[format!("{key}_scale")] = json!({ "diffuse": s.diffuse, "specular": s.specular });
        }
    }
    Ok(out)
}

/// The `file_path` of every frame of a NeRF-style transforms file.
fn relit_frame_paths(path: &Path) -> Result<Vec<String>> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let json: serde_json::Value = serde_json::from_str(&text)
        .with_context(|| format!("{}: not valid JSON", path.display()))?;
    json["frames"]
        .as_array()
        .with_context(|| format!("{}: no `frames` list", path.display()))?
        .iter()
        .map(|f| {
            f["file_path"]
                .as_str()
                .map(str::to_owned)
                .with_context(|| format!("{}: a frame without `file_path`", path.display()))
        })
        .collect()
}

/// The relit ground-truth image of `file_path` (no extension), with the extension of the test photo when that
/// file exists, else the first of PNG and EXR that does.
fn relit_image_path(
    root: &Path,
    file_path: &str,
    trained: &Trained,
    index: usize,
) -> Result<std::path::PathBuf> {
    let stem = root.join(file_path);
    let own = trained.dataset.frames[index]
        .image_path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("png")
        .to_owned();
    [own.as_str(), "png", "exr"]
        .iter()
        .map(|ext| stem.with_extension(ext))
        .find(|p| p.is_file())
        .with_context(|| format!("{}: no relit image (.png or .exr)", stem.display()))
}

/// Reads a ground-truth map and checks it has the size of test frame `index`.
fn read_sized(path: &Path, trained: &Trained, index: usize) -> Result<RgbImage> {
    let image = read_image(path)?.rgb;
    let k = trained.dataset.normalized_camera(index).intrinsics;
    if (image.width, image.height) != (k.width, k.height) {
        bail!(
            "{}: {}×{}, but the test view is {}×{}",
            path.display(),
            image.width,
            image.height,
            k.width,
            k.height
        );
    }
    Ok(image)
}

fn pixels_of(image: &RgbImage) -> impl Iterator<Item = [f32; 3]> + '_ {
    image.data.chunks_exact(3).map(|c| [c[0], c[1], c[2]])
}

/// The first channel of each pixel (single-channel maps repeat their value in R, G, B).
fn a_channel(image: &RgbImage) -> impl Iterator<Item = f32> + '_ {
    image.data.chunks_exact(3).map(|c| c[0])
}

/// sRGB-encoded values of `rgb` multiplied by its coverage (the relit renders have a black background).
fn composite_on_black(rgb: &RgbImage, alpha: Option<&[f32]>) -> Vec<[f32; 3]> {
    pixels_of(rgb)
        .enumerate()
        .map(|(i, c)| {
            let a = alpha.map_or(1.0, |a| a[i]);
            c.map(|v| encode(v * a))
        })
        .collect()
}

fn encode(v: f32) -> f32 {
    linear_to_srgb(v.clamp(0.0, 1.0)).clamp(0.0, 1.0)
}
