//! The report's sections for stages 2 and 3, each present only when the run folder holds what it shows: training
//! curves from `log_stage2.jsonl` and `log_stage3.jsonl`, the visibility and indirect light of test views, the
//! materials and shading of every test view beside the ground truth, the learned light beside the training light,
//! the relit test views beside their ground truth, and the stage-2 and stage-3 rows of the metrics table.

use anyhow::Result;
use pipeline::{RunFolder, RunLayout, Stage};
use scene::dataset::{Dataset, Split};
use scene::envmap::EnvMap;

use crate::curves::{CurvePlot, LOSS_COLOUR, PSNR_COLOUR, write_curves};
use crate::envmap_preview::{exposure_for, write_preview};
use crate::plot::YScale;
use crate::report::{Figure, Report, relative};

/// Test views whose stage-2 images the report shows.
const STAGE2_VIEWS: usize = 2;
/// The ground-truth training light `synth` writes, inside the dataset folder.
const GT_TRAIN_LIGHT: &str = "gt/env_train.exr";

/// Adds the stage-2 and stage-3 training curves (nothing for a run without those logs).
pub fn training_curves(report: &mut Report, run: &RunFolder) -> Result<()> {
    let stage2 = [CurvePlot {
        name: "stage2_loss",
        series: &[
            ("loss_visibility", LOSS_COLOUR),
            ("loss_indirect", PSNR_COLOUR),
        ],
        scale: YScale::Log,
        caption: "visibility loss (red) and indirect-light loss (blue) per step (log scale)",
    }];
    if let Some(curves) = write_curves(run, RunLayout::log(Stage::Two), &stage2)? {
        report.heading("Training curves: stage 2");
        report.figures(&curves, 2);
    }
    let stage3 = [
        CurvePlot {
            name: "stage3_loss",
            series: &[("loss_rgb", LOSS_COLOUR)],
            scale: YScale::Log,
            caption: "re-rendering loss per step (log scale)",
        },
        CurvePlot {
            name: "stage3_visibility",
            series: &[("mean_visibility", PSNR_COLOUR)],
            scale: YScale::Linear,
            caption: "mean direct-light visibility of the batch",
        },
    ];
    if let Some(curves) = write_curves(run, RunLayout::log(Stage::Three), &stage3)? {
        report.heading("Training curves: stage 3");
        report.figures(&curves, 2);
    }
    Ok(())
}

/// Adds the stage-2, stage-3, light and relighting sections.
pub fn stage_sections(
    report: &mut Report,
    run: &RunFolder,
    dataset: &Dataset,
    metrics: Option<&serde_json::Value>,
) -> Result<()> {
    let tests = dataset.indices(Split::Test);
    let names: Vec<&str> = tests
        .iter()
        .map(|&i| dataset.frames[i].name.as_str())
        .collect();
    let stage2: Vec<Figure> = names
        .iter()
        .filter(|name| has_render(run, name, "_visibility"))
        .take(STAGE2_VIEWS)
        .flat_map(|name| {
            [
                ("", "render"),
                ("_visibility", "visibility (mean over the hemisphere)"),
                ("_indirect", "indirect irradiance / π"),
            ]
            .into_iter()
            .filter_map(|(suffix, caption)| rendered_figure(run, name, suffix, caption))
        })
        .collect();
    if !stage2.is_empty() {
        report.heading("Stage 2: light visibility and indirect light");
        report.figures(&stage2, 3);
    }
    stage3_materials(report, run, dataset, &names);
    light(report, run, dataset, metrics)?;
    relighting(report, run, &names, metrics);
    Ok(())
}

