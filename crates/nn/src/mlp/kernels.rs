//! MLP forward and backward, side by side. Work runs on chunks of `CHUNK_POINTS` points; backward gives each
//! thread a fixed run of chunks with its own gradient buffer and sums the buffers in a fixed order.

use rayon::prelude::*;

use super::workspace::{Slab, ensure_len};
use super::{CHUNK_POINTS, Layer, Mlp, MlpWorkspace};
use crate::gemm::{StridedA, gemm_acc, gemm_bias};
use crate::isa::{ChunkKernel, dispatch};
use crate::parallel::{slab_layout, sum_in_order};
use crate::real::Real;

/// Floor of a weight-norm row norm, so an all-zero direction gives a zero weight instead of NaN.
const MIN_ROW_NORM: f64 = 1e-12;

impl Mlp {
    /// Runs the network on `input` (`points × input_dim`), writing `output` (`points × output_dim`) and keeping
    /// in `ws` what [`Mlp::backward`] needs.
    pub fn forward<T: Real>(
        &self,
        params: &[T],
        input: &[T],
        output: &mut [T],
        ws: &mut MlpWorkspace<T>,
    ) {
        let (n_in, n_out) = (self.input_dim(), self.output_dim());
        let n = input.len() / n_in;
        assert_eq!(
            params.len(),
            self.param_count(),
            "MLP parameter buffer length"
        );
        assert_eq!(
            input.len(),
            n * n_in,
            "MLP input length is not a multiple of the input width"
        );
        assert_eq!(output.len(), n * n_out, "MLP output length");
        self.prepare_weights(params, ws);
        ensure_len(
            &mut ws.acts,
            n.div_ceil(CHUNK_POINTS) * CHUNK_POINTS * self.act_width,
        );
        ws.batch = n;
        let w_fwd = &ws.w_fwd;
        ws.acts
            .par_chunks_mut(CHUNK_POINTS * self.act_width)
            .zip(input.par_chunks(CHUNK_POINTS * n_in))
            .zip(output.par_chunks_mut(CHUNK_POINTS * n_out))
            .for_each(|((acts, x), y)| {
                dispatch(&mut ForwardChunk {
                    mlp: self,
                    params,
                    w_fwd,
                    first: FirstLayer::Input(x),
                    acts,
                    y,
                })
            });
    }

    /// The network on concat(left_i, right_j) for every pair (i, j) with `keep[i·m + j]`, where `left` is
    /// `n × split` and `right` is `m × (input_dim − split)`: writes pair (i, j)'s outputs to row i·m + j of
    /// `output` (`n·m × output_dim`) and leaves the rows of the other pairs as they were. Forward only: it keeps
    /// nothing for [`Mlp::backward`], and the network must have no skip layer (which would need the whole input).
    ///
    /// The first layer splits, W·[a; b] + c = (W_a·a + c) + W_b·b, so each half is multiplied once per row of
    /// its own and a pair costs one vector sum in place of the first layer's `input_dim × width` multiply-adds.
    /// For a fan of points × directions (stage 3's cone visibility) that is most of the first layer's work.
    #[allow(clippy::too_many_arguments)]
    pub fn forward_pairs<T: Real>(
        &self,
        params: &[T],
        left: &[T],
        right: &[T],
        split: usize,
        keep: &[bool],
        output: &mut [T],
        ws: &mut MlpWorkspace<T>,
    ) {
        let (n_x, n_out) = (self.input_dim(), self.output_dim());
        assert!(
            self.config().skip_layer.is_none(),
            "MLP forward_pairs: the network has a skip layer"
        );
        assert!(
            0 < split && split < n_x,
            "MLP forward_pairs: split {split} outside 1..{n_x}"
        );
        assert_eq!(
            params.len(),
            self.param_count(),
            "MLP parameter buffer length"
        );
        let (n, m) = (left.len() / split, right.len() / (n_x - split));
        assert_eq!(left.len(), n * split, "MLP forward_pairs: left length");
        assert_eq!(
            right.len(),
            m * (n_x - split),
            "MLP forward_pairs: right length"
        );
        assert_eq!(keep.len(), n * m, "MLP forward_pairs: keep length");
        assert_eq!(
            output.len(),
            n * m * n_out,
            "MLP forward_pairs: output length"
        );
        self.prepare_weights(params, ws);
        let first = &self.layers[0];
        let width = first.out_dim;
        let (w_left, w_right) =
            ws.w_fwd[first.eff..first.eff + n_x * width].split_at(split * width);
        let bias = &params[first.bias..first.bias + width];
        ensure_len(&mut ws.pair_left, n * width);
        ensure_len(&mut ws.pair_right, m * width);
        half_layer(left, split, w_left, Some(bias), width, &mut ws.pair_left);
        half_layer(right, n_x - split, w_right, None, width, &mut ws.pair_right);
        ws.pairs.clear();
        ws.pairs.extend(
            keep.iter()
                .enumerate()
                .filter(|(_, k)| **k)
                .map(|(p, _)| [(p / m) as u32, (p % m) as u32]),
        );
        let kept = ws.pairs.len();
        ensure_len(
            &mut ws.acts,
            kept.div_ceil(CHUNK_POINTS) * CHUNK_POINTS * self.act_width,
        );
        ensure_len(&mut ws.pair_out, kept * n_out);
        ws.batch = 0;
        let (w_fwd, pair_left, pair_right) = (&ws.w_fwd, &ws.pair_left, &ws.pair_right);
        ws.acts
            .par_chunks_mut(CHUNK_POINTS * self.act_width)
            .zip(ws.pairs.par_chunks(CHUNK_POINTS))
            .zip(ws.pair_out.par_chunks_mut(CHUNK_POINTS * n_out))
            .for_each(|((acts, pairs), y)| {
                dispatch(&mut ForwardChunk {
                    mlp: self,
                    params,
                    w_fwd,
                    first: FirstLayer::Pairs {
                        left: pair_left,
                        right: pair_right,
                        pairs,
                    },
                    acts,
                    y,
                })
            });
        for (&[i, j], y) in ws.pairs.iter().zip(ws.pair_out.chunks_exact(n_out)) {
            let row = i as usize * m + j as usize;
            output[row * n_out..(row + 1) * n_out].copy_from_slice(y);
        }
    }

