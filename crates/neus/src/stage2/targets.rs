//! The training targets of stage 2 (METHOD.md §2.2), computed once from the frozen stage 1 for a pool of
//! (surface point, direction) pairs.
//!
//! Why a pool: a target costs a secondary-ray march (hundreds of SDF evaluations) while a field step costs two small
//! MLP passes, and the targets never change (stage 1 is frozen). Marching `pool_rays` camera rays once and drawing
//! batches from the pool reuses each target over several epochs; per-step marching would redo the same work every
//! epoch. The pool is a pure function of the seed, so a resumed run rebuilds exactly the same pool.
//!
//! Surface points: the first zero crossing of each camera ray (crate::surface), with the finite-difference normal.
//! Each gets [`DIRECTIONS_PER_POINT`] directions from the hemisphere sampler. The march starts
//! `start_offset_widths`/inv_s off the surface along the normal (not along ω, so grazing directions leave as much
//! room as steep ones): started on the surface, the NeuS density of the point's own surface would occlude it
//! (the reference starts at the surface, METHOD.md §5 item 8).

use rand::SeedableRng;

use super::march::march_secondary;
use super::sampler::{DIRECTIONS_PER_POINT, sample_directions};
use crate::config::{IndirectSpace, Stage2Config};
use crate::occupancy::OccupancyGrid;
use crate::stage1::rays::{RayBatch, TrainingRays};
use crate::surface::{RadianceProbe, SurfaceHit, TraceSettings, surface_points_of};
use scene::colour::srgb_to_linear;
use scene::image::ColourSpace;

/// Mixes into the seed for the pool's draws (distinct from the training steps' streams).
const POOL_SEED_MIX: u64 = 0xD1B5_4A32_D192_ED03;
/// Camera rays traced per chunk while building the pool.
const POOL_CHUNK_RAYS: usize = 4096;

/// (point, direction) pairs with their targets; directions come `DIRECTIONS_PER_POINT` per point.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TargetPool {
    /// Surface points.
    pub points: Vec<[f32; 3]>,
    /// Their unit normals.
    pub normals: Vec<[f32; 3]>,
    /// Secondary directions, `DIRECTIONS_PER_POINT` per point.
    pub dirs: Vec<[f32; 3]>,
    /// Visibility target per direction.
    pub visibility: Vec<f32>,
    /// Indirect radiance target per direction (in the configured colour space; 0 without a hit).
    pub indirect: Vec<[f32; 3]>,
}

impl TargetPool {
    /// Surface points in the pool.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the pool has no point.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Adds the targets of `hits`: directions drawn from `rng`, marched through `probe` (module docs).
    #[allow(clippy::too_many_arguments)]
    pub fn extend<P: RadianceProbe + ?Sized>(
        &mut self,
        probe: &mut P,
        grid: Option<&OccupancyGrid>,
        config: &Stage2Config,
        inv_s: f32,
        stage1_space: ColourSpace,
        hits: &[SurfaceHit],
        rng: &mut impl rand::Rng,
    ) {
        let offset = start_offset(config, inv_s);
        let first = self.dirs.len();
        let mut starts = Vec::with_capacity(hits.len() * DIRECTIONS_PER_POINT);
        for hit in hits {
            self.points.push(hit.point);
            self.normals.push(hit.normal);
            sample_directions(hit.normal, DIRECTIONS_PER_POINT, rng, &mut self.dirs);
            let start = [0, 1, 2].map(|a| hit.point[a] + offset * hit.normal[a]);
            starts.extend(std::iter::repeat_n(start, DIRECTIONS_PER_POINT));
        }
        let out = march_secondary(
            probe,
            grid,
            &config.march,
            inv_s,
            &starts,
            &self.dirs[first..],
        );
        self.visibility.extend_from_slice(&out.visibility);
        let to_linear =
            config.indirect_space == IndirectSpace::Linear && stage1_space == ColourSpace::Srgb;
        self.indirect.extend(
            out.radiance
                .iter()
                .map(|c| if to_linear { c.map(srgb_to_linear) } else { *c }),
        );
    }
}

/// How far off the surface, along the normal, secondary rays start (normalised units).
pub fn start_offset(config: &Stage2Config, inv_s: f32) -> f32 {
    config.march.start_offset_widths / inv_s
}

/// Builds the pool from `config.pool_rays` camera rays drawn from the training images, calling `progress(done,
/// total)` after every chunk of rays. `stage1_space` is the space of the probe's radiance (stage 1's volume colour,
/// [`crate::config::ColourConfig::volume_space`]).
#[allow(clippy::too_many_arguments)]
pub fn build_pool<P: RadianceProbe + ?Sized>(
    probe: &mut P,
    grid: Option<&OccupancyGrid>,
    rays: &TrainingRays,
    config: &Stage2Config,
    inv_s: f32,
    stage1_space: ColourSpace,
    seed: u64,
    mut progress: impl FnMut(usize, usize),
) -> TargetPool {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed ^ POOL_SEED_MIX);
    let mut pool = TargetPool::default();
    let mut batch = RayBatch::default();
    let total = config.pool_rays;
    let mut done = 0;
    while done < total {
        let count = POOL_CHUNK_RAYS.min(total - done);
        rays.sample(count, &mut rng, &mut batch);
        let hits: Vec<SurfaceHit> = surface_points_of(
            probe,
            grid,
            &batch.origins,
            &batch.dirs,
            &TraceSettings::default(),
        )
        .into_iter()
        .flatten()
        .collect();
        pool.extend(probe, grid, config, inv_s, stage1_space, &hits, &mut rng);
        done += count;
        progress(done, total);
    }
    pool
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::surface::testing::{SPHERE_COLOUR, SphereOnPlane};

    #[test]
    fn linear_space_decodes_srgb_targets_and_leaves_linear_ones() {
        let mut scene = SphereOnPlane::resting(0.3);
        // Plane points right beside the sphere: many directions hit it.
        let hits: Vec<SurfaceHit> = (0..16)
            .map(|k| SurfaceHit {
                t: 0.0,
                point: [
                    0.12 * (k as f32 * 0.4).cos(),
                    0.12 * (k as f32 * 0.4).sin(),
                    0.0,
                ],
                normal: [0.0, 0.0, 1.0],
            })
            .collect();
        let config = Config::preset("fast").unwrap().stage2;
        let pool_of = |space: IndirectSpace, stage1: ColourSpace, scene: &mut SphereOnPlane| {
            let mut c = config.clone();
            c.indirect_space = space;
            let mut pool = TargetPool::default();
            let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
            pool.extend(scene, None, &c, 800.0, stage1, &hits, &mut rng);
            pool
        };
        let raw = pool_of(IndirectSpace::Stage1Output, ColourSpace::Srgb, &mut scene);
        let linear = pool_of(IndirectSpace::Linear, ColourSpace::Srgb, &mut scene);
        let untouched = pool_of(IndirectSpace::Linear, ColourSpace::Linear, &mut scene);
        assert_eq!(raw.len(), 16);
        assert_eq!(raw.dirs.len(), 16 * DIRECTIONS_PER_POINT);
        assert_eq!(raw, untouched);
        let on_sphere: Vec<usize> = (0..raw.indirect.len())
            .filter(|&i| raw.indirect[i] == SPHERE_COLOUR)
            .collect();
        assert!(
            on_sphere.len() > 8,
            "{} directions hit the sphere",
            on_sphere.len()
        );
        for &i in &on_sphere {
            assert_eq!(linear.indirect[i], SPHERE_COLOUR.map(srgb_to_linear));
            assert!(raw.visibility[i] < 0.05, "{}", raw.visibility[i]);
        }
    }
}
