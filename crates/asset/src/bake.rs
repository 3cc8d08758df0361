//! Texture baking: which surface point each texel of an atlas covers, the materials there from a caller's
//! function, and dilation past the charts' borders.
//!
//! The baker knows nothing of how materials are represented: it hands batches of surface points and unit normals
//! to a [`MaterialFn`] and stores the [`PbrSample`]s it returns, the quantities glTF's metallic–roughness material
//! with `KHR_materials_specular` keeps in its maps.
//!
//! * Rasterisation: a texel belongs to the triangle that contains its centre ((x + ½, y + ½)/size in UV space); its
//!   point and normal are the barycentric blends of the triangle's corners (the normal renormalised). Texels whose
//!   centre no triangle contains are empty.
//! * Dilation: empty texels within [`BakeOptions::dilation`] texels of a chart take, ring by ring, the mean of
//!   their already filled 8-neighbours, so bilinear filtering and mip-maps near a chart's border read the chart's
//!   own values instead of the background.

use glam::DVec3;
use rayon::prelude::*;

use crate::atlas::Atlas;
use crate::tangents::{TangentAtlas, tangent_space_normal};

/// Texels per call of the material function (bounds the caller's buffers; calls run in parallel).
const MATERIAL_BATCH: usize = 1 << 14;
/// Barycentric slack of the inside test, so a texel centre on an edge shared by two triangles is not lost to
/// rounding.
const INSIDE_EPSILON: f64 = 1e-9;
/// An unclaimed texel.
const NO_TRIANGLE: u32 = u32::MAX;

/// The material at one surface point, as the glTF maps store it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PbrSample {
    /// Base colour (the diffuse albedo of a dielectric), linear RGB in [0, 1].
    pub base_colour: [f32; 3],
    /// Perceptual roughness r (GGX α = r²), in [0, 1].
    pub roughness: f32,
    /// Metalness in [0, 1].
    pub metallic: f32,
    /// Reflectance at normal incidence F₀ of the dielectric specular lobe, linear RGB in [0, 1].
    pub specular_f0: [f32; 3],
    /// The detailed surface's unit normal there (the SDF's, in the frame of the points): the normal map stores it
    /// against the mesh's tangent frame.
    pub normal: [f32; 3],
}

/// The caller's materials: for surface points and their unit normals (same length), one sample per point.
pub trait MaterialFn: Fn(&[[f32; 3]], &[[f32; 3]]) -> Vec<PbrSample> + Sync {}

impl<F: Fn(&[[f32; 3]], &[[f32; 3]]) -> Vec<PbrSample> + Sync> MaterialFn for F {}

/// Errors baking.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum BakeError {
    /// The vertex normals or tangents do not match the atlas's vertices.
    #[error("{normals} vertex normals or tangents for {vertices} atlas vertices")]
    NormalCount {
        /// Normals given.
        normals: usize,
        /// Vertices of the atlas.
        vertices: usize,
    },
    /// The material function returned the wrong number of samples.
    #[error("the material function returned {got} samples for {asked} points")]
    SampleCount {
        /// Points asked.
        asked: usize,
        /// Samples returned.
        got: usize,
    },
    /// No texel centre fell inside any triangle.
    #[error("no texel of the {size}×{size} atlas lies inside a triangle")]
    NothingCovered {
        /// Page size.
        size: u32,
    },
}

/// How to bake.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BakeOptions {
    /// Rings of empty texels filled around the charts.
    pub dilation: u32,
}

/// The texels an atlas covers, with their surface points and normals.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Coverage {
    /// Page size in texels.
    pub size: u32,
    /// Row-major index (y · size + x) of each covered texel, in increasing order.
    pub texels: Vec<u32>,
    /// Surface point of each covered texel (the atlas's frame).
    pub points: Vec<[f32; 3]>,
    /// Unit normal of each covered texel.
    pub normals: Vec<[f32; 3]>,
    /// Interpolated MikkTSpace tangent of each covered texel (xyz not renormalised, w = ±1).
    pub tangents: Vec<[f32; 4]>,
}

/// Baked maps: one entry per texel, row-major, `size` × `size`.
#[derive(Clone, Debug, PartialEq)]
pub struct MaterialMaps {
    /// Page size in texels.
    pub size: u32,
    /// Whether a texel is covered by a chart (before dilation).
    pub covered: Vec<bool>,
    /// Base colour, linear RGB.
    pub base_colour: Vec<[f32; 3]>,
    /// Roughness and metalness.
    pub roughness_metallic: Vec<[f32; 2]>,
    /// Specular F₀, linear RGB.
    pub specular_f0: Vec<[f32; 3]>,
    /// The detail normal in tangent space (x right, y up, z out; (0, 0, 1) where nothing is covered).
    pub normal: Vec<[f32; 3]>,
}

