//! Images and masks: decoding to linear RGB, encoding back, and box-filter downscaling.
//!
//! PNG and JPEG (8- or 16-bit) are sRGB-encoded and are converted to linear with [`crate::colour::srgb_to_linear`];
//! EXR and Radiance HDR are already linear. An alpha channel is returned as a [`Mask`].

use std::path::Path;

use image::{DynamicImage, ImageFormat, ImageReader};
use serde::{Deserialize, Serialize};

use crate::colour::{linear_to_srgb, srgb_to_linear};
use crate::error::{Result, SceneError, write_atomically};

/// Mask coverage above which a pixel counts as foreground (NeuS reads 8-bit masks as value > 127.5).
pub const MASK_FOREGROUND_THRESHOLD: f32 = 0.5;

/// How an input image's values were encoded; stage 1 trains on sRGB values for sRGB inputs and linear for HDR ones.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ColourSpace {
    /// 8/16-bit PNG or JPEG with the sRGB curve.
    Srgb,
    /// EXR or HDR, linear radiance.
    Linear,
}

/// A linear-RGB image: row-major, three f32 per pixel (`data[3·(y·width + x) + c]`).
#[derive(Clone, Debug, PartialEq)]
pub struct RgbImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major RGB values, linear.
    pub data: Vec<f32>,
}

/// A foreground mask: row-major coverage in [0, 1] (1 = object). Soft values come from anti-aliased alpha or from
/// downscaling; [`Mask::is_foreground`] thresholds at [`MASK_FOREGROUND_THRESHOLD`].
#[derive(Clone, Debug, PartialEq)]
pub struct Mask {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major coverage.
    pub data: Vec<f32>,
}

/// What [`read_image`] returns: the linear RGB, the alpha channel if the file had one, and the source encoding.
#[derive(Clone, Debug)]
pub struct DecodedImage {
    /// Linear RGB as the file stores it: straight for PNG, premultiplied for EXR (each format's convention).
    pub rgb: RgbImage,
    /// The alpha channel as coverage, when the file has one.
    pub alpha: Option<Mask>,
    /// How the file's values were encoded.
    pub colour_space: ColourSpace,
}

impl RgbImage {
    /// A black image.
    pub fn new(width: u32, height: u32) -> Self {
        Self {
            width,
            height,
            data: vec![0.0; 3 * width as usize * height as usize],
        }
    }

    /// The linear RGB at (x, y).
    pub fn pixel(&self, x: u32, y: u32) -> [f32; 3] {
        let i = 3 * (y as usize * self.width as usize + x as usize);
        [self.data[i], self.data[i + 1], self.data[i + 2]]
    }

    /// Sets the linear RGB at (x, y).
    pub fn set_pixel(&mut self, x: u32, y: u32, rgb: [f32; 3]) {
        let i = 3 * (y as usize * self.width as usize + x as usize);
        self.data[i..i + 3].copy_from_slice(&rgb);
    }

    /// Box-filters the image down by an integer factor in linear space (size floored).
    pub fn downscaled(&self, k: u32) -> Self {
        let (data, width, height) = box_downscale(&self.data, self.width, self.height, 3, k);
        Self {
            width,
            height,
            data,
        }
    }

    /// The straight colour of an image composited on black with coverage `mask`: c / m where m > 0, black
    /// where nothing is covered (the inverse of `composited(mask, [0, 0, 0])` wherever m > 0).
    pub fn uncomposited(&self, mask: &Mask) -> Self {
        let mut out = self.clone();
        for (px, &m) in out.data.chunks_exact_mut(3).zip(&mask.data) {
            for c in px.iter_mut() {
                *c = if m > 0.0 { *c / m } else { 0.0 };
            }
        }
        out
    }

    /// Composites over a constant background using `mask` as coverage: c·m + bg·(1 − m).
    pub fn composited(&self, mask: &Mask, background: [f32; 3]) -> Self {
        let mut out = self.clone();
        for (px, &m) in out.data.chunks_exact_mut(3).zip(&mask.data) {
            for (c, bg) in px.iter_mut().zip(background) {
                *c = *c * m + bg * (1.0 - m);
            }
        }
        out
    }
}

impl Mask {
    /// A mask of constant coverage.
    pub fn filled(width: u32, height: u32, coverage: f32) -> Self {
        Self {
            width,
            height,
            data: vec![coverage; width as usize * height as usize],
        }
    }

