//! The stage-2 companions of a rendered view: `_visibility.png`, the mean learned visibility over the sampled
//! hemisphere about the normal (ambient occlusion, grey), and `_indirect.png`, the indirect irradiance of the
//! learned SGs divided by π (the radiance a white Lambertian surface would reflect), sRGB-encoded.

use std::path::Path;

use anyhow::Result;
use glam::DVec2;
use neus::config::IndirectSpace;
use neus::sg::Sg;
use neus::sg::V3;
use neus::sg::hemisphere::{HorizonCosine, cosine_lobe_integral};
use neus::stage2::Stage2Transport;
use neus::stage2::sampler::sample_directions;
use neus::stage3::LightTransport;
use neus::surface::surface_points;
use pipeline::Trained;
use rand::SeedableRng;
use scene::colour::linear_to_srgb;
use scene::image::{ColourSpace, write_png};

use crate::images::display_image;

/// Hemisphere directions averaged per pixel for the ambient occlusion.
const AO_DIRECTIONS: usize = 32;
/// Seed of the ambient-occlusion directions (the same for every view, so images are reproducible).
const AO_SEED: u64 = 0x5EED_A0A0;

/// A run's trained stage-2 fields, ready to render.
pub struct Stage2Renderer {
    /// The fields, queried through stage 3's seam (visibility and the indirect lobes).
    transport: Stage2Transport,
    /// Whether the indirect values are linear (and need the sRGB curve for display).
    indirect_linear: bool,
}

impl Stage2Renderer {
    /// The run's stage-2 fields, or `None` when it has no stage-2 checkpoint.
    pub fn open(trained: &Trained) -> Result<Option<Self>> {
        let Some((config, fields)) = crate::stage2_run::load_fields(trained)? else {
            return Ok(None);
        };
        let indirect_linear = config.stage2.indirect_space == IndirectSpace::Linear
            || trained.volume_space() == ColourSpace::Linear;
        Ok(Some(Self {
            transport: Stage2Transport::new(fields),
            indirect_linear,
        }))
    }

    /// Renders frame `index` at full resolution and writes `<stem>_visibility.png` and `<stem>_indirect.png`.
    pub fn write_view(
        &self,
        trained: &Trained,
        index: usize,
        dir: &Path,
        stem: &str,
    ) -> Result<()> {
        let camera = trained.dataset.normalized_camera(index);
        let (w, h) = (camera.intrinsics.width, camera.intrinsics.height);
        let (mut origins, mut dirs) = (Vec::new(), Vec::new());
        for p in 0..w as usize * h as usize {
            let ray = camera.ray(DVec2::new((p % w as usize) as f64, (p / w as usize) as f64));
            origins.push(ray.origin.as_vec3().to_array());
            dirs.push(ray.direction.as_vec3().to_array());
        }
        let hits = surface_points(&trained.model, trained.grid.as_ref(), &origins, &dirs);
        let pixels: Vec<usize> = (0..hits.len()).filter(|&i| hits[i].is_some()).collect();
        let points: Vec<[f32; 3]> = pixels
            .iter()
            .map(|&i| hits[i].map_or([0.0; 3], |h| h.point))
            .collect();
        let normals: Vec<[f32; 3]> = pixels
            .iter()
            .map(|&i| hits[i].map_or([0.0; 3], |h| h.normal))
            .collect();
        let (occlusion, irradiance) = self.shade(&points, &normals);
        let mut grey = vec![[0.0f32; 3]; hits.len()];
        let mut indirect = vec![[0.0f32; 3]; hits.len()];
        for ((&p, v), e) in pixels.iter().zip(occlusion).zip(irradiance) {
            grey[p] = [v; 3];
            indirect[p] = if self.indirect_linear {
                e.map(linear_to_srgb)
            } else {
                e
            };
        }
        for (suffix, values) in [("visibility", grey), ("indirect", indirect)] {
            write_png(
                &dir.join(format!("{stem}_{suffix}.png")),
                &display_image(w, h, values.into_iter()),
                None,
            )?;
        }
        Ok(())
    }

    /// Mean V over [`AO_DIRECTIONS`] sampled directions, and E/π clipped to [0, 1], at each point.
    fn shade(&self, points: &[[f32; 3]], normals: &[[f32; 3]]) -> (Vec<f32>, Vec<[f32; 3]>) {
        let n = normals.len();
        let mut rng = rand_pcg::Pcg64::seed_from_u64(AO_SEED);
        let mut omega = Vec::with_capacity(n * AO_DIRECTIONS);
        for normal in normals {
            sample_directions(*normal, AO_DIRECTIONS, &mut rng, &mut omega);
        }
        let repeated: Vec<[f32; 3]> = points
            .iter()
            .flat_map(|&p| std::iter::repeat_n(p, AO_DIRECTIONS))
            .collect();
        let mut v = vec![0.0; n * AO_DIRECTIONS];
        self.transport.visibility(&repeated, &omega, &mut v);
        let occlusion = v
            .chunks_exact(AO_DIRECTIONS)
            .map(|c| c.iter().sum::<f32>() / AO_DIRECTIONS as f32)
            .collect();
        let per_point = self.transport.indirect_lobes_per_point();
        let mut lobes = vec![Sg::ZERO; n * per_point];
        self.transport.indirect_lobes(points, &mut lobes);
        let irradiance = lobes
            .chunks_exact(per_point)
            .zip(normals)
            .map(|(lobes, normal)| {
                let normal = V3::from_array(*normal);
                let e = lobes.iter().fold(V3::ZERO, |acc, lobe| {
                    acc + cosine_lobe_integral(normal, lobe, HorizonCosine::Clamped)
                });
                e.to_array()
                    .map(|c| (c / std::f32::consts::PI).clamp(0.0, 1.0))
            })
            .collect();
        (occlusion, irradiance)
    }
}
