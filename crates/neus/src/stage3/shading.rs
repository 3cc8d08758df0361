//! The closed-form rendering equation of stage 3 (METHOD.md §3.5) for one point and for a batch.
//!
//! L^dir = shade(lights with amplitudes × per-lobe visibility), with s on the specular lobe when `sai_on_direct`;
//! L^ind = shade(the point's indirect lobes, no visibility), always with s; each is clamped to [0, 1] inside
//! [`shade`], and the output is C = clip(T(L^dir + L^ind), 0, 1) with T the sRGB curve or the identity
//! ([`SurfaceCurve`]). The backward gives the material adjoint and the decoded-light adjoint; visibility and the
//! indirect lobes are constants (stop-gradient and frozen stage 2).

use nn::Real;
use rayon::prelude::*;

use crate::render::srgb::SurfaceCurve;
use crate::sg::ggx::LobeModel;
use crate::sg::shade::{MaterialGrad, ShadeOptions, Shading, SurfacePoint, shade, shade_backward};
use crate::sg::{Sg, V3};

/// Points per rayon task: one point costs a few µs per light lobe, so 32 points balance 512 over the cores.
const POINTS_PER_TASK: usize = 32;

/// The two shaded terms of one point and their sum before the output curve.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PointRender<T> {
    /// Direct light (the SG environment with visibility).
    pub direct: Shading<T>,
    /// Indirect light (the stage-2 lobes).
    pub indirect: Shading<T>,
    /// L^dir.total + L^ind.total, linear.
    pub linear: V3<T>,
}

/// The configurable parts of the stage-3 shading model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadingModel {
    /// s is part of the model at all; false is the paper's ablation without the specular albedo (the lobe is then
    /// never scaled and s receives no gradient).
    pub specular_albedo: bool,
    /// s multiplies the direct specular lobe too (the released code), not only the indirect one (METHOD.md §5
    /// item 1).
    pub sai_on_direct: bool,
    /// The specular lobe: its Fresnel F₀ (the paper: 0.02) and how s enters it.
    pub lobe: LobeModel,
}

impl Default for ShadingModel {
    /// The released code: s on both terms, scaling the lobe below F₀ = 0.02.
    fn default() -> Self {
        Self {
            specular_albedo: true,
            sai_on_direct: true,
            lobe: LobeModel::default(),
        }
    }
}

impl ShadingModel {
    fn direct_options(&self) -> ShadeOptions {
        ShadeOptions {
            apply_specular_albedo: self.specular_albedo && self.sai_on_direct,
            lobe: self.lobe,
            ..ShadeOptions::default()
        }
    }

    fn indirect_options(&self) -> ShadeOptions {
        ShadeOptions {
            apply_specular_albedo: self.specular_albedo,
            lobe: self.lobe,
            ..ShadeOptions::default()
        }
    }
}

/// Renders one point: `lights` are the decoded environment lobes with `visibility[k]` each, `indirect` the
/// point's indirect lobes and `ones` a slice of at least `indirect.len()` ones (their visibility).
#[inline]
pub fn render_point<T: Real>(
    p: &SurfacePoint<T>,
    lights: &[Sg<T>],
    visibility: &[T],
    indirect: &[Sg<T>],
    ones: &[T],
    model: ShadingModel,
) -> PointRender<T> {
    let direct = shade(p, lights, visibility, &model.direct_options());
    let indirect = shade(
        p,
        indirect,
        &ones[..indirect.len()],
        &model.indirect_options(),
    );
    PointRender {
        direct,
        indirect,
        linear: direct.total + indirect.total,
    }
}

