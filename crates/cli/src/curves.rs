//! The report's training curves: plots of a stage's JSON-lines log, written as PNG files into the run's `plots/`.

use anyhow::Result;
use pipeline::{RunFolder, RunLayout};

use crate::plot::{Series, YScale, line_plot};
use crate::report::Figure;

/// Size of each plot in pixels.
const PLOT_SIZE: (u32, u32) = (560, 300);
/// Colour of the first curve of a plot (a loss).
pub(crate) const LOSS_COLOUR: [u8; 3] = [200, 40, 40];
/// Colour of the second curve of a plot, or of a PSNR.
pub(crate) const PSNR_COLOUR: [u8; 3] = [30, 90, 200];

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
        let file = format!("{}/{}.png", RunLayout::PLOTS, plot.name);
        run.write_bytes(&file, &bytes)?;
        figures.push(Figure {
            src: file,
            caption: plot.caption.into(),
        });
    }
    Ok(Some(figures))
}
