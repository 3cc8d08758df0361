//! Closed-form SG shading of one surface point under a set of light lobes (METHOD.md §3.5 without the networks):
//! direct diffuse and specular terms, each an [`integrate_rgb`](super::hemisphere::integrate_rgb) over the lights.

use super::ggx::{LobeModel, specular_lobe, specular_lobe_backward};
use super::hemisphere::{HorizonCosine, cosine_lobe_integral, cosine_lobe_integral_backward};
use super::lobe::Sg;
use super::product::{product, product_backward};
use super::vec3::V3;

use nn::Real;
use rayon::prelude::*;

/// 1/π of the Lambertian BRDF a/π.
const INV_PI: f64 = std::f64::consts::FRAC_1_PI;

/// The material and geometry of one surface point.
#[derive(Clone, Copy, Debug)]
pub struct SurfacePoint<T> {
    /// Unit surface normal n.
    pub normal: V3<T>,
    /// Unit view direction v = −d (point → camera).
    pub view: V3<T>,
    /// Diffuse albedo a (RGB).
    pub albedo: V3<T>,
    /// Roughness r ∈ [0.09, 0.99].
    pub roughness: T,
    /// Specular albedo s (the network's single channel replicated to RGB).
    pub specular_albedo: V3<T>,
}

/// Switches of the shading model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadeOptions {
    /// Multiply the specular lobe by s. The direct term sets this from the config key `sai_on_direct` (default
    /// true, the code's behaviour; the ICLR text applies s only to the indirect term, METHOD.md §5 item 1); the
    /// indirect term always sets it.
    pub apply_specular_albedo: bool,
    /// NDF amplitude convention (METHOD.md §5 item 4) and Fresnel F₀.
    pub lobe: LobeModel,
    /// Cosine handling at the horizon in the hemispherical integrals (default: the code's clamp).
    pub horizon: HorizonCosine,
}

impl Default for ShadeOptions {
    fn default() -> Self {
        Self {
            apply_specular_albedo: true,
            lobe: LobeModel::default(),
            horizon: HorizonCosine::Clamped,
        }
    }
}

/// Shaded radiance of one point (linear RGB).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Shading<T> {
    /// Diffuse term, integrate_rgb of the lights × a/π, clamped to [0, 1].
    pub diffuse: V3<T>,
    /// Specular term, integrate_rgb of the lights × the BRDF lobe, clamped to [0, 1].
    pub specular: V3<T>,
    /// clamp(diffuse + specular, 0, 1).
    pub total: V3<T>,
}

/// Adjoint of the material of one point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MaterialGrad<T> {
    /// ∂L/∂a.
    pub albedo: V3<T>,
    /// ∂L/∂r.
    pub roughness: T,
    /// ∂L/∂s (all zero when s is not applied).
    pub specular_albedo: V3<T>,
}

/// The s actually multiplied into the lobe.
#[inline]
fn applied_specular_albedo<T: Real>(p: &SurfacePoint<T>, opts: &ShadeOptions) -> V3<T> {
    if opts.apply_specular_albedo {
        p.specular_albedo
    } else {
        V3::splat(T::ONE)
    }
}

/// Shades `p` under `lights` (decoded lobes), each lobe's amplitude multiplied by its visibility `visibility[k]`
/// ∈ [0, 1] (pass 1 for unshadowed light such as the indirect SGs).
#[inline]
pub fn shade<T: Real>(
    p: &SurfacePoint<T>,
    lights: &[Sg<T>],
    visibility: &[T],
    opts: &ShadeOptions,
) -> Shading<T> {
    debug_assert_eq!(lights.len(), visibility.len());
    let brdf = specular_lobe(
        p.normal,
        p.view,
        p.roughness,
        applied_specular_albedo(p, opts),
        opts.lobe,
    );
    let diffuse_scale = p.albedo * T::from_f64(INV_PI);
    let (mut diffuse, mut specular) = (V3::ZERO, V3::ZERO);
    for (light, &vis) in lights.iter().zip(visibility) {
        let lit = Sg::new(light.axis, light.sharpness, light.amplitude * vis);
        let diffuse_lobe = Sg::new(
            lit.axis,
            lit.sharpness,
            lit.amplitude.mul_elem(diffuse_scale),
        );
        diffuse += cosine_lobe_integral(p.normal, &diffuse_lobe, opts.horizon);
        specular += cosine_lobe_integral(p.normal, &product(&lit, &brdf), opts.horizon);
    }
    let (diffuse, specular) = (diffuse.clamp_unit(), specular.clamp_unit());
    Shading {
        diffuse,
        specular,
        total: (diffuse + specular).clamp_unit(),
    }
}

