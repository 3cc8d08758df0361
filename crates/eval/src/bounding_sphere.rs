//! The smallest sphere enclosing a point set, used to normalise Chamfer distances by the object's size.
//!
//! Exact up to floating-point tolerance: Welzl's algorithm (1991) in its iterative form (one nested loop per
//! boundary point, up to four), over the points in a seeded random order so that the expected cost is linear.

use glam::{DMat3, DVec3};
use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_pcg::Pcg64;
use serde::Serialize;

use crate::error::EvalError;

/// Fixed shuffle seed: the result does not depend on it, only the running time does.
const SHUFFLE_SEED: u64 = 0x5eed_b0b5;
/// Containment slack relative to the point set's extent, so rounding does not restart the search forever.
const RELATIVE_TOLERANCE: f64 = 1e-10;
/// Below this |det| (relative to the edge lengths) four points count as coplanar.
const COPLANAR: f64 = 1e-12;

/// A sphere by centre and radius.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BoundingSphere {
    /// Centre.
    pub centre: DVec3,
    /// Radius.
    pub radius: f64,
}

impl BoundingSphere {
    fn contains(&self, p: DVec3, tolerance: f64) -> bool {
        p.distance(self.centre) <= self.radius + tolerance
    }
}

/// The minimal enclosing sphere of `points` (finite, at least one).
pub fn bounding_sphere(points: &[DVec3]) -> Result<BoundingSphere, EvalError> {
    if points.is_empty() {
        return Err(EvalError::Empty("bounding sphere points"));
    }
    if let Some(index) = points.iter().position(|p| !p.is_finite()) {
        return Err(EvalError::NotFinite {
            what: "bounding sphere points",
            index,
        });
    }
    let (lo, hi) = points.iter().fold((points[0], points[0]), |(lo, hi), &p| {
        (lo.min(p), hi.max(p))
    });
    let tolerance =
        RELATIVE_TOLERANCE * (hi - lo).length().max(hi.abs().max(lo.abs()).max_element());
    let mut order = points.to_vec();
    order.shuffle(&mut Pcg64::seed_from_u64(SHUFFLE_SEED));
    let mut sphere = BoundingSphere {
        centre: order[0],
        radius: 0.0,
    };
    for i in 1..order.len() {
        if !sphere.contains(order[i], tolerance) {
            sphere = with_one(&order[..i], order[i], tolerance);
        }
    }
    Ok(sphere)
}

/// Smallest sphere enclosing `points` with `q` on its boundary.
fn with_one(points: &[DVec3], q: DVec3, tolerance: f64) -> BoundingSphere {
    let mut sphere = BoundingSphere {
        centre: q,
        radius: 0.0,
    };
    for (j, &p) in points.iter().enumerate() {
        if !sphere.contains(p, tolerance) {
            sphere = with_two(&points[..j], q, p, tolerance);
        }
    }
    sphere
}

/// Smallest sphere enclosing `points` with `q1`, `q2` on its boundary.
fn with_two(points: &[DVec3], q1: DVec3, q2: DVec3, tolerance: f64) -> BoundingSphere {
    let mut sphere = diametral(q1, q2);
    for (k, &p) in points.iter().enumerate() {
        if !sphere.contains(p, tolerance) {
            sphere = with_three(&points[..k], q1, q2, p, tolerance);
        }
    }
    sphere
}

/// Smallest sphere enclosing `points` with `q1`, `q2`, `q3` on its boundary.
fn with_three(points: &[DVec3], q1: DVec3, q2: DVec3, q3: DVec3, tolerance: f64) -> BoundingSphere {
    let mut sphere = circumscribed_three(q1, q2, q3);
    for &p in points {
        if !sphere.contains(p, tolerance) {
            sphere = circumscribed_four([q1, q2, q3, p], tolerance);
        }
    }
    sphere
}

fn diametral(a: DVec3, b: DVec3) -> BoundingSphere {
    BoundingSphere {
        centre: (a + b) / 2.0,
        radius: a.distance(b) / 2.0,
    }
}

/// The smallest sphere through three points (centred on their circumcircle); collinear points give the
/// sphere on their farthest pair.
fn circumscribed_three(a: DVec3, b: DVec3, c: DVec3) -> BoundingSphere {
    let (ab, ac) = (b - a, c - a);
    let n = ab.cross(ac);
    let n2 = n.length_squared();
    if n2 <= COPLANAR * ab.length_squared() * ac.length_squared() {
        return [diametral(a, b), diametral(a, c), diametral(b, c)]
            .into_iter()
            .max_by(|x, y| x.radius.total_cmp(&y.radius))
            .expect("three candidates");
    }
    let offset =
        (ac.length_squared() * n.cross(ab) + ab.length_squared() * ac.cross(n)) / (2.0 * n2);
    BoundingSphere {
        centre: a + offset,
        radius: offset.length(),
    }
}