/// The stage-2 and stage-3 rows of the metrics table (none for a stage-1 run).
pub fn metric_rows(metrics: &serde_json::Value) -> Vec<Vec<String>> {
    let m = &metrics["materials"];
    let rows = [
        (
            "stage 2: visibility MAE against ray casts, learned",
            &metrics["visibility"]["mae_learned"],
        ),
        (
            "stage 2: visibility MAE, marched targets",
            &metrics["visibility"]["mae_marched_targets"],
        ),
        (
            "stage 3: albedo PSNR (linear), unaligned, dB",
            &m["albedo"]["psnr_unaligned"],
        ),
        (
            "stage 3: albedo PSNR (linear), least-squares scale, dB",
            &m["albedo"]["psnr_least_squares"],
        ),
        (
            "stage 3: albedo PSNR (linear), median-ratio scale, dB",
            &m["albedo"]["psnr_median_ratio"],
        ),
        ("stage 3: roughness MSE", &m["roughness_mse"]),
        (
            "stage 3: light PSNR after scale, dB",
            &m["envmap"]["psnr_aligned"],
        ),
        ("relit test PSNR (sRGB), dB", &m["relit"]["mean_psnr"]),
        (
            "relit test PSNR, aligned albedo, dB",
            &m["relit"]["mean_psnr_albedo_aligned"],
        ),
        (
            "relit test PSNR, light scale removed, dB",
            &m["relit"]["mean_psnr_light_aligned"],
        ),
        (
            "relit masked test PSNR, dB",
            &m["relit"]["mean_masked_psnr"],
        ),
    ];
    rows.iter()
        .filter_map(|(name, value)| {
            Some(vec![(*name).to_owned(), format!("{:.4}", value.as_f64()?)])
        })
        .collect()
}

/// Per test view: the photo and re-render, true and learned albedo and roughness, the reflectance at normal
/// incidence (and base colour and metallic with metallic–roughness materials) and shading.
fn stage3_materials(report: &mut Report, run: &RunFolder, dataset: &Dataset, names: &[&str]) {
    let gt = dataset.root.join("gt/test");
    let mut figures = Vec::new();
    let mut columns = 0;
    for (k, name) in names.iter().enumerate() {
        let rendered = |suffix: &str, caption: &str| rendered_figure(run, name, suffix, caption);
        let truth = |map: &str, caption: &str| {
            let path = gt.join(format!("{k:03}_{map}.png"));
            path.is_file()
                .then(|| relative(run.root(), &path))
                .flatten()
                .map(|src| Figure {
                    src,
                    caption: format!("{name}: {caption}"),
                })
        };
        if !has_render(run, name, "_albedo") {
            continue;
        }
        let view: Vec<Figure> = [
            rendered("_gt", "photo"),
            rendered("_rerender", "re-render"),
            truth("diffuse_albedo", "true albedo"),
            rendered("_albedo", "albedo"),
            truth("roughness", "true roughness"),
            rendered("_roughness", "roughness"),
            rendered("_specular_albedo", "reflectance at normal incidence F0"),
            rendered("_base_color", "base colour"),
            rendered("_metallic", "metallic"),
            rendered("_diffuse_shading", "diffuse shading"),
            rendered("_specular_shading", "specular shading"),
        ]
        .into_iter()
        .flatten()
        .collect();
        columns = columns.max(view.len());
        figures.extend(view);
    }
    if !figures.is_empty() {
        report.heading("Stage 3: materials and shading of the test views");
        report.paragraph(
            "Albedo, reflectance at normal incidence, base colour and shading are linear values shown \
             sRGB-encoded; roughness and metallic are the BRDF parameters as grey. The background is black.",
        );
        report.figures(&figures, columns);
    }
}

