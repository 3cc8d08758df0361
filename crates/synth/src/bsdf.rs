//! The material model that METHOD.md reconstructs: Lambert diffuse weighted by (1 − F) plus GGX specular.
//!
//! f(ωo, ωi) = (1 − F(ωo·h))·a/π + F(ωo·h)·D(h)·G₂(ωo, ωi) / (4 |n·ωo| |n·ωi|), with α = roughness²,
//! D the GGX (Trowbridge–Reitz) normal distribution, G₂ the height-correlated Smith masking-shadowing and F
//! Schlick's approximation with F₀ = the specular albedo s. Both Fresnel factors use ωo·h = ωi·h, so f is
//! reciprocal. Directions are in the local shading frame (normal = +z) and point away from the surface.
//! Sampling picks the diffuse lobe (cosine-weighted) or the specular lobe (visible normals, Heitz 2018).

use std::f32::consts::PI;

use glam::Vec3;

/// Roughness below this is clamped so that D stays finite (α ≥ MIN_ALPHA).
const MIN_ALPHA: f32 = 1e-3;
/// The specular lobe is picked with a probability clamped into this range so neither lobe is starved.
const MIN_LOBE_PROBABILITY: f32 = 0.05;

/// Material parameters at one surface point (linear RGB).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Diffuse albedo a.
    pub diffuse: Vec3,
    /// Specular albedo s (Schlick F₀).
    pub specular: Vec3,
    /// Perceptual roughness r; α = r².
    pub roughness: f32,
}

/// An orthonormal frame around a unit normal (Duff et al. 2017, branchless).
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    tangent: Vec3,
    bitangent: Vec3,
    /// The normal (+z of the local frame).
    pub normal: Vec3,
}

impl Frame {
    /// The frame whose +z is the unit `normal`.
    #[inline]
    pub fn new(normal: Vec3) -> Frame {
        let sign = 1.0f32.copysign(normal.z);
        let a = -1.0 / (sign + normal.z);
        let b = normal.x * normal.y * a;
        let tangent = Vec3::new(
            1.0 + sign * normal.x * normal.x * a,
            sign * b,
            -sign * normal.x,
        );
        let bitangent = Vec3::new(b, sign + normal.y * normal.y * a, -normal.y);
        Frame {
            tangent,
            bitangent,
            normal,
        }
    }
    /// World → local.
    #[inline]
    pub fn to_local(&self, v: Vec3) -> Vec3 {
        Vec3::new(
            v.dot(self.tangent),
            v.dot(self.bitangent),
            v.dot(self.normal),
        )
    }
    /// Local → world.
    #[inline]
    pub fn to_world(&self, v: Vec3) -> Vec3 {
        self.tangent * v.x + self.bitangent * v.y + self.normal * v.z
    }
}

/// A sampled incident direction with its throughput weight f·cos/pdf and its pdf (solid angle).
#[derive(Clone, Copy, Debug)]
pub struct BsdfSample {
    /// Local incident direction.
    pub wi: Vec3,
    /// f(ωo, ωi)·cos θi / pdf.
    pub weight: Vec3,
    /// Solid-angle pdf of the combined strategy.
    pub pdf: f32,
}

#[inline]
fn alpha(roughness: f32) -> f32 {
    (roughness * roughness).max(MIN_ALPHA)
}

#[inline]
fn luminance(c: Vec3) -> f32 {
    0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z
}

/// Schlick's Fresnel F₀ + (1 − F₀)(1 − cos)⁵.
#[inline]
pub fn schlick(f0: Vec3, cos: f32) -> Vec3 {
    let m = (1.0 - cos).clamp(0.0, 1.0);
    let m2 = m * m;
    f0 + (Vec3::ONE - f0) * (m2 * m2 * m)
}

/// GGX normal distribution D(h) for cos θh and α.
#[inline]
pub fn ggx_d(cos_h: f32, alpha: f32) -> f32 {
    if cos_h <= 0.0 {
        return 0.0;
    }
    let a2 = alpha * alpha;
    let c2 = cos_h * cos_h;
    let denom = c2 * (a2 - 1.0) + 1.0;
    a2 / (PI * denom * denom)
}