/// The sphere through four points; when they are (numerically) coplanar, the smallest sphere on two or three of
/// them that encloses all four.
fn circumscribed_four(q: [DVec3; 4], tolerance: f64) -> BoundingSphere {
    let (u, v, w) = (q[1] - q[0], q[2] - q[0], q[3] - q[0]);
    let rows = DMat3::from_cols(u, v, w).transpose();
    let det = rows.determinant();
    if det.abs() > COPLANAR * u.length() * v.length() * w.length() {
        let offset = rows.inverse()
            * (0.5 * DVec3::new(u.length_squared(), v.length_squared(), w.length_squared()));
        return BoundingSphere {
            centre: q[0] + offset,
            radius: offset.length(),
        };
    }
    let pairs =
        [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)].map(|(i, j)| diametral(q[i], q[j]));
    let triples = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]
        .map(|(i, j, k)| circumscribed_three(q[i], q[j], q[k]));
    pairs
        .into_iter()
        .chain(triples)
        .filter(|s| q.iter().all(|&p| s.contains(p, tolerance)))
        .min_by(|x, y| x.radius.total_cmp(&y.radius))
        .unwrap_or_else(|| circumscribed_three(q[0], q[1], q[2]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::RngExt;

    #[test]
    fn cube_corners_give_the_circumscribed_sphere() {
        let corners: Vec<DVec3> = (0..8)
            .map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        let s = bounding_sphere(&corners).unwrap();
        assert!(
            (s.centre - DVec3::splat(0.5)).length() < 1e-12,
            "centre {}",
            s.centre
        );
        assert!(
            (s.radius - 3f64.sqrt() / 2.0).abs() < 1e-12,
            "radius {}",
            s.radius
        );
    }

    #[test]
    fn matches_brute_force_on_small_random_sets() {
        let mut rng = Pcg64::seed_from_u64(11);
        for _ in 0..20 {
            let points: Vec<DVec3> = (0..9)
                .map(|_| {
                    DVec3::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-2.0..2.0),
                        rng.random_range(0.0..0.5),
                    )
                })
                .collect();
            let s = bounding_sphere(&points).unwrap();
            let tol = 1e-9;
            assert!(
                points.iter().all(|&p| s.contains(p, tol)),
                "a point lies outside"
            );
            // The minimal sphere is determined by at most four points: no candidate that encloses all is smaller.
            let n = points.len();
            let mut best = f64::INFINITY;
            for a in 0..n {
                for b in a + 1..n {
                    let mut candidates = vec![diametral(points[a], points[b])];
                    for c in b + 1..n {
                        candidates.push(circumscribed_three(points[a], points[b], points[c]));
                        for d in c + 1..n {
                            candidates.push(circumscribed_four(
                                [points[a], points[b], points[c], points[d]],
                                tol,
                            ));
                        }
                    }
                    for cand in candidates {
                        if points.iter().all(|&p| cand.contains(p, tol)) {
                            best = best.min(cand.radius);
                        }
                    }
                }
            }
            assert!(
                (s.radius - best).abs() < 1e-9,
                "welzl {} vs brute force {best}",
                s.radius
            );
        }
    }

    #[test]
    fn points_on_a_sphere_recover_it() {
        let mut rng = Pcg64::seed_from_u64(5);
        let centre = DVec3::new(100.0, -50.0, 20.0);
        let points: Vec<DVec3> = (0..20_000)
            .map(|_| {
                let d = DVec3::new(
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                );
                centre + 30.0 * d.normalize()
            })
            .collect();
        let s = bounding_sphere(&points).unwrap();
        assert!((s.radius - 30.0).abs() < 0.05, "radius {}", s.radius);
        assert!((s.centre - centre).length() < 0.05, "centre {}", s.centre);
        assert_eq!(
            bounding_sphere(&[]).unwrap_err(),
            EvalError::Empty("bounding sphere points")
        );
        assert!(matches!(
            bounding_sphere(&[DVec3::NAN]),
            Err(EvalError::NotFinite { index: 0, .. })
        ));
    }
}