    /// Back-propagates `d_output` (`points × output_dim`) through the last [`Mlp::forward`], which must have had
    /// the same `params` and `input`. Adds the parameter gradient to `grads` (so several calls accumulate, e.g.
    /// the four points of a finite-difference stencil) and, if given, overwrites `d_input` with the input gradient.
    pub fn backward<T: Real>(
        &self,
        params: &[T],
        input: &[T],
        d_output: &[T],
        grads: &mut [T],
        d_input: Option<&mut [T]>,
        ws: &mut MlpWorkspace<T>,
    ) {
        let (n_in, n_out) = (self.input_dim(), self.output_dim());
        let n = ws.batch;
        assert_eq!(
            input.len(),
            n * n_in,
            "MLP backward: input differs from the forward's"
        );
        assert_eq!(
            d_output.len(),
            n * n_out,
            "MLP backward: output gradient length"
        );
        assert_eq!(
            grads.len(),
            self.param_count(),
            "MLP backward: gradient buffer length"
        );
        if let Some(d) = &d_input {
            assert_eq!(d.len(), n * n_in, "MLP backward: input gradient length");
        }
        if n == 0 {
            return;
        }
        let n_chunks = n.div_ceil(CHUNK_POINTS);
        let (per_slab, n_slabs) = slab_layout(n_chunks);
        let MlpWorkspace {
            w_bwd,
            acts,
            slabs,
            grad_sum,
            row_norm,
            ..
        } = ws;
        if slabs.len() < n_slabs {
            slabs.resize_with(n_slabs, Slab::default);
        }
        for slab in slabs.iter_mut() {
            ensure_len(&mut slab.grad, self.param_count());
            ensure_len(&mut slab.delta, CHUNK_POINTS * self.max_width);
            ensure_len(&mut slab.delta_in, CHUNK_POINTS * self.max_width);
        }
        let block = CHUNK_POINTS * self.act_width;
        let run_slab = |s: usize, slab: &mut Slab<T>, mut d_in: Option<&mut [T]>| {
            slab.grad.iter_mut().for_each(|g| *g = T::ZERO);
            for c in s * per_slab..((s + 1) * per_slab).min(n_chunks) {
                let (r0, r1) = (c * CHUNK_POINTS, ((c + 1) * CHUNK_POINTS).min(n));
                let local = (c - s * per_slab) * CHUNK_POINTS;
                dispatch(&mut BackwardChunk {
                    mlp: self,
                    w_bwd,
                    acts: &acts[c * block..(c + 1) * block],
                    x: &input[r0 * n_in..r1 * n_in],
                    dy: &d_output[r0 * n_out..r1 * n_out],
                    dx: d_in
                        .as_deref_mut()
                        .map(|d| &mut d[local * n_in..(local + r1 - r0) * n_in]),
                    slab,
                });
            }
        };
        let slabs = &mut slabs[..n_slabs];
        match d_input {
            Some(d) => slabs
                .par_iter_mut()
                .zip(d.par_chunks_mut(per_slab * CHUNK_POINTS * n_in))
                .enumerate()
                .for_each(|(s, (slab, d))| run_slab(s, slab, Some(d))),
            None => slabs
                .par_iter_mut()
                .enumerate()
                .for_each(|(s, slab)| run_slab(s, slab, None)),
        }
        ensure_len(grad_sum, self.param_count());
        sum_in_order(grad_sum, slabs, |s| &s.grad);
        for layer in &self.layers {
            layer_param_grads(layer, params, row_norm, grad_sum, grads);
        }
    }

