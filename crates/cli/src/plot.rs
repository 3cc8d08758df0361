//! Line plots of training curves as PNG images, with numeric tick labels drawn from a tiny built-in bitmap font
//! (the report must not depend on fonts being installed). Titles and legends live in the HTML around the image.

use image::{Rgb, RgbImage};

/// One curve of a plot.
pub struct Series<'a> {
    /// (x, y) samples in drawing order; non-finite points are skipped.
    pub points: &'a [(f64, f64)],
    /// Line colour.
    pub colour: [u8; 3],
}

/// Axis scaling of the y axis.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum YScale {
    /// Linear y.
    Linear,
    /// Base-10 logarithmic y (values ≤ 0 are skipped).
    Log,
}

const MARGIN_LEFT: u32 = 70;
const MARGIN_BOTTOM: u32 = 28;
const MARGIN_TOP: u32 = 10;
const MARGIN_RIGHT: u32 = 16;
const GLYPH_SCALE: u32 = 2;
const TICKS: usize = 5;
const BACKGROUND: [u8; 3] = [255, 255, 255];
const AXIS: [u8; 3] = [60, 60, 60];
const GRID: [u8; 3] = [225, 225, 225];

/// Draws `series` into a `width`×`height` image.
pub fn line_plot(series: &[Series], width: u32, height: u32, y_scale: YScale) -> RgbImage {
    let mut img = RgbImage::from_pixel(width, height, Rgb(BACKGROUND));
    let transform_y = |y: f64| if y_scale == YScale::Log { y.log10() } else { y };
    let finite: Vec<(f64, f64)> = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|(x, y)| x.is_finite() && y.is_finite() && (y_scale == YScale::Linear || *y > 0.0))
        .map(|&(x, y)| (x, transform_y(y)))
        .collect();
    let plot_w = width.saturating_sub(MARGIN_LEFT + MARGIN_RIGHT).max(1) as f64;
    let plot_h = height.saturating_sub(MARGIN_TOP + MARGIN_BOTTOM).max(1) as f64;
    let (x_lo, x_hi) = padded_range(finite.iter().map(|p| p.0));
    let (y_lo, y_hi) = padded_range(finite.iter().map(|p| p.1));
    let to_px = |x: f64, y: f64| {
        (
            MARGIN_LEFT as f64 + (x - x_lo) / (x_hi - x_lo) * plot_w,
            MARGIN_TOP as f64 + (1.0 - (y - y_lo) / (y_hi - y_lo)) * plot_h,
        )
    };
    for i in 0..TICKS {
        let f = i as f64 / (TICKS - 1) as f64;
        let (gx, _) = to_px(x_lo + f * (x_hi - x_lo), y_lo);
        let (_, gy) = to_px(x_lo, y_lo + f * (y_hi - y_lo));
        draw_line(
            &mut img,
            (gx, MARGIN_TOP as f64),
            (gx, MARGIN_TOP as f64 + plot_h),
            GRID,
        );
        draw_line(
            &mut img,
            (MARGIN_LEFT as f64, gy),
            (MARGIN_LEFT as f64 + plot_w, gy),
            GRID,
        );
        let x_label = format_tick(x_lo + f * (x_hi - x_lo));
        let x_text_w = text_width(&x_label);
        draw_text(
            &mut img,
            &x_label,
            (gx as i64 - x_text_w as i64 / 2).max(0),
            (height - MARGIN_BOTTOM + 8) as i64,
        );
        let y_value = y_lo + f * (y_hi - y_lo);
        let y_label = format_tick(if y_scale == YScale::Log {
            10f64.powf(y_value)
        } else {
            y_value
        });
        let y_text_w = text_width(&y_label) as i64;
        draw_text(
            &mut img,
            &y_label,
            (MARGIN_LEFT as i64 - 6 - y_text_w).max(0),
            gy as i64 - 5,
        );
    }
    let origin = (MARGIN_LEFT as f64, MARGIN_TOP as f64 + plot_h);
    draw_line(
        &mut img,
        origin,
        (MARGIN_LEFT as f64 + plot_w, origin.1),
        AXIS,
    );
    draw_line(
        &mut img,
        origin,
        (MARGIN_LEFT as f64, MARGIN_TOP as f64),
        AXIS,
    );
    for s in series {
        let mut previous: Option<(f64, f64)> = None;
        for &(x, y) in s.points {
            if !x.is_finite() || !y.is_finite() || (y_scale == YScale::Log && y <= 0.0) {
                previous = None;
                continue;
            }
            let p = to_px(x, transform_y(y));
            if let Some(q) = previous {
                draw_line(&mut img, q, p, s.colour);
                draw_line(&mut img, (q.0, q.1 + 1.0), (p.0, p.1 + 1.0), s.colour);
            }
            previous = Some(p);
        }
    }
    img
}

/// The data range widened by 5% (and made non-empty), so curves do not sit on the frame.
fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
    (lo - 0.05 * span, hi + 0.05 * span)
}

