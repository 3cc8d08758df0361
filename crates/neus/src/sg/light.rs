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

/// Decodes one lobe from its raw parameters: ξ = axis/|axis|, λ = |λ_raw|, μ = |μ_raw| (METHOD.md §3.2).
#[inline]
pub fn decode_lobe<T: Real>(raw: &[T; LOBE_LEN]) -> Sg<T> {
    let r = Sg::from_array(*raw);
    Sg::new(
        normalize(r.axis),
        r.sharpness.abs(),
        r.amplitude.map(Real::abs),
    )
}

/// Backward of [`decode_lobe`]: the raw-parameter gradient from the decoded lobe's adjoint.
#[inline]
pub fn decode_lobe_backward<T: Real>(raw: &[T; LOBE_LEN], d_lobe: &Sg<T>) -> [T; LOBE_LEN] {
    let r = Sg::from_array(*raw);
    let sign = r.amplitude.map(Real::abs_derivative);
    Sg::new(
        normalize_backward(r.axis, d_lobe.axis),
        d_lobe.sharpness * r.sharpness.abs_derivative(),
        d_lobe.amplitude.mul_elem(sign),
    )
    .to_array()
}

/// Decodes a flat raw buffer (7 numbers per lobe) into lobes.
pub fn decode_lobes<T: Real>(raw: &[T]) -> Vec<Sg<T>> {
    debug_assert_eq!(raw.len() % LOBE_LEN, 0);
    raw.chunks_exact(LOBE_LEN)
        .map(|c| decode_lobe(c.try_into().expect("chunk of seven")))
        .collect()
}

/// Backward of [`decode_lobes`]: adds the raw gradient of every lobe into `d_raw` (same layout as `raw`).
pub fn decode_lobes_backward<T: Real>(raw: &[T], d_lobes: &[Sg<T>], d_raw: &mut [T]) {
    debug_assert_eq!(raw.len(), d_lobes.len() * LOBE_LEN);
    debug_assert_eq!(raw.len(), d_raw.len());
    for ((r, d), out) in raw
        .chunks_exact(LOBE_LEN)
        .zip(d_lobes)
        .zip(d_raw.chunks_exact_mut(LOBE_LEN))
    {
        let g = decode_lobe_backward(r.try_into().expect("chunk of seven"), d);
        for (o, gi) in out.iter_mut().zip(g) {
            *o += gi;
        }
    }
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
/// Fibonacci sphere of num_lobes/2 points used twice. Returns 7 numbers per lobe (axis, λ, μ).
pub fn init_light_raw(num_lobes: usize, seed: u64) -> Result<Vec<f32>, SgError> {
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
    let energy = lobes
        .iter()
        .fold(V3::ZERO, |acc, p| acc + sphere_integral(&decode_lobe(p)));
    let axes = fibonacci_sphere(num_lobes / 2);
    for (k, p) in lobes.iter_mut().enumerate() {
        for (c, e) in [(4, energy.x), (5, energy.y), (6, energy.z)] {
            p[c] = p[c].abs() / e * INIT_TOTAL_ENERGY;
        }
        let axis = axes[k % axes.len()];
        p[..3].copy_from_slice(&axis.to_array());
    }
    Ok(lobes.iter().flatten().map(|&x| x as f32).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};

    #[test]
    fn init_has_the_energy_axes_and_sharpness_of_the_method() {
        let raw = init_light_raw(NUM_LIGHT_LOBES, 7).expect("valid count");
        assert_eq!(raw.len(), NUM_LIGHT_LOBES * LOBE_LEN);
        let lobes = decode_lobes(&raw);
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
        assert_eq!(
            init_light_raw(16, 3).expect("ok"),
            init_light_raw(16, 3).expect("ok")
        );
        assert_ne!(
            init_light_raw(16, 3).expect("ok"),
            init_light_raw(16, 4).expect("ok")
        );
        let err = init_light_raw(7, 0).expect_err("odd count");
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
    fn decode_backward_matches_finite_differences() {
        let raw = [0.4, -1.1, 0.3, -12.0, 0.5, -0.2, 0.9];
        let w = Sg::new(V3::new(0.3, 0.8, -0.5), 0.7, V3::new(-0.4, 1.2, 0.6));
        let loss = |l: Sg<f64>| {
            l.axis.dot(w.axis) + l.sharpness * w.sharpness + l.amplitude.dot(w.amplitude)
        };
        let analytic = decode_lobe_backward(&raw, &w);
        let numeric = central_diff(&raw, |p| loss(decode_lobe(p.try_into().expect("seven"))));
        assert_grad_close(&analytic, &numeric, 1e-7, "decode_lobe");
        let mut d_raw = [0.0; 7];
        decode_lobes_backward(&raw, &[w], &mut d_raw);
        assert_eq!(d_raw, analytic);
    }
}