/// Smith Λ for GGX.
#[inline]
fn smith_lambda(cos: f32, alpha: f32) -> f32 {
    let c2 = cos * cos;
    let tan2 = ((1.0 - c2) / c2.max(f32::MIN_POSITIVE)).max(0.0);
    0.5 * ((1.0 + alpha * alpha * tan2).sqrt() - 1.0)
}

/// Pdf (solid angle of ωi) of visible-normal sampling, for any ωi on the sphere; integrates to 1.
#[inline]
pub fn ggx_vndf_pdf(wo: Vec3, wi: Vec3, alpha: f32) -> f32 {
    let h = (wo + wi).normalize_or_zero();
    if wo.z <= 0.0 || h.z <= 0.0 {
        return 0.0;
    }
    let g1 = 1.0 / (1.0 + smith_lambda(wo.z, alpha));
    g1 * ggx_d(h.z, alpha) / (4.0 * wo.z)
}

/// Samples a microfacet normal from the visible normals of ωo (Heitz 2018, "Sampling the GGX distribution of
/// visible normals").
#[inline]
fn sample_vndf(wo: Vec3, alpha: f32, u1: f32, u2: f32) -> Vec3 {
    let vh = Vec3::new(alpha * wo.x, alpha * wo.y, wo.z).normalize();
    let len2 = vh.x * vh.x + vh.y * vh.y;
    let t1 = if len2 > 0.0 {
        Vec3::new(-vh.y, vh.x, 0.0) / len2.sqrt()
    } else {
        Vec3::X
    };
    let t2 = vh.cross(t1);
    let r = u1.sqrt();
    let phi = 2.0 * PI * u2;
    let p1 = r * phi.cos();
    let s = 0.5 * (1.0 + vh.z);
    let p2 = (1.0 - s) * (1.0 - p1 * p1).max(0.0).sqrt() + s * r * phi.sin();
    let nh = p1 * t1 + p2 * t2 + (1.0 - p1 * p1 - p2 * p2).max(0.0).sqrt() * vh;
    Vec3::new(alpha * nh.x, alpha * nh.y, nh.z.max(0.0)).normalize()
}