/// Backward of [`render_point`] given its output and ∂L/∂linear: returns the material adjoint and adds the light
/// adjoints (decoded-lobe space) into `light_grads`; `indirect_scratch` (≥ `indirect.len()` lobes) receives the
/// unused indirect-lobe adjoints.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn render_point_backward<T: Real>(
    p: &SurfacePoint<T>,
    lights: &[Sg<T>],
    visibility: &[T],
    indirect: &[Sg<T>],
    ones: &[T],
    model: ShadingModel,
    out: &PointRender<T>,
    d_linear: V3<T>,
    light_grads: &mut [Sg<T>],
    indirect_scratch: &mut [Sg<T>],
) -> MaterialGrad<T> {
    let k = indirect.len();
    let direct = shade_backward(
        p,
        lights,
        visibility,
        &model.direct_options(),
        &out.direct,
        d_linear,
        light_grads,
    );
    let ind = shade_backward(
        p,
        indirect,
        &ones[..k],
        &model.indirect_options(),
        &out.indirect,
        d_linear,
        &mut indirect_scratch[..k],
    );
    MaterialGrad {
        albedo: direct.albedo + ind.albedo,
        roughness: direct.roughness + ind.roughness,
        specular_albedo: direct.specular_albedo + ind.specular_albedo,
    }
}

/// Output colour C = clip(T(linear), 0, 1) per channel and its derivative.
#[inline]
pub fn output_colour(curve: SurfaceCurve, linear: V3<f32>) -> ([f32; 3], [f32; 3]) {
    let c = linear.to_array().map(|x| curve.eval(x));
    (c.map(|(y, _)| y), c.map(|(_, d)| d))
}

/// A batch of points under one environment light, each with its own visibility row and indirect lobes.
#[derive(Clone, Copy, Debug)]
pub struct RenderBatch<'a> {
    /// Geometry and material of each point.
    pub points: &'a [SurfacePoint<f32>],
    /// Decoded environment lobes (M).
    pub lights: &'a [Sg<f32>],
    /// Per-point, per-lobe visibility, row-major `[point][lobe]`.
    pub visibility: &'a [f32],
    /// Indirect lobes, `indirect_per_point` per point, point-major.
    pub indirect: &'a [Sg<f32>],
    /// Indirect lobes per point (0: none).
    pub indirect_per_point: usize,
    /// The shading model's switches.
    pub model: ShadingModel,
}

