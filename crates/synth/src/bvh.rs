//! A binned-SAH bounding volume hierarchy over triangles, flattened depth-first, with f32 Möller–Trumbore tests.

use glam::{Vec3, Vec3A};

/// Number of SAH bins per split axis.
const SAH_BINS: usize = 12;
/// Leaves hold at most this many triangles.
const MAX_LEAF_TRIANGLES: usize = 4;
/// Relative cost of one triangle test against one node traversal step.
const TRIANGLE_COST: f32 = 1.0;
const TRAVERSAL_COST: f32 = 1.0;
/// Depth of the traversal stack; a SAH tree over realistic meshes stays far below it.
const STACK_DEPTH: usize = 64;

/// A ray in f32 with a precomputed reciprocal direction.
#[derive(Clone, Copy, Debug)]
pub struct Ray {
    /// Origin.
    pub origin: Vec3,
    /// Unit direction.
    pub direction: Vec3,
    /// The origin and reciprocal direction as SIMD vectors, for the slab test.
    origin_simd: Vec3A,
    inverse_direction: Vec3A,
}

impl Ray {
    /// A ray from `origin` along the unit `direction`.
    #[inline]
    pub fn new(origin: Vec3, direction: Vec3) -> Ray {
        Ray {
            origin,
            direction,
            origin_simd: origin.into(),
            inverse_direction: Vec3A::from(direction).recip(),
        }
    }
}

/// The closest intersection: distance, triangle (index into the mesh given to [`Bvh::build`]) and barycentrics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Distance along the ray.
    pub t: f32,
    /// Triangle index in the original mesh order.
    pub triangle: u32,
    /// Barycentric weight of vertex 1.
    pub u: f32,
    /// Barycentric weight of vertex 2.
    pub v: f32,
}

#[derive(Clone, Copy, Debug)]
struct Node {
    // SIMD vectors: the slab test is the innermost loop of every ray.
    min: Vec3A,
    max: Vec3A,
    /// Interior: index of the right child (the left child follows the node). Leaf: first triangle.
    offset: u32,
    /// Triangles in a leaf; 0 for an interior node.
    count: u32,
}

/// A triangle stored for the intersection test: v0 and two edges.
#[derive(Clone, Copy, Debug)]
struct PackedTriangle {
    v0: Vec3,
    e1: Vec3,
    e2: Vec3,
}

/// The hierarchy: flattened nodes plus triangles in leaf order.
#[derive(Clone, Debug)]
pub struct Bvh {
    nodes: Vec<Node>,
    triangles: Vec<PackedTriangle>,
    /// Original index of each packed triangle.
    original: Vec<u32>,
}

#[derive(Clone, Copy)]
struct Bounds {
    min: Vec3,
    max: Vec3,
}

impl Bounds {
    const EMPTY: Bounds = Bounds {
        min: Vec3::splat(f32::INFINITY),
        max: Vec3::splat(f32::NEG_INFINITY),
    };
    fn grow(&mut self, p: Vec3) {
        self.min = self.min.min(p);
        self.max = self.max.max(p);
    }
    fn merge(&mut self, o: &Bounds) {
        self.min = self.min.min(o.min);
        self.max = self.max.max(o.max);
    }
    fn area(&self) -> f32 {
        let e = (self.max - self.min).max(Vec3::ZERO);
        2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)
    }
}

impl Bvh {
    /// Builds the hierarchy over triangles given by their three corners.
    pub fn build(corners: &[[Vec3; 3]]) -> Bvh {
        let mut order: Vec<u32> = (0..corners.len() as u32).collect();
        let centroids: Vec<Vec3> = corners.iter().map(|c| (c[0] + c[1] + c[2]) / 3.0).collect();
        let mut nodes = Vec::with_capacity(2 * corners.len().max(1));
        build_node(corners, &centroids, &mut order, 0, &mut nodes);
        let triangles = order
            .iter()
            .map(|&i| {
                let [a, b, c] = corners[i as usize];
                PackedTriangle {
                    v0: a,
                    e1: b - a,
                    e2: c - a,
                }
            })
            .collect();
        Bvh {
            nodes,
            triangles,
            original: order,
        }
    }

