//! Stage-3 metrics against the ground truth `synth` writes (docs/SYNTH.md), for `eval`'s `metrics.json`:
//!
//! * albedo: PSNR over the ground-truth masks of all test views together, unaligned and after one per-channel
//!   scale (least squares and median ratio) for the whole test set, on **linear** albedo;
//!   with the mean predicted and true albedo (a metal's should be near zero);
//! * roughness: MSE over the masks (the BRDF parameter r, no encoding);
//! * specular reflectance: PSNR of F₀ (the reflectance at normal incidence of the physical material the model
//!   renders as, `Stage3Model::reflectance_at_normal_incidence`) against
//!   `NNN_specular_albedo.exr`, both sRGB-encoded, with no scale;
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
use eval::image_metrics::{
    ColourSpace as MetricSpace, RgbImage as MetricImage, image_metrics, psnr,
};
use neus::stage3::export::light_image;
use pipeline::{Trained, stage3_pixels::ViewPixels};
use scene::colour::linear_to_srgb;
use scene::dataset::Split;
use scene::envmap::EnvMap;
use scene::image::{RgbImage, read_image, write_png};

use crate::ground_truth::{GroundTruth, first_channel, pixels_of};
use serde_json::json;

use crate::images::display_image;
use crate::relight_lights::{RELIGHT_TRANSFORMS, dataset_relight_map, load_lights};
use crate::stage3_images::{RelitScale, Stage3Renderer, relit_image};

/// Predicted and true values of one figure over the test views that have its ground truth.
struct Paired<T> {
    predicted: Vec<T>,
    truth: Vec<T>,
    mask: Vec<bool>,
}

impl<T> Default for Paired<T> {
    fn default() -> Self {
        Self {
            predicted: Vec::new(),
            truth: Vec::new(),
            mask: Vec::new(),
        }
    }
}

impl<T> Paired<T> {
    fn push(&mut self, predicted: Vec<T>, truth: impl Iterator<Item = T>, mask: &[bool]) {
        self.predicted.extend(predicted);
        self.truth.extend(truth);
        self.mask.extend_from_slice(mask);
    }

    fn is_empty(&self) -> bool {
        self.predicted.is_empty()
    }
}

/// The stage-3 entry of `metrics.json`, or `None` when the dataset has no `gt/test` maps; the relit test views go
/// to `relit_dir`. A missing map drops the figures that need it (listed under `missing`), not the others.
pub fn material_metrics(
    trained: &Trained,
    renderer: &Stage3Renderer,
    relit_dir: &Path,
) -> Result<Option<serde_json::Value>> {
    let Some(gt) = GroundTruth::open(trained) else {
        return Ok(None);
    };
    let root = &trained.dataset.root;
    let tests = trained.dataset.indices(Split::Test);
    let maps = TestMaps::collect(trained, renderer, &gt, &tests)?;
    let mut metrics = json!({ "albedo_views": tests.len() });
    let albedo_scale = albedo_entry(&mut metrics, &maps.albedo)?;
    roughness_entry(&mut metrics, &maps.rough)?;
    specular_entry(&mut metrics, &maps.f0)?;
    let light_scale = envmap_entry(&mut metrics, root, renderer)?;
    if let Some(map) = dataset_relight_map(root)? {
        let masks: Option<Vec<Vec<bool>>> = maps.masks.into_iter().collect();
        match masks {
            Some(masks) => {
                let relit = RelitViews {
                    map: &map,
                    tests: &tests,
                    masks: &masks,
                    dir: relit_dir,
                };
                let variants = relit_variants(albedo_scale, light_scale);
                metrics["relit"] = relit_metrics(trained, renderer, &relit, &variants)?;
            }
            None => eprintln!(
                "warning: relit views not measured: a test view has neither a mask map nor a mask of its own"
            ),
        }
    }
    let missing = gt.missing();
    if !missing.is_empty() {
        metrics["missing"] = missing.into();
    }
    Ok(Some(metrics))
}

/// The learned materials of the test views beside their ground-truth maps, and each view's mask (`None` for a
/// view without one, which the relit figures then cannot use).
struct TestMaps {
    albedo: Paired<[f32; 3]>,
    rough: Paired<f32>,
    f0: Paired<[f32; 3]>,
    masks: Vec<Option<Vec<bool>>>,
}

impl TestMaps {
    /// Traces every test view with a mask and pairs its materials with the ground-truth maps it has.
    fn collect(
        trained: &Trained,
        renderer: &Stage3Renderer,
        gt: &GroundTruth,
        tests: &[usize],
    ) -> Result<Self> {
        let mut maps = Self {
            albedo: Paired::default(),
            rough: Paired::default(),
            f0: Paired::default(),
            masks: Vec::with_capacity(tests.len()),
        };
        for (k, &index) in tests.iter().enumerate() {
            let Some(mask) = gt.mask(k, index, "every material figure of this view")? else {
                maps.masks.push(None);
                continue;
            };
            let view = ViewPixels::trace(
                trained,
                &renderer.rays,
                index,
                renderer.model.config.shading_normal_scale,
            );
            let materials = renderer.model.materials(&view.pixels);
            let reflectance = renderer.model.reflectance_at_normal_incidence(&materials);
            if let Some(a) = gt.map(k, index, "diffuse_albedo", "albedo PSNR")? {
                maps.albedo.push(
                    view.scatter(materials.albedo.into_iter(), [0.0; 3]),
                    pixels_of(&a),
                    &mask,
                );
            }
            if let Some(r) = gt.map(k, index, "roughness", "roughness MSE")? {
                maps.rough.push(
                    view.scatter(materials.roughness.into_iter(), 0.0),
                    first_channel(&r),
                    &mask,
                );
            }
            if let Some(s) = gt.map(k, index, "specular_albedo", "F0 PSNR")? {
                maps.f0.push(
                    view.scatter(reflectance.into_iter(), [0.0; 3]),
                    pixels_of(&s),
                    &mask,
                );
            }
            maps.masks.push(Some(mask));
        }
        Ok(maps)
    }
}

