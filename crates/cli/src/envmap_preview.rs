//! PNG previews of lat-long HDR environment maps for the report. Maps that are compared share one exposure, so a
//! light learned too bright looks too bright; Reinhard's x / (1 + x) then keeps the bright lobes' shape visible.

use std::path::Path;

use anyhow::Result;
use scene::envmap::EnvMap;
use scene::image::{RgbImage, write_png};

/// Rec. 709 luminance weights of linear RGB.
const LUMINANCE: [f32; 3] = [0.2126, 0.7152, 0.0722];

/// The exposure that maps the map's solid-angle-weighted mean luminance to 1 (1 for a black map).
pub fn exposure_for(map: &EnvMap) -> f32 {
    let (w, h) = (map.width as usize, map.height as usize);
    let (mut weighted, mut total) = (0.0f64, 0.0f64);
    for (row, pixels) in map.pixels.chunks_exact(w.max(1)).take(h).enumerate() {
        // Row `row` spans polar angles around (row + ½)·π/h; its solid angle is proportional to sin θ.
        let weight = (std::f64::consts::PI * (row as f64 + 0.5) / h as f64).sin();
        for p in pixels {
            let y: f32 = (0..3).map(|c| LUMINANCE[c] * p[c]).sum();
            weighted += weight * f64::from(y.max(0.0));
            total += weight;
        }
    }
    let mean = if total > 0.0 { weighted / total } else { 0.0 };
    if mean > 0.0 { (1.0 / mean) as f32 } else { 1.0 }
}

/// Writes `map` scaled by `exposure` and tone-mapped by x / (1 + x) as an sRGB PNG at `path`.
pub fn write_preview(map: &EnvMap, exposure: f32, path: &Path) -> Result<()> {
    let data = map
        .pixels
        .iter()
        .flat_map(|p| {
            p.map(|v| {
                let x = (v * exposure).max(0.0);
                x / (1.0 + x)
            })
        })
        .collect();
    let image = RgbImage {
        width: map.width,
        height: map.height,
        data,
    };
    write_png(path, &image, None)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exposure_brings_the_mean_luminance_to_one_and_the_preview_keeps_order() {
        let (width, height) = (8u32, 4u32);
        let pixels = vec![[2.0f32, 2.0, 2.0]; (width * height) as usize];
        let uniform = EnvMap {
            width,
            height,
            pixels,
        };
        assert!((exposure_for(&uniform) - 0.5).abs() < 1e-6);
        let black = EnvMap {
            width,
            height,
            pixels: vec![[0.0; 3]; (width * height) as usize],
        };
        assert_eq!(exposure_for(&black), 1.0);

        let mut pixels = vec![[1.0f32, 1.0, 1.0]; (width * height) as usize];
        pixels[0] = [30.0, 0.0, 0.0];
        let map = EnvMap {
            width,
            height,
            pixels,
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("env.png");
        write_preview(&map, 1.0, &path).unwrap();
        let png = image::open(&path).unwrap().to_rgb8();
        assert_eq!(png.dimensions(), (width, height));
        // 30 → 30/31 stays below white; 1 → ½ is sRGB 188; the red lobe has no green.
        assert_eq!(png.get_pixel(0, 0).0[1], 0);
        assert!(png.get_pixel(0, 0).0[0] > 250 && png.get_pixel(0, 0).0[0] < 255);
        assert_eq!(png.get_pixel(1, 0).0, [188; 3]);
    }
}