    /// The closest hit with t in (t_min, t_max).
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        let mut closest = t_max;
        self.traverse(ray, t_min, &mut closest, |index, t, u, v| {
            best = Some(Hit {
                t,
                triangle: index,
                u,
                v,
            });
            false
        });
        best
    }

    /// Whether anything lies along the ray with t in (t_min, t_max).
    #[inline]
    pub fn occluded(&self, ray: &Ray, t_min: f32, t_max: f32) -> bool {
        let mut any = false;
        let mut closest = t_max;
        self.traverse(ray, t_min, &mut closest, |_, _, _, _| {
            any = true;
            true
        });
        any
    }

    /// Walks the tree nearest child first; `on_hit` gets every hit closer than `closest` (which shrinks) and
    /// returns whether to stop. The stack keeps each farther child's entry distance so nodes behind a hit are
    /// skipped.
    #[inline]
    fn traverse(
        &self,
        ray: &Ray,
        t_min: f32,
        closest: &mut f32,
        mut on_hit: impl FnMut(u32, f32, f32, f32) -> bool,
    ) {
        let Some(root) = self.nodes.first() else {
            return;
        };
        if slab(ray, root.min, root.max, t_min, *closest).is_none() {
            return;
        }
        let mut stack = [(0u32, 0.0f32); STACK_DEPTH];
        let mut top = 0usize;
        // The node being visited; its box is known to be entered before `closest`.
        let mut current = 0u32;
        loop {
            let node = &self.nodes[current as usize];
            if node.count > 0 {
                let first = node.offset as usize;
                for k in first..first + node.count as usize {
                    if let Some((t, u, v)) =
                        moller_trumbore(ray, &self.triangles[k], t_min, *closest)
                    {
                        *closest = t;
                        if on_hit(self.original[k], t, u, v) {
                            return;
                        }
                    }
                }
            } else {
                let (left, right) = (current + 1, node.offset);
                let l = &self.nodes[left as usize];
                let r = &self.nodes[right as usize];
                let hit_left = slab(ray, l.min, l.max, t_min, *closest);
                let hit_right = slab(ray, r.min, r.max, t_min, *closest);
                // Descend into the nearer child at once and keep the farther one for later.
                match (hit_left, hit_right) {
                    (Some(dl), Some(dr)) => {
                        let (near, far) = if dl <= dr {
                            (left, (right, dr))
                        } else {
                            (right, (left, dl))
                        };
                        if top < STACK_DEPTH {
                            stack[top] = far;
                            top += 1;
                        }
                        current = near;
                        continue;
                    }
                    (Some(_), None) => {
                        current = left;
                        continue;
                    }
                    (None, Some(_)) => {
                        current = right;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // Resume with the nearest pending node that still lies before the closest hit.
            loop {
                if top == 0 {
                    return;
                }
                top -= 1;
                let (index, entry) = stack[top];
                if entry <= *closest {
                    current = index;
                    break;
                }
            }
        }
    }
}

/// Entry distance of the ray into the box, or `None` when it misses within (t_min, t_max).
#[inline]
fn slab(ray: &Ray, min: Vec3A, max: Vec3A, t_min: f32, t_max: f32) -> Option<f32> {
    let t0 = (min - ray.origin_simd) * ray.inverse_direction;
    let t1 = (max - ray.origin_simd) * ray.inverse_direction;
    let near = t0.min(t1).max_element().max(t_min);
    let far = t0.max(t1).min_element().min(t_max);
    (near <= far).then_some(near)
}

#[inline]
fn moller_trumbore(
    ray: &Ray,
    tri: &PackedTriangle,
    t_min: f32,
    t_max: f32,
) -> Option<(f32, f32, f32)> {
    let p = ray.direction.cross(tri.e2);
    let det = tri.e1.dot(p);
    if det.abs() < f32::MIN_POSITIVE {
        return None;
    }
    let inv = 1.0 / det;
    let s = ray.origin - tri.v0;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(tri.e1);
    let v = ray.direction.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = tri.e2.dot(q) * inv;
    (t > t_min && t < t_max).then_some((t, u, v))
}

/// Builds the subtree over `order[..]` (a slice of the global order starting at `start`) and returns its index.
fn build_node(
    corners: &[[Vec3; 3]],
    centroids: &[Vec3],
    order: &mut [u32],
    start: usize,
    nodes: &mut Vec<Node>,
) {
    let mut bounds = Bounds::EMPTY;
    let mut centroid_bounds = Bounds::EMPTY;
    for &i in order.iter() {
        for &c in &corners[i as usize] {
            bounds.grow(c);
        }
        centroid_bounds.grow(centroids[i as usize]);
    }
    let index = nodes.len();
    nodes.push(Node {
        min: bounds.min.into(),
        max: bounds.max.into(),
        offset: start as u32,
        count: order.len() as u32,
    });
    if order.len() <= MAX_LEAF_TRIANGLES {
        return;
    }
    let Some((axis, split)) = best_split(corners, centroids, order, &bounds, &centroid_bounds)
    else {
        return;
    };
    let extent = centroid_bounds.max[axis] - centroid_bounds.min[axis];
    let bin_of = |c: Vec3| {
        (((c[axis] - centroid_bounds.min[axis]) / extent * SAH_BINS as f32) as usize)
            .min(SAH_BINS - 1)
    };
    let mut mid = 0;
    for k in 0..order.len() {
        if bin_of(centroids[order[k] as usize]) < split {
            order.swap(k, mid);
            mid += 1;
        }
    }
    if mid == 0 || mid == order.len() {
        return;
    }
    let (left, right) = order.split_at_mut(mid);
    build_node(corners, centroids, left, start, nodes);
    let right_index = nodes.len() as u32;
    build_node(corners, centroids, right, start + mid, nodes);
    nodes[index].offset = right_index;
    nodes[index].count = 0;
}

/// The SAH-best (axis, first bin of the right side), or `None` when a leaf is cheaper.
fn best_split(
    corners: &[[Vec3; 3]],
    centroids: &[Vec3],
    order: &[u32],
    bounds: &Bounds,
    centroid_bounds: &Bounds,
) -> Option<(usize, usize)> {
    let leaf_cost = TRIANGLE_COST * order.len() as f32;
    let mut best: Option<(f32, usize, usize)> = None;
    for axis in 0..3 {
        let extent = centroid_bounds.max[axis] - centroid_bounds.min[axis];
        if extent <= 0.0 {
            continue;
        }
        let mut bin_bounds = [Bounds::EMPTY; SAH_BINS];
        let mut bin_counts = [0usize; SAH_BINS];
        for &i in order {
            let c = centroids[i as usize];
            let b = (((c[axis] - centroid_bounds.min[axis]) / extent * SAH_BINS as f32) as usize)
                .min(SAH_BINS - 1);
            bin_counts[b] += 1;
            for &p in &corners[i as usize] {
                bin_bounds[b].grow(p);
            }
        }
        let mut right_area = [0.0f32; SAH_BINS];
        let mut right_count = [0usize; SAH_BINS];
        let mut acc = Bounds::EMPTY;
        let mut n = 0;
        for b in (1..SAH_BINS).rev() {
            acc.merge(&bin_bounds[b]);
            n += bin_counts[b];
            right_area[b] = acc.area();
            right_count[b] = n;
        }
        let mut acc = Bounds::EMPTY;
        let mut n = 0;
        for split in 1..SAH_BINS {
            acc.merge(&bin_bounds[split - 1]);
            n += bin_counts[split - 1];
            if n == 0 || right_count[split] == 0 {
                continue;
            }
            let cost = TRAVERSAL_COST
                + TRIANGLE_COST
                    * (acc.area() * n as f32 + right_area[split] * right_count[split] as f32)
                    / bounds.area().max(f32::MIN_POSITIVE);
            if best.is_none_or(|(c, _, _)| cost < c) {
                best = Some((cost, axis, split));
            }
        }
    }
    best.filter(|(cost, _, _)| *cost < leaf_cost || order.len() > 4 * MAX_LEAF_TRIANGLES)
        .map(|(_, a, s)| (a, s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn bvh_agrees_with_brute_force() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(3);
        let mut corners = Vec::new();
        for _ in 0..500 {
            let c = Vec3::new(rng.random(), rng.random(), rng.random()) * 4.0 - 2.0;
            let tri: [Vec3; 3] = std::array::from_fn(|_| {
                c + (Vec3::new(rng.random(), rng.random(), rng.random()) - 0.5) * 0.4
            });
            corners.push(tri);
        }
        let bvh = Bvh::build(&corners);
        for _ in 0..500 {
            let o = Vec3::new(rng.random(), rng.random(), rng.random()) * 6.0 - 3.0;
            let d = (Vec3::new(rng.random(), rng.random(), rng.random()) - 0.5).normalize();
            let ray = Ray::new(o, d);
            let brute = corners
                .iter()
                .enumerate()
                .filter_map(|(i, c)| {
                    let p = PackedTriangle {
                        v0: c[0],
                        e1: c[1] - c[0],
                        e2: c[2] - c[0],
                    };
                    moller_trumbore(&ray, &p, 0.0, f32::INFINITY).map(|(t, _, _)| (t, i as u32))
                })
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let hit = bvh
                .intersect(&ray, 0.0, f32::INFINITY)
                .map(|h| (h.t, h.triangle));
            assert_eq!(hit, brute);
            assert_eq!(bvh.occluded(&ray, 0.0, f32::INFINITY), brute.is_some());
        }
    }
}
