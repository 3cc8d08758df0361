//! Register-blocked matrix product C += A·B, the one kernel behind every linear layer's forward and backward.
//!
//! B and C are row-major with unit column stride (so rows of B load as vectors); A is read element by element
//! through arbitrary row and column strides, which serves the three products of a layer without any transposition
//! of activations: forward Y = X·Wᵀ (B = Wᵀ), input gradient dX = dY·W (B = W) and weight gradient dW = dYᵀ·X
//! (A = dY read column-wise, B = X).

#[cfg(target_arch = "x86_64")]
use crate::isa::{AVX2_NR, AVX512_NR};
use crate::real::Real;

/// Operand A: element (i, k) is `data[i * row_stride + k * col_stride]`.
#[derive(Clone, Copy)]
pub struct StridedA<'a, T> {
    /// Storage.
    pub data: &'a [T],
    /// Distance between rows.
    pub row_stride: usize,
    /// Distance between columns.
    pub col_stride: usize,
}

/// C[i][j] += Σ_k A(i,k)·B[k][j] for i < m, j < n, k < depth; `ldb` and `ldc` are the row strides of B and C.
///
/// Panics if a slice is too short for the given shape (a programming error inside this crate).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn gemm_acc<T: Real, const FMA: bool, const MR: usize, const NR: usize>(
    m: usize,
    n: usize,
    depth: usize,
    a: StridedA<'_, T>,
    b: &[T],
    ldb: usize,
    c: &mut [T],
    ldc: usize,
) {
    gemm::<T, FMA, MR, NR>(m, n, depth, a, b, ldb, c, ldc, None);
}

/// C[i][j] = bias[j] + Σ_k A(i,k)·B[k][j]: a linear layer's forward in one pass over C (no separate bias copy).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn gemm_bias<T: Real, const FMA: bool, const MR: usize, const NR: usize>(
    m: usize,
    n: usize,
    depth: usize,
    a: StridedA<'_, T>,
    b: &[T],
    ldb: usize,
    c: &mut [T],
    ldc: usize,
    bias: &[T],
) {
    assert!(bias.len() >= n);
    gemm::<T, FMA, MR, NR>(m, n, depth, a, b, ldb, c, ldc, Some(bias));
}

/// Accumulates into C, or overwrites it with `bias` + A·B.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn gemm<T: Real, const FMA: bool, const MR: usize, const NR: usize>(
    m: usize,
    n: usize,
    depth: usize,
    a: StridedA<'_, T>,
    b: &[T],
    ldb: usize,
    c: &mut [T],
    ldc: usize,
    bias: Option<&[T]>,
) {
    if m == 0 || n == 0 {
        return;
    }
    let bias = bias.map_or(std::ptr::null(), |b| b.as_ptr());
    if depth == 0 {
        // Nothing to multiply: only the bias (if any) is written.
        if !bias.is_null() {
            for row in c.chunks_mut(ldc).take(m) {
                // SAFETY: gemm_bias checked bias.len() >= n.
                row[..n]
                    .iter_mut()
                    .enumerate()
                    .for_each(|(j, v)| *v = unsafe { *bias.add(j) });
            }
        }
        return;
    }
    assert!((m - 1) * a.row_stride + (depth - 1) * a.col_stride < a.data.len());
    assert!((depth - 1) * ldb + n <= b.len() && n <= ldb);
    assert!((m - 1) * ldc + n <= c.len() && n <= ldc);
    let mut i = 0;
    while i + MR <= m {
        // SAFETY: the asserts above bound every index the panel touches.
        unsafe { row_panel::<T, FMA, MR, NR>(i, n, depth, a, b, ldb, c, ldc, bias) };
        i += MR;
    }
    while i < m {
        // SAFETY: as above.
        unsafe { row_panel::<T, FMA, 1, NR>(i, n, depth, a, b, ldb, c, ldc, bias) };
        i += 1;
    }
}

/// Widths of the column blocks used for what is left of a row after full `NR` blocks.
const TAIL_WIDTHS: [usize; 3] = [16, 8, 4];

