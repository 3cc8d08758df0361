//! The path tracer: unidirectional, next-event estimation of the environment with multiple importance sampling
//! (power heuristic), Russian roulette, box pixel filter and coverage alpha; rows of tiles in parallel.
//!
//! Every pixel draws from its own generator seeded by (seed, view, pixel), so images do not depend on the
//! thread count or scheduling.

use glam::{DVec2, Vec3};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use rayon::prelude::*;
use scene::camera::Camera;
use scene::mesh::TriMesh;

use crate::bsdf::{Frame, Material};
use crate::bvh::{Bvh, Hit, Ray};
use crate::desc::MaterialDesc;
use crate::envlight::EnvLight;

/// Rays leave a surface this far (relative to the object radius) along its geometric normal.
const RAY_OFFSET: f32 = 1e-4;
/// Image rows rendered per parallel task.
const TILE_ROWS: usize = 4;
/// Russian roulette never keeps a path with probability above this.
const MAX_SURVIVAL: f32 = 0.95;

/// How direct lighting is estimated; MIS in production, the other two to test it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strategy {
    /// Light and BSDF sampling combined with the power heuristic.
    Mis,
    /// Light sampling only: environment hits found by BSDF sampling are ignored.
    LightOnly,
    /// BSDF sampling only: no shadow rays.
    BsdfOnly,
}

/// Path tracer settings.
#[derive(Clone, Copy, Debug)]
pub struct RenderSettings {
    /// Samples per pixel.
    pub spp: u32,
    /// Surface interactions per path.
    pub max_bounces: u32,
    /// Russian roulette starts after this many interactions.
    pub roulette_depth: u32,
    /// Direct-light estimator.
    pub strategy: Strategy,
    /// Seed; combined with the view index and pixel index.
    pub seed: u64,
}

/// The geometry and material ready for ray tracing.
pub struct TraceScene {
    bvh: Bvh,
    positions: Vec<Vec3>,
    vertex_normals: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    face_normals: Vec<Vec3>,
    material: MaterialDesc,
    /// Linear diffuse albedo per vertex, replacing `material.diffuse` when present.
    vertex_diffuse: Option<Vec<Vec3>>,
    offset: f32,
}

/// A rendered view. Radiance is premultiplied by coverage (background black); ground-truth maps are
/// coverage-weighted means over the samples that hit the object (zero where none did).
#[derive(Clone, Debug, Default)]
pub struct ViewRender {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// Linear radiance × coverage.
    pub radiance: Vec<[f32; 3]>,
    /// Fraction of samples that hit the object.
    pub alpha: Vec<f32>,
    /// Ground truth, when requested.
    pub truth: Option<TruthMaps>,
}

/// Per-pixel ground truth of the first hit.
#[derive(Clone, Debug, Default)]
pub struct TruthMaps {
    /// Diffuse albedo.
    pub diffuse: Vec<[f32; 3]>,
    /// Specular albedo.
    pub specular: Vec<[f32; 3]>,
    /// Roughness.
    pub roughness: Vec<f32>,
    /// World-space shading normal.
    pub normal: Vec<[f32; 3]>,
    /// Depth along the camera's optical axis (OpenCV z), world units.
    pub depth: Vec<f32>,
}

/// The shading point of a hit.
struct Surface {
    position: Vec3,
    geometric_normal: Vec3,
    frame: Frame,
    material: Material,
}

impl TraceScene {
    /// Builds the BVH and smooth vertex normals for `mesh` (world frame) with `material`; `vertex_diffuse`
    /// (linear, one per vertex) overrides the material's diffuse albedo.
    pub fn new(
        mesh: &TriMesh,
        material: MaterialDesc,
        vertex_diffuse: Option<&[[f32; 3]]>,
    ) -> TraceScene {
        let positions: Vec<Vec3> = mesh.positions.iter().map(|p| p.as_vec3()).collect();
        let corners: Vec<[Vec3; 3]> = mesh
            .triangles
            .iter()
            .map(|t| t.map(|i| positions[i as usize]))
            .collect();
        let mut vertex_normals = vec![Vec3::ZERO; positions.len()];
        let mut face_normals = Vec::with_capacity(corners.len());
        for (t, c) in mesh.triangles.iter().zip(&corners) {
            // The unnormalised cross product weights each face by its area.
            let n = (c[1] - c[0]).cross(c[2] - c[0]);
            for &i in t {
                vertex_normals[i as usize] += n;
            }
            face_normals.push(n.normalize_or(Vec3::Z));
        }
        for n in &mut vertex_normals {
            *n = n.normalize_or(Vec3::Z);
        }
        let (_, radius) = mesh.bounding_sphere();
        TraceScene {
            bvh: Bvh::build(&corners),
            positions,
            vertex_normals,
            triangles: mesh.triangles.clone(),
            face_normals,
            material,
            vertex_diffuse: vertex_diffuse
                .map(|c| c.iter().map(|&v| Vec3::from_array(v)).collect()),
            offset: RAY_OFFSET * (radius as f32).max(1e-3),
        }
    }

