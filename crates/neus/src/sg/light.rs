//! The environment light of stage 3: M SG lobes stored as 7 raw parameters each, their decoding and the seeded
//! initialisation of METHOD.md §3.2.

use nn::Real;
use rand::{Rng, RngExt, SeedableRng};
use rand_pcg::Pcg64;

use super::SgError;
use super::integral::sphere_integral;
use super::lobe::{LOBE_LEN, Sg};
use super::vec3::{V3, normalize, normalize_backward};

/// Number of light lobes (METHOD.md §3.2).
pub const NUM_LIGHT_LOBES: usize = 128;
/// Initial sharpness λ = INIT_SHARPNESS_BASE + |INIT_SHARPNESS_SPREAD·N(0, 1)| (METHOD.md §3.2).
const INIT_SHARPNESS_BASE: f64 = 10.0;
/// See [`INIT_SHARPNESS_BASE`].
const INIT_SHARPNESS_SPREAD: f64 = 20.0;
/// Total initial energy per channel, 2π·0.8 = 1.6π (METHOD.md §3.2).
pub const INIT_TOTAL_ENERGY: f64 = 2.0 * std::f64::consts::PI * 0.8;
/// The Fibonacci-sphere azimuth step π(3 − √5), the golden angle (METHOD.md §3.2).
const GOLDEN_ANGLE: f64 = 2.399_963_229_728_653;

/// How a lobe's sharpness and amplitude are stored in its raw parameters (METHOD.md §3.2).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LightEncoding {
    /// The reference's λ = |λ_raw|, μ = |μ_raw|: an optimiser step moves them by a fixed amount, so with the
    /// light's learning rate of 5e-2 no lobe sharpens much beyond λ ≈ 100 or brightens by more than ≈ 75 in
    /// 1500 steps.
    #[default]
    Absolute,
    /// λ = exp(λ_raw), μ = exp(μ_raw): a step scales them by a fixed factor, so a lobe can narrow to a sun of a
    /// degree or two (λ in the thousands) and take its radiance within a few hundred steps.
    Logarithmic,
}

impl LightEncoding {
    /// The decoded value of a raw sharpness or amplitude.
    #[inline]
    fn decode<T: Real>(self, raw: T) -> T {
        match self {
            Self::Absolute => raw.abs(),
            Self::Logarithmic => raw.exp(),
        }
    }

    /// ∂(decoded)/∂raw at `raw`.
    #[inline]
    fn derivative<T: Real>(self, raw: T) -> T {
        match self {
            Self::Absolute => raw.abs_derivative(),
            Self::Logarithmic => raw.exp(),
        }
    }

    /// The raw value that decodes to `value` (> 0 for the logarithmic encoding; smaller values are clamped).
    fn encode(self, value: f64) -> f64 {
        match self {
            Self::Absolute => value,
            Self::Logarithmic => value.max(MIN_LOG_ENCODED).ln(),
        }
    }
}

/// The smallest sharpness or amplitude the logarithmic encoding starts from (ln = −23): an initial amplitude of
/// exactly 0 has no logarithm.
const MIN_LOG_ENCODED: f64 = 1e-10;

/// Decodes one lobe from its raw parameters: ξ = axis/|axis|, λ and μ per `encoding` (METHOD.md §3.2).
#[inline]
pub fn decode_lobe<T: Real>(raw: &[T; LOBE_LEN], encoding: LightEncoding) -> Sg<T> {
    let r = Sg::from_array(*raw);
    Sg::new(
        normalize(r.axis),
        encoding.decode(r.sharpness),
        r.amplitude.map(|a| encoding.decode(a)),
    )
}

/// Backward of [`decode_lobe`]: the raw-parameter gradient from the decoded lobe's adjoint.
#[inline]
pub fn decode_lobe_backward<T: Real>(
    raw: &[T; LOBE_LEN],
    encoding: LightEncoding,
    d_lobe: &Sg<T>,
) -> [T; LOBE_LEN] {
    let r = Sg::from_array(*raw);
    let slope = r.amplitude.map(|a| encoding.derivative(a));
    Sg::new(
        normalize_backward(r.axis, d_lobe.axis),
        d_lobe.sharpness * encoding.derivative(r.sharpness),
        d_lobe.amplitude.mul_elem(slope),
    )
    .to_array()
}

/// Decodes a flat raw buffer (7 numbers per lobe) into lobes.
pub fn decode_lobes<T: Real>(raw: &[T], encoding: LightEncoding) -> Vec<Sg<T>> {
    debug_assert_eq!(raw.len() % LOBE_LEN, 0);
    raw.chunks_exact(LOBE_LEN)
        .map(|c| decode_lobe(c.try_into().expect("chunk of seven"), encoding))
        .collect()
}

