//! The run's `report.html`, assembled from whatever the run folder holds: configuration, training curves,
//! validation renders, test renders beside ground truth, the turntable and the metrics.

use std::path::Path;

use anyhow::Result;
use scene::dataset::{Dataset, Split};

use crate::commands::eval::TEST_RENDERS;
use crate::plot::{Series, YScale, line_plot};
use crate::report::{Figure, Report};
use crate::run_folder::RunFolder;
use crate::run_meta::RunMeta;
use crate::stage1_run::LOG;

const PLOT_SIZE: (u32, u32) = (560, 300);
/// Colour of the first curve of a plot (a loss).
pub(crate) const LOSS_COLOUR: [u8; 3] = [200, 40, 40];
/// Colour of the second curve of a plot, or of a PSNR.
pub(crate) const PSNR_COLOUR: [u8; 3] = [30, 90, 200];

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
    if let Some(curves) = write_curves(run, LOG, &stage1_curves)? {
        report.heading("Training curves");
        report.figures(&curves, 2);
    }
    crate::summary_stages::training_curves(&mut report, run)?;
    let metrics = std::fs::read_to_string(run.path("metrics.json"))
        .ok()
        .and_then(|text| serde_json::from_str::<serde_json::Value>(&text).ok());
    if let Some(metrics) = &metrics {
        report.heading("Metrics");
        let mut rows = metric_rows(metrics);
        rows.extend(crate::summary_stages::metric_rows(metrics));
        report.table(&["metric", "value"], &rows);
    }
    let renders = run.path(TEST_RENDERS);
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
                    src: format!("{TEST_RENDERS}/{file}"),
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
    let viewer = format!(
        "{}/{}",
        crate::commands::export::DEFAULT_ASSET_FOLDER,
        crate::asset_export::VIEWER
    );
    if run.path(&viewer).is_file() {
        report.heading("Asset (model.glb under the learned light)");
        report.embed(
            &viewer,
            "drag to orbit, wheel to zoom; the panel switches the light, turns it and shows the unlit base colour",
        );
    }
    let turntable = listed(run, "turntable");
    if !turntable.is_empty() {
        report.heading("Mesh turntable (SDF normals)");
        report.figures(&turntable, 4);
    }
    let validation = listed(run, "validation");
    if !validation.is_empty() {
        report.heading("Validation renders during training");
        report.figures(&validation, 6);
    }
    report
        .paragraph("Mesh: mesh.ply and mesh.obj in the run folder, in the dataset's world units.");
    run.write_bytes("report.html", report.finish().as_bytes())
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

/// One plot of a training log: the curves of some record keys.
pub(crate) struct CurvePlot<'a> {
    /// File name in `plots/` without the extension.
    pub name: &'a str,
    /// Record keys and their line colours.
    pub series: &'a [(&'a str, [u8; 3])],
    /// Scale of the y axis.
    pub scale: YScale,
    /// Caption under the plot.
    pub caption: &'a str,
}

/// Plots of a JSON-lines training log in the run folder as PNG files in `plots/`, or `None` when the log is
/// missing or the first plot's first key has no values.
pub(crate) fn write_curves(
    run: &RunFolder,
    log: &str,
    plots: &[CurvePlot],
) -> Result<Option<Vec<Figure>>> {
    let Ok(text) = std::fs::read_to_string(run.path(log)) else {
        return Ok(None);
    };
    let records: Vec<serde_json::Value> = text
        .lines()
        .filter_map(|l| serde_json::from_str(l).ok())
        .collect();
    let series = |key: &str| -> Vec<(f64, f64)> {
        records
            .iter()
            .filter_map(|r| Some((r["step"].as_f64()?, r[key].as_f64()?)))
            .collect()
    };
    let Some(first) = plots.first().and_then(|p| p.series.first()) else {
        return Ok(None);
    };
    if series(first.0).is_empty() {
        return Ok(None);
    }
    let (w, h) = PLOT_SIZE;
    let mut figures = Vec::new();
    for plot in plots {
        let points: Vec<Vec<(f64, f64)>> = plot.series.iter().map(|(k, _)| series(k)).collect();
        let lines: Vec<Series> = points
            .iter()
            .zip(plot.series)
            .map(|(points, &(_, colour))| Series { points, colour })
            .collect();
        let image = line_plot(&lines, w, h, plot.scale);
        let mut bytes = Vec::new();
        image::DynamicImage::ImageRgb8(image).write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )?;
        let file = format!("plots/{}.png", plot.name);
        run.write_bytes(&file, &bytes)?;
        figures.push(Figure {
            src: file,
            caption: plot.caption.into(),
        });
    }
    Ok(Some(figures))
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

/// `path` relative to `root` when it lies inside it, else as an absolute file URL-able path.
pub(crate) fn relative(root: &Path, path: &Path) -> Option<String> {
    let absolute = std::path::absolute(path).ok()?;
    let root = std::path::absolute(root).ok()?;
    match absolute.strip_prefix(&root) {
        Ok(inside) => Some(inside.display().to_string()),
        Err(_) => Some(format!("file://{}", absolute.display())),
    }
}
