//! Building the world-frame environment maps from their descriptions.

use glam::Vec3;
use scene::envmap::EnvMap;

use crate::SynthError;
use crate::desc::{EnvDesc, SkyDesc};

/// Width of the blend from horizon to ground, in cos φ.
const HORIZON_BLEND: f32 = 0.05;

/// The environment map an [`EnvDesc`] describes, rotation applied.
pub fn build_env_map(desc: &EnvDesc) -> Result<EnvMap, SynthError> {
    let (w, h) = (desc.width, (desc.width / 2).max(1));
    let map = if let Some(sky) = &desc.sky {
        EnvMap::from_fn(w, h, |d| sky_radiance(sky, d))
    } else if let Some(lobes) = &desc.sgs {
        EnvMap::from_fn(w, h, |d| {
            lobes.iter().fold([0.0; 3], |acc, l| {
                let axis = Vec3::from_array(l.axis).normalize_or(Vec3::Z);
                let g = (l.sharpness.abs() * (d.dot(axis) - 1.0)).exp();
                std::array::from_fn(|k| acc[k] + l.amplitude[k].abs() * g)
            })
        })
    } else if let Some(path) = &desc.exr {
        EnvMap::load(path)?
    } else if let Some(c) = desc.constant {
        EnvMap::from_fn(w, h, |_| c)
    } else {
        unreachable!("validated: one env source")
    };
    Ok(if desc.rotation_deg == 0.0 {
        map
    } else {
        map.rotated_about_z(desc.rotation_deg.to_radians())
    })
}

fn sky_radiance(sky: &SkyDesc, d: Vec3) -> [f32; 3] {
    let up = d.z.max(0.0).sqrt();
    let t = ((d.z + HORIZON_BLEND) / (2.0 * HORIZON_BLEND)).clamp(0.0, 1.0);
    let mut c: [f32; 3] = std::array::from_fn(|k| {
        let sky_part = sky.horizon[k] + (sky.zenith[k] - sky.horizon[k]) * up;
        sky.ground[k] + (sky_part - sky.ground[k]) * t
    });
    for sun in &sky.suns {
        let (el, az) = (sun.elevation_deg.to_radians(), sun.azimuth_deg.to_radians());
        let axis = Vec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
        let g = (sun.sharpness * (d.dot(axis) - 1.0)).exp();
        for (channel, peak) in c.iter_mut().zip(sun.radiance) {
            *channel += peak * g;
        }
    }
    c
}
