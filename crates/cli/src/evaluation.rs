//! A run's metrics against its dataset's ground truth (`eval`, and `demo` at its end), with the images the report
//! shows.
//!
//! * test views: PSNR and SSIM of the rendered colour against the photo, both sRGB-encoded (the photo's own
//!   space), over the whole image and over the mask;
//! * mesh: Chamfer distance to a ground-truth mesh (`--gt-mesh`, or `DATA/gt/mesh.ply` as `synth` writes it),
//!   10⁵ area-uniform samples each way, in world units and divided by the ground-truth bounding-sphere radius,
//!   and the signed offset of the predicted samples (positive outside the truth: a grown surface);
//! * silhouettes: IoU between the rasterised mesh and each view's mask;
//! * normals: the angular error of the rendered normal against `gt/test/NNN_normal.exr` over the ground-truth
//!   masks of all test views (median, mean, fraction within 5°; `eval::normals`);
//! * with a stage-2 checkpoint and a ground-truth mesh: the visibility MAE (crate::stage2_eval);
//! * with a stage-3 checkpoint and `synth`'s ground-truth maps: albedo, roughness, light and relighting
//!   (crate::stage3_eval).
//!
//! Beside the metrics it writes what the report shows: the test renders with their stage-2 and stage-3 companions
//! (`renders/test/`), the relit test views beside their ground truth (`relit/test/`) and the turntable.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use asset::measure::{enclosed_volume, triangle_corners};
use asset::raster::rasterise_silhouette;
use asset::sampling::{sample_surface, sample_surface_triangles};
use eval::chamfer::{mesh_chamfer, surface_offset};
use eval::image_metrics::{
    ColourSpace as MetricSpace, ImageMetrics, RgbImage as MetricImage, image_metrics, mask_iou,
};
use eval::normals::normal_errors;
use glam::DVec3;
use neus::stage1::RenderedImage;
use neus::stage2::Stage2Transport;
use pipeline::{RunLayout, Trained};
use scene::camera::orbit_poses;
use scene::colour::linear_to_srgb;
use scene::dataset::{Dataset, Split};
use scene::image::{ColourSpace, Mask, RgbImage, write_png};
use scene::mesh::TriMesh;
use serde_json::json;

use crate::ground_truth::{GroundTruth, pixels_of};
use crate::images::{display_image, render_view, write_view_set};
use crate::orbit::ORBIT_ELEVATION;
use crate::stage_renderers::StageRenderers;

/// Surface samples per mesh for the Chamfer distance.
const CHAMFER_SAMPLES: usize = 100_000;
/// F-score threshold as a fraction of the ground-truth radius.
const F_SCORE_FRACTION: f64 = 0.01;
/// Views in the turntable of the report.
const TURNTABLE_VIEWS: usize = 8;
/// Width of the turntable images.
const TURNTABLE_WIDTH: u32 = 192;

/// Computes every metric the dataset allows and writes the test renders, relit views and turntable used by the
/// report.
pub fn evaluate(trained: &Trained, gt_mesh: Option<PathBuf>) -> Result<serde_json::Value> {
    let renders = trained.run.path(RunLayout::TEST_RENDERS);
    std::fs::create_dir_all(&renders)
        .with_context(|| format!("cannot create {}", renders.display()))?;
    let stages = StageRenderers::open(trained)?;
    let gt = GroundTruth::open(trained);
    let mut metrics = test_view_metrics(trained, &stages, gt.as_ref(), &renders)?;
    if let Some(missing) = gt.map(|gt| gt.missing()).filter(|m| !m.is_empty()) {
        metrics["missing"] = missing.into();
    }
    let mesh_path = trained.run.path(RunLayout::MESH_PLY);
    if mesh_path.is_file() {
        let mesh = TriMesh::load(&mesh_path)?;
        metrics["silhouette_iou"] = silhouette_iou(&mesh, &trained.dataset)?;
        let gt_path = gt_mesh
            .or_else(|| Some(trained.dataset.root.join("gt/mesh.ply")).filter(|p| p.is_file()));
        if let Some(gt_path) = gt_path {
            mesh_metrics(&mut metrics, trained, &mesh, &gt_path)?;
        }
    }
    if let Some(renderer) = &stages.stage3
        && let Some(materials) = crate::stage3_eval::material_metrics(
            trained,
            renderer,
            &trained.run.path(RunLayout::RELIT_RENDERS),
        )?
    {
        metrics["materials"] = materials;
    }
    write_turntable(trained)?;
    Ok(metrics)
}

