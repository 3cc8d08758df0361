//! Relighting: fit SG lobes to a user's lat-long HDR environment (optionally turned about the up axis) and shade
//! the trained materials under them, with visibility from the light transport.

use std::path::Path;

use scene::envmap::EnvMap;

use super::model::{RenderedPixels, Stage3Model};
use super::pixels::SurfacePixel;
use super::transport::LightTransport;
use crate::error::{NeusError, Result};
use crate::render::srgb::SurfaceCurve;
use crate::sg::Sg;
use crate::sg::fit::{FitOptions, fit_lobes};
use crate::sg::latlong::LatLongImage;

/// Fits `options.num_lobes` SG lobes to `map` turned by `rotation_degrees` about +z (the env-map up axis,
/// [`scene::envmap`]): a feature the original map shows in direction d appears in R_z(angle)·d.
pub fn fit_environment(
    map: &EnvMap,
    rotation_degrees: f32,
    options: &FitOptions,
) -> Result<Vec<Sg<f32>>> {
    let turned = if rotation_degrees == 0.0 {
        map.clone()
    } else {
        map.rotated_about_z(rotation_degrees.to_radians())
    };
    let image = LatLongImage::new(
        turned.width as usize,
        turned.height as usize,
        turned.pixels.iter().flatten().copied().collect(),
    )
    .and_then(|img| fit_lobes(&img, options))
    .map_err(|e| NeusError::Dataset(format!("environment map: {e}")))?;
    Ok(image)
}

/// Reads a lat-long HDR (EXR or Radiance HDR) from `path` and fits it as [`fit_environment`] does.
pub fn load_environment(
    path: &Path,
    rotation_degrees: f32,
    options: &FitOptions,
) -> Result<Vec<Sg<f32>>> {
    let map = EnvMap::load(path).map_err(|e| NeusError::Dataset(e.to_string()))?;
    fit_environment(&map, rotation_degrees, options)
        .map_err(|e| NeusError::Dataset(format!("{}: {e}", path.display())))
}

/// Shades `pixels` with the trained materials under `lights` (e.g. from [`load_environment`]) and the transport's
/// visibility, without the capture's indirect light; `curve` is the output colour space.
pub fn relight(
    model: &Stage3Model,
    pixels: &[SurfacePixel],
    lights: &[Sg<f32>],
    transport: &dyn LightTransport,
    curve: SurfaceCurve,
    seed: u64,
) -> RenderedPixels {
    model.render(
        pixels,
        lights,
        transport,
        &model.render_settings(curve, false, seed),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::V3;
    use crate::sg::lobe::eval_sum;

    #[test]
    fn rotation_turns_the_fitted_light_about_up() {
        // A bright spot on the horizon at +x; turned by 90° it must light +y.
        let spot = glam::Vec3::X;
        let map = EnvMap::from_fn(64, 32, |d| {
            let c = d.dot(spot);
            let v = 0.1 + 4.0 * (20.0 * (c - 1.0)).exp();
            [v, v, v]
        });
        let options = FitOptions::with_lobes(64);
        let fitted = fit_environment(&map, 90.0, &options).unwrap();
        let at = |d: V3<f32>| eval_sum(&fitted, d).x;
        assert!(at(V3::new(0.0, 1.0, 0.0)) > 5.0 * at(V3::new(1.0, 0.0, 0.0)));
        let straight = fit_environment(&map, 0.0, &options).unwrap();
        let a = eval_sum(&straight, V3::new(1.0, 0.0, 0.0)).x;
        // The 64-lobe fit (λ ≈ 10) blurs the λ = 20 spot, so its peak is lower than 4.1 but well above the floor.
        assert!((2.0..4.2).contains(&a), "fitted peak {a}");
    }

    #[test]
    fn unreadable_environment_names_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sky.exr");
        std::fs::write(&path, b"nope").unwrap();
        let err = load_environment(&path, 0.0, &FitOptions::default())
            .unwrap_err()
            .to_string();
        assert!(err.contains("sky.exr"), "{err}");
    }

    #[test]
    fn a_uniform_environment_gives_the_lambertian_irradiance() {
        // Under a constant radiance L with no occluder the diffuse radiance of a Lambertian surface is a·L. The
        // method's per-lobe visibility (METHOD.md §3.5) dims the lobes that straddle the horizon although the
        // hemispherical integral has already cut them, so the closed form comes out about 13% darker (a hard cut
        // by lobe axis gives 3% darker, signed cosines without visibility 1%); the bound below allows for that.
        use crate::config::Config;
        use crate::stage3::{SurfacePixel, Unoccluded};
        let config = Config::preset("fast").unwrap().stage3;
        let model = Stage3Model::new(&config, 4).unwrap();
        let map = EnvMap::from_fn(64, 32, |_| [0.5, 0.5, 0.5]);
        let lights = fit_environment(&map, 0.0, &FitOptions::default()).unwrap();
        let pixels: Vec<SurfacePixel> = [[0.0f32, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, -1.0, 0.0]]
            .iter()
            .map(|&n| SurfacePixel {
                point: n.map(|c| 0.5 * c),
                normal: n,
                view_dir: n,
                target_rgb: [0.0; 3],
                weight: 1.0,
            })
            .collect();
        let out = relight(
            &model,
            &pixels,
            &lights,
            &Unoccluded,
            SurfaceCurve::Linear,
            1,
        );
        for (i, (d, a)) in out.diffuse.iter().zip(&out.materials.albedo).enumerate() {
            for (c, (&diffuse, &albedo)) in d.iter().zip(a).enumerate() {
                let expected = 0.5 * albedo;
                assert!(
                    (0.8 * expected..expected).contains(&diffuse),
                    "pixel {i} channel {c}: diffuse {diffuse} vs a·L = {expected}"
                );
            }
        }
    }
}