/// Finds the surface point, normal and tangent behind every texel of `mesh`'s atlas (module docs).
pub fn rasterise(mesh: &TangentAtlas) -> Result<Coverage, BakeError> {
    let (atlas, normals) = (&mesh.atlas, &mesh.normals);
    if normals.len() != atlas.positions.len() || mesh.tangents.len() != atlas.positions.len() {
        return Err(BakeError::NormalCount {
            normals: normals.len().min(mesh.tangents.len()),
            vertices: atlas.positions.len(),
        });
    }
    let size = atlas.size as usize;
    // Each texel is claimed by the first triangle containing its centre; charts do not overlap, and inside a
    // chart only texels on a shared edge are contested, where both triangles give the same point.
    let mut owner = vec![NO_TRIANGLE; size * size];
    for (t, tri) in atlas.triangles.iter().enumerate() {
        let uv = texel_corners(atlas, tri);
        let lo = |a: usize| uv.iter().map(|p| p[a]).fold(f64::INFINITY, f64::min);
        let hi = |a: usize| uv.iter().map(|p| p[a]).fold(f64::NEG_INFINITY, f64::max);
        let span = |a: usize| {
            let first = (lo(a) - 0.5).ceil().max(0.0) as i64;
            let last = ((hi(a) - 0.5).floor() as i64).min(size as i64 - 1);
            first..=last
        };
        for y in span(1) {
            for x in span(0).clone() {
                let i = y as usize * size + x as usize;
                if owner[i] == NO_TRIANGLE
                    && barycentric(uv, [x as f64 + 0.5, y as f64 + 0.5])
                        .is_some_and(|b| b.iter().all(|&w| w >= -INSIDE_EPSILON))
                {
                    owner[i] = t as u32;
                }
            }
        }
    }
    let tangent_xyz: Vec<DVec3> = mesh
        .tangents
        .iter()
        .map(|t| DVec3::new(t[0].into(), t[1].into(), t[2].into()))
        .collect();
    let mut coverage = Coverage {
        size: atlas.size,
        ..Coverage::default()
    };
    for (i, &t) in owner.iter().enumerate() {
        if t == NO_TRIANGLE {
            continue;
        }
        let tri = atlas.triangles[t as usize];
        let centre = [(i % size) as f64 + 0.5, (i / size) as f64 + 0.5];
        let Some(b) = barycentric(texel_corners(atlas, &tri), centre) else {
            continue;
        };
        let blend = |values: &[DVec3]| {
            tri.iter()
                .zip(b)
                .fold(DVec3::ZERO, |acc, (&v, w)| acc + values[v as usize] * w)
        };
        coverage.texels.push(i as u32);
        coverage
            .points
            .push(blend(&atlas.positions).as_vec3().to_array());
        coverage
            .normals
            .push(blend(normals).normalize_or(DVec3::Z).as_vec3().to_array());
        let t = blend(&tangent_xyz).as_vec3();
        coverage
            .tangents
            .push([t.x, t.y, t.z, mesh.tangents[tri[0] as usize][3]]);
    }
    if coverage.texels.is_empty() {
        return Err(BakeError::NothingCovered { size: atlas.size });
    }
    Ok(coverage)
}

/// The corners of triangle `tri` of `atlas` in texel units.
fn texel_corners(atlas: &Atlas, tri: &[u32; 3]) -> [[f64; 2]; 3] {
    let s = f64::from(atlas.size);
    tri.map(|v| {
        let c = atlas.uvs[v as usize];
        [f64::from(c[0]) * s, f64::from(c[1]) * s]
    })
}

/// The barycentric coordinates of `p` in the 2D triangle `t`, or `None` when it has no area.
fn barycentric(t: [[f64; 2]; 3], p: [f64; 2]) -> Option<[f64; 3]> {
    let area = cross(t[0], t[1], t[2]);
    (area.abs() >= f64::MIN_POSITIVE).then(|| {
        [
            cross(p, t[1], t[2]) / area,
            cross(t[0], p, t[2]) / area,
            cross(t[0], t[1], p) / area,
        ]
    })
}