/// Renders every test view into `renders` (with the later stages' companions) and measures it against its
/// photo, and the normals against `gt`'s normal maps; the colour and normal entries of `metrics.json`.
fn test_view_metrics(
    trained: &Trained,
    stages: &StageRenderers,
    gt: Option<&GroundTruth>,
    renders: &Path,
) -> Result<serde_json::Value> {
    let dataset = &trained.dataset;
    let mut views = Vec::new();
    let (mut psnr_sum, mut masked_sum, mut ssim_sum, mut masked_count) = (0.0, 0.0, 0.0, 0usize);
    let (mut normals, mut normals_gt, mut normals_mask) = (Vec::new(), Vec::new(), Vec::new());
    for (k, index) in dataset.indices(Split::Test).into_iter().enumerate() {
        let frame = &dataset.frames[index];
        let view = render_view(
            &trained.model,
            trained.grid.as_ref(),
            dataset,
            index,
            trained.meta.surface_branch,
            u32::MAX,
        );
        write_view_set(renders, &frame.name, &view, dataset)?;
        if let Some(gt) = gt
            && let Some(truth) = gt.map(k, index, "normal", "the normal error")?
            && let Some(mask) = gt.mask(k, index, "the normal error")?
        {
            normals.extend_from_slice(&view.normal);
            normals_gt.extend(pixels_of(&truth));
            normals_mask.extend(mask);
        }
        stages.write_view(trained, index, renders, &frame.name)?;
        let image = frame.image.as_ref().context("test frame without pixels")?;
        write_png(&renders.join(format!("{}_gt.png", frame.name)), image, None)?;
        let m = colour_metrics(&view, image, frame.mask.as_ref(), dataset.colour_space)?;
        psnr_sum += m.psnr;
        ssim_sum += m.ssim;
        if let Some(p) = m.masked_psnr {
            masked_sum += p;
            masked_count += 1;
        }
        views.push(json!({ "name": frame.name, "psnr": m.psnr, "masked_psnr": m.masked_psnr, "ssim": m.ssim, "masked_ssim": m.masked_ssim }));
    }
    let n = views.len().max(1) as f64;
    let mut metrics = json!({
        "colour_space": "srgb",
        "test_views": views,
        "mean_psnr": psnr_sum / n,
        "mean_ssim": ssim_sum / n,
        "mean_masked_psnr": (masked_count > 0).then(|| masked_sum / masked_count as f64),
    });
    if !normals.is_empty() {
        let mut report =
            serde_json::to_value(normal_errors(&normals, &normals_gt, &normals_mask)?)?;
        report["source"] =
            "stage 1: the volume-rendered SDF normal against gt/test/NNN_normal.exr".into();
        metrics["normals"] = report;
    }
    Ok(metrics)
}

/// PSNR and SSIM of the rendered colour of `view` against the photo `image`, both sRGB-encoded, over the whole
/// image and over `mask`; the colour of a dataset already in sRGB is only clamped.
fn colour_metrics(
    view: &RenderedImage,
    image: &RgbImage,
    mask: Option<&Mask>,
    space: ColourSpace,
) -> Result<ImageMetrics> {
    let predicted: Vec<[f32; 3]> = view
        .colour
        .iter()
        .map(|c| {
            if space == ColourSpace::Srgb {
                c.map(|v| v.clamp(0.0, 1.0))
            } else {
                c.map(encode)
            }
        })
        .collect();
    let truth: Vec<[f32; 3]> = image
        .data
        .chunks_exact(3)
        .map(|c| [encode(c[0]), encode(c[1]), encode(c[2])])
        .collect();
    let mask: Option<Vec<bool>> = mask.map(|m| m.data.iter().map(|&v| v > 0.5).collect());
    let (w, h) = (view.width as usize, view.height as usize);
    Ok(image_metrics(
        MetricImage::new(w, h, &predicted)?,
        MetricImage::new(w, h, &truth)?,
        mask.as_deref(),
        MetricSpace::Srgb,
    )?)
}

