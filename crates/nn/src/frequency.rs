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
                    let mut freq = T::ONE;
                    for k in 0..self.n_freqs {
                        let base = d * (1 + 2 * k);
                        for (j, &xj) in x.iter().enumerate() {
                            o[base + j] = (xj * freq).sin();
                            o[base + d + j] = (xj * freq).cos();
                        }
                        freq = freq + freq;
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