/// Backward of [`shade`] given its output `out` and `d_total` = ∂L/∂total. Adds each light's adjoint (w.r.t. the
/// decoded lobe: axis, sharpness, amplitude) into `light_grads[k]` so a batch of points accumulates into one buffer;
/// visibility gets no gradient (it is evaluated under stop-gradient, METHOD.md §3.5).
#[inline]
pub fn shade_backward<T: Real>(
    p: &SurfacePoint<T>,
    lights: &[Sg<T>],
    visibility: &[T],
    opts: &ShadeOptions,
    out: &Shading<T>,
    d_total: V3<T>,
    light_grads: &mut [Sg<T>],
) -> MaterialGrad<T> {
    debug_assert_eq!(lights.len(), visibility.len());
    debug_assert_eq!(lights.len(), light_grads.len());
    let s = applied_specular_albedo(p, opts);
    let brdf = specular_lobe(p.normal, p.view, p.roughness, s, opts.lobe);
    let diffuse_scale = p.albedo * T::from_f64(INV_PI);
    let d_sum = out.total.clamp_unit_backward(d_total);
    let d_diffuse = out.diffuse.clamp_unit_backward(d_sum);
    let d_specular = out.specular.clamp_unit_backward(d_sum);

    let mut d_albedo = V3::ZERO;
    let mut d_brdf = Sg::ZERO;
    for ((light, &vis), grad) in lights.iter().zip(visibility).zip(light_grads.iter_mut()) {
        let lit = Sg::new(light.axis, light.sharpness, light.amplitude * vis);

        let diffuse_lobe = Sg::new(
            lit.axis,
            lit.sharpness,
            lit.amplitude.mul_elem(diffuse_scale),
        );
        let d_diffuse_lobe =
            cosine_lobe_integral_backward(p.normal, &diffuse_lobe, opts.horizon, d_diffuse);
        d_albedo += d_diffuse_lobe.amplitude.mul_elem(lit.amplitude) * T::from_f64(INV_PI);
        let mut d_lit = Sg::new(
            d_diffuse_lobe.axis,
            d_diffuse_lobe.sharpness,
            d_diffuse_lobe.amplitude.mul_elem(diffuse_scale),
        );

        let d_product = cosine_lobe_integral_backward(
            p.normal,
            &product(&lit, &brdf),
            opts.horizon,
            d_specular,
        );
        let (d_lit_spec, d_brdf_k) = product_backward(&lit, &brdf, &d_product);
        d_lit.accumulate(&d_lit_spec);
        d_brdf.accumulate(&d_brdf_k);

        grad.accumulate(&Sg::new(d_lit.axis, d_lit.sharpness, d_lit.amplitude * vis));
    }
    let (d_roughness, d_s) =
        specular_lobe_backward(p.normal, p.view, p.roughness, s, opts.lobe, &d_brdf);
    MaterialGrad {
        albedo: d_albedo,
        roughness: d_roughness,
        specular_albedo: if opts.apply_specular_albedo {
            d_s
        } else {
            V3::ZERO
        },
    }
}

/// Points per rayon task in the batch functions: large enough to amortise scheduling and the per-task light-gradient
/// buffer, small enough to balance a few thousand points over the cores.
const POINTS_PER_TASK: usize = 64;