/// Twice the signed area of the 2D triangle (a, b, c).
fn cross(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Evaluates `materials` at every covered texel (in parallel batches) and dilates the maps (module docs).
pub fn bake(
    coverage: &Coverage,
    options: BakeOptions,
    materials: &impl MaterialFn,
) -> Result<MaterialMaps, BakeError> {
    let samples: Vec<Vec<PbrSample>> = coverage
        .points
        .par_chunks(MATERIAL_BATCH)
        .zip(coverage.normals.par_chunks(MATERIAL_BATCH))
        .map(|(points, normals)| {
            let out = materials(points, normals);
            if out.len() == points.len() {
                Ok(out)
            } else {
                Err(BakeError::SampleCount {
                    asked: points.len(),
                    got: out.len(),
                })
            }
        })
        .collect::<Result<_, _>>()?;
    let texels = (coverage.size as usize).pow(2);
    let mut maps = MaterialMaps {
        size: coverage.size,
        covered: vec![false; texels],
        base_colour: vec![[0.0; 3]; texels],
        roughness_metallic: vec![[0.0; 2]; texels],
        specular_f0: vec![[0.0; 3]; texels],
        normal: vec![[0.0, 0.0, 1.0]; texels],
    };
    for (k, (&t, sample)) in coverage
        .texels
        .iter()
        .zip(samples.iter().flatten())
        .enumerate()
    {
        let t = t as usize;
        maps.normal[t] =
            tangent_space_normal(coverage.normals[k], coverage.tangents[k], sample.normal);
        maps.covered[t] = true;
        maps.base_colour[t] = sample.base_colour;
        maps.roughness_metallic[t] = [sample.roughness, sample.metallic];
        maps.specular_f0[t] = sample.specular_f0;
    }
    let plan = DilationPlan::new(&maps.covered, coverage.size, options.dilation);
    plan.apply(&mut maps.base_colour);
    plan.apply(&mut maps.roughness_metallic);
    plan.apply(&mut maps.specular_f0);
    plan.apply(&mut maps.normal);
    Ok(maps)
}

/// Which empty texels dilation fills, in order, and from which neighbours: computed once from the coverage and
/// applied to every map.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DilationPlan {
    /// Texels to fill, ring by ring.
    targets: Vec<u32>,
    /// `sources[starts[k]..starts[k + 1]]` are the neighbours whose mean fills `targets[k]`.
    starts: Vec<u32>,
    sources: Vec<u32>,
}

impl DilationPlan {
    /// The plan that fills `rings` rings of empty texels around the `filled` ones of a `size` × `size` page.
    pub fn new(filled: &[bool], size: u32, rings: u32) -> Self {
        let size = size as i64;
        let mut filled = filled.to_vec();
        let mut plan = Self {
            starts: vec![0],
            ..Self::default()
        };
        let neighbours = |i: usize| {
            let (x, y) = (i as i64 % size, i as i64 / size);
            (-1..=1)
                .flat_map(move |dy| (-1..=1).map(move |dx| (x + dx, y + dy)))
                .filter(move |&(nx, ny)| {
                    (nx, ny) != (x, y) && (0..size).contains(&nx) && (0..size).contains(&ny)
                })
                .map(move |(nx, ny)| (ny * size + nx) as usize)
        };
        let mut frontier: Vec<usize> = (0..filled.len()).filter(|&i| filled[i]).collect();
        for _ in 0..rings {
            let mut ring: Vec<usize> = frontier
                .iter()
                .flat_map(|&i| neighbours(i))
                .filter(|&n| !filled[n])
                .collect();
            ring.sort_unstable();
            ring.dedup();
            if ring.is_empty() {
                break;
            }
            for &t in &ring {
                plan.targets.push(t as u32);
                plan.sources
                    .extend(neighbours(t).filter(|&n| filled[n]).map(|n| n as u32));
                plan.starts.push(plan.sources.len() as u32);
            }
            // Marked after the whole ring, so a ring reads only the rings before it.
            for &t in &ring {
                filled[t] = true;
            }
            frontier = ring;
        }
        plan
    }

