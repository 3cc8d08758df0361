//! Run-time choice of the instruction set, so one binary runs fast on any x86-64 and on aarch64.
//!
//! Hot code is written once as a generic kernel (`ChunkKernel::run`) with the register-block shape and the use of
//! fused multiply-add as const parameters. [`dispatch`] calls it through a wrapper compiled with the matching target
//! features, so the compiler vectorises the inlined loops for AVX-512, AVX2+FMA or the baseline.

use std::sync::OnceLock;

/// The instruction-set level kernels run with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// x86-64 with AVX-512 F/VL/BW/DQ and FMA.
    Avx512,
    /// x86-64 with AVX2 and FMA.
    Avx2,
    /// Anything else: SSE2 on x86-64, NEON on aarch64, scalar elsewhere.
    Baseline,
}

impl Isa {
    /// Short name for benchmark reports.
    pub fn name(self) -> &'static str {
        match self {
            Isa::Avx512 => "avx512",
            Isa::Avx2 => "avx2+fma",
            Isa::Baseline => "baseline",
        }
    }
}

/// The best instruction set this CPU supports (detected once).
pub fn current() -> Isa {
    static ISA: OnceLock<Isa> = OnceLock::new();
    *ISA.get_or_init(detect)
}

#[cfg(target_arch = "x86_64")]
fn detect() -> Isa {
    if is_x86_feature_detected!("avx512f")
        && is_x86_feature_detected!("avx2")
        && is_x86_feature_detected!("avx512vl")
        && is_x86_feature_detected!("avx512bw")
        && is_x86_feature_detected!("avx512dq")
        && is_x86_feature_detected!("fma")
    {
        Isa::Avx512
    } else if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
        Isa::Avx2
    } else {
        Isa::Baseline
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn detect() -> Isa {
    Isa::Baseline
}

/// A piece of work compiled once per instruction set.
///
/// `FMA`: fused multiply-add is an instruction (never pass true where it would become a library call).
/// `MR` × `NR`: the register block of the matrix kernels (rows × columns of accumulators).
pub trait ChunkKernel {
    /// Runs the work; implementations must be `#[inline(always)]` so they take the caller's target features.
    fn run<const FMA: bool, const MR: usize, const NR: usize>(&mut self);
}

/// Runs `kernel` with the best instruction set of this CPU.
#[inline]
pub fn dispatch<K: ChunkKernel>(kernel: &mut K) {
    dispatch_as(current(), kernel);
}

/// Runs `kernel` with `isa`, or with the best supported level below it (so tests and benchmarks can exercise
/// every path a CPU supports).
#[inline]
pub fn dispatch_as<K: ChunkKernel>(isa: Isa, kernel: &mut K) {
    let best = current();
    match (isa, best) {
        #[cfg(target_arch = "x86_64")]
        // SAFETY: `current()` verified AVX-512 (and with it AVX2 and FMA) at run time.
        (Isa::Avx512, Isa::Avx512) => unsafe { run_avx512(kernel) },
        #[cfg(target_arch = "x86_64")]
        // SAFETY: as above; every AVX-512 CPU detected here also has AVX2 and FMA.
        (Isa::Avx512 | Isa::Avx2, Isa::Avx512 | Isa::Avx2) => unsafe { run_avx2(kernel) },
        _ => run_baseline(kernel),
    }
}

/// Evaluates `$body` with the constant `$F` equal to the row width `$f` (features per hash-grid level, values per
/// table row) when it is 1, 2, 4 or 8, so that per-row loops have a constant trip count (they unroll, and short
/// row copies stop being `memcpy` calls); any other width gets `$F` = 0, meaning "read it at run time".
macro_rules! with_feature_count {
    ($f:expr, $F:ident => $body:expr) => {
        match $f {
            1 => {
                const $F: usize = 1;
                $body
            }
            2 => {
                const $F: usize = 2;
                $body
            }
            4 => {
                const $F: usize = 4;
                $body
            }
            8 => {
                const $F: usize = 8;
                $body
            }
            _ => {
                const $F: usize = 0;
                $body
            }
        }
    };
}
pub(crate) use with_feature_count;

/// Register-block width of the AVX-512 path; `gemm` recognises the instruction set by it.
pub const AVX512_NR: usize = 32;
/// Register-block width of the AVX2 path.
pub const AVX2_NR: usize = 16;

/// 8 rows × 32 columns = 16 zmm accumulators of the 32 registers.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl,avx512bw,avx512dq,avx2,fma")]
unsafe fn run_avx512<K: ChunkKernel>(kernel: &mut K) {
    kernel.run::<true, 8, AVX512_NR>();
}

/// 6 rows × 16 columns = 12 ymm accumulators of the 16 registers.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn run_avx2<K: ChunkKernel>(kernel: &mut K) {
    kernel.run::<true, 6, AVX2_NR>();
}

/// SSE2: 4 × 8 = 8 xmm accumulators; NEON (which has FMA): 8 × 8 = 16 of 32 registers.
fn run_baseline<K: ChunkKernel>(kernel: &mut K) {
    #[cfg(target_arch = "aarch64")]
    kernel.run::<true, 8, 8>();
    #[cfg(not(target_arch = "aarch64"))]
    kernel.run::<false, 4, 8>();
}