/// A compact label: plain decimals for moderate magnitudes, scientific otherwise.
fn format_tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-2..1e5).contains(&a) {
        format!("{v:.1e}")
    } else if a >= 100.0 {
        format!("{v:.0}")
    } else if a >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}

/// Draws a 1-pixel line (DDA).
fn draw_line(img: &mut RgbImage, from: (f64, f64), to: (f64, f64), colour: [u8; 3]) {
    let steps = (to.0 - from.0)
        .abs()
        .max((to.1 - from.1).abs())
        .ceil()
        .max(1.0) as usize;
    for i in 0..=steps {
        let t = i as f64 / steps as f64;
        let (x, y) = (from.0 + t * (to.0 - from.0), from.1 + t * (to.1 - from.1));
        put(img, x.round() as i64, y.round() as i64, colour);
    }
}

fn put(img: &mut RgbImage, x: i64, y: i64, colour: [u8; 3]) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, Rgb(colour));
    }
}

/// 3×5 glyphs for the characters tick labels use; each row is 3 bits, most significant bit on the left.
fn glyph(c: char) -> Option<[u8; 5]> {
    Some(match c {
        '0' => [0b111, 0b101, 0b101, 0b101, 0b111],
        '1' => [0b010, 0b110, 0b010, 0b010, 0b111],
        '2' => [0b111, 0b001, 0b111, 0b100, 0b111],
        '3' => [0b111, 0b001, 0b111, 0b001, 0b111],
        '4' => [0b101, 0b101, 0b111, 0b001, 0b001],
        '5' => [0b111, 0b100, 0b111, 0b001, 0b111],
        '6' => [0b111, 0b100, 0b111, 0b101, 0b111],
        '7' => [0b111, 0b001, 0b010, 0b010, 0b010],
        '8' => [0b111, 0b101, 0b111, 0b101, 0b111],
        '9' => [0b111, 0b101, 0b111, 0b001, 0b111],
        '.' => [0b000, 0b000, 0b000, 0b000, 0b010],
        '-' => [0b000, 0b000, 0b111, 0b000, 0b000],
        '+' => [0b000, 0b010, 0b111, 0b010, 0b000],
        'e' => [0b000, 0b111, 0b111, 0b100, 0b111],
        _ => return None,
    })
}

fn text_width(text: &str) -> u32 {
    text.chars().count() as u32 * 4 * GLYPH_SCALE
}

fn draw_text(img: &mut RgbImage, text: &str, x0: i64, y0: i64) {
    for (i, c) in text.chars().enumerate() {
        let Some(rows) = glyph(c) else { continue };
        let gx = x0 + (i as u32 * 4 * GLYPH_SCALE) as i64;
        for (row, bits) in rows.iter().enumerate() {
            for col in 0..3 {
                if bits & (0b100 >> col) != 0 {
                    for dy in 0..GLYPH_SCALE {
                        for dx in 0..GLYPH_SCALE {
                            let x = gx + (col * GLYPH_SCALE + dx) as i64;
                            let y = y0 + (row as u32 * GLYPH_SCALE + dy) as i64;
                            put(img, x, y, AXIS);
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rising_line_goes_from_bottom_left_to_top_right() {
        let points: Vec<(f64, f64)> = (0..=100).map(|i| (i as f64, i as f64 * 0.5)).collect();
        let colour = [200, 30, 30];
        let img = line_plot(
            &[Series {
                points: &points,
                colour,
            }],
            400,
            300,
            YScale::Linear,
        );
        let red: Vec<(u32, u32)> = img
            .enumerate_pixels()
            .filter(|(_, _, p)| p.0 == colour)
            .map(|(x, y, _)| (x, y))
            .collect();
        assert!(red.len() > 300, "the curve is drawn: {} pixels", red.len());
        let leftmost = red.iter().min_by_key(|p| p.0).unwrap();
        let rightmost = red.iter().max_by_key(|p| p.0).unwrap();
        assert!(
            leftmost.1 > rightmost.1 + 150,
            "rising: {leftmost:?} → {rightmost:?}"
        );
        assert!(leftmost.0 >= MARGIN_LEFT && rightmost.0 < 400 - MARGIN_RIGHT + 1);
    }

    #[test]
    fn log_scale_skips_non_positive_values_and_ticks_format_compactly() {
        let points = [(0.0, 1.0), (1.0, 0.0), (2.0, 0.01)];
        let img = line_plot(
            &[Series {
                points: &points,
                colour: [0, 0, 255],
            }],
            200,
            120,
            YScale::Log,
        );
        assert_eq!(img.dimensions(), (200, 120));
        assert_eq!(format_tick(0.0), "0");
        assert_eq!(format_tick(2500.0), "2500");
        assert_eq!(format_tick(0.25), "0.250");
        assert_eq!(format_tick(3e-4), "3.0e-4");
    }
}