    /// Coverage at (x, y).
    pub fn coverage(&self, x: u32, y: u32) -> f32 {
        self.data[y as usize * self.width as usize + x as usize]
    }

    /// True when (x, y) is object rather than background.
    pub fn is_foreground(&self, x: u32, y: u32) -> bool {
        self.coverage(x, y) > MASK_FOREGROUND_THRESHOLD
    }

    /// Box-filters the coverage down by an integer factor (size floored).
    pub fn downscaled(&self, k: u32) -> Self {
        let (data, width, height) = box_downscale(&self.data, self.width, self.height, 1, k);
        Self {
            width,
            height,
            data,
        }
    }
}

/// Averages each k×k block of a row-major image with `channels` interleaved channels.
fn box_downscale(
    data: &[f32],
    width: u32,
    height: u32,
    channels: usize,
    k: u32,
) -> (Vec<f32>, u32, u32) {
    let (w, h) = (width / k, height / k);
    let k = k as usize;
    let inv = 1.0 / (k * k) as f32;
    let mut out = vec![0.0; w as usize * h as usize * channels];
    for (y, row) in out.chunks_exact_mut(w as usize * channels).enumerate() {
        for sy in y * k..y * k + k {
            let src = &data[sy * width as usize * channels..];
            for (x, px) in row.chunks_exact_mut(channels).enumerate() {
                for sx in x * k..x * k + k {
                    for (c, v) in px.iter_mut().enumerate() {
                        *v += src[sx * channels + c];
                    }
                }
            }
        }
    }
    out.iter_mut().for_each(|v| *v *= inv);
    (out, w, h)
}

/// Opens and decodes an image file of any supported format (guessed from its content).
fn decode(path: &Path) -> Result<(DynamicImage, ColourSpace)> {
    let reader = ImageReader::open(path)
        .map_err(|e| SceneError::new(path, format!("cannot open image: {e}")))?
        .with_guessed_format()
        .map_err(|e| SceneError::new(path, format!("cannot read image: {e}")))?;
    let space = match reader.format() {
        Some(ImageFormat::OpenExr | ImageFormat::Hdr) => ColourSpace::Linear,
        Some(_) => ColourSpace::Srgb,
        None => {
            return Err(SceneError::new(
                path,
                "not a recognised image format (PNG, JPEG, EXR or HDR)",
            ));
        }
    };
    let image = reader
        .decode()
        .map_err(|e| SceneError::new(path, format!("cannot decode image: {e}")))?;
    Ok((image, space))
}

/// Reads an image to linear RGB (plus its alpha channel as a mask when it has one).
pub fn read_image(path: &Path) -> Result<DecodedImage> {
    let (image, colour_space) = decode(path)?;
    let (width, height) = (image.width(), image.height());
    let has_alpha = image.color().has_alpha();
    let sixteen_bit = image.color().bytes_per_pixel() / image.color().channel_count() == 2;
    let (rgb, alpha) = match colour_space {
        ColourSpace::Linear => {
            let raw = image.into_rgba32f().into_raw();
            split_rgba(
                raw.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]]),
                has_alpha,
            )
        }
        ColourSpace::Srgb if sixteen_bit => {
            let raw = image.into_rgba16().into_raw();
            let unit = |v: u16| f32::from(v) / 65535.0;
            let texel = |p: &[u16]| {
                [
                    srgb_to_linear(unit(p[0])),
                    srgb_to_linear(unit(p[1])),
                    srgb_to_linear(unit(p[2])),
                    unit(p[3]),
                ]
            };
            split_rgba(raw.chunks_exact(4).map(texel), has_alpha)
        }
        ColourSpace::Srgb => {
            let lut: Vec<f32> = (0..=255u8)
                .map(|v| srgb_to_linear(f32::from(v) / 255.0))
                .collect();
            let raw = image.into_rgba8().into_raw();
            let texel = |p: &[u8]| {
                [
                    lut[p[0] as usize],
                    lut[p[1] as usize],
                    lut[p[2] as usize],
                    f32::from(p[3]) / 255.0,
                ]
            };
            split_rgba(raw.chunks_exact(4).map(texel), has_alpha)
        }
    };
    Ok(DecodedImage {
        rgb: RgbImage {
            width,
            height,
            data: rgb,
        },
        alpha: has_alpha.then_some(Mask {
            width,
            height,
            data: alpha,
        }),
        colour_space,
    })
}

