//! Per-lobe visibility of the direct light (METHOD.md §3.5), evaluated under stop-gradient.
//!
//! For each light lobe k, `per_lobe` directions are drawn in a cone about its axis ξ_k: polar angle
//! φ ~ U[0, φ_max,k] with φ_max,k = arccos(1 − 1.95·λ_min/λ_k) (λ_min over all lobes) and azimuth ~ U[0, 2π), in a
//! tangent frame built with the helper axis (0, 0, 1). The same directions serve every point of a batch and are
//! redrawn every step (METHOD.md §5 item 9). At point x with normal n:
//! v_kj = V(x, ω_kj) if n·ω_kj > 1e-6 else 0, and V_k = Σ_j v_kj w_kj / (Σ_j w_kj + 1e-6) with
//! w_kj = exp(λ_k(ω_kj·ξ_k − 1)). V_k then multiplies the lobe's amplitude.

use rand::{Rng, RngExt};

use super::transport::LightTransport;
use crate::sg::Sg;

/// The cone's polar extent factor: cos φ_max,k = 1 − CONE_SPREAD·λ_min/λ_k (METHOD.md §3.5).
const CONE_SPREAD: f64 = 1.95;
/// A sample counts only if n·ω exceeds this (METHOD.md §3.5).
const HORIZON_EPS: f32 = 1e-6;
/// Added to Σ_j w_kj (METHOD.md §3.5).
const WEIGHT_SUM_EPS: f64 = 1e-6;
/// The helper axis of the tangent frame (METHOD.md §3.5).
const HELPER_AXIS: [f64; 3] = [0.0, 0.0, 1.0];
/// Above this |ξ·helper| the frame would degenerate, so (1, 0, 0) is used instead; the cone's distribution is
/// symmetric about ξ, so the choice of frame does not change it.
const HELPER_PARALLEL: f64 = 0.999;
/// Points whose queries are gathered into one call of the transport: bounds the scratch memory (a few bytes per
/// pair) while keeping the per-direction work of each call, which is repeated per call, small beside the pairs'.
const POINTS_PER_QUERY: usize = 128;

/// The cone directions of one step and their normalised weights w_kj/(Σ_j w_kj + 1e-6).
#[derive(Clone, Debug, Default)]
pub struct ConeSamples {
    per_lobe: usize,
    dirs: Vec<[f32; 3]>,
    weights: Vec<f32>,
}

/// Reused buffers of [`ConeSamples::visibility`].
#[derive(Debug, Default)]
pub struct ConeScratch {
    /// Whether each (point, sample) pair lies above the point's horizon.
    keep: Vec<bool>,
    values: Vec<f32>,
}

impl ConeSamples {
    /// Draws `per_lobe` (≥ 1) directions for every lobe of `lights` (decoded lobes).
    pub fn draw(lights: &[Sg<f32>], per_lobe: usize, rng: &mut impl Rng) -> Self {
        let mut samples = Self::default();
        samples.redraw(lights, per_lobe, rng);
        samples
    }

    /// [`Self::draw`] into the existing buffers (the trainer redraws every step).
    pub fn redraw(&mut self, lights: &[Sg<f32>], per_lobe: usize, rng: &mut impl Rng) {
        let lambda_min = lights
            .iter()
            .map(|l| f64::from(l.sharpness))
            .fold(f64::INFINITY, f64::min);
        self.per_lobe = per_lobe;
        self.dirs.clear();
        self.weights.clear();
        for light in lights {
            let lambda = f64::from(light.sharpness);
            let axis = [light.axis.x, light.axis.y, light.axis.z].map(f64::from);
            let (u, v) = tangent_frame(axis);
            let cos_max =
                (1.0 - CONE_SPREAD * lambda_min / lambda.max(f64::MIN_POSITIVE)).clamp(-1.0, 1.0);
            let phi_max = cos_max.acos();
            let first = self.weights.len();
            let mut sum = WEIGHT_SUM_EPS;
            for _ in 0..per_lobe {
                let phi = rng.random::<f64>() * phi_max;
                let azimuth = rng.random::<f64>() * std::f64::consts::TAU;
                let (sp, cp) = phi.sin_cos();
                let (sa, ca) = azimuth.sin_cos();
                let d = [0, 1, 2].map(|i| (u[i] * ca * sp + v[i] * sa * sp + axis[i] * cp) as f32);
                self.dirs.push(d);
                let w = (lambda * (cp - 1.0)).exp();
                sum += w;
                self.weights.push(w as f32);
            }
            let inv = (1.0 / sum) as f32;
            self.weights[first..].iter_mut().for_each(|w| *w *= inv);
        }
    }

