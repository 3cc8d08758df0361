//! Caller-owned memory of an MLP pass: what forward keeps for backward, and backward's per-task scratch.

use crate::real::Real;

/// Scratch of one backward task (a fixed run of consecutive chunks).
#[derive(Debug, Default)]
pub(crate) struct Slab<T> {
    /// Gradient of this task's points, in parameter layout (effective weights, before weight-norm chain rule).
    pub grad: Vec<T>,
    /// Gradient w.r.t. the current layer's outputs, `CHUNK_POINTS × width`.
    pub delta: Vec<T>,
    /// Gradient w.r.t. the current layer's inputs.
    pub delta_in: Vec<T>,
}

/// Everything an MLP forward keeps for its backward, plus backward's scratch. Create one per network and reuse it:
/// buffers grow on first use and are not reallocated in steady state.
#[derive(Debug, Default)]
pub struct MlpWorkspace<T> {
    /// Per layer `in × out`: effective weights transposed (and scaled on the skip layer), the forward's B operand.
    pub(crate) w_fwd: Vec<T>,
    /// Per layer `out × in`: effective weights (scaled), the input-gradient's B operand.
    pub(crate) w_bwd: Vec<T>,
    /// Per layer `out`: |v| of each weight-norm row.
    pub(crate) row_norm: Vec<T>,
    /// Post-activation outputs of every layer, chunk by chunk (`CHUNK_POINTS × Σ out` per chunk).
    pub(crate) acts: Vec<T>,
    /// Points of the last forward.
    pub(crate) batch: usize,
    pub(crate) slabs: Vec<Slab<T>>,
    /// Sum of the slabs' gradients, in fixed slab order.
    pub(crate) grad_sum: Vec<T>,
    /// [`crate::Mlp::forward_pairs`]: first-layer pre-activations of the left rows (bias included) and of the
    /// right rows, the kept pairs (i, j), and their outputs in that order.
    pub(crate) pair_left: Vec<T>,
    pub(crate) pair_right: Vec<T>,
    pub(crate) pairs: Vec<[u32; 2]>,
    pub(crate) pair_out: Vec<T>,
}

impl<T: Real> MlpWorkspace<T> {
    /// An empty workspace.
    pub fn new() -> Self {
        MlpWorkspace {
            w_fwd: Vec::new(),
            w_bwd: Vec::new(),
            row_norm: Vec::new(),
            acts: Vec::new(),
            batch: 0,
            slabs: Vec::new(),
            grad_sum: Vec::new(),
            pair_left: Vec::new(),
            pair_right: Vec::new(),
            pairs: Vec::new(),
            pair_out: Vec::new(),
        }
    }

    /// Points of the last forward pass.
    pub fn batch(&self) -> usize {
        self.batch
    }
}

/// Resizes `v` to `len` (new elements zero) without giving memory back.
pub(crate) fn ensure_len<T: Real>(v: &mut Vec<T>, len: usize) {
    if v.len() != len {
        v.resize(len, T::ZERO);
    }
}