    /// Effective weights w = g·v/|v| (or v), scaled on the skip layer, in both layouts the kernels read.
    fn prepare_weights<T: Real>(&self, params: &[T], ws: &mut MlpWorkspace<T>) {
        let eff_len = self.layers.iter().map(|l| l.in_dim * l.out_dim).sum();
        ensure_len(&mut ws.w_fwd, eff_len);
        ensure_len(&mut ws.w_bwd, eff_len);
        ensure_len(&mut ws.row_norm, self.act_width);
        for layer in &self.layers {
            let (n_in, n_out) = (layer.in_dim, layer.out_dim);
            let norm_at = layer.act / CHUNK_POINTS;
            for o in 0..n_out {
                let v = &params[layer.weight + o * n_in..layer.weight + (o + 1) * n_in];
                let mut factor = T::from_f64(layer.scale);
                if let Some(g) = layer.gain {
                    let mut sq = T::ZERO;
                    v.iter().for_each(|x| sq += *x * *x);
                    let norm = sq.sqrt().max(T::from_f64(MIN_ROW_NORM));
                    ws.row_norm[norm_at + o] = norm;
                    factor = factor * params[g + o] / norm;
                }
                for (i, &vi) in v.iter().enumerate() {
                    let w = vi * factor;
                    ws.w_bwd[layer.eff + o * n_in + i] = w;
                    ws.w_fwd[layer.eff + i * n_out + o] = w;
                }
            }
        }
    }
}

/// Chain rule from the gradient of the effective (unscaled-input) weights to the stored parameters, added to
/// `grads`: w = s·g·v/|v| gives dL/dg = Σ dL/dw·v/|v| and dL/dv = g/|v|·(dL/dw − dL/dg·v/|v|).
fn layer_param_grads<T: Real>(
    layer: &Layer,
    params: &[T],
    row_norm: &[T],
    eff: &[T],
    grads: &mut [T],
) {
    let (n_in, n_out) = (layer.in_dim, layer.out_dim);
    let scale = T::from_f64(layer.scale);
    for o in 0..n_out {
        grads[layer.bias + o] += eff[layer.bias + o];
        let row = layer.weight + o * n_in..layer.weight + (o + 1) * n_in;
        match layer.gain {
            None => {
                for (g, e) in grads[row.clone()].iter_mut().zip(&eff[row]) {
                    *g += scale * *e;
                }
            }
            Some(gain_at) => {
                let norm = row_norm[layer.act / CHUNK_POINTS + o];
                let v = &params[row.clone()];
                let mut d_gain = T::ZERO;
                for (e, vi) in eff[row.clone()].iter().zip(v) {
                    d_gain += scale * *e * *vi;
                }
                d_gain = d_gain / norm;
                grads[gain_at + o] += d_gain;
                let f = params[gain_at + o] / norm;
                for ((g, e), vi) in grads[row.clone()].iter_mut().zip(&eff[row]).zip(v) {
                    *g += f * (scale * *e - d_gain * *vi / norm);
                }
            }
        }
    }
}

/// `y = x·w (+ bias)` for the rows of one input half of [`Mlp::forward_pairs`] (`x` is `rows × depth`, `w` is
/// `depth × width`), chunk by chunk in parallel.
fn half_layer<T: Real>(
    x: &[T],
    depth: usize,
    w: &[T],
    bias: Option<&[T]>,
    width: usize,
    y: &mut [T],
) {
    y.par_chunks_mut(CHUNK_POINTS * width)
        .zip(x.par_chunks(CHUNK_POINTS * depth))
        .for_each(|(y, x)| {
            dispatch(&mut HalfLayerChunk {
                x,
                depth,
                w,
                bias,
                width,
                y,
            })
        });
}