    #[inline]
    fn surface(&self, ray: &Ray, hit: &Hit) -> Surface {
        let t = self.triangles[hit.triangle as usize];
        let w = 1.0 - hit.u - hit.v;
        let position = w * self.positions[t[0] as usize]
            + hit.u * self.positions[t[1] as usize]
            + hit.v * self.positions[t[2] as usize];
        let mut geometric_normal = self.face_normals[hit.triangle as usize];
        let mut shading = (w * self.vertex_normals[t[0] as usize]
            + hit.u * self.vertex_normals[t[1] as usize]
            + hit.v * self.vertex_normals[t[2] as usize])
            .normalize_or(geometric_normal);
        if shading.dot(geometric_normal) <= 0.0 {
            shading = geometric_normal;
        }
        // Hit from inside (or a back face): shade the side the ray sees.
        if geometric_normal.dot(ray.direction) > 0.0 {
            geometric_normal = -geometric_normal;
            shading = -shading;
        }
        let mut material = self.material.at(position);
        if let Some(colours) = &self.vertex_diffuse {
            material.diffuse = w * colours[t[0] as usize]
                + hit.u * colours[t[1] as usize]
                + hit.v * colours[t[2] as usize];
        }
        Surface {
            position,
            geometric_normal,
            frame: Frame::new(shading),
            material,
        }
    }

    fn spawn(&self, s: &Surface, direction: Vec3) -> Ray {
        Ray::new(s.position + s.geometric_normal * self.offset, direction)
    }

    /// Radiance carried back along a camera ray whose first hit is `hit`.
    fn path_radiance(
        &self,
        light: &EnvLight,
        mut ray: Ray,
        mut hit: Hit,
        rng: &mut Pcg64Mcg,
        settings: &RenderSettings,
    ) -> Vec3 {
        let mut radiance = Vec3::ZERO;
        let mut throughput = Vec3::ONE;
        for bounce in 0..settings.max_bounces {
            let s = self.surface(&ray, &hit);
            let wo = s.frame.to_local(-ray.direction);
            if wo.z <= 0.0 {
                break;
            }
            if settings.strategy != Strategy::BsdfOnly {
                let l = light.sample(rng.random(), rng.random());
                let wi = s.frame.to_local(l.direction);
                if wi.z > 0.0 && l.direction.dot(s.geometric_normal) > 0.0 && l.pdf > 0.0 {
                    let f = s.material.eval(wo, wi);
                    if f.max_element() > 0.0
                        && !self
                            .bvh
                            .occluded(&self.spawn(&s, l.direction), 0.0, f32::INFINITY)
                    {
                        let weight = match settings.strategy {
                            Strategy::Mis => power_heuristic(l.pdf, s.material.pdf(wo, wi)),
                            _ => 1.0,
                        };
                        radiance += throughput * f * l.radiance * (wi.z * weight / l.pdf);
                    }
                }
            }
            let Some(sample) = s
                .material
                .sample(wo, [rng.random(), rng.random(), rng.random()])
            else {
                break;
            };
            let direction = s.frame.to_world(sample.wi);
            if direction.dot(s.geometric_normal) <= 0.0 {
                break;
            }
            throughput *= sample.weight;
            ray = self.spawn(&s, direction);
            match self.bvh.intersect(&ray, 0.0, f32::INFINITY) {
                None => {
                    if settings.strategy != Strategy::LightOnly {
                        let weight = match settings.strategy {
                            Strategy::Mis => power_heuristic(sample.pdf, light.pdf(direction)),
                            _ => 1.0,
                        };
                        radiance += throughput * light.radiance(direction) * weight;
                    }
                    break;
                }
                Some(h) => hit = h,
            }
            if bounce + 1 >= settings.roulette_depth {
                let survival = throughput.max_element().min(MAX_SURVIVAL);
                if rng.random::<f32>() >= survival {
                    break;
                }
                throughput /= survival;
            }
        }
        radiance
    }

