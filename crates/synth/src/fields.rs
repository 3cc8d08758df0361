//! Evaluation of spatially varying material fields and of the material at a surface point.

use glam::Vec3;

use crate::bsdf::Material;
use crate::desc::{Field, MaterialDesc};

/// Values a [`Field`] can blend.
pub trait Blend: Copy {
    /// (1 − t)·a + t·b.
    fn blend(a: Self, b: Self, t: f32) -> Self;
}

impl Blend for f32 {
    #[inline]
    fn blend(a: f32, b: f32, t: f32) -> f32 {
        a + (b - a) * t
    }
}

impl Blend for [f32; 3] {
    #[inline]
    fn blend(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
        std::array::from_fn(|k| a[k] + (b[k] - a[k]) * t)
    }
}

impl<T: Blend> Field<T> {
    /// The field's value at object-space position `p`.
    #[inline]
    pub fn at(&self, p: Vec3) -> T {
        match self {
            Field::Constant(v) => *v,
            Field::Checker { a, b, cell } => {
                let c = (p / *cell).floor();
                let parity = (c.x as i64 + c.y as i64 + c.z as i64).rem_euclid(2);
                if parity == 0 { *a } else { *b }
            }
            Field::Noise { a, b, scale } => T::blend(*a, *b, value_noise(p * *scale)),
        }
    }
}

impl MaterialDesc {
    /// The material at object-space position `p`, roughness clamped to [0, 1] and albedos to ≥ 0.
    #[inline]
    pub fn at(&self, p: Vec3) -> Material {
        Material {
            diffuse: Vec3::from_array(self.diffuse.at(p)).max(Vec3::ZERO),
            specular: Vec3::from_array(self.specular.at(p)).clamp(Vec3::ZERO, Vec3::ONE),
            roughness: self.roughness.at(p).clamp(0.0, 1.0),
        }
    }
}

/// A hash of a lattice point to [0, 1).
#[inline]
fn lattice_hash(x: i32, y: i32, z: i32) -> f32 {
    let mut h = (x as u32).wrapping_mul(0x8da6_b343)
        ^ (y as u32).wrapping_mul(0xd816_3841)
        ^ (z as u32).wrapping_mul(0xcb1a_b31f);
    h ^= h >> 15;
    h = h.wrapping_mul(0x2c1b_3c6d);
    h ^= h >> 12;
    h = h.wrapping_mul(0x297a_2d39);
    h ^= h >> 15;
    (h >> 8) as f32 / (1u32 << 24) as f32
}

/// Trilinear value noise with smoothstep weights, in [0, 1).
#[inline]
fn value_noise(p: Vec3) -> f32 {
    let base = p.floor();
    let f = p - base;
    let w = f * f * (Vec3::splat(3.0) - 2.0 * f);
    let (x, y, z) = (base.x as i32, base.y as i32, base.z as i32);
    let corner = |dx: i32, dy: i32, dz: i32| lattice_hash(x + dx, y + dy, z + dz);
    let lerp = |a: f32, b: f32, t: f32| a + (b - a) * t;
    let x00 = lerp(corner(0, 0, 0), corner(1, 0, 0), w.x);
    let x10 = lerp(corner(0, 1, 0), corner(1, 1, 0), w.x);
    let x01 = lerp(corner(0, 0, 1), corner(1, 0, 1), w.x);
    let x11 = lerp(corner(0, 1, 1), corner(1, 1, 1), w.x);
    lerp(lerp(x00, x10, w.y), lerp(x01, x11, w.y), w.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_stay_between_their_endpoints_and_checker_alternates() {
        let noise = Field::Noise {
            a: 0.2f32,
            b: 0.6,
            scale: 3.0,
        };
        let mut seen = (f32::INFINITY, f32::NEG_INFINITY);
        for i in 0..1000 {
            let p = Vec3::new(
                i as f32 * 0.013,
                (i as f32 * 0.7).sin(),
                (i as f32 * 0.3).cos(),
            );
            let v = noise.at(p);
            seen = (seen.0.min(v), seen.1.max(v));
        }
        assert!(
            seen.0 >= 0.2 && seen.1 <= 0.6 && seen.1 - seen.0 > 0.15,
            "{seen:?}"
        );
        let checker = Field::Checker {
            a: 0.0f32,
            b: 1.0,
            cell: 0.5,
        };
        assert_eq!(checker.at(Vec3::splat(0.1)), 0.0);
        assert_eq!(checker.at(Vec3::new(0.6, 0.1, 0.1)), 1.0);
    }
}