/// One chunk of [`half_layer`].
struct HalfLayerChunk<'a, T> {
    x: &'a [T],
    depth: usize,
    w: &'a [T],
    bias: Option<&'a [T]>,
    width: usize,
    y: &'a mut [T],
}

impl<T: Real> ChunkKernel for HalfLayerChunk<'_, T> {
    #[inline(always)]
    fn run<const FMA: bool, const MR: usize, const NR: usize>(&mut self) {
        let rows = self.x.len() / self.depth;
        let x = StridedA {
            data: self.x,
            row_stride: self.depth,
            col_stride: 1,
        };
        let (w, n) = (self.w, self.width);
        match self.bias {
            Some(bias) => {
                gemm_bias::<T, FMA, MR, NR>(rows, n, self.depth, x, w, n, self.y, n, bias)
            }
            None => {
                self.y.iter_mut().for_each(|v| *v = T::ZERO);
                gemm_acc::<T, FMA, MR, NR>(rows, n, self.depth, x, w, n, self.y, n)
            }
        }
    }
}

/// Where a forward chunk's first layer takes its input.
#[derive(Clone, Copy)]
enum FirstLayer<'a, T> {
    /// The chunk's rows of the network input (`rows × input_dim`).
    Input(&'a [T]),
    /// Pairs (i, j) whose first-layer pre-activation is `left[i] + right[j]` (rows `width` wide, the bias in
    /// `left`), from [`Mlp::forward_pairs`].
    Pairs {
        left: &'a [T],
        right: &'a [T],
        pairs: &'a [[u32; 2]],
    },
}

/// Forward of one chunk through every layer.
struct ForwardChunk<'a, T> {
    mlp: &'a Mlp,
    params: &'a [T],
    w_fwd: &'a [T],
    first: FirstLayer<'a, T>,
    acts: &'a mut [T],
    y: &'a mut [T],
}

impl<T: Real> ChunkKernel for ForwardChunk<'_, T> {
    #[inline(always)]
    fn run<const FMA: bool, const MR: usize, const NR: usize>(&mut self) {
        let mlp = self.mlp;
        let n_x = mlp.input_dim();
        let (input, rows): (&[T], usize) = match self.first {
            FirstLayer::Input(x) => (x, x.len() / n_x),
            FirstLayer::Pairs { pairs, .. } => (&[], pairs.len()),
        };
        let last = mlp.layers.len() - 1;
        for (l, layer) in mlp.layers.iter().enumerate() {
            let (n_in, n_out) = (layer.in_dim, layer.out_dim);
            let (done, rest) = self.acts.split_at_mut(layer.act);
            let y = &mut rest[..rows * n_out];
            let bias = &self.params[layer.bias..layer.bias + n_out];
            let w = &self.w_fwd[layer.eff..layer.eff + n_in * n_out];
            let x = StridedA {
                data: input,
                row_stride: n_x,
                col_stride: 1,
            };
            if l == 0 {
                match self.first {
                    FirstLayer::Input(_) => {
                        gemm_bias::<T, FMA, MR, NR>(rows, n_out, n_in, x, w, n_out, y, n_out, bias)
                    }
                    FirstLayer::Pairs { left, right, pairs } => {
                        for (y, &[i, j]) in y.chunks_exact_mut(n_out).zip(pairs) {
                            let (i, j) = (i as usize * n_out, j as usize * n_out);
                            for ((v, a), b) in y
                                .iter_mut()
                                .zip(&left[i..i + n_out])
                                .zip(&right[j..j + n_out])
                            {
                                *v = *a + *b;
                            }
                        }
                    }
                }
            } else {
                let prev = &mlp.layers[l - 1];
                let h = StridedA {
                    data: &done[prev.act..],
                    row_stride: prev.out_dim,
                    col_stride: 1,
                };
                let split = layer.hidden_in * n_out;
                gemm_bias::<T, FMA, MR, NR>(
                    rows,
                    n_out,
                    layer.hidden_in,
                    h,
                    &w[..split],
                    n_out,
                    y,
                    n_out,
                    bias,
                );
                if n_in > layer.hidden_in {
                    gemm_acc::<T, FMA, MR, NR>(rows, n_out, n_x, x, &w[split..], n_out, y, n_out);
                }
            }
            let act = if l == last {
                mlp.config().output_activation
            } else {
                mlp.config().hidden_activation
            };
            act.forward_in_place::<T, FMA>(y);
            if l == last {
                self.y.copy_from_slice(y);
            }
        }
    }
}

