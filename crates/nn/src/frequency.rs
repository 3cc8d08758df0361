//! NeRF positional encoding with the layout of METHOD.md §0:
//! γ(p) = [p, sin(2⁰p), cos(2⁰p), …, sin(2^{L−1}p), cos(2^{L−1}p)], each block D wide, frequencies 2^k without π.

use rayon::prelude::*;

use crate::error::{NnError, Result};
use crate::real::Real;

/// Points per parallel task.
const CHUNK_POINTS: usize = 256;

/// The frequency encoding of D-dimensional points with L frequencies (output D·(1+2L) wide). No parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrequencyEncoding {
    input_dim: usize,
    n_freqs: usize,
}

impl FrequencyEncoding {
    /// Encoding of `input_dim`-wide points with `n_freqs` frequencies.
    pub fn new(input_dim: usize, n_freqs: usize) -> Result<Self> {
        if input_dim == 0 || n_freqs > 30 {
            return Err(NnError::Config(format!(
                "frequency encoding needs input width > 0 and at most 30 frequencies, got {input_dim} and {n_freqs}"
            )));
        }
        Ok(FrequencyEncoding { input_dim, n_freqs })
    }

    /// Input width D.
    pub fn input_dim(&self) -> usize {
        self.input_dim
    }

    /// Output width D·(1+2L).
    pub fn output_dim(&self) -> usize {
        self.input_dim * (1 + 2 * self.n_freqs)
    }

    /// Encodes `input` (`points × D`) into `output` (`points × D(1+2L)`).
    pub fn forward<T: Real>(&self, input: &[T], output: &mut [T]) {
        let (d, w) = (self.input_dim, self.output_dim());
        assert_eq!(
            input.len() / d * w,
            output.len(),
            "frequency encoding output length"
        );
        output
            .par_chunks_mut(CHUNK_POINTS * w)
            .zip(input.par_chunks(CHUNK_POINTS * d))
            .for_each(|(out, inp)| {
                for (o, x) in out.chunks_exact_mut(w).zip(inp.chunks_exact(d)) {
                    o[..d].copy_from_slice(x);
                    for (j, &xj) in x.iter().enumerate() {
                        // One sine and cosine per input, then the double-angle formulas: the library calls were
                        // most of this function's time, and each doubling only doubles the absolute error (test:
                        // `doubling_stays_within_the_bound_of_direct_evaluation`).
                        let (mut sin, mut cos) = (xj.sin(), xj.cos());
                        for k in 0..self.n_freqs {
                            let base = d * (1 + 2 * k);
                            o[base + j] = sin;
                            o[base + d + j] = cos;
                            (sin, cos) = ((sin + sin) * cos, (cos - sin) * (cos + sin));
                        }
                    }
                }
            });
    }

    /// Writes into `d_input` the gradient w.r.t. the input, given the forward's `output` (its sines and cosines
    /// are the derivatives) and the gradient w.r.t. it.
    pub fn backward<T: Real>(&self, output: &[T], d_output: &[T], d_input: &mut [T]) {
        let (d, w) = (self.input_dim, self.output_dim());
        assert_eq!(
            output.len(),
            d_output.len(),
            "frequency encoding gradient length"
        );
        assert_eq!(
            d_input.len() / d * w,
            output.len(),
            "frequency encoding input-gradient length"
        );
        d_input
            .par_chunks_mut(CHUNK_POINTS * d)
            .zip(
                output
                    .par_chunks(CHUNK_POINTS * w)
                    .zip(d_output.par_chunks(CHUNK_POINTS * w)),
            )
            .for_each(|(dx, (out, dout))| {
                for ((g, o), go) in dx
                    .chunks_exact_mut(d)
                    .zip(out.chunks_exact(w))
                    .zip(dout.chunks_exact(w))
                {
                    g.copy_from_slice(&go[..d]);
                    let mut freq = T::ONE;
                    for k in 0..self.n_freqs {
                        let base = d * (1 + 2 * k);
                        for (j, gj) in g.iter_mut().enumerate() {
                            let (s, c) = (base + j, base + d + j);
                            *gj += freq * (o[c] * go[s] - o[s] * go[c]);
                        }
                        freq = freq + freq;
                    }
                }
            });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doubling_stays_within_the_bound_of_direct_evaluation() {
        // Ten frequencies (the largest any preset uses), f32, inputs over the unit cube's range.
        let enc = FrequencyEncoding::new(1, 10).unwrap();
        let xs: Vec<f32> = (0..2001).map(|i| -1.0 + i as f32 * 1e-3).collect();
        let mut out = vec![0.0f32; xs.len() * enc.output_dim()];
        enc.forward(&xs, &mut out);
        let mut worst = [0.0f64; 10];
        for (x, o) in xs.iter().zip(out.chunks_exact(enc.output_dim())) {
            for (k, w) in worst.iter_mut().enumerate() {
                let arg = f64::from(*x) * f64::from(1u32 << k);
                let err = (f64::from(o[1 + 2 * k]) - arg.sin())
                    .abs()
                    .max((f64::from(o[2 + 2 * k]) - arg.cos()).abs());
                *w = w.max(err);
            }
        }
        // Rounding of f32 is 6e-8; after k doublings the error may reach about 2^k times that.
        for (k, &w) in worst.iter().enumerate() {
            assert!(
                w < 3e-7 * f64::from(1u32 << k),
                "frequency 2^{k}: worst error {w:e}"
            );
        }
    }
}