impl Material {
    /// f(ωo, ωi) in local coordinates; zero when either direction is below the surface.
    #[inline]
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> Vec3 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return Vec3::ZERO;
        }
        let h = (wo + wi).normalize();
        let a = alpha(self.roughness);
        let fresnel = schlick(self.specular, wo.dot(h));
        let g2 = 1.0 / (1.0 + smith_lambda(wo.z, a) + smith_lambda(wi.z, a));
        let specular = fresnel * (ggx_d(h.z, a) * g2 / (4.0 * wo.z * wi.z));
        (Vec3::ONE - fresnel) * self.diffuse / PI + specular
    }

    /// Probability of choosing the specular lobe when sampling from ωo.
    #[inline]
    fn specular_probability(&self, wo: Vec3) -> f32 {
        let f = luminance(schlick(self.specular, wo.z));
        let d = luminance(self.diffuse) * (1.0 - f);
        if f + d <= 0.0 {
            return 0.5;
        }
        (f / (f + d)).clamp(MIN_LOBE_PROBABILITY, 1.0 - MIN_LOBE_PROBABILITY)
    }

    /// Solid-angle pdf with which [`Material::sample`] picks ωi.
    #[inline]
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        let p = self.specular_probability(wo);
        p * ggx_vndf_pdf(wo, wi, alpha(self.roughness)) + (1.0 - p) * wi.z / PI
    }

    /// Samples ωi from three uniform numbers; `None` when the sample falls below the surface.
    #[inline]
    pub fn sample(&self, wo: Vec3, u: [f32; 3]) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let p = self.specular_probability(wo);
        let wi = if u[0] < p {
            let h = sample_vndf(wo, alpha(self.roughness), u[1], u[2]);
            2.0 * wo.dot(h) * h - wo
        } else {
            let r = u[1].sqrt();
            let phi = 2.0 * PI * u[2];
            Vec3::new(r * phi.cos(), r * phi.sin(), (1.0 - u[1]).max(0.0).sqrt())
        };
        if wi.z <= 0.0 {
            return None;
        }
        let pdf = self.pdf(wo, wi);
        if pdf <= 0.0 {
            return None;
        }
        Some(BsdfSample {
            wi,
            weight: self.eval(wo, wi) * (wi.z / pdf),
            pdf,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// Midpoint quadrature over the sphere in (cos θ, φ), `n` × 2n cells.
    fn sphere_quadrature(n: usize, f: impl Fn(Vec3) -> f64) -> f64 {
        let mut sum = 0.0;
        for i in 0..n {
            let z = -1.0 + 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            for j in 0..2 * n {
                let phi = 2.0 * std::f64::consts::PI * (j as f64 + 0.5) / (2 * n) as f64;
                let d = Vec3::new((r * phi.cos()) as f32, (r * phi.sin()) as f32, z as f32);
                sum += f(d);
            }
        }
        sum * 4.0 * std::f64::consts::PI / (2 * n * n) as f64
    }

    fn direction(theta_deg: f32) -> Vec3 {
        let t = theta_deg.to_radians();
        Vec3::new(t.sin(), 0.0, t.cos())
    }

    #[test]
    fn vndf_pdf_integrates_to_one() {
        for &roughness in &[0.3f32, 0.5, 0.8] {
            for &theta in &[0.0f32, 40.0, 70.0] {
                let wo = direction(theta);
                let total =
                    sphere_quadrature(800, |wi| ggx_vndf_pdf(wo, wi, alpha(roughness)) as f64);
                assert!(
                    (total - 1.0).abs() < 0.01,
                    "roughness {roughness}, θ {theta}: ∫pdf = {total}"
                );
            }
        }
    }

    #[test]
    fn monte_carlo_albedo_matches_quadrature() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(11);
        for material in [
            Material {
                diffuse: Vec3::new(0.5, 0.2, 0.1),
                specular: Vec3::splat(0.04),
                roughness: 0.5,
            },
            Material {
                diffuse: Vec3::ZERO,
                specular: Vec3::new(0.9, 0.6, 0.5),
                roughness: 0.4,
            },
            Material {
                diffuse: Vec3::splat(0.8),
                specular: Vec3::splat(0.2),
                roughness: 0.7,
            },
        ] {
            for &theta in &[10.0f32, 60.0] {
                let wo = direction(theta);
                let quadrature =
                    sphere_quadrature(600, |wi| (material.eval(wo, wi).x * wi.z.max(0.0)) as f64);
                let n = 200_000;
                let mut mc = 0.0f64;
                for _ in 0..n {
                    if let Some(s) = material.sample(wo, [rng.random(), rng.random(), rng.random()])
                    {
                        mc += s.weight.x as f64;
                    }
                }
                mc /= n as f64;
                assert!(
                    (mc - quadrature).abs() < 0.01 + 0.01 * quadrature,
                    "{material:?} θ {theta}: {mc} vs {quadrature}"
                );
            }
        }
    }

    #[test]
    fn bsdf_is_reciprocal() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
        let material = Material {
            diffuse: Vec3::new(0.6, 0.3, 0.2),
            specular: Vec3::new(0.5, 0.4, 0.3),
            roughness: 0.35,
        };
        for _ in 0..1000 {
            let mut random_dir = || {
                let z: f32 = rng.random::<f32>() * 0.99 + 0.01;
                let phi = 2.0 * PI * rng.random::<f32>();
                let r = (1.0 - z * z).sqrt();
                Vec3::new(r * phi.cos(), r * phi.sin(), z)
            };
            let (a, b) = (random_dir(), random_dir());
            let (f, g) = (material.eval(a, b), material.eval(b, a));
            assert!(
                (f - g).abs().max_element() <= 1e-5 * f.max_element().max(1.0),
                "{f} vs {g}"
            );
        }
    }

    #[test]
    fn frame_is_orthonormal() {
        for n in [
            Vec3::Z,
            -Vec3::Z,
            Vec3::new(0.3, -0.5, 0.8).normalize(),
            Vec3::new(0.0, 0.0, -0.999).normalize(),
        ] {
            let f = Frame::new(n);
            let v = Vec3::new(0.2, 0.7, -0.4);
            assert!((f.to_world(f.to_local(v)) - v).length() < 1e-5);
            assert!((f.to_local(n) - Vec3::Z).length() < 1e-5);
        }
    }
}