    /// Renders one view (`view_index` feeds the seed); `with_truth` also fills the ground-truth maps.
    pub fn render_view(
        &self,
        camera: &Camera,
        light: &EnvLight,
        settings: &RenderSettings,
        view_index: u32,
        with_truth: bool,
    ) -> ViewRender {
        let (w, h) = (
            camera.intrinsics.width as usize,
            camera.intrinsics.height as usize,
        );
        let mut out = ViewRender {
            width: w as u32,
            height: h as u32,
            radiance: vec![[0.0; 3]; w * h],
            alpha: vec![0.0; w * h],
            truth: None,
        };
        let mut truth = TruthMaps {
            diffuse: vec![[0.0; 3]; w * h],
            specular: vec![[0.0; 3]; w * h],
            roughness: vec![0.0; w * h],
            normal: vec![[0.0; 3]; w * h],
            depth: vec![0.0; w * h],
        };
        let rows = TILE_ROWS * w;
        let rotation = camera.rotation().as_mat3();
        let origin = camera.centre().as_vec3();
        let optical_axis = rotation.z_axis;
        let k = camera.intrinsics;
        out.radiance
            .par_chunks_mut(rows)
            .zip(out.alpha.par_chunks_mut(rows))
            .zip(truth.diffuse.par_chunks_mut(rows))
            .zip(truth.specular.par_chunks_mut(rows))
            .zip(truth.roughness.par_chunks_mut(rows))
            .zip(truth.normal.par_chunks_mut(rows))
            .zip(truth.depth.par_chunks_mut(rows))
            .enumerate()
            .for_each(
                |(
                    tile,
                    ((((((radiance, alpha), diffuse), specular), roughness), normal), depth),
                )| {
                    for local in 0..radiance.len() {
                        let pixel = tile * rows + local;
                        let (px, py) = ((pixel % w) as f64, (pixel / w) as f64);
                        let mut rng = pixel_rng(settings.seed, view_index, pixel as u64);
                        let mut sum = Vec3::ZERO;
                        let mut hits = 0u32;
                        let mut gt = TruthAccumulator::default();
                        for _ in 0..settings.spp {
                            // Box filter: a uniform point in the pixel's square around its centre.
                            let p = DVec2::new(
                                px + rng.random::<f64>() - 0.5,
                                py + rng.random::<f64>() - 0.5,
                            );
                            let local_dir = Vec3::new(
                                ((p.x - k.cx) / k.fx) as f32,
                                ((p.y - k.cy) / k.fy) as f32,
                                1.0,
                            );
                            let ray = Ray::new(origin, (rotation * local_dir).normalize());
                            let Some(hit) = self.bvh.intersect(&ray, 0.0, f32::INFINITY) else {
                                continue;
                            };
                            hits += 1;
                            if with_truth {
                                let s = self.surface(&ray, &hit);
                                gt.add(&s, (s.position - origin).dot(optical_axis));
                            }
                            sum += self.path_radiance(light, ray, hit, &mut rng, settings);
                        }
                        let spp = settings.spp as f32;
                        radiance[local] = (sum / spp).to_array();
                        alpha[local] = hits as f32 / spp;
                        if with_truth && hits > 0 {
                            let n = hits as f32;
                            diffuse[local] = (gt.diffuse / n).to_array();
                            specular[local] = (gt.specular / n).to_array();
                            roughness[local] = gt.roughness / n;
                            normal[local] = gt.normal.normalize_or_zero().to_array();
                            depth[local] = gt.depth / n;
                        }
                    }
                },
            );
        if with_truth {
            out.truth = Some(truth);
        }
        out
    }
}

#[derive(Default)]
struct TruthAccumulator {
    diffuse: Vec3,
    specular: Vec3,
    roughness: f32,
    normal: Vec3,
    depth: f32,
}

impl TruthAccumulator {
    fn add(&mut self, s: &Surface, depth: f32) {
        self.diffuse += s.material.diffuse;
        self.specular += s.material.specular;
        self.roughness += s.material.roughness;
        self.normal += s.frame.normal;
        self.depth += depth;
    }
}

#[inline]
fn power_heuristic(a: f32, b: f32) -> f32 {
    let (a2, b2) = (a * a, b * b);
    if a2 + b2 > 0.0 { a2 / (a2 + b2) } else { 0.0 }
}

/// SplitMix64 finaliser: decorrelates nearby (view, pixel) indices.
#[inline]
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