/// All columns of the `R` rows starting at row `i0`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn row_panel<T: Real, const FMA: bool, const R: usize, const NR: usize>(
    i0: usize,
    n: usize,
    depth: usize,
    a: StridedA<'_, T>,
    b: &[T],
    ldb: usize,
    c: &mut [T],
    ldc: usize,
    bias: *const T,
) {
    let bias_at = |j: usize| {
        if bias.is_null() {
            bias
        } else {
            unsafe { bias.add(j) }
        }
    };
    let a_ptr = unsafe { a.data.as_ptr().add(i0 * a.row_stride) };
    let c_ptr = unsafe { c.as_mut_ptr().add(i0 * ldc) };
    let b_ptr = b.as_ptr();
    let (rs, cs) = (a.row_stride, a.col_stride);
    let mut j = 0;
    while j + NR <= n {
        unsafe {
            micro::<T, FMA, R, NR, NR>(
                depth,
                a_ptr,
                rs,
                cs,
                b_ptr.add(j),
                ldb,
                c_ptr.add(j),
                ldc,
                bias_at(j),
            )
        };
        j += NR;
    }
    for (w, width) in TAIL_WIDTHS.into_iter().enumerate() {
        while width < NR && j + width <= n {
            unsafe {
                match w {
                    0 => micro::<T, FMA, R, NR, 16>(
                        depth,
                        a_ptr,
                        rs,
                        cs,
                        b_ptr.add(j),
                        ldb,
                        c_ptr.add(j),
                        ldc,
                        bias_at(j),
                    ),
                    1 => micro::<T, FMA, R, NR, 8>(
                        depth,
                        a_ptr,
                        rs,
                        cs,
                        b_ptr.add(j),
                        ldb,
                        c_ptr.add(j),
                        ldc,
                        bias_at(j),
                    ),
                    _ => micro::<T, FMA, R, NR, 4>(
                        depth,
                        a_ptr,
                        rs,
                        cs,
                        b_ptr.add(j),
                        ldb,
                        c_ptr.add(j),
                        ldc,
                        bias_at(j),
                    ),
                }
            }
            j += width;
        }
    }
    while j < n {
        unsafe {
            micro::<T, FMA, R, NR, 1>(
                depth,
                a_ptr,
                rs,
                cs,
                b_ptr.add(j),
                ldb,
                c_ptr.add(j),
                ldc,
                bias_at(j),
            )
        };
        j += 1;
    }
}

/// The register block: `R` × `W` accumulators held across the whole depth, written once at the end (`NR` is the
/// instruction set's main block width). A non-null `bias` (W values) starts every row and C is overwritten;
/// otherwise the block is added to C.
#[inline(always)]
#[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
unsafe fn micro<T: Real, const FMA: bool, const R: usize, const NR: usize, const W: usize>(
    depth: usize,
    a: *const T,
    a_rs: usize,
    a_cs: usize,
    b: *const T,
    ldb: usize,
    c: *mut T,
    ldc: usize,
    bias: *const T,
) {
    #[cfg(target_arch = "x86_64")]
    if FMA && std::any::TypeId::of::<T>() == std::any::TypeId::of::<f32>() {
        let (a, b, c) = (a as *const f32, b as *const f32, c as *mut f32);
        // SAFETY: T is f32; NR identifies the instruction set `isa::dispatch` verified (see its constants).
        unsafe {
            match (NR, W) {
                (AVX512_NR, 32) => {
                    return x86::micro_avx512::<R, 2>(
                        depth,
                        a,
                        a_rs,
                        a_cs,
                        b,
                        ldb,
                        c,
                        ldc,
                        bias as *const f32,
                    );
                }
                (AVX512_NR, 16) => {
                    return x86::micro_avx512::<R, 1>(
                        depth,
                        a,
                        a_rs,
                        a_cs,
                        b,
                        ldb,
                        c,
                        ldc,
                        bias as *const f32,
                    );
                }
                (AVX2_NR, 16) => {
                    return x86::micro_avx2::<R, 2>(
                        depth,
                        a,
                        a_rs,
                        a_cs,
                        b,
                        ldb,
                        c,
                        ldc,
                        bias as *const f32,
                    );
                }
                (AVX2_NR, 8) => {
                    return x86::micro_avx2::<R, 1>(
                        depth,
                        a,
                        a_rs,
                        a_cs,
                        b,
                        ldb,
                        c,
                        ldc,
                        bias as *const f32,
                    );
                }
                _ => {}
            }
        }
    }
    // Portable block (f64, the baseline, and narrow tails): the compiler vectorises the inner loop.
    let mut acc = [[T::ZERO; W]; R];
    if !bias.is_null() {
        let b_init = unsafe { std::ptr::read_unaligned(bias as *const [T; W]) };
        acc.iter_mut().for_each(|row| *row = b_init);
    }
    for k in 0..depth {
        let b_row = unsafe { std::ptr::read_unaligned(b.add(k * ldb) as *const [T; W]) };
        let a_col = unsafe { a.add(k * a_cs) };
        for i in 0..R {
            let av = unsafe { *a_col.add(i * a_rs) };
            for jj in 0..W {
                acc[i][jj] = av.mul_add_opt::<FMA>(b_row[jj], acc[i][jj]);
            }
        }
    }
    for i in 0..R {
        let c_row = unsafe { c.add(i * ldc) };
        for jj in 0..W {
            unsafe {
                if bias.is_null() {
                    *c_row.add(jj) += acc[i][jj];
                } else {
                    *c_row.add(jj) = acc[i][jj];
                }
            }
        }
    }
}