/// Backward of [`decode_lobes`]: adds the raw gradient of every lobe into `d_raw` (same layout as `raw`).
pub fn decode_lobes_backward<T: Real>(
    raw: &[T],
    encoding: LightEncoding,
    d_lobes: &[Sg<T>],
    d_raw: &mut [T],
) {
    debug_assert_eq!(raw.len(), d_lobes.len() * LOBE_LEN);
    debug_assert_eq!(raw.len(), d_raw.len());
    for ((r, d), out) in raw
        .chunks_exact(LOBE_LEN)
        .zip(d_lobes)
        .zip(d_raw.chunks_exact_mut(LOBE_LEN))
    {
        let g = decode_lobe_backward(r.try_into().expect("chunk of seven"), encoding, d);
        for (o, gi) in out.iter_mut().zip(g) {
            *o += gi;
        }
    }
}

/// The raw parameters that [`decode_lobes`] turns back into `lobes` (axes kept as they are), 7 numbers per lobe.
pub fn encode_lobes(lobes: &[Sg<f32>], encoding: LightEncoding) -> Vec<f32> {
    lobes
        .iter()
        .flat_map(|l| {
            let (a, m) = (l.axis.to_array(), l.amplitude.to_array());
            [a[0], a[1], a[2], l.sharpness, m[0], m[1], m[2]]
                .map(f64::from)
                .into_iter()
                .enumerate()
                .map(move |(i, v)| if i < 3 { v } else { encoding.encode(v) } as f32)
        })
        .collect()
}

/// N ≥ 2 points of the Fibonacci sphere of METHOD.md §3.2: y_i = 1 − 2i/(N − 1), r = √(1 − y²),
/// θ_i = i·π(3 − √5), point = (r cos θ, y, r sin θ).
pub fn fibonacci_sphere(n: usize) -> Vec<V3<f64>> {
    (0..n)
        .map(|i| {
            let y = 1.0 - 2.0 * i as f64 / (n - 1).max(1) as f64;
            let r = (1.0 - y * y).max(0.0).sqrt();
            let (s, c) = (i as f64 * GOLDEN_ANGLE).sin_cos();
            V3::new(r * c, y, r * s)
        })
        .collect()
}