    /// Number of lobes the samples were drawn for.
    pub fn lobes(&self) -> usize {
        self.dirs.len() / self.per_lobe.max(1)
    }

    /// The directions of lobe k.
    pub fn directions(&self, k: usize) -> &[[f32; 3]] {
        &self.dirs[k * self.per_lobe..(k + 1) * self.per_lobe]
    }

    /// V_k(x_i) for every point and lobe into `out`, row-major `[point][lobe]` (`points.len() × lobes`).
    pub fn visibility(
        &self,
        transport: &dyn LightTransport,
        points: &[[f32; 3]],
        normals: &[[f32; 3]],
        out: &mut [f32],
        scratch: &mut ConeScratch,
    ) {
        let m = self.lobes();
        debug_assert_eq!(points.len(), normals.len());
        debug_assert_eq!(out.len(), points.len() * m);
        out.iter_mut().for_each(|v| *v = 0.0);
        let samples = self.dirs.len();
        for (first, chunk) in (0..points.len())
            .step_by(POINTS_PER_QUERY)
            .zip(points.chunks(POINTS_PER_QUERY))
        {
            scratch.keep.clear();
            for n in &normals[first..first + chunk.len()] {
                scratch.keep.extend(
                    self.dirs
                        .iter()
                        .map(|d| n[0] * d[0] + n[1] * d[1] + n[2] * d[2] > HORIZON_EPS),
                );
            }
            // below the horizon v_kj = 0
            scratch.values.clear();
            scratch.values.resize(chunk.len() * samples, 0.0);
            transport.visibility_fan(chunk, &self.dirs, &scratch.keep, &mut scratch.values);
            for (i, values) in scratch.values.chunks_exact(samples).enumerate() {
                let row = &mut out[(first + i) * m..(first + i + 1) * m];
                for (j, (&v, &w)) in values.iter().zip(&self.weights).enumerate() {
                    row[j / self.per_lobe] += v * w;
                }
            }
        }
    }
}