impl RenderBatch<'_> {
    fn rows(&self, i: usize) -> (&[f32], &[Sg<f32>]) {
        let (m, k) = (self.lights.len(), self.indirect_per_point);
        (
            &self.visibility[i * m..(i + 1) * m],
            &self.indirect[i * k..(i + 1) * k],
        )
    }

    fn check(&self) {
        assert_eq!(
            self.visibility.len(),
            self.points.len() * self.lights.len(),
            "visibility rows"
        );
        assert_eq!(
            self.indirect.len(),
            self.points.len() * self.indirect_per_point,
            "indirect lobes"
        );
    }

    /// [`render_point`] of every point into `out`.
    pub fn render(&self, out: &mut [PointRender<f32>]) {
        self.check();
        assert_eq!(out.len(), self.points.len());
        let ones = vec![1.0f32; self.indirect_per_point];
        out.par_chunks_mut(POINTS_PER_TASK)
            .enumerate()
            .for_each(|(chunk, outs)| {
                for (j, o) in outs.iter_mut().enumerate() {
                    let i = chunk * POINTS_PER_TASK + j;
                    let (vis, ind) = self.rows(i);
                    *o = render_point(&self.points[i], self.lights, vis, ind, &ones, self.model);
                }
            });
    }

    /// Backward of [`Self::render`] given its outputs and ∂L/∂linear per point: writes each point's material
    /// adjoint and adds all points' light adjoints (decoded-lobe space) into `light_grads`, summed in a fixed order.
    pub fn backward(
        &self,
        outs: &[PointRender<f32>],
        d_linear: &[V3<f32>],
        material_grads: &mut [MaterialGrad<f32>],
        light_grads: &mut [Sg<f32>],
    ) {
        self.check();
        let m = self.lights.len();
        assert_eq!(light_grads.len(), m);
        let ones = vec![1.0f32; self.indirect_per_point];
        let partial: Vec<Vec<Sg<f32>>> = material_grads
            .par_chunks_mut(POINTS_PER_TASK)
            .enumerate()
            .map(|(chunk, grads)| {
                let mut local = vec![Sg::ZERO; m];
                let mut scratch = vec![Sg::ZERO; self.indirect_per_point];
                for (j, g) in grads.iter_mut().enumerate() {
                    let i = chunk * POINTS_PER_TASK + j;
                    let (vis, ind) = self.rows(i);
                    *g = render_point_backward(
                        &self.points[i],
                        self.lights,
                        vis,
                        ind,
                        &ones,
                        self.model,
                        &outs[i],
                        d_linear[i],
                        &mut local,
                        &mut scratch,
                    );
                }
                local
            })
            .collect();
        for local in &partial {
            light_grads
                .iter_mut()
                .zip(local)
                .for_each(|(a, b)| a.accumulate(b));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::light::{LightEncoding, decode_lobes, decode_lobes_backward, init_light_raw};
    use crate::sg::testing::{assert_grad_close, central_diff};
    use crate::sg::vec3::normalize;

    fn indirect() -> Vec<Sg<f64>> {
        vec![
            Sg::new(
                normalize(V3::new(0.2, 0.3, 0.9)),
                6.0,
                V3::new(0.05, 0.08, 0.04),
            ),
            Sg::new(
                normalize(V3::new(-0.7, 0.1, 0.5)),
                15.0,
                V3::new(0.1, 0.05, 0.02),
            ),
        ]
    }

    fn point(m: &[f64]) -> SurfacePoint<f64> {
        SurfacePoint {
            normal: normalize(V3::new(0.1, -0.2, 0.95)),
            view: normalize(V3::new(-0.3, 0.2, 0.9)),
            albedo: V3::new(m[0], m[1], m[2]),
            roughness: m[3],
            specular_albedo: V3::splat(m[4]),
        }
    }

    /// Raw light of 8 lobes in f64, scaled so the test point is not clamped, stored per `encoding`.
    fn raw_light(encoding: LightEncoding) -> Vec<f64> {
        let raw = init_light_raw(8, 21, LightEncoding::Absolute).expect("valid count");
        raw.iter()
            .enumerate()
            .map(|(i, &v)| {
                let v = if i % 7 >= 4 {
                    f64::from(v) * 0.3
                } else {
                    f64::from(v)
                };
                match encoding {
                    LightEncoding::Logarithmic if i % 7 >= 3 => v.ln(),
                    _ => v,
                }
            })
            .collect()
    }

    #[test]
    fn backward_matches_finite_differences_for_materials_and_raw_light() {
        let material = [0.3, 0.5, 0.2, 0.35, 0.6];
        let visibility = [1.0, 0.7, 0.4, 0.0, 1.0, 0.9, 0.2, 0.5];
        let ind = indirect();
        let ones = [1.0; 2];
        let w = V3::new(0.8, -0.5, 0.6);
        let models = [
            ShadingModel::default(),
            ShadingModel {
                sai_on_direct: false,
                ..ShadingModel::default()
            },
            ShadingModel {
                lobe: LobeModel {
                    fresnel_f0: 0.4,
                    ..LobeModel::default()
                },
                ..ShadingModel::default()
            },
            ShadingModel {
                lobe: LobeModel {
                    fresnel_f0: 1.0,
                    specular_albedo_sets_f0: true,
                    ..LobeModel::default()
                },
                ..ShadingModel::default()
            },
        ];
        let encodings = [LightEncoding::Absolute, LightEncoding::Logarithmic];
        for (sai, encoding) in models.into_iter().flat_map(|m| encodings.map(|e| (m, e))) {
            let raw = raw_light(encoding);
            let lights = decode_lobes(&raw, encoding);
            let out = render_point(&point(&material), &lights, &visibility, &ind, &ones, sai);
            for c in [
                out.direct.total,
                out.indirect.total,
                out.direct.specular,
                out.indirect.diffuse,
            ] {
                assert!(
                    c.to_array().iter().all(|&x| x > 0.0 && x < 1.0),
                    "clamped: {out:?}"
                );
            }
            let mut d_lights = vec![Sg::ZERO; lights.len()];
            let mut scratch = vec![Sg::ZERO; 2];
            let g = render_point_backward(
                &point(&material),
                &lights,
                &visibility,
                &ind,
                &ones,
                sai,
                &out,
                w,
                &mut d_lights,
                &mut scratch,
            );
            let numeric = central_diff(&material, |m| {
                render_point(&point(m), &lights, &visibility, &ind, &ones, sai)
                    .linear
                    .dot(w)
            });
            let analytic = [
                g.albedo.x,
                g.albedo.y,
                g.albedo.z,
                g.roughness,
                g.specular_albedo.x + g.specular_albedo.y + g.specular_albedo.z,
            ];
            assert_grad_close(&analytic, &numeric, 1e-6, "render d/material");
            let mut d_raw = vec![0.0; raw.len()];
            decode_lobes_backward(&raw, encoding, &d_lights, &mut d_raw);
            let numeric = central_diff(&raw, |r| {
                render_point(
                    &point(&material),
                    &decode_lobes(r, encoding),
                    &visibility,
                    &ind,
                    &ones,
                    sai,
                )
                .linear
                .dot(w)
            });
            assert_grad_close(&d_raw, &numeric, 1e-6, "render d/raw light");
        }
    }

    #[test]
    fn indirect_light_always_carries_s_and_direct_only_with_the_switch() {
        let lights = decode_lobes(&raw_light(LightEncoding::Absolute), LightEncoding::Absolute);
        let vis = [1.0; 8];
        let ind = indirect();
        let half = [0.3, 0.5, 0.2, 0.35, 0.5];
        let full = [0.3, 0.5, 0.2, 0.35, 1.0];
        let r = |m: &[f64], sai_on_direct| {
            let model = ShadingModel {
                sai_on_direct,
                ..ShadingModel::default()
            };
            render_point(&point(m), &lights, &vis, &ind, &[1.0; 2], model)
        };
        let (a, b) = (r(&half, false), r(&full, false));
        assert_eq!(a.direct, b.direct);
        assert!((a.indirect.specular.x / b.indirect.specular.x - 0.5).abs() < 1e-9);
        let (a, b) = (r(&half, true), r(&full, true));
        assert!((a.direct.specular.x / b.direct.specular.x - 0.5).abs() < 1e-9);
        assert!((a.linear.y - (a.direct.total.y + a.indirect.total.y)).abs() < 1e-15);
        // Without the specular albedo neither term sees s, and the lobe is the one of s = 1.
        let without = ShadingModel {
            specular_albedo: false,
            ..ShadingModel::default()
        };
        let r = |m: &[f64]| render_point(&point(m), &lights, &vis, &ind, &[1.0; 2], without);
        assert_eq!(r(&half), r(&full));
        assert_eq!(r(&half).direct, b.direct);
    }

    #[test]
    fn batch_matches_the_per_point_functions() {
        let lights = decode_lobes(
            &init_light_raw(16, 4, LightEncoding::Absolute).expect("count"),
            LightEncoding::Absolute,
        );
        let n = 70;
        let k = 3;
        let points: Vec<SurfacePoint<f32>> = (0..n)
            .map(|i| {
                let a = i as f32 / n as f32;
                SurfacePoint {
                    normal: normalize(V3::new(a - 0.5, 0.3, 0.8)),
                    view: normalize(V3::new(0.2, a - 0.4, 0.9)),
                    albedo: V3::new(0.2 + 0.5 * a, 0.4, 0.3),
                    roughness: 0.1 + 0.8 * a,
                    specular_albedo: V3::splat(0.7),
                }
            })
            .collect();
        let visibility: Vec<f32> = (0..n * 16).map(|i| (i % 5) as f32 / 4.0).collect();
        let indirect: Vec<Sg<f32>> = (0..n * k)
            .map(|i| {
                Sg::new(
                    normalize(V3::new(0.1 * (i % 7) as f32, 0.5, 0.6)),
                    8.0,
                    V3::splat(0.05),
                )
            })
            .collect();
        let batch = RenderBatch {
            points: &points,
            lights: &lights,
            visibility: &visibility,
            indirect: &indirect,
            indirect_per_point: k,
            model: ShadingModel::default(),
        };
        let mut outs = vec![PointRender::default(); n];
        batch.render(&mut outs);
        let d: Vec<V3<f32>> = (0..n)
            .map(|i| V3::new(1.0, -0.3, (i % 4) as f32 * 0.5))
            .collect();
        let mut mats = vec![MaterialGrad::default(); n];
        let mut grads = vec![Sg::ZERO; 16];
        batch.backward(&outs, &d, &mut mats, &mut grads);
        let mut expected = vec![Sg::<f64>::ZERO; 16];
        for i in 0..n {
            let (vis, ind) = (
                &visibility[i * 16..(i + 1) * 16],
                &indirect[i * k..(i + 1) * k],
            );
            let out = render_point(
                &points[i],
                &lights,
                vis,
                ind,
                &[1.0; 3],
                ShadingModel::default(),
            );
            assert_eq!(out, outs[i]);
            let mut local = vec![Sg::ZERO; 16];
            let g = render_point_backward(
                &points[i],
                &lights,
                vis,
                ind,
                &[1.0; 3],
                ShadingModel::default(),
                &out,
                d[i],
                &mut local,
                &mut [Sg::ZERO; 3],
            );
            assert_eq!(g, mats[i]);
            for (e, l) in expected.iter_mut().zip(&local) {
                e.accumulate(&Sg::from_array(l.to_array().map(f64::from)));
            }
        }
        for (e, g) in expected.iter().zip(&grads) {
            for (x, y) in e.to_array().iter().zip(g.to_array()) {
                assert!(
                    (x - f64::from(y)).abs() <= 1e-4 * (1.0 + x.abs()),
                    "{x} vs {y}"
                );
            }
        }
    }

    #[test]
    fn output_curve_is_srgb_or_identity_and_clips() {
        let (c, d) = output_colour(SurfaceCurve::Srgb, V3::new(0.5, 2.0, 0.0));
        assert!((c[0] - scene::colour::linear_to_srgb(0.5)).abs() < 1e-7);
        assert_eq!((c[1], d[1]), (1.0, 0.0));
        let (c, d) = output_colour(SurfaceCurve::Linear, V3::new(0.25, 0.5, 0.75));
        assert_eq!((c, d), ([0.25, 0.5, 0.75], [1.0; 3]));
    }

    #[test]
    #[ignore = "throughput figure: cargo test -p neus --release stage3 -- --ignored --nocapture"]
    fn throughput_of_shading_under_128_lobes() {
        let lights = decode_lobes(
            &init_light_raw(128, 1, LightEncoding::Absolute).expect("count"),
            LightEncoding::Absolute,
        );
        let n = 4096;
        // The first pass warms the thread pool and caches up.
        for k in [0, 0, crate::stage3::INDIRECT_LOBES] {
            let points: Vec<SurfacePoint<f32>> = (0..n)
                .map(|i| {
                    let a = i as f32 / n as f32;
                    SurfacePoint {
                        normal: normalize(V3::new(a - 0.5, 0.3, 0.8)),
                        view: normalize(V3::new(0.2, a - 0.4, 0.9)),
                        albedo: V3::splat(0.5),
                        roughness: 0.1 + 0.8 * a,
                        specular_albedo: V3::splat(0.7),
                    }
                })
                .collect();
            let visibility = vec![0.8f32; n * 128];
            let indirect = vec![Sg::new(V3::new(0.0, 0.0, 1.0), 8.0, V3::splat(0.02)); n * k];
            let batch = RenderBatch {
                points: &points,
                lights: &lights,
                visibility: &visibility,
                indirect: &indirect,
                indirect_per_point: k,
                model: ShadingModel::default(),
            };
            let mut outs = vec![PointRender::default(); n];
            let start = std::time::Instant::now();
            batch.render(&mut outs);
            let forward = start.elapsed().as_secs_f64();
            let d = vec![V3::splat(0.1f32); n];
            let mut mats = vec![MaterialGrad::default(); n];
            let mut grads = vec![Sg::ZERO; 128];
            let start = std::time::Instant::now();
            batch.backward(&outs, &d, &mut mats, &mut grads);
            let backward = start.elapsed().as_secs_f64();
            eprintln!(
                "{n} points × 128 lobes + {k} indirect on {} threads: forward {:.0} points/s, backward {:.0} points/s",
                rayon::current_num_threads(),
                n as f64 / forward,
                n as f64 / backward
            );
            assert!(
                outs.iter()
                    .all(|o| o.linear.to_array().iter().all(|v| v.is_finite()))
            );
        }
    }
}