/// Backward of one chunk through every layer, accumulating into its slab's gradient.
struct BackwardChunk<'a, T> {
    mlp: &'a Mlp,
    w_bwd: &'a [T],
    acts: &'a [T],
    x: &'a [T],
    dy: &'a [T],
    dx: Option<&'a mut [T]>,
    slab: &'a mut Slab<T>,
}

impl<T: Real> ChunkKernel for BackwardChunk<'_, T> {
    #[inline(always)]
    fn run<const FMA: bool, const MR: usize, const NR: usize>(&mut self) {
        let mlp = self.mlp;
        let n_x = mlp.input_dim();
        let rows = self.x.len() / n_x;
        let layers = &mlp.layers;
        let Slab {
            grad,
            delta,
            delta_in,
        } = &mut *self.slab;
        let top = &layers[layers.len() - 1];
        delta[..rows * top.out_dim].copy_from_slice(self.dy);
        mlp.config().output_activation.backward_in_place(
            &self.acts[top.act..top.act + rows * top.out_dim],
            &mut delta[..rows * top.out_dim],
        );
        if let Some(dx) = self.dx.as_deref_mut() {
            dx.iter_mut().for_each(|v| *v = T::ZERO);
        }
        for l in (0..layers.len()).rev() {
            let layer = &layers[l];
            let (n_in, n_out) = (layer.in_dim, layer.out_dim);
            let d = &delta[..rows * n_out];
            // dW += dYᵀ·X (columns of dY as A's rows).
            let d_cols = StridedA {
                data: d,
                row_stride: 1,
                col_stride: n_out,
            };
            let gw = &mut grad[layer.weight..layer.weight + n_out * n_in];
            if l == 0 {
                gemm_acc::<T, FMA, MR, NR>(n_out, n_in, rows, d_cols, self.x, n_x, gw, n_in);
            } else {
                let prev = &layers[l - 1];
                let h = &self.acts[prev.act..prev.act + rows * prev.out_dim];
                gemm_acc::<T, FMA, MR, NR>(
                    n_out,
                    layer.hidden_in,
                    rows,
                    d_cols,
                    h,
                    prev.out_dim,
                    gw,
                    n_in,
                );
                if n_in > layer.hidden_in {
                    let gw_x = &mut gw[layer.hidden_in..];
                    gemm_acc::<T, FMA, MR, NR>(n_out, n_x, rows, d_cols, self.x, n_x, gw_x, n_in);
                }
            }
            let gb = &mut grad[layer.bias..layer.bias + n_out];
            for r in d.chunks_exact(n_out) {
                gb.iter_mut().zip(r).for_each(|(g, v)| *g += *v);
            }
            if l == 0 && self.dx.is_none() {
                break;
            }
            // dX = dY·W.
            let din = &mut delta_in[..rows * n_in];
            din.iter_mut().for_each(|v| *v = T::ZERO);
            let d_rows = StridedA {
                data: d,
                row_stride: n_out,
                col_stride: 1,
            };
            let w = &self.w_bwd[layer.eff..layer.eff + n_out * n_in];
            gemm_acc::<T, FMA, MR, NR>(rows, n_in, n_out, d_rows, w, n_in, din, n_in);
            if l == 0 {
                if let Some(dx) = self.dx.as_deref_mut() {
                    dx.iter_mut().zip(din.iter()).for_each(|(a, b)| *a += *b);
                }
                break;
            }
            let h_w = layer.hidden_in;
            if n_in > h_w {
                for r in 0..rows {
                    if let Some(dx) = self.dx.as_deref_mut() {
                        let src = &din[r * n_in + h_w..(r + 1) * n_in];
                        dx[r * n_x..(r + 1) * n_x]
                            .iter_mut()
                            .zip(src)
                            .for_each(|(a, b)| *a += *b);
                    }
                    delta[r * h_w..(r + 1) * h_w].copy_from_slice(&din[r * n_in..r * n_in + h_w]);
                }
            } else {
                std::mem::swap(delta, delta_in);
            }
            let prev = &layers[l - 1];
            mlp.config().hidden_activation.backward_in_place(
                &self.acts[prev.act..prev.act + rows * prev.out_dim],
                &mut delta[..rows * prev.out_dim],
            );
        }
    }
}