/// Adds the albedo figures (when any view has the map); returns the least-squares per-channel scale.
fn albedo_entry(
    metrics: &mut serde_json::Value,
    albedo: &Paired<[f32; 3]>,
) -> Result<Option<[f32; 3]>> {
    if albedo.is_empty() {
        return Ok(None);
    }
    let report = albedo_metrics(
        &albedo.predicted,
        &albedo.truth,
        Some(&albedo.mask),
        MetricSpace::Linear,
    )
    .context("albedo metrics")?;
    let scale = report.least_squares_scale.map(|s| s as f32);
    metrics["albedo"] = serde_json::to_value(report)?;
    metrics["albedo_mean"] = json!({
        "predicted": masked_mean(&albedo.predicted, &albedo.mask),
        "truth": masked_mean(&albedo.truth, &albedo.mask),
        "colour_space": "linear",
    });
    Ok(Some(scale))
}

/// Adds the roughness MSE (when any view has the map).
fn roughness_entry(metrics: &mut serde_json::Value, rough: &Paired<f32>) -> Result<()> {
    if !rough.is_empty() {
        metrics["roughness_mse"] = roughness_mse(&rough.predicted, &rough.truth, Some(&rough.mask))
            .context("roughness MSE")?
            .into();
        metrics["roughness_colour_space"] = "none (the BRDF roughness r)".into();
    }
    Ok(())
}

/// Adds the PSNR of the reflectance at normal incidence (when any view has the map).
fn specular_entry(metrics: &mut serde_json::Value, f0: &Paired<[f32; 3]>) -> Result<()> {
    if f0.is_empty() {
        return Ok(());
    }
    let encoded = |v: &[[f32; 3]]| -> Vec<[f32; 3]> { v.iter().map(|c| c.map(encode)).collect() };
    let (p, t) = (encoded(&f0.predicted), encoded(&f0.truth));
    metrics["specular_reflectance"] = json!({
        "psnr": psnr(&p, &t, Some(&f0.mask)).context("F0 PSNR")?,
        "colour_space": "srgb, no scale",
        "mean_predicted": masked_mean(&f0.predicted, &f0.mask),
        "mean_truth": masked_mean(&f0.truth, &f0.mask),
        "definition": "reflectance at normal incidence of the normalised-GGX material that renders as the model: k·fresnel_f0·s (grey) or k·((1 − m)·s_d + m·b) (metallic_roughness), k = 2 under the code's NDF amplitude, 1 under the textbook one; at most 1",
    });
    Ok(())
}

/// Adds the learned light's error against `gt/env_train.exr` (when the dataset has it); returns the light's
/// per-channel alignment scale.
fn envmap_entry(
    metrics: &mut serde_json::Value,
    root: &Path,
    renderer: &Stage3Renderer,
) -> Result<Option<[f32; 3]>> {
    let env_gt = root.join("gt/env_train.exr");
    if !env_gt.is_file() {
        return Ok(None);
    }
    let truth = EnvMap::load(&env_gt)?;
    let (w, h) = (truth.width as usize, truth.height as usize);
    let predicted = light_image(&renderer.model.lights(), w, h)?;
    let predicted: Vec<[f32; 3]> = pixels_of(&predicted).collect();
    let report = envmap_error(
        MetricImage::new(w, h, &predicted)?,
        MetricImage::new(w, h, &truth.pixels)?,
    )?;
    let scale = report.scale.map(|s| s as f32);
    let mut env = serde_json::to_value(report)?;
    env["colour_space"] = "linear".into();
    env["gt"] = env_gt.display().to_string().into();
    metrics["envmap"] = env;
    Ok(Some(scale))
}

/// The scalings the relit views are measured under: raw, then with the albedo's scale and with the light's
/// scale removed where those were measured (module docs).
fn relit_variants(
    albedo_scale: Option<[f32; 3]>,
    light_scale: Option<[f32; 3]>,
) -> Vec<(&'static str, RelitScale)> {
    let mut variants = vec![("raw", RelitScale::NONE)];
    if let Some(scale) = albedo_scale {
        variants.push((
            "albedo_aligned",
            RelitScale {
                diffuse: scale,
                specular: [1.0; 3],
            },
        ));
    }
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
    variants
}

/// Mean of the masked pixels, per channel.
fn masked_mean(pixels: &[[f32; 3]], mask: &[bool]) -> [f64; 3] {
    let (mut sum, mut n) = ([0.0f64; 3], 0usize);
    for (p, _) in pixels.iter().zip(mask).filter(|(_, m)| **m) {
        for c in 0..3 {
            sum[c] += f64::from(p[c]);
        }
        n += 1;
    }
    sum.map(|s| s / n.max(1) as f64)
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