/// The learned light beside the dataset's training light, both at the exposure of the reference.
fn light(
    report: &mut Report,
    run: &RunFolder,
    dataset: &Dataset,
    metrics: Option<&serde_json::Value>,
) -> Result<()> {
    let learned_path = run.path(RunLayout::ENVMAP);
    if !learned_path.is_file() {
        return Ok(());
    }
    let learned = EnvMap::load(&learned_path)?;
    let truth_path = dataset.root.join(GT_TRAIN_LIGHT);
    let truth = if truth_path.is_file() {
        Some(EnvMap::load(&truth_path)?)
    } else {
        None
    };
    let exposure = exposure_for(truth.as_ref().unwrap_or(&learned));
    write_preview(&learned, exposure, &run.path(RunLayout::LIGHT_PREVIEW))?;
    let psnr = metrics
        .and_then(|m| m["materials"]["envmap"]["psnr_aligned"].as_f64())
        .map(|p| format!(" (PSNR {p:.1} dB after per-channel scale)"))
        .unwrap_or_default();
    let mut figures = vec![Figure {
        src: RunLayout::LIGHT_PREVIEW.into(),
        caption: format!("learned light, {}{psnr}", RunLayout::ENVMAP),
    }];
    if let Some(truth) = &truth {
        write_preview(truth, exposure, &run.path(RunLayout::GT_LIGHT_PREVIEW))?;
        figures.push(Figure {
            src: RunLayout::GT_LIGHT_PREVIEW.into(),
            caption: format!("ground-truth training light, {GT_TRAIN_LIGHT}"),
        });
    }
    report.heading("Stage 3: environment light");
    report.paragraph(&format!(
        "Lat-long maps, zenith at the top, at one exposure (the {} map's mean radiance maps to 1), tone-mapped by \
         x / (1 + x).",
        if truth.is_some() { "ground-truth" } else { "learned" }
    ));
    report.figures(&figures, 2);
    Ok(())
}

/// The relit test views beside their ground truth, with each view's PSNR.
fn relighting(
    report: &mut Report,
    run: &RunFolder,
    names: &[&str],
    metrics: Option<&serde_json::Value>,
) {
    let relit = metrics.map(|m| &m["materials"]["relit"]);
    let view_psnr = |name: &str| {
        relit?["views"]
            .as_array()?
            .iter()
            .find(|v| v["frame"] == name)?["raw"]["psnr"]
            .as_f64()
    };
    let mut figures = Vec::new();
    for name in names {
        let file = |suffix: &str| format!("{}/{name}{suffix}.png", RunLayout::RELIT_RENDERS);
        if !run.path(&file("")).is_file() || !run.path(&file("_gt")).is_file() {
            continue;
        }
        let psnr = view_psnr(name)
            .map(|p| format!(", PSNR {p:.2} dB"))
            .unwrap_or_default();
        figures.push(Figure {
            src: file("_gt"),
            caption: format!("{name}: ground truth relit"),
        });
        figures.push(Figure {
            src: file(""),
            caption: format!("{name}: relit render{psnr}"),
        });
    }
    if figures.is_empty() {
        return;
    }
    report.heading("Relighting: the test views under a new light");
    let mut text = String::from("The learned materials under the dataset's relighting map");
    if let Some(relit) = relit {
        if let Some(map) = relit["envmap"].as_str() {
            text.push_str(&format!(" ({map})"));
        }
        if let (Some(raw), Some(aligned)) = (
            relit["mean_psnr"].as_f64(),
            relit["mean_psnr_albedo_aligned"].as_f64(),
        ) {
            text.push_str(&format!(
                ": mean PSNR {raw:.2} dB, {aligned:.2} dB with the albedo's per-channel scale aligned to the truth"
            ));
            if let Some(light) = relit["mean_psnr_light_aligned"].as_f64() {
                text.push_str(&format!(
                    ", {light:.2} dB with the light's per-channel scale removed from every material"
                ));
            }
        }
    }
    text.push_str(". sRGB, composited on black.");
    report.paragraph(&text);
    report.figures(&figures, 6);
}

/// The test render `<name><suffix>.png` as a figure, when it exists.
fn rendered_figure(run: &RunFolder, name: &str, suffix: &str, caption: &str) -> Option<Figure> {
    has_render(run, name, suffix).then(|| Figure {
        src: render_path(name, suffix),
        caption: format!("{name}: {caption}"),
    })
}

/// Whether the test render `<name><suffix>.png` exists.
fn has_render(run: &RunFolder, name: &str, suffix: &str) -> bool {
    run.path(&render_path(name, suffix)).is_file()
}

/// The test render `<name><suffix>.png` relative to the run folder.
fn render_path(name: &str, suffix: &str) -> String {
    format!("{}/{name}{suffix}.png", RunLayout::TEST_RENDERS)
}