/// Splits linear RGBA texels into an RGB buffer and (when `keep_alpha`) an alpha buffer.
fn split_rgba(texels: impl Iterator<Item = [f32; 4]>, keep_alpha: bool) -> (Vec<f32>, Vec<f32>) {
    let mut rgb = Vec::new();
    let mut alpha = Vec::new();
    for t in texels {
        rgb.extend_from_slice(&t[..3]);
        if keep_alpha {
            alpha.push(t[3]);
        }
    }
    (rgb, alpha)
}

/// Reads a mask file: its alpha channel when it has one that is not fully opaque, else channel 0 (white = object).
pub fn read_mask(path: &Path) -> Result<Mask> {
    let (image, _) = decode(path)?;
    let (width, height) = (image.width(), image.height());
    let rgba = image.into_rgba32f().into_raw();
    let alpha_used = rgba.chunks_exact(4).any(|px| px[3] < 1.0);
    let channel = if alpha_used { 3 } else { 0 };
    let data = rgba
        .chunks_exact(4)
        .map(|px| px[channel].clamp(0.0, 1.0))
        .collect();
    Ok(Mask {
        width,
        height,
        data,
    })
}

/// Reads only an image's size from its header.
pub fn image_size(path: &Path) -> Result<(u32, u32)> {
    image::image_dimensions(path)
        .map_err(|e| SceneError::new(path, format!("cannot read image size: {e}")))
}

/// The error for an image whose buffer length does not match its width and height.
fn mismatch(path: &Path) -> SceneError {
    SceneError::new(path, "image buffer does not match its size")
}

/// Writes an 8-bit sRGB PNG (values clipped to [0, 1]); with a mask it becomes the alpha channel.
pub fn write_png(path: &Path, image: &RgbImage, alpha: Option<&Mask>) -> Result<()> {
    let encode = |v: f32| (linear_to_srgb(v.clamp(0.0, 1.0)).clamp(0.0, 1.0) * 255.0).round() as u8;
    let to_byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    if let Some(mask) = alpha
        && (mask.width, mask.height) != (image.width, image.height)
    {
        return Err(SceneError::new(path, "alpha mask and image sizes differ"));
    }
    let dynamic = match alpha {
        Some(mask) => {
            let bytes = image
                .data
                .chunks_exact(3)
                .zip(&mask.data)
                .flat_map(|(px, &a)| [encode(px[0]), encode(px[1]), encode(px[2]), to_byte(a)])
                .collect();
            DynamicImage::ImageRgba8(
                image::RgbaImage::from_raw(image.width, image.height, bytes)
                    .ok_or_else(|| mismatch(path))?,
            )
        }
        None => {
            let bytes = image.data.iter().map(|&v| encode(v)).collect();
            DynamicImage::ImageRgb8(
                image::RgbImage::from_raw(image.width, image.height, bytes)
                    .ok_or_else(|| mismatch(path))?,
            )
        }
    };
    write_atomically(path, |tmp| {
        dynamic
            .save_with_format(tmp, ImageFormat::Png)
            .map_err(|e| e.to_string())
    })
}

/// Writes a linear float EXR.
pub fn write_exr(path: &Path, image: &RgbImage) -> Result<()> {
    let buffer = image::Rgb32FImage::from_raw(image.width, image.height, image.data.clone())
        .ok_or_else(|| mismatch(path))?;
    let dynamic = DynamicImage::ImageRgb32F(buffer);
    write_atomically(path, |tmp| {
        dynamic
            .save_with_format(tmp, ImageFormat::OpenExr)
            .map_err(|e| e.to_string())
    })
}

/// Writes a linear Radiance HDR (RGBE).
pub fn write_hdr(path: &Path, image: &RgbImage) -> Result<()> {
    let buffer = image::Rgb32FImage::from_raw(image.width, image.height, image.data.clone())
        .ok_or_else(|| mismatch(path))?;
    let dynamic = DynamicImage::ImageRgb32F(buffer);
    write_atomically(path, |tmp| {
        dynamic
            .save_with_format(tmp, ImageFormat::Hdr)
            .map_err(|e| e.to_string())
    })
}