/// Unit U, V with (U, V, ξ) orthonormal: U = normalise(h × ξ), V = ξ × U.
fn tangent_frame(axis: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let dot = axis[0] * HELPER_AXIS[0] + axis[1] * HELPER_AXIS[1] + axis[2] * HELPER_AXIS[2];
    let helper = if dot.abs() > HELPER_PARALLEL {
        [1.0, 0.0, 0.0]
    } else {
        HELPER_AXIS
    };
    let u = normalized(cross(helper, axis));
    (u, cross(axis, u))
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalized(a: [f64; 3]) -> [f64; 3] {
    let len = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2])
        .sqrt()
        .max(f64::MIN_POSITIVE);
    a.map(|c| c / len)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::V3;
    use crate::stage3::transport::{Unoccluded, doubles::GroundPlane};
    use rand::SeedableRng;

    fn lights() -> Vec<Sg<f32>> {
        vec![
            Sg::new(V3::new(0.0, 0.0, 1.0), 10.0, V3::splat(1.0)),
            Sg::new(V3::new(0.6, 0.0, 0.8), 40.0, V3::splat(1.0)),
            Sg::new(V3::new(0.0, 1.0, 0.0), 100.0, V3::splat(1.0)),
        ]
    }

    #[test]
    fn samples_stay_inside_each_lobes_cone() {
        let ls = lights();
        let cones = ConeSamples::draw(&ls, 32, &mut rand_pcg::Pcg64::seed_from_u64(1));
        assert_eq!(cones.lobes(), 3);
        for (k, l) in ls.iter().enumerate() {
            let cos_max = 1.0 - 1.95 * 10.0 / l.sharpness;
            let dirs = cones.directions(k);
            assert_eq!(dirs.len(), 32);
            let mut widest: f32 = 1.0;
            for d in dirs {
                let c = d[0] * l.axis.x + d[1] * l.axis.y + d[2] * l.axis.z;
                assert!((V3::from_array(*d).length() - 1.0).abs() < 1e-5);
                assert!(c >= cos_max - 1e-5, "lobe {k}: cos {c} below {cos_max}");
                widest = widest.min(c);
            }
            // 32 uniform polar angles reach well into the cone.
            assert!(
                widest < 1.0 - 0.5 * (1.0 - cos_max),
                "lobe {k}: widest cos {widest}"
            );
        }
    }

    #[test]
    fn unoccluded_visibility_is_one_above_the_horizon_and_weighted_below() {
        let ls = lights();
        let cones = ConeSamples::draw(&ls, 32, &mut rand_pcg::Pcg64::seed_from_u64(2));
        let points = [[0.0, 0.0, 0.5], [0.1, 0.2, 0.3]];
        // The first normal sees lobe 0's cone entirely; the second (−z) sees none of it.
        let normals = [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];
        let mut out = vec![0.0; 6];
        cones.visibility(
            &Unoccluded,
            &points,
            &normals,
            &mut out,
            &mut ConeScratch::default(),
        );
        // Lobe 0 has λ_min = λ so its cone reaches 1 − 1.95 below the horizon: V is the weight above it.
        let expected: f32 = cones
            .directions(0)
            .iter()
            .zip(&cones.weights[..32])
            .filter(|(d, _)| d[2] > 1e-6)
            .map(|(_, w)| *w)
            .sum();
        assert!(
            (out[0] - expected).abs() < 1e-6 && expected > 0.9,
            "{out:?}"
        );
        // Lobe 1 (λ = 40) has a cone of cos ≥ 0.51 about an axis 37° from +z: all above the horizon.
        assert!((out[1] - 1.0).abs() < 1e-5, "{out:?}");
        assert!(out[3] < 1.0 - expected + 1e-6, "{out:?}");
    }

    #[test]
    fn an_occluder_removes_the_light_from_below() {
        let ls = vec![
            Sg::new(V3::new(0.0, 0.0, 1.0), 30.0, V3::splat(1.0)),
            Sg::new(V3::new(0.0, 0.0, -1.0), 30.0, V3::splat(1.0)),
            Sg::new(V3::new(1.0, 0.0, 0.0), 30.0, V3::splat(1.0)),
        ];
        let cones = ConeSamples::draw(&ls, 64, &mut rand_pcg::Pcg64::seed_from_u64(3));
        // A normal along +x sees all three lobes' upper parts; the ground blocks ω_z ≤ 0.
        let mut out = vec![0.0; 3];
        let ground = GroundPlane::default();
        cones.visibility(
            &ground,
            &[[0.0; 3]],
            &[[1.0, 0.0, 0.0]],
            &mut out,
            &mut ConeScratch::default(),
        );
        assert!(out[1] < 1e-6, "{out:?}");
        let upper: f32 = cones
            .directions(2)
            .iter()
            .zip(&cones.weights[128..])
            .filter(|(d, _)| d[2] > 0.0 && d[0] > 1e-6)
            .map(|(_, w)| *w)
            .sum();
        // Only the few samples near the axis carry weight, so the split is noisy; it must be partial, not 0 or 1.
        assert!(
            (out[2] - upper).abs() < 1e-6 && (0.05..0.95).contains(&out[2]),
            "{out:?}"
        );
    }
}
