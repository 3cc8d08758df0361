//! The stage-2 fields seen by stage 3 through its [`LightTransport`] seam: visibility is the learned V(x, ω) and
//! the indirect lobes are the decoded 24 SGs of I(x).
//!
//! Colour space: the lobes are handed over as stage 2 fitted them. With `stage2.indirect_space = "linear"` they
//! are linear light, which stage 3 adds to its linear direct light as it should; with `"stage1_output"` on sRGB
//! data they hold sRGB-encoded values and stage 3 adds them as if linear, which is the reference code's behaviour
//! (METHOD.md §5 item 2, parity). Converting a lobe's amplitude afterwards would not give the γ⁻¹ of the summed
//! radiance, so the choice is made where the targets are built (`stage2::targets`), not here.

use std::sync::Mutex;

use super::decode::{INDIRECT_RAW, RAW_PER_LOBE, decode_lobe};
use super::fields::{FieldWorkspace, Stage2Fields};
use crate::sg::Sg;
use crate::stage3::{INDIRECT_LOBES, LightTransport};

/// Buffers of one transport query, reused across calls.
#[derive(Default)]
struct TransportScratch {
    field: FieldWorkspace,
    raw: Vec<f32>,
}

/// Trained stage-2 fields as the light transport of stage 3.
pub struct Stage2Transport {
    /// The trained fields.
    pub fields: Stage2Fields,
    /// One workspace, locked per query: the fields' MLP passes parallelise internally.
    scratch: Mutex<TransportScratch>,
}

impl Stage2Transport {
    /// Wraps trained fields.
    pub fn new(fields: Stage2Fields) -> Self {
        Self {
            fields,
            scratch: Mutex::new(TransportScratch::default()),
        }
    }

    fn scratch(&self) -> std::sync::MutexGuard<'_, TransportScratch> {
        // A panic in another query leaves only stale buffers behind, which the next forward overwrites.
        self.scratch
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

impl LightTransport for Stage2Transport {
    fn visibility(&self, points: &[[f32; 3]], dirs: &[[f32; 3]], out: &mut [f32]) {
        if points.is_empty() {
            return;
        }
        let mut scratch = self.scratch();
        self.fields.visibility.forward(
            &self.fields.params,
            points.as_flattened(),
            dirs.as_flattened(),
            out,
            &mut scratch.field,
        );
    }

    fn visibility_fan(
        &self,
        points: &[[f32; 3]],
        dirs: &[[f32; 3]],
        keep: &[bool],
        out: &mut [f32],
    ) {
        if points.is_empty() || dirs.is_empty() {
            return;
        }
        let mut scratch = self.scratch();
        self.fields.visibility.forward_fan(
            &self.fields.params,
            points.as_flattened(),
            dirs.as_flattened(),
            keep,
            out,
            &mut scratch.field,
        );
    }

    fn indirect_lobes_per_point(&self) -> usize {
        INDIRECT_LOBES
    }

    fn indirect_lobes(&self, points: &[[f32; 3]], out: &mut [Sg<f32>]) {
        if points.is_empty() {
            return;
        }
        let mut guard = self.scratch();
        let scratch = &mut *guard;
        scratch.raw.resize(points.len() * INDIRECT_RAW, 0.0);
        self.fields.indirect.forward(
            &self.fields.params,
            points.as_flattened(),
            &mut scratch.raw,
            &mut scratch.field,
        );
        for (lobe, raw) in out.iter_mut().zip(scratch.raw.chunks_exact(RAW_PER_LOBE)) {
            *lobe = decode_lobe(raw);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::stage2::decode::decode_lobes;

    #[test]
    fn transport_answers_what_the_fields_compute() {
        let mut config = Config::preset("fast").unwrap().stage2;
        for f in [&mut config.visibility, &mut config.indirect] {
            f.hidden_width = 16;
            f.hash.log2_table = 10;
        }
        let transport = Stage2Transport::new(Stage2Fields::new(&config, 3).unwrap());
        let points = [[0.1f32, -0.2, 0.3], [0.4, 0.0, -0.5], [-0.3, 0.2, 0.1]];
        let dirs = [[0.0f32, 0.0, 1.0], [0.6, 0.8, 0.0], [0.0, -0.6, 0.8]];
        let fields = &transport.fields;
        let mut ws = FieldWorkspace::default();
        let mut expected = [0.0f32; 3];
        fields.visibility.forward(
            &fields.params,
            points.as_flattened(),
            dirs.as_flattened(),
            &mut expected,
            &mut ws,
        );
        let mut got = [0.0f32; 3];
        transport.visibility(&points, &dirs, &mut got);
        assert_eq!(got, expected);
        assert!(got.iter().all(|v| (0.0..=1.0).contains(v)), "{got:?}");

        // The fan (split first layer) against the per-pair query, with one pair dropped.
        let keep = [true, true, false, true, true, true, true, false, true];
        let mut fan = [-1.0f32; 9];
        transport.visibility_fan(&points, &dirs, &keep, &mut fan);
        for (k, (&v, &kept)) in fan.iter().zip(&keep).enumerate() {
            if !kept {
                assert_eq!(v, -1.0, "pair {k} was written");
                continue;
            }
            let mut one = [0.0f32];
            transport.visibility(&[points[k / 3]], &[dirs[k % 3]], &mut one);
            assert!(
                (v - one[0]).abs() < 1e-6,
                "pair {k}: fan {v}, pair {}",
                one[0]
            );
        }

        let mut raw = vec![0.0; points.len() * INDIRECT_RAW];
        fields
            .indirect
            .forward(&fields.params, points.as_flattened(), &mut raw, &mut ws);
        let mut lobes = vec![Sg::ZERO; points.len() * transport.indirect_lobes_per_point()];
        transport.indirect_lobes(&points, &mut lobes);
        assert_eq!(lobes.len(), 3 * 24);
        for (i, chunk) in raw.chunks_exact(INDIRECT_RAW).enumerate() {
            assert_eq!(&lobes[i * 24..(i + 1) * 24], decode_lobes(chunk).as_slice());
        }
        assert!(lobes.iter().all(|l| l.sharpness > 0.0
            && (l.axis.length() - 1.0).abs() < 1e-4
            && l.amplitude.to_array().iter().all(|&a| a >= 0.0)));
    }
}