/// Writes a mask as an 8-bit grey PNG (white = object).
pub fn write_mask_png(path: &Path, mask: &Mask) -> Result<()> {
    let bytes = mask
        .data
        .iter()
        .map(|&v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
        .collect();
    let buffer =
        image::GrayImage::from_raw(mask.width, mask.height, bytes).ok_or_else(|| mismatch(path))?;
    write_atomically(path, |tmp| {
        buffer
            .save_with_format(tmp, ImageFormat::Png)
            .map_err(|e| e.to_string())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gradient(width: u32, height: u32) -> RgbImage {
        let mut img = RgbImage::new(width, height);
        for y in 0..height {
            for x in 0..width {
                img.set_pixel(
                    x,
                    y,
                    [x as f32 / width as f32, y as f32 / height as f32, 0.25],
                );
            }
        }
        img
    }

    #[test]
    fn png_round_trip_is_within_one_srgb_code_and_alpha_survives() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.png");
        let img = gradient(8, 6);
        let mut mask = Mask::filled(8, 6, 1.0);
        mask.data[5] = 0.0;
        write_png(&path, &img, Some(&mask)).unwrap();
        let back = read_image(&path).unwrap();
        assert_eq!(back.colour_space, ColourSpace::Srgb);
        for (a, b) in img.data.iter().zip(&back.rgb.data) {
            assert!(
                (linear_to_srgb(*a) - linear_to_srgb(*b)).abs() <= 0.5 / 255.0 + 1e-6,
                "{a} vs {b}"
            );
        }
        assert_eq!(back.alpha.unwrap().data, mask.data);
        assert_eq!(read_mask(&path).unwrap().data, mask.data);
    }

    #[test]
    fn exr_round_trip_is_exact_and_linear() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.exr");
        let mut img = gradient(5, 4);
        img.data[0] = 7.5; // HDR values above 1 survive.
        write_exr(&path, &img).unwrap();
        let back = read_image(&path).unwrap();
        assert_eq!(back.colour_space, ColourSpace::Linear);
        assert_eq!(back.rgb.data, img.data);
    }

    #[test]
    fn hdr_round_trip_is_linear_within_rgbe_precision() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.hdr");
        let mut img = gradient(5, 4);
        img.data[3] = 12.0;
        write_hdr(&path, &img).unwrap();
        let back = read_image(&path).unwrap();
        assert_eq!(back.colour_space, ColourSpace::Linear);
        for (a, b) in img.data.iter().zip(&back.rgb.data) {
            // RGBE keeps 8 mantissa bits of the pixel's largest channel.
            assert!(
                (a - b).abs() <= 1.0 / 128.0 * 12.0_f32.max(*a),
                "{a} vs {b}"
            );
        }
    }

    #[test]
    fn sixteen_bit_png_decodes_through_the_srgb_curve() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("deep.png");
        let codes: Vec<u16> = vec![0, 1000, 32768, 65535, 20000, 50000];
        image::ImageBuffer::<image::Rgb<u16>, _>::from_raw(2, 1, codes.clone())
            .unwrap()
            .save(&path)
            .unwrap();
        let back = read_image(&path).unwrap();
        assert!(back.alpha.is_none());
        for (code, v) in codes.iter().zip(&back.rgb.data) {
            let expected = srgb_to_linear(f32::from(*code) / 65535.0);
            assert!(
                (v - expected).abs() < 1e-7,
                "code {code}: {v} vs {expected}"
            );
        }
    }

    #[test]
    fn box_downscale_averages_blocks_and_floors_the_size() {
        let img = gradient(9, 5);
        let small = img.downscaled(2);
        assert_eq!((small.width, small.height), (4, 2));
        let expected: f32 = (0..2)
            .flat_map(|y| (0..2).map(move |x| (x, y)))
            .map(|(x, y)| img.pixel(2 + x, 2 + y)[0])
            .sum::<f32>()
            / 4.0;
        assert!((small.pixel(1, 1)[0] - expected).abs() < 1e-7);
        let m = Mask {
            width: 2,
            height: 2,
            data: vec![1.0, 0.0, 0.0, 1.0],
        }
        .downscaled(2);
        assert_eq!(m.data, vec![0.5]);
    }

    #[test]
    fn truncated_png_is_an_error_naming_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("cut.png");
        write_png(&path, &gradient(32, 32), None).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
        let err = read_image(&path).unwrap_err().to_string();
        assert!(err.contains("cut.png") && err.contains("decode"), "{err}");
    }
}