    /// Fills the plan's texels of `values` (row-major, one entry per texel).
    pub fn apply<const N: usize>(&self, values: &mut [[f32; N]]) {
        for (k, &t) in self.targets.iter().enumerate() {
            let sources = &self.sources[self.starts[k] as usize..self.starts[k + 1] as usize];
            let mut sum = [0.0f32; N];
            for &s in sources {
                for (acc, v) in sum.iter_mut().zip(values[s as usize]) {
                    *acc += v;
                }
            }
            values[t as usize] = sum.map(|v| v / sources.len() as f32);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::atlas::build_atlas;
    use crate::simplify::tests::uv_sphere;
    use crate::tangents::mikktspace_tangents;

    /// The texel of `values` (a baked map) nearest to UV `uv`.
    fn sample_nearest<const N: usize>(values: &[[f32; N]], size: u32, uv: [f32; 2]) -> [f32; N] {
        let texel =
            |c: f32| ((c * size as f32).floor() as i64).clamp(0, i64::from(size) - 1) as usize;
        values[texel(uv[1]) * size as usize + texel(uv[0])]
    }

    /// A smooth analytic colour of position.
    fn colour_at(p: [f32; 3]) -> [f32; 3] {
        [
            0.5 + 0.4 * p[0],
            0.5 + 0.4 * p[1] * p[2],
            0.5 + 0.3 * (2.0 * p[2]).sin(),
        ]
    }

    fn analytic(points: &[[f32; 3]], normals: &[[f32; 3]]) -> Vec<PbrSample> {
        points
            .iter()
            .zip(normals)
            .map(|(&p, &n)| PbrSample {
                base_colour: colour_at(p),
                roughness: 0.5 + 0.4 * n[2],
                metallic: 0.0,
                specular_f0: [0.04, 0.05, 0.06],
                normal: n,
            })
            .collect()
    }

    #[test]
    fn baked_maps_read_back_the_analytic_colour_at_the_vertices() {
        let sphere = uv_sphere(24);
        let size = 256;
        let atlas = build_atlas(&sphere, size, 4).unwrap();
        // On the unit sphere the outward normal is the position.
        let normals: Vec<DVec3> = atlas.positions.iter().map(|p| p.normalize()).collect();
        let coverage = rasterise(&mikktspace_tangents(&atlas, &normals).unwrap()).unwrap();
        for (p, n) in coverage.points.iter().zip(&coverage.normals) {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((len - 1.0).abs() < 1e-5);
            let radius = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            assert!(radius > 0.99 && radius <= 1.0 + 1e-5, "{radius}");
        }
        let maps = bake(&coverage, BakeOptions { dilation: 4 }, &analytic).unwrap();
        let covered = maps.covered.iter().filter(|&&c| c).count();
        assert_eq!(covered, coverage.texels.len());
        // A vertex's UV can lie on a chart's border, where the nearest texel is a dilated one: the dilation carries
        // the chart's own values there, so the colour still matches to within its change over a texel or
        // two (the sphere is 2π around, about 0.03 per texel on this page).
        let mut worst = 0.0f32;
        for (v, uv) in atlas.uvs.iter().enumerate() {
            let p = atlas.positions[v].as_vec3().to_array();
            let want = colour_at(p);
            let got = sample_nearest(&maps.base_colour, size, *uv);
            for c in 0..3 {
                worst = worst.max((got[c] - want[c]).abs());
            }
            let rm = sample_nearest(&maps.roughness_metallic, size, *uv);
            assert!((rm[0] - (0.5 + 0.4 * p[2])).abs() < 0.05, "{rm:?} at {p:?}");
            assert_eq!(rm[1], 0.0);
            let f0 = sample_nearest(&maps.specular_f0, size, *uv);
            assert!(
                (f0[0] - 0.04).abs() < 1e-6 && (f0[2] - 0.06).abs() < 1e-6,
                "{f0:?}"
            );
        }
        assert!(worst < 0.02, "largest colour error at a vertex {worst}");
        // The detail normal is the mesh's own: the normal map is the unperturbed (0, 0, 1) everywhere.
        for n in &maps.normal {
            assert!((n[2] - 1.0).abs() < 1e-4, "{n:?}");
        }
    }

    #[test]
    fn dilation_fills_rings_around_the_charts_from_their_own_values() {
        // One filled texel in the middle of a 9 × 9 page: two rings fill the 5 × 5 block around it.
        let size = 9;
        let mut filled = vec![false; 81];
        filled[4 * 9 + 4] = true;
        let plan = DilationPlan::new(&filled, size, 2);
        assert_eq!(plan.targets.len(), 24);
        let mut values = vec![[0.0f32; 1]; 81];
        values[4 * 9 + 4] = [2.0];
        plan.apply(&mut values);
        for y in 0..9 {
            for x in 0..9 {
                let inside = (2..=6).contains(&x) && (2..=6).contains(&y);
                assert_eq!(
                    values[y * 9 + x][0],
                    if inside { 2.0 } else { 0.0 },
                    "({x}, {y})"
                );
            }
        }
        assert!(DilationPlan::new(&filled, size, 0).targets.is_empty());
    }

    #[test]
    fn wrong_lengths_are_refused() {
        let atlas = build_atlas(&uv_sphere(6), 64, 2).unwrap();
        let normals: Vec<DVec3> = atlas.positions.iter().map(|p| p.normalize()).collect();
        let mut mesh = mikktspace_tangents(&atlas, &normals).unwrap();
        let vertices = mesh.atlas.positions.len();
        mesh.tangents.pop();
        assert_eq!(
            rasterise(&mesh).unwrap_err(),
            BakeError::NormalCount {
                normals: vertices - 1,
                vertices
            }
        );
        let coverage = rasterise(&mikktspace_tangents(&atlas, &normals).unwrap()).unwrap();
        let short = |_: &[[f32; 3]], _: &[[f32; 3]]| Vec::new();
        assert!(matches!(
            bake(&coverage, BakeOptions { dilation: 1 }, &short).unwrap_err(),
            BakeError::SampleCount { got: 0, .. }
        ));
    }
}
