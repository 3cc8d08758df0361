//! The seam between stage 3 and the light-transport fields of stage 2: visibility V(x, ω) and the indirect SG
//! lobes per point (METHOD.md §2.1), seen through one narrow trait so stage 3 never depends on how they are built.

use crate::sg::Sg;

/// Indirect SG lobes per point of the stage-2 indirect field (METHOD.md §2.1).
pub const INDIRECT_LOBES: usize = 24;

/// What stage 3 needs from stage 2. Implementations must be deterministic and thread-safe (rayon calls them from
/// the trainer's thread; they may parallelise internally). All positions are in the normalised (unit-sphere) frame
/// and all directions are unit vectors in the same frame.
pub trait LightTransport: Sync {
    /// Visibility V(x_i, ω_i) ∈ [0, 1] of the pairs (`points[i]`, `dirs[i]`) into `out[i]`; ω points from the
    /// surface outwards (METHOD.md §2.1). The three slices have equal length.
    fn visibility(&self, points: &[[f32; 3]], dirs: &[[f32; 3]], out: &mut [f32]);

    /// Visibility of every point against a shared set of directions: for `keep[i·m + j]` (m = `dirs.len()`),
    /// `out[i·m + j]` = V(`points[i]`, `dirs[j]`); other entries are left as they are. The default gathers the
    /// kept pairs into one [`Self::visibility`] call; a field whose cost is mostly per point overrides it.
    fn visibility_fan(
        &self,
        points: &[[f32; 3]],
        dirs: &[[f32; 3]],
        keep: &[bool],
        out: &mut [f32],
    ) {
        let m = dirs.len();
        let (mut pair_points, mut pair_dirs) = (Vec::new(), Vec::new());
        for (k, _) in keep.iter().enumerate().filter(|(_, k)| **k) {
            pair_points.push(points[k / m]);
            pair_dirs.push(dirs[k % m]);
        }
        let mut values = vec![0.0; pair_points.len()];
        self.visibility(&pair_points, &pair_dirs, &mut values);
        for ((o, _), v) in out.iter_mut().zip(keep).filter(|(_, k)| **k).zip(values) {
            *o = v;
        }
    }

    /// Indirect lobes per point: [`INDIRECT_LOBES`] for the stage-2 field, 0 for none.
    fn indirect_lobes_per_point(&self) -> usize;

    /// Writes [`Self::indirect_lobes_per_point`] decoded lobes (unit axis, λ > 0, μ ≥ 0) per point into `out`,
    /// point-major. They are added to the direct light as they are: METHOD.md §5 item 2 (parity keeps the stage-2
    /// colour space) is the implementation's choice.
    fn indirect_lobes(&self, points: &[[f32; 3]], out: &mut [Sg<f32>]);
}

/// No occluders and no indirect light: V = 1 everywhere and zero indirect lobes (training before stage 2 exists,
/// or an ablation).
#[derive(Clone, Copy, Debug, Default)]
pub struct Unoccluded;

impl LightTransport for Unoccluded {
    fn visibility(&self, _points: &[[f32; 3]], _dirs: &[[f32; 3]], out: &mut [f32]) {
        out.iter_mut().for_each(|v| *v = 1.0);
    }

    fn indirect_lobes_per_point(&self) -> usize {
        0
    }

    fn indirect_lobes(&self, _points: &[[f32; 3]], out: &mut [Sg<f32>]) {
        debug_assert!(out.is_empty());
    }
}

/// Test doubles with known answers.
#[cfg(test)]
pub mod doubles {
    use super::*;

    /// An infinite occluding half-space below z = 0 seen from above: V = 1 for directions with ω_z > 0, else 0;
    /// and the same fixed indirect lobes at every point.
    #[derive(Clone, Debug, Default)]
    pub struct GroundPlane {
        /// Indirect lobes given to every point.
        pub indirect: Vec<Sg<f32>>,
    }

    impl LightTransport for GroundPlane {
        fn visibility(&self, _points: &[[f32; 3]], dirs: &[[f32; 3]], out: &mut [f32]) {
            for (o, d) in out.iter_mut().zip(dirs) {
                *o = if d[2] > 0.0 { 1.0 } else { 0.0 };
            }
        }

        fn indirect_lobes_per_point(&self) -> usize {
            self.indirect.len()
        }

        fn indirect_lobes(&self, points: &[[f32; 3]], out: &mut [Sg<f32>]) {
            for chunk in out
                .chunks_exact_mut(self.indirect.len().max(1))
                .take(points.len())
            {
                chunk.copy_from_slice(&self.indirect);
            }
        }
    }
}