/// A batch of points shaded under one light, in parallel over chunks of points.
#[derive(Clone, Copy, Debug)]
pub struct ShadeBatch<'a> {
    /// The surface points.
    pub points: &'a [SurfacePoint<f32>],
    /// Decoded light lobes shared by all points.
    pub lights: &'a [Sg<f32>],
    /// Per-point, per-lobe visibility, row-major `[point][lobe]` (points.len() × lights.len()).
    pub visibility: &'a [f32],
    /// Shading switches.
    pub opts: ShadeOptions,
}

impl ShadeBatch<'_> {
    #[inline]
    fn visibility_of(&self, k: usize) -> &[f32] {
        let m = self.lights.len();
        &self.visibility[k * m..(k + 1) * m]
    }

    /// [`shade`] of every point into `out` (one entry per point).
    pub fn shade(&self, out: &mut [Shading<f32>]) {
        debug_assert_eq!(self.visibility.len(), self.points.len() * self.lights.len());
        debug_assert_eq!(out.len(), self.points.len());
        out.par_chunks_mut(POINTS_PER_TASK)
            .enumerate()
            .for_each(|(chunk, outs)| {
                for (i, o) in outs.iter_mut().enumerate() {
                    let k = chunk * POINTS_PER_TASK + i;
                    *o = shade(
                        &self.points[k],
                        self.lights,
                        self.visibility_of(k),
                        &self.opts,
                    );
                }
            });
    }

    /// Backward of [`ShadeBatch::shade`] given its outputs and ∂L/∂total per point: writes each point's material
    /// adjoint into `material_grads` and adds the light adjoints of all points into `light_grads` (decoded-lobe
    /// space; chain through [`decode_lobes_backward`](super::light::decode_lobes_backward) once per batch).
    pub fn backward(
        &self,
        outs: &[Shading<f32>],
        d_totals: &[V3<f32>],
        material_grads: &mut [MaterialGrad<f32>],
        light_grads: &mut [Sg<f32>],
    ) {
        let m = self.lights.len();
        debug_assert_eq!(self.visibility.len(), self.points.len() * m);
        debug_assert_eq!(outs.len(), self.points.len());
        debug_assert_eq!(d_totals.len(), self.points.len());
        debug_assert_eq!(material_grads.len(), self.points.len());
        debug_assert_eq!(light_grads.len(), m);
        let summed = material_grads
            .par_chunks_mut(POINTS_PER_TASK)
            .enumerate()
            .map(|(chunk, grads)| {
                let mut local = vec![Sg::ZERO; m];
                for (i, g) in grads.iter_mut().enumerate() {
                    let k = chunk * POINTS_PER_TASK + i;
                    let vis = self.visibility_of(k);
                    *g = shade_backward(
                        &self.points[k],
                        self.lights,
                        vis,
                        &self.opts,
                        &outs[k],
                        d_totals[k],
                        &mut local,
                    );
                }
                local
            })
            .reduce(
                || vec![Sg::ZERO; m],
                |mut a, b| {
                    a.iter_mut().zip(&b).for_each(|(x, y)| x.accumulate(y));
                    a
                },
            );
        light_grads
            .iter_mut()
            .zip(&summed)
            .for_each(|(x, y)| x.accumulate(y));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sg::testing::{assert_grad_close, central_diff};
    use crate::sg::vec3::normalize;

    fn lights() -> Vec<Sg<f64>> {
        vec![
            Sg::new(
                normalize(V3::new(0.3, 0.1, 0.9)),
                12.0,
                V3::new(0.9, 0.7, 0.5),
            ),
            Sg::new(
                normalize(V3::new(-0.5, -0.3, 0.6)),
                25.0,
                V3::new(1.6, 0.6, 1.2),
            ),
            Sg::new(
                normalize(V3::new(0.0, 0.9, 0.2)),
                4.0,
                V3::new(0.2, 0.3, 0.4),
            ),
            Sg::new(
                normalize(V3::new(0.1, 0.0, -1.0)),
                8.0,
                V3::new(0.5, 0.5, 0.5),
            ),
        ]
    }

    fn point(x: &[f64]) -> SurfacePoint<f64> {
        SurfacePoint {
            normal: normalize(V3::new(0.1, -0.2, 0.95)),
            view: normalize(V3::new(-0.3, 0.2, 0.9)),
            albedo: V3::new(x[0], x[1], x[2]),
            roughness: x[3],
            specular_albedo: V3::new(x[4], x[5], x[6]),
        }
    }

    #[test]
    fn shade_backward_matches_finite_differences() {
        let material = [0.3, 0.5, 0.2, 0.35, 0.7, 0.7, 0.7];
        let visibility = [1.0, 0.6, 0.3, 0.0];
        let w = V3::new(0.9, -0.4, 0.6);
        let modes = [
            (true, HorizonCosine::Clamped),
            (false, HorizonCosine::Clamped),
            (true, HorizonCosine::Signed),
        ];
        for (apply, horizon) in modes {
            let opts = ShadeOptions {
                apply_specular_albedo: apply,
                lobe: LobeModel::default(),
                horizon,
            };
            let ls = lights();
            let p = point(&material);
            let out = shade(&p, &ls, &visibility, &opts);
            for c in [out.diffuse, out.specular, out.total] {
                assert!(
                    c.to_array().iter().all(|&x| x > 0.0 && x < 1.0),
                    "unclamped test point wanted: {out:?}"
                );
            }
            let mut light_grads = vec![Sg::ZERO; ls.len()];
            let g = shade_backward(&p, &ls, &visibility, &opts, &out, w, &mut light_grads);

            let numeric = central_diff(&material, |m| {
                shade(&point(m), &ls, &visibility, &opts).total.dot(w)
            });
            let analytic = [
                g.albedo.x,
                g.albedo.y,
                g.albedo.z,
                g.roughness,
                g.specular_albedo.x,
                g.specular_albedo.y,
                g.specular_albedo.z,
            ];
            assert_grad_close(&analytic, &numeric, 1e-6, "shade d/material");

            let flat: Vec<f64> = ls.iter().flat_map(|l| l.to_array()).collect();
            let numeric = central_diff(&flat, |q| {
                let ls: Vec<Sg<f64>> = q
                    .chunks_exact(7)
                    .map(|c| Sg::from_array(c.try_into().expect("7")))
                    .collect();
                shade(&p, &ls, &visibility, &opts).total.dot(w)
            });
            let analytic: Vec<f64> = light_grads.iter().flat_map(|g| g.to_array()).collect();
            assert_grad_close(&analytic, &numeric, 1e-6, "shade d/lights");
        }
    }

    #[test]
    fn specular_albedo_flag_scales_only_the_specular_term() {
        let material = [0.3, 0.5, 0.2, 0.35, 0.5, 0.5, 0.5];
        let visibility = [1.0; 4];
        let p = point(&material);
        let on = shade(&p, &lights(), &visibility, &ShadeOptions::default());
        let off = shade(
            &p,
            &lights(),
            &visibility,
            &ShadeOptions {
                apply_specular_albedo: false,
                ..Default::default()
            },
        );
        assert_eq!(on.diffuse, off.diffuse);
        assert!((on.specular.x / off.specular.x - 0.5).abs() < 1e-9);
    }

    #[test]
    fn zero_visibility_gives_darkness() {
        let p = point(&[0.3, 0.5, 0.2, 0.35, 0.5, 0.5, 0.5]);
        let out = shade(&p, &lights(), &[0.0; 4], &ShadeOptions::default());
        assert_eq!(out.total, V3::ZERO);
    }

    #[test]
    fn f32_shading_matches_f64_down_to_the_lowest_roughness() {
        let l32 = crate::sg::light::decode_lobes(
            &crate::sg::light::init_light_raw(128, 3, crate::sg::light::LightEncoding::Absolute)
                .expect("valid count"),
            crate::sg::light::LightEncoding::Absolute,
        );
        let l64: Vec<Sg<f64>> = l32
            .iter()
            .map(|l| Sg::from_array(l.to_array().map(f64::from)))
            .collect();
        let (v32, v64) = (vec![1.0f32; 128], vec![1.0f64; 128]);
        for r in [0.09f64, 0.12, 0.2, 0.5, 0.99] {
            for cos_view in [1.0f64, 0.8, 0.5, 0.2] {
                let view = V3::new((1.0 - cos_view * cos_view).sqrt(), 0.0, cos_view);
                let p64 = SurfacePoint {
                    normal: V3::new(0.0, 0.0, 1.0),
                    view,
                    albedo: V3::splat(0.5),
                    roughness: r,
                    specular_albedo: V3::splat(1.0),
                };
                let p32 = SurfacePoint {
                    normal: V3::new(0.0f32, 0.0, 1.0),
                    view: V3::new(view.x as f32, view.y as f32, view.z as f32),
                    albedo: V3::splat(0.5),
                    roughness: r as f32,
                    specular_albedo: V3::splat(1.0),
                };
                let (a, b) = (
                    shade(&p64, &l64, &v64, &ShadeOptions::default()),
                    shade(&p32, &l32, &v32, &ShadeOptions::default()),
                );
                for (x, y) in [(a.specular.x, b.specular.x), (a.diffuse.x, b.diffuse.x)] {
                    assert!(
                        (x - f64::from(y)).abs() <= 1e-4 * x,
                        "r {r}, cos {cos_view}: f64 {x} vs f32 {y}"
                    );
                }
            }
        }
    }

    #[test]
    fn batch_matches_the_per_point_functions() {
        let l32 = crate::sg::light::decode_lobes(
            &crate::sg::light::init_light_raw(16, 9, crate::sg::light::LightEncoding::Absolute)
                .expect("valid count"),
            crate::sg::light::LightEncoding::Absolute,
        );
        let points: Vec<SurfacePoint<f32>> = (0..150)
            .map(|i| {
                let a = i as f32 / 150.0;
                SurfacePoint {
                    normal: normalize(V3::new(a - 0.5, 0.2, 0.9)),
                    view: normalize(V3::new(0.1, a - 0.3, 0.8)),
                    albedo: V3::new(0.2 + a * 0.5, 0.3, 0.4),
                    roughness: 0.1 + 0.8 * a,
                    specular_albedo: V3::splat(0.6),
                }
            })
            .collect();
        let visibility: Vec<f32> = (0..points.len() * l32.len())
            .map(|i| (i % 7) as f32 / 6.0)
            .collect();
        let opts = ShadeOptions::default();
        let batch = ShadeBatch {
            points: &points,
            lights: &l32,
            visibility: &visibility,
            opts,
        };
        let mut outs = vec![Shading::default(); points.len()];
        batch.shade(&mut outs);
        let d_totals: Vec<V3<f32>> = (0..points.len())
            .map(|i| V3::new(1.0, -0.5, (i % 3) as f32))
            .collect();
        let mut material = vec![MaterialGrad::default(); points.len()];
        let mut lights_grad = vec![Sg::ZERO; l32.len()];
        batch.backward(&outs, &d_totals, &mut material, &mut lights_grad);

        let mut expected_lights = vec![Sg::<f64>::ZERO; l32.len()];
        for (k, p) in points.iter().enumerate() {
            let vis = &visibility[k * l32.len()..(k + 1) * l32.len()];
            let out = shade(p, &l32, vis, &opts);
            assert_eq!(out, outs[k]);
            let mut local = vec![Sg::ZERO; l32.len()];
            assert_eq!(
                shade_backward(p, &l32, vis, &opts, &out, d_totals[k], &mut local),
                material[k]
            );
            for (e, l) in expected_lights.iter_mut().zip(&local) {
                e.accumulate(&Sg::from_array(l.to_array().map(f64::from)));
            }
        }
        for (e, g) in expected_lights.iter().zip(&lights_grad) {
            for (x, y) in e.to_array().iter().zip(g.to_array()) {
                assert!(
                    (x - f64::from(y)).abs() <= 1e-4 * (1.0 + x.abs()),
                    "{x} vs {y}"
                );
            }
        }
    }
}