/// One N(0, 1) draw by Box–Muller (rand 0.10 ships no normal distribution without an extra crate).
fn standard_normal(rng: &mut impl Rng) -> f64 {
    // 1 − U ∈ (0, 1] keeps the logarithm finite.
    let u1 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

/// The initial raw light of METHOD.md §3.2 for `num_lobes` (even, ≥ 4) lobes from `seed`: N(0, 1) draws, white
/// amplitudes, λ = 10 + |20·N(0, 1)|, amplitudes rescaled to a total energy of 1.6π per channel, and axes set to a
/// Fibonacci sphere of num_lobes/2 points used twice. Returns 7 numbers per lobe (axis, λ, μ), λ and μ stored
/// per `encoding` (the same light whatever the encoding).
pub fn init_light_raw(
    num_lobes: usize,
    seed: u64,
    encoding: LightEncoding,
) -> Result<Vec<f32>, SgError> {
    if num_lobes < 4 || num_lobes % 2 == 1 {
        return Err(SgError::LobeCount(num_lobes));
    }
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut lobes: Vec<[f64; LOBE_LEN]> = (0..num_lobes)
        .map(|_| std::array::from_fn(|_| standard_normal(&mut rng)))
        .collect();
    for p in &mut lobes {
        p[5] = p[4];
        p[6] = p[4];
        p[3] = INIT_SHARPNESS_BASE + (INIT_SHARPNESS_SPREAD * p[3]).abs();
    }
    let energy = lobes.iter().fold(V3::ZERO, |acc, p| {
        acc + sphere_integral(&decode_lobe(p, LightEncoding::Absolute))
    });
    let axes = fibonacci_sphere(num_lobes / 2);
    for (k, p) in lobes.iter_mut().enumerate() {
        for (c, e) in [(4, energy.x), (5, energy.y), (6, energy.z)] {
            p[c] = p[c].abs() / e * INIT_TOTAL_ENERGY;
        }
        let axis = axes[k % axes.len()];
        p[..3].copy_from_slice(&axis.to_array());
        for value in &mut p[3..] {
            *value = encoding.encode(*value);
        }
    }
    Ok(lobes.iter().flatten().map(|&x| x as f32).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};

    #[test]
    fn init_has_the_energy_axes_and_sharpness_of_the_method() {
        let raw = init_light_raw(NUM_LIGHT_LOBES, 7, LightEncoding::Absolute).expect("valid count");
        assert_eq!(raw.len(), NUM_LIGHT_LOBES * LOBE_LEN);
        let lobes = decode_lobes(&raw, LightEncoding::Absolute);
        let energy = lobes.iter().fold(V3::<f64>::ZERO, |acc, l| {
            let l64 = Sg::from_array(l.to_array().map(f64::from));
            acc + sphere_integral(&l64)
        });
        for e in energy.to_array() {
            assert!((e - INIT_TOTAL_ENERGY).abs() < 1e-4, "energy {e}");
        }
        let half = NUM_LIGHT_LOBES / 2;
        for k in 0..half {
            assert_eq!(lobes[k].axis, lobes[k + half].axis);
            assert!((lobes[k].axis.length() - 1.0).abs() < 1e-5);
        }
        assert!(lobes.iter().all(|l| l.sharpness >= 10.0
            && l.amplitude.x == l.amplitude.y
            && l.amplitude.y == l.amplitude.z));
        assert!((lobes[0].axis - V3::new(0.0, 1.0, 0.0)).length() < 1e-5);
    }

    #[test]
    fn init_is_deterministic_per_seed_and_rejects_odd_counts() {
        let init = |n, seed| init_light_raw(n, seed, LightEncoding::Absolute);
        assert_eq!(init(16, 3).expect("ok"), init(16, 3).expect("ok"));
        assert_ne!(init(16, 3).expect("ok"), init(16, 4).expect("ok"));
        let err = init(7, 0).expect_err("odd count");
        assert!(err.to_string().contains('7'), "{err}");
    }

    #[test]
    fn fibonacci_points_are_unit_and_spread_over_both_hemispheres() {
        let pts = fibonacci_sphere(64);
        assert!(pts.iter().all(|p| (p.length() - 1.0).abs() < 1e-12));
        let mean = pts.iter().fold(V3::ZERO, |a, &p| a + p) * (1.0 / 64.0);
        assert!(mean.length() < 0.05, "mean {mean:?}");
    }

    #[test]
    fn both_encodings_start_from_the_same_light() {
        let absolute = init_light_raw(32, 5, LightEncoding::Absolute).expect("ok");
        let log = init_light_raw(32, 5, LightEncoding::Logarithmic).expect("ok");
        let (a, b) = (
            decode_lobes(&absolute, LightEncoding::Absolute),
            decode_lobes(&log, LightEncoding::Logarithmic),
        );
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.axis, y.axis);
            assert!(
                (x.sharpness / y.sharpness - 1.0).abs() < 1e-5,
                "{x:?} {y:?}"
            );
            for (p, q) in x
                .amplitude
                .to_array()
                .into_iter()
                .zip(y.amplitude.to_array())
            {
                assert!((p - q).abs() <= 1e-5 * p.max(1e-6), "{p} {q}");
            }
        }
    }

    #[test]
    fn decode_backward_matches_finite_differences() {
        let raw = [0.4, -1.1, 0.3, -3.0, 0.5, -0.2, 0.9];
        let w = Sg::new(V3::new(0.3, 0.8, -0.5), 0.7, V3::new(-0.4, 1.2, 0.6));
        let loss = |l: Sg<f64>| {
            l.axis.dot(w.axis) + l.sharpness * w.sharpness + l.amplitude.dot(w.amplitude)
        };
        for encoding in [LightEncoding::Absolute, LightEncoding::Logarithmic] {
            let analytic = decode_lobe_backward(&raw, encoding, &w);
            let numeric = central_diff(&raw, |p| {
                loss(decode_lobe(p.try_into().expect("seven"), encoding))
            });
            assert_grad_close(&analytic, &numeric, 1e-7, "decode_lobe");
            let mut d_raw = [0.0; 7];
            decode_lobes_backward(&raw, encoding, &[w], &mut d_raw);
            assert_eq!(d_raw, analytic);
        }
    }

    #[test]
    fn encode_inverts_decode() {
        let lobes = [Sg::new(
            V3::new(0.0, 0.6, 0.8),
            1500.0,
            V3::new(3.0, 0.5, 0.02),
        )];
        for encoding in [LightEncoding::Absolute, LightEncoding::Logarithmic] {
            let back = decode_lobes(&encode_lobes(&lobes, encoding), encoding);
            assert!((back[0].axis - lobes[0].axis).length() < 1e-6);
            assert!((back[0].sharpness / 1500.0 - 1.0).abs() < 1e-5);
            let (p, q) = (back[0].amplitude.to_array(), lobes[0].amplitude.to_array());
            assert!(
                p.iter().zip(q).all(|(x, y)| (x / y - 1.0).abs() < 1e-5),
                "{p:?}"
            );
        }
    }
}