fn pixel_rng(seed: u64, view: u32, pixel: u64) -> Pcg64Mcg {
    Pcg64Mcg::seed_from_u64(mix(mix(seed ^ mix(u64::from(view) + 1)) ^ pixel))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cameras::{look_at_origin, rig_intrinsics};
    use crate::desc::{CameraDesc, Field, GeometryDesc, Shape, UpAxis};
    use crate::shapes::build_geometry;
    use glam::DVec3;
    use scene::envmap::EnvMap;

    fn camera(resolution: u32) -> Camera {
        let desc = CameraDesc {
            resolution,
            fov_deg: 45.0,
            ..CameraDesc::default()
        };
        look_at_origin(DVec3::new(2.5, 1.0, 1.2), rig_intrinsics(&desc))
    }

    fn scene(shape: Shape, material: MaterialDesc) -> TraceScene {
        let geometry = GeometryDesc {
            shape: Some(shape),
            mesh: None,
            radius: 1.0,
            up: UpAxis::Z,
            tessellation: 48,
        };
        TraceScene::new(&build_geometry(&geometry).unwrap().0, material, None)
    }

    fn settings(spp: u32, strategy: Strategy) -> RenderSettings {
        RenderSettings {
            spp,
            max_bounces: 8,
            roulette_depth: 3,
            strategy,
            seed: 9,
        }
    }

    #[test]
    fn white_furnace_renders_the_environment_value() {
        let material = MaterialDesc {
            diffuse: Field::Constant([1.0; 3]),
            specular: Field::Constant([0.0; 3]),
            roughness: Field::Constant(0.5),
            diffuse_from_mesh: false,
        };
        let s = scene(Shape::Sphere, material);
        let light = EnvLight::new(EnvMap::from_fn(32, 16, |_| [0.7; 3]));
        let view = s.render_view(&camera(24), &light, &settings(64, Strategy::Mis), 0, false);
        let inside: Vec<usize> = (0..view.alpha.len())
            .filter(|&i| view.alpha[i] == 1.0)
            .collect();
        assert!(inside.len() > 50);
        let mean: f32 =
            inside.iter().map(|&i| view.radiance[i][0]).sum::<f32>() / inside.len() as f32;
        assert!((mean - 0.7).abs() < 0.01, "furnace mean {mean}");
        for &i in &inside {
            assert!(
                (view.radiance[i][1] - 0.7).abs() < 0.1,
                "pixel {i}: {:?}",
                view.radiance[i]
            );
        }
    }

    #[test]
    fn light_only_and_bsdf_only_converge_to_the_mis_image() {
        let material = MaterialDesc {
            diffuse: Field::Constant([0.5, 0.3, 0.2]),
            specular: Field::Constant([0.3; 3]),
            roughness: Field::Constant(0.4),
            diffuse_from_mesh: false,
        };
        let s = scene(Shape::TorusKnot, material);
        let sun = Vec3::new(0.4, 0.3, 0.85).normalize();
        let light = EnvLight::new(EnvMap::from_fn(64, 32, |d| {
            let g = 20.0 * (30.0 * (d.dot(sun) - 1.0)).exp();
            [0.3 + g, 0.3 + g, 0.4 + g]
        }));
        let cam = camera(16);
        // Means over the whole image and over its four quadrants, so a strategy cannot be right only on average.
        let means = |strategy| {
            let v = s.render_view(&cam, &light, &settings(4096, strategy), 1, false);
            let mut sums = [0.0f64; 5];
            for (i, p) in v.radiance.iter().enumerate() {
                let (x, y) = (i % 16, i / 16);
                let value = f64::from(p[0] + p[1] + p[2]);
                sums[0] += value;
                sums[1 + (x / 8) + 2 * (y / 8)] += value;
            }
            sums
        };
        let (mis, light_only, bsdf_only) = (
            means(Strategy::Mis),
            means(Strategy::LightOnly),
            means(Strategy::BsdfOnly),
        );
        for k in 0..5 {
            let tolerance = (if k == 0 { 0.02 } else { 0.04 }) * mis[k] + 1e-3;
            assert!(
                (light_only[k] - mis[k]).abs() < tolerance,
                "region {k}: light-only {} vs MIS {}",
                light_only[k],
                mis[k]
            );
            assert!(
                (bsdf_only[k] - mis[k]).abs() < tolerance,
                "region {k}: BSDF-only {} vs MIS {}",
                bsdf_only[k],
                mis[k]
            );
        }
    }

    #[test]
    fn rendering_is_deterministic_for_a_seed() {
        let s = scene(Shape::Blob, MaterialDesc::default());
        let light = EnvLight::new(EnvMap::from_fn(32, 16, |d| [d.z.max(0.0) + 0.1; 3]));
        let a = s.render_view(&camera(12), &light, &settings(4, Strategy::Mis), 3, true);
        let b = s.render_view(&camera(12), &light, &settings(4, Strategy::Mis), 3, true);
        assert_eq!(a.radiance, b.radiance);
        assert_eq!(a.truth.unwrap().depth, b.truth.unwrap().depth);
    }
}
