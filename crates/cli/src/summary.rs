//! The run's `report.html`, assembled from whatever the run folder holds: configuration, training curves,
//! validation renders, test renders beside ground truth, the turntable and the metrics.

use anyhow::Result;
use pipeline::{AssetLayout, RunFolder, RunLayout, RunMeta, Stage};
use scene::dataset::{Dataset, Split};

use crate::curves::{CurvePlot, LOSS_COLOUR, PSNR_COLOUR, write_curves};
use crate::plot::YScale;
use crate::report::{Figure, Report, relative};

/// Writes `report.html` into the run folder.
pub fn write_report(run: &RunFolder, dataset: &Dataset) -> Result<()> {
    let meta = RunMeta::read(run)?;
    let mut report = Report::new(&format!("factored-neus — {}", run.root().display()));
    report.heading("Run");
    report.table(
        &["key", "value"],
        &[
            vec!["dataset".into(), meta.dataset.data.display().to_string()],
            vec!["format".into(), dataset.format.name().into()],
            vec![
                "frames (train / test)".into(),
                format!(
                    "{} / {}",
                    dataset.indices(Split::Train).len(),
                    dataset.indices(Split::Test).len()
                ),
            ],
            vec!["downscale".into(), meta.dataset.downscale.to_string()],
            vec!["preset".into(), meta.preset.clone()],
            vec!["surface branch".into(), meta.surface_branch.to_string()],
            vec!["seed".into(), meta.seed.to_string()],
            vec!["version".into(), meta.version.clone()],
        ],
    );
    let inputs: Vec<Figure> = dataset
        .indices(Split::Train)
        .iter()
        .take(6)
        .filter_map(|&i| {
            relative(run.root(), &dataset.frames[i].image_path).map(|src| Figure {
                src,
                caption: dataset.frames[i].name.clone(),
            })
        })
        .collect();
    if !inputs.is_empty() {
        report.heading("Input views");
        report.figures(&inputs, 6);
    }
    let stage1_curves = [
        CurvePlot {
            name: "loss",
            series: &[("loss", LOSS_COLOUR)],
            scale: YScale::Log,
            caption: "total loss per step (log scale)",
        },
        CurvePlot {
            name: "psnr",
            series: &[("psnr", PSNR_COLOUR)],
            scale: YScale::Linear,
            caption: "batch PSNR of the volume colour, dB",
        },
    ];
    if let Some(curves) = write_curves(run, RunLayout::log(Stage::One), &stage1_curves)? {
        report.heading("Training curves");
        report.figures(&curves, 2);
    }
    crate::summary_stages::training_curves(&mut report, run)?;
    let metrics = std::fs::read_to_string(run.path(RunLayout::METRICS))
        .ok()
        .and_then(|text| serde_json::from_str::<serde_json::Value>(&text).ok());
    if let Some(metrics) = &metrics {
        report.heading("Metrics");
        let mut rows = metric_rows(metrics);
        rows.extend(crate::summary_stages::metric_rows(metrics));
        report.table(&["metric", "value"], &rows);
    }
    let renders = run.path(RunLayout::TEST_RENDERS);
    let mut test_figures = Vec::new();
    for &i in &dataset.indices(Split::Test) {
        let name = &dataset.frames[i].name;
        for (suffix, caption) in [
            ("_gt", "ground truth"),
            ("", "render"),
            ("_normal", "normal"),
            ("_diffuse", "diffuse"),
            ("_specular", "specular"),
        ] {
            let file = format!("{name}{suffix}.png");
            if renders.join(&file).is_file() {
                test_figures.push(Figure {
                    src: format!("{}/{file}", RunLayout::TEST_RENDERS),
                    caption: format!("{name}: {caption}"),
                });
            }
        }
    }
    if !test_figures.is_empty() {
        report.heading("Test views: ground truth, render, normal, diffuse, specular");
        report.figures(&test_figures, 5);
    }
    crate::summary_stages::stage_sections(&mut report, run, dataset, metrics.as_ref())?;
    let viewer = format!("{}/{}", RunLayout::ASSET, AssetLayout::VIEWER);
    if run.path(&viewer).is_file() {
        report.heading("Asset (model.glb under the learned light)");
        report.embed(
            &viewer,
            "drag to orbit, wheel to zoom; the panel switches the light, turns it and shows the unlit base colour",
        );
    }
    let turntable = listed(run, RunLayout::TURNTABLE);
    if !turntable.is_empty() {
        report.heading("Mesh turntable (SDF normals)");
        report.figures(&turntable, 4);
    }
    let validation = listed(run, RunLayout::VALIDATION);
    if !validation.is_empty() {
        report.heading("Validation renders during training");
        report.figures(&validation, 6);
    }
    report
        .paragraph("Mesh: mesh.ply and mesh.obj in the run folder, in the dataset's world units.");
    run.write_bytes(RunLayout::REPORT, report.finish().as_bytes())
}

/// PNG figures in a sub-folder, sorted by name.
fn listed(run: &RunFolder, folder: &str) -> Vec<Figure> {
    let Ok(entries) = std::fs::read_dir(run.path(folder)) else {
        return Vec::new();
    };
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".png"))
        .collect();
    names.sort();
    names
        .into_iter()
        .map(|n| Figure {
            src: format!("{folder}/{n}"),
            caption: n.trim_end_matches(".png").to_owned(),
        })
        .collect()
}

fn metric_rows(metrics: &serde_json::Value) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    let mut push = |name: &str, value: &serde_json::Value| {
        if let Some(v) = value.as_f64() {
            rows.push(vec![name.to_owned(), format!("{v:.4}")]);
        }
    };
    push("mean test PSNR (sRGB), dB", &metrics["mean_psnr"]);
    push(
        "mean masked test PSNR (sRGB), dB",
        &metrics["mean_masked_psnr"],
    );
    push("mean test SSIM", &metrics["mean_ssim"]);
    push(
        "Chamfer, world units",
        &metrics["chamfer"]["world"]["chamfer"],
    );
    push(
        "Chamfer / GT radius",
        &metrics["chamfer"]["fraction_of_gt_radius"]["chamfer"],
    );
    push(
        "F-score at 1% of GT radius",
        &metrics["chamfer"]["world"]["f_score"],
    );
    push(
        "silhouette IoU, min over views",
        &metrics["silhouette_iou"]["min"],
    );
    push("silhouette IoU, mean", &metrics["silhouette_iou"]["mean"]);
    rows
}