/// Explicit SIMD register blocks for f32. Written with intrinsics because with plain arrays the compiler keeps
/// the accumulators in memory (a store per FMA, half speed).
#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::*;

    /// `R` rows × `V` zmm vectors of 16 columns.
    #[target_feature(enable = "avx512f,avx512vl,fma")]
    #[inline]
    #[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
    pub unsafe fn micro_avx512<const R: usize, const V: usize>(
        depth: usize,
        a: *const f32,
        a_rs: usize,
        a_cs: usize,
        b: *const f32,
        ldb: usize,
        c: *mut f32,
        ldc: usize,
        bias: *const f32,
    ) {
        unsafe {
            let mut acc = [[_mm512_setzero_ps(); V]; R];
            if !bias.is_null() {
                for v in 0..V {
                    let b_init = _mm512_loadu_ps(bias.add(16 * v));
                    acc.iter_mut().for_each(|row| row[v] = b_init);
                }
            }
            for k in 0..depth {
                let b_row = b.add(k * ldb);
                let mut bv = [_mm512_setzero_ps(); V];
                for v in 0..V {
                    bv[v] = _mm512_loadu_ps(b_row.add(16 * v));
                }
                let a_col = a.add(k * a_cs);
                for i in 0..R {
                    let av = _mm512_set1_ps(*a_col.add(i * a_rs));
                    for v in 0..V {
                        acc[i][v] = _mm512_fmadd_ps(av, bv[v], acc[i][v]);
                    }
                }
            }
            for i in 0..R {
                for v in 0..V {
                    let p = c.add(i * ldc + 16 * v);
                    if bias.is_null() {
                        _mm512_storeu_ps(p, _mm512_add_ps(_mm512_loadu_ps(p), acc[i][v]));
                    } else {
                        _mm512_storeu_ps(p, acc[i][v]);
                    }
                }
            }
        }
    }

    /// `R` rows × `V` ymm vectors of 8 columns.
    #[target_feature(enable = "avx2,fma")]
    #[inline]
    #[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
    pub unsafe fn micro_avx2<const R: usize, const V: usize>(
        depth: usize,
        a: *const f32,
        a_rs: usize,
        a_cs: usize,
        b: *const f32,
        ldb: usize,
        c: *mut f32,
        ldc: usize,
        bias: *const f32,
    ) {
        unsafe {
            let mut acc = [[_mm256_setzero_ps(); V]; R];
            if !bias.is_null() {
                for v in 0..V {
                    let b_init = _mm256_loadu_ps(bias.add(8 * v));
                    acc.iter_mut().for_each(|row| row[v] = b_init);
                }
            }
            for k in 0..depth {
                let b_row = b.add(k * ldb);
                let mut bv = [_mm256_setzero_ps(); V];
                for v in 0..V {
                    bv[v] = _mm256_loadu_ps(b_row.add(8 * v));
                }
                let a_col = a.add(k * a_cs);
                for i in 0..R {
                    let av = _mm256_set1_ps(*a_col.add(i * a_rs));
                    for v in 0..V {
                        acc[i][v] = _mm256_fmadd_ps(av, bv[v], acc[i][v]);
                    }
                }
            }
            for i in 0..R {
                for v in 0..V {
                    let p = c.add(i * ldc + 8 * v);
                    if bias.is_null() {
                        _mm256_storeu_ps(p, _mm256_add_ps(_mm256_loadu_ps(p), acc[i][v]));
                    } else {
                        _mm256_storeu_ps(p, acc[i][v]);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::isa::{ChunkKernel, Isa, dispatch_as};

    struct Case<'a> {
        m: usize,
        n: usize,
        depth: usize,
        a: &'a [f32],
        b: &'a [f32],
        c: &'a mut [f32],
        bias: Option<&'a [f32]>,
    }
    impl ChunkKernel for Case<'_> {
        #[inline(always)]
        fn run<const FMA: bool, const MR: usize, const NR: usize>(&mut self) {
            let a = StridedA {
                data: self.a,
                row_stride: 1,
                col_stride: self.m,
            };
            let (m, n, d) = (self.m, self.n, self.depth);
            match self.bias {
                None => gemm_acc::<f32, FMA, MR, NR>(m, n, d, a, self.b, n, self.c, n),
                Some(bias) => gemm_bias::<f32, FMA, MR, NR>(m, n, d, a, self.b, n, self.c, n, bias),
            }
        }
    }

    #[test]
    fn every_instruction_set_matches_naive_product_on_odd_shapes() {
        for isa in [Isa::Avx512, Isa::Avx2, Isa::Baseline] {
            for &(m, n, depth) in &[(1, 1, 1), (13, 39, 7), (64, 257, 33), (9, 217, 5)] {
                let a: Vec<f32> = (0..m * depth)
                    .map(|i| ((i * 37 % 17) as f32 - 8.0) / 8.0)
                    .collect();
                let b: Vec<f32> = (0..depth * n)
                    .map(|i| ((i * 11 % 23) as f32 - 11.0) / 11.0)
                    .collect();
                let bias: Vec<f32> = (0..n).map(|j| j as f32 * 0.25).collect();
                let mut c = vec![0.5f32; m * n];
                let (a, b) = (&a[..], &b[..]);
                dispatch_as(
                    isa,
                    &mut Case {
                        m,
                        n,
                        depth,
                        a,
                        b,
                        c: &mut c,
                        bias: None,
                    },
                );
                let mut c_bias = vec![f32::NAN; m * n];
                dispatch_as(
                    isa,
                    &mut Case {
                        m,
                        n,
                        depth,
                        a,
                        b,
                        c: &mut c_bias,
                        bias: Some(&bias),
                    },
                );
                for i in 0..m {
                    for j in 0..n {
                        let want: f64 = 0.5
                            + (0..depth)
                                .map(|k| a[k * m + i] as f64 * b[k * n + j] as f64)
                                .sum::<f64>();
                        let got = c[i * n + j] as f64;
                        assert!(
                            (got - want).abs() < 1e-4,
                            "{isa:?} ({m},{n},{depth}) at {i},{j}"
                        );
                        // Bias mode overwrites C (the NaN start) with bias + A·B.
                        let got_bias = (c_bias[i * n + j] - bias[j]) as f64 + 0.5;
                        assert!(
                            (got_bias - want).abs() < 1e-4,
                            "{isa:?} bias ({m},{n},{depth})"
                        );
                    }
                }
            }
        }
    }
}
