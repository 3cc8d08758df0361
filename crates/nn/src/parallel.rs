//! Fixed work partitions, so results depend on the thread count but never on scheduling.

use crate::real::Real;
use rayon::prelude::*;

/// Values per task when reducing per-slab buffers.
const REDUCE_BLOCK: usize = 1 << 14;

/// Slabs per worker thread: more than one, so that work stealing evens out a thread that was preempted, at the
/// cost of one more gradient buffer per slab.
const SLABS_PER_THREAD: usize = 4;

/// Splits `n_chunks` chunks into consecutive slabs (a fixed number per thread): returns (chunks per slab, number
/// of slabs). The split depends only on the thread count, so the gradient sum order does too.
pub(crate) fn slab_layout(n_chunks: usize) -> (usize, usize) {
    let slabs = (SLABS_PER_THREAD * rayon::current_num_threads()).clamp(1, n_chunks.max(1));
    let per = n_chunks.div_ceil(slabs).max(1);
    (per, n_chunks.div_ceil(per))
}

/// out[i] = Σ_s parts[s][i], summed in slab order (a fixed-order reduction: bit-identical on every run).
pub(crate) fn sum_in_order<T: Real, P: Sync>(
    out: &mut [T],
    parts: &[P],
    get: impl Fn(&P) -> &[T] + Sync,
) {
    out.par_chunks_mut(REDUCE_BLOCK)
        .enumerate()
        .for_each(|(b, out)| {
            let start = b * REDUCE_BLOCK;
            out.iter_mut().for_each(|v| *v = T::ZERO);
            for part in parts {
                let part = &get(part)[start..start + out.len()];
                out.iter_mut().zip(part).for_each(|(o, p)| *o += *p);
            }
        });
}