/// Adds the Chamfer distance and surface offset of `mesh` against the ground-truth mesh at `gt_path`, and the
/// visibility MAE when the run has a stage-2 checkpoint.
fn mesh_metrics(
    metrics: &mut serde_json::Value,
    trained: &Trained,
    mesh: &TriMesh,
    gt_path: &Path,
) -> Result<()> {
    let gt = TriMesh::load(gt_path)?;
    let predicted = sample_surface(mesh, CHAMFER_SAMPLES, 1)?;
    let (truth, truth_normals) = outward_samples(&gt, CHAMFER_SAMPLES, 2)?;
    let chamfer = mesh_chamfer(&predicted, &truth, &gt.positions, F_SCORE_FRACTION)?;
    let offset = surface_offset(&predicted, &truth, &truth_normals)?;
    let radius = chamfer.gt_bounding_sphere.radius;
    metrics["chamfer"] = json!({
        "gt_mesh": gt_path,
        "world": chamfer.world,
        "fraction_of_gt_radius": chamfer.normalised,
        "gt_radius": radius,
        "offset_world": offset,
        "offset_fraction_of_gt_radius": offset.in_units_of(radius),
    });
    if let Some((config, fields)) = crate::stage2_run::load_fields(trained)? {
        metrics["visibility"] = crate::stage2_eval::visibility_metrics(
            trained,
            &config,
            &Stage2Transport::new(fields),
            &gt,
        )?;
    }
    Ok(())
}

/// Area-uniform samples of `mesh` with the outward unit normal of the triangle each lies on (the winding is
/// flipped for a mesh wound inward, whose enclosed volume is negative).
fn outward_samples(mesh: &TriMesh, count: usize, seed: u64) -> Result<(Vec<DVec3>, Vec<DVec3>)> {
    let outward = if enclosed_volume(mesh) < 0.0 {
        -1.0
    } else {
        1.0
    };
    Ok(sample_surface_triangles(mesh, count, seed)?
        .into_iter()
        .map(|(point, t)| {
            let [a, b, c] = triangle_corners(mesh, t);
            (point, outward * (b - a).cross(c - a).normalize_or_zero())
        })
        .unzip())
}

fn encode(v: f32) -> f32 {
    linear_to_srgb(v.clamp(0.0, 1.0)).clamp(0.0, 1.0)
}

/// IoU of the rasterised mesh against every mask (min, mean and per view).
fn silhouette_iou(mesh: &TriMesh, dataset: &Dataset) -> Result<serde_json::Value> {
    let mut per_view = Vec::new();
    for frame in dataset.frames.iter().filter(|f| f.mask.is_some()) {
        let mask: Vec<bool> = frame
            .mask
            .as_ref()
            .unwrap()
            .data
            .iter()
            .map(|&v| v > 0.5)
            .collect();
        let silhouette = rasterise_silhouette(mesh, &frame.camera);
        per_view.push((frame.name.clone(), mask_iou(&silhouette, &mask)?));
    }
    if per_view.is_empty() {
        return Ok(serde_json::Value::Null);
    }
    let min = per_view.iter().map(|v| v.1).fold(f64::INFINITY, f64::min);
    let mean = per_view.iter().map(|v| v.1).sum::<f64>() / per_view.len() as f64;
    let views: serde_json::Map<String, serde_json::Value> =
        per_view.into_iter().map(|(k, v)| (k, v.into())).collect();
    Ok(json!({ "min": min, "mean": mean, "views": views }))
}

/// Normal renders from a ring of cameras around the ROI (the report's turntable).
fn write_turntable(trained: &Trained) -> Result<()> {
    let dataset = &trained.dataset;
    let reference =
        dataset.normalized_camera(dataset.indices(Split::Train).first().copied().unwrap_or(0));
    let distance = reference.centre().length().max(1.5);
    let k = reference.intrinsics.width.div_ceil(TURNTABLE_WIDTH).max(1);
    let dir = trained.run.path(RunLayout::TURNTABLE);
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    for (i, pose) in orbit_poses(distance, ORBIT_ELEVATION.to_radians(), TURNTABLE_VIEWS)
        .into_iter()
        .enumerate()
    {
        let eye = pose.w_axis.truncate();
        let camera = scene::camera::Camera {
            camera_to_world: pose,
            distortion: None,
            ..reference
        }
        .downscaled(k);
        let options = neus::stage1::trace::TraceOptions {
            anneal: 1.0,
            surface: false,
            curve: neus::render::srgb::SurfaceCurve::Linear,
        };
        let view =
            neus::stage1::render_image(&trained.model, trained.grid.as_ref(), &camera, options);
        // Shade by the normal's facing ratio so the shape reads like a matte render.
        let view_dir = (DVec3::ZERO - eye).normalize();
        let shaded = view.normal.iter().zip(&view.opacity).map(|(n, &o)| {
            let facing = -(view_dir.x * n[0] as f64
                + view_dir.y * n[1] as f64
                + view_dir.z * n[2] as f64) as f32;
            let v = o * (0.15 + 0.85 * facing.max(0.0)) + (1.0 - o);
            [v; 3]
        });
        let image = display_image(view.width, view.height, shaded);
        write_png(&dir.join(format!("view_{i:02}.png")), &image, None)?;
    }
    Ok(())
}
