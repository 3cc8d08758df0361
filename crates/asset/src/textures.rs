//! Baked maps as 8-bit PNG files, in the colour spaces glTF prescribes: base colour and specular colour
//! sRGB-encoded, roughness, metalness and the tangent-space normal map linear.

use image::{ImageEncoder, codecs::png::PngEncoder};
use scene::colour::linear_to_srgb;

use crate::bake::MaterialMaps;

/// How a map's values become bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encoding {
    /// The sRGB curve (colours: glTF's base colour and `KHR_materials_specular`'s specular colour).
    Srgb,
    /// Value × 255 (data: roughness, metalness).
    Linear,
}

impl Encoding {
    /// The name `asset.json` gives this colour space.
    pub fn name(self) -> &'static str {
        match self {
            Self::Srgb => "srgb",
            Self::Linear => "linear",
        }
    }

    /// A value (clipped to [0, 1]) as an 8-bit code of this encoding.
    pub fn byte(self, v: f32) -> u8 {
        let v = v.clamp(0.0, 1.0);
        let encoded = match self {
            Self::Srgb => linear_to_srgb(v).clamp(0.0, 1.0),
            Self::Linear => v,
        };
        (encoded * 255.0).round() as u8
    }
}

/// PNG bytes of a square RGB map of `size` × `size` texels.
pub fn rgb_png(values: &[[f32; 3]], size: u32, encoding: Encoding) -> Result<Vec<u8>, String> {
    let bytes: Vec<u8> = values
        .iter()
        .flat_map(|px| px.map(|v| encoding.byte(v)))
        .collect();
    encode(&bytes, size, image::ExtendedColorType::Rgb8)
}

/// PNG bytes of a square grey map (linear).
pub fn grey_png(values: impl Iterator<Item = f32>, size: u32) -> Result<Vec<u8>, String> {
    let bytes: Vec<u8> = values.map(|v| Encoding::Linear.byte(v)).collect();
    encode(&bytes, size, image::ExtendedColorType::L8)
}

fn encode(bytes: &[u8], size: u32, colour: image::ExtendedColorType) -> Result<Vec<u8>, String> {
    let mut png = Vec::new();
    PngEncoder::new(&mut png)
        .write_image(bytes, size, size, colour)
        .map_err(|e| format!("cannot encode a {size}×{size} PNG: {e}"))?;
    Ok(png)
}

/// glTF's `metallicRoughnessTexture` of the maps: G = roughness, B = metalness, R = 0 (unused; nvdiffrec's `ks`
/// maps use the same layout).
pub fn metallic_roughness_rgb(maps: &MaterialMaps) -> Vec<[f32; 3]> {
    maps.roughness_metallic
        .iter()
        .map(|&[r, m]| [0.0, r, m])
        .collect()
}

/// glTF's `normalTexture` of the maps: the tangent-space normal (x, y, z) ∈ [−1, 1]³ stored as (x, y, z)/2 + ½
/// (encode with [`Encoding::Linear`]); the unperturbed normal is (0.5, 0.5, 1).
pub fn normal_rgb(maps: &MaterialMaps) -> Vec<[f32; 3]> {
    maps.normal
        .iter()
        .map(|n| n.map(|c| 0.5 * c + 0.5))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_round_trip_through_png_in_their_colour_space() {
        let values = vec![
            [0.0, 0.5, 1.0],
            [0.2, 0.04, 0.9],
            [1.5, -1.0, 0.25],
            [0.7; 3],
        ];
        let srgb = image::load_from_memory(&rgb_png(&values, 2, Encoding::Srgb).unwrap())
            .unwrap()
            .to_rgb8();
        let linear = image::load_from_memory(&rgb_png(&values, 2, Encoding::Linear).unwrap())
            .unwrap()
            .to_rgb8();
        assert_eq!(srgb.dimensions(), (2, 2));
        // Linear 0.5 is sRGB 0.735; values outside [0, 1] are clipped.
        assert_eq!(srgb.get_pixel(0, 0).0, [0, 188, 255]);
        assert_eq!(linear.get_pixel(0, 0).0, [0, 128, 255]);
        assert_eq!(linear.get_pixel(0, 1).0, [255, 0, 64]);
        let grey =
            image::load_from_memory(&grey_png([0.0, 0.25, 0.5, 1.0].into_iter(), 2).unwrap())
                .unwrap()
                .to_luma8();
        assert_eq!(grey.as_raw(), &[0, 64, 128, 255]);
    }
}
