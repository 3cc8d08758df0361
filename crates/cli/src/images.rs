//! Rendering dataset views with a trained stage-1 model and writing them as PNG.
//!
//! Colours come out of the model in the loss's space (sRGB values for sRGB datasets, linear for EXR ones); normal,
//! diffuse, specular and opacity images are display values. Both are written as 8-bit sRGB PNG files.

use anyhow::{Context, Result};
use neus::occupancy::OccupancyGrid;
use neus::render::srgb::SurfaceCurve;
use neus::stage1::trace::TraceOptions;
use neus::stage1::{RenderedImage, Stage1Model, render_image};
use pipeline::RunFolder;
use scene::colour::srgb_to_linear;
use scene::dataset::Dataset;
use scene::image::{ColourSpace, RgbImage, write_png};

/// Width of validation renders during training (views are box-downscaled to about this).
pub const VALIDATION_WIDTH: u32 = 160;

/// Renders frame `index` of `dataset`, downscaled by an integer factor so it is at most `max_width` wide.
pub fn render_view(
    model: &Stage1Model,
    grid: Option<&OccupancyGrid>,
    dataset: &Dataset,
    index: usize,
    surface: bool,
    max_width: u32,
) -> RenderedImage {
    let camera = dataset.normalized_camera(index);
    let k = camera.intrinsics.width.div_ceil(max_width.max(1)).max(1);
    let camera = if k > 1 { camera.downscaled(k) } else { camera };
    let options = TraceOptions {
        anneal: 1.0,
        surface,
        curve: SurfaceCurve::from(dataset.colour_space),
    };
    render_image(model, grid, &camera, options)
}

/// The rendered colour as a linear image (decoding the sRGB values an sRGB dataset's model produces).
pub fn linear_colour(view: &RenderedImage, dataset: &Dataset) -> RgbImage {
    let decode = dataset.colour_space == ColourSpace::Srgb;
    let data = view
        .colour
        .iter()
        .flat_map(|c| {
            c.map(|v| {
                if decode {
                    srgb_to_linear(v.clamp(0.0, 1.0))
                } else {
                    v
                }
            })
        })
        .collect();
    RgbImage {
        width: view.width,
        height: view.height,
        data,
    }
}

/// An image that [`write_png`] (which sRGB-encodes) writes with exactly these display values.
pub fn display_image(width: u32, height: u32, display: impl Iterator<Item = [f32; 3]>) -> RgbImage {
    let data = display
        .flat_map(|c| c.map(|v| srgb_to_linear(v.clamp(0.0, 1.0))))
        .collect();
    RgbImage {
        width,
        height,
        data,
    }
}

/// Writes the colour image to `relative` in the run folder.
pub fn write_colour(
    run: &RunFolder,
    relative: &str,
    view: &RenderedImage,
    dataset: &Dataset,
) -> Result<()> {
    let path = run.path(relative);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    write_png(&path, &linear_colour(view, dataset), None)?;
    Ok(())
}

/// Writes `<stem>.png` and its `_normal`, `_diffuse`, `_specular` and `_opacity` companions into `dir`.
pub fn write_view_set(
    dir: &std::path::Path,
    stem: &str,
    view: &RenderedImage,
    dataset: &Dataset,
) -> Result<()> {
    let (w, h) = (view.width, view.height);
    write_png(
        &dir.join(format!("{stem}.png")),
        &linear_colour(view, dataset),
        None,
    )?;
    let normal = view.normal.iter().map(|n| n.map(|c| 0.5 * (c + 1.0)));
    write_png(
        &dir.join(format!("{stem}_normal.png")),
        &display_image(w, h, normal),
        None,
    )?;
    write_png(
        &dir.join(format!("{stem}_diffuse.png")),
        &display_image(w, h, view.diffuse.iter().copied()),
        None,
    )?;
    write_png(
        &dir.join(format!("{stem}_specular.png")),
        &display_image(w, h, view.specular.iter().copied()),
        None,
    )?;
    let opacity = view.opacity.iter().map(|&o| [o; 3]);
    write_png(
        &dir.join(format!("{stem}_opacity.png")),
        &display_image(w, h, opacity),
        None,
    )?;
    Ok(())
}
