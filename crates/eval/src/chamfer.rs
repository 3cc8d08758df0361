//! Chamfer distance and F-score between point sets, and the mesh protocol of the project's evaluation:
//! area-uniform samples of both meshes, distances in world units and divided by the ground truth's bounding-sphere
//! radius.
//!
//! accuracy = mean distance from each predicted point to its nearest ground-truth point; completeness = the same
//! from ground truth to prediction; chamfer = their mean. At a threshold τ, precision is the fraction of predicted
//! points within τ of the ground truth, recall the fraction of ground-truth points within τ of the prediction, and
//! F-score their harmonic mean. No outlier cap is applied (the DTU protocol's `max_dist` is a separate step).

use glam::DVec3;
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rayon::prelude::*;
use serde::Serialize;

use crate::bounding_sphere::{BoundingSphere, bounding_sphere};
use crate::error::EvalError;

/// Chamfer statistics between a prediction and the ground truth, all distances in one unit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ChamferReport {
    /// Mean prediction → ground-truth nearest distance.
    pub accuracy: f64,
    /// Mean ground-truth → prediction nearest distance.
    pub completeness: f64,
    /// (accuracy + completeness) / 2.
    pub chamfer: f64,
    /// The F-score threshold τ, in the same unit.
    pub threshold: f64,
    /// Fraction of predicted points within τ of the ground truth.
    pub precision: f64,
    /// Fraction of ground-truth points within τ of the prediction.
    pub recall: f64,
    /// 2·precision·recall / (precision + recall), 0 when both are 0.
    pub f_score: f64,
}

impl ChamferReport {
    /// The same report with every distance divided by `unit` (fractions unchanged).
    pub fn in_units_of(&self, unit: f64) -> Self {
        Self {
            accuracy: self.accuracy / unit,
            completeness: self.completeness / unit,
            chamfer: self.chamfer / unit,
            threshold: self.threshold / unit,
            ..*self
        }
    }
}

/// The mesh protocol's result: world units, and normalised by the ground truth's bounding-sphere radius.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MeshChamfer {
    /// Distances in world units.
    pub world: ChamferReport,
    /// Distances divided by `gt_bounding_sphere.radius`.
    pub normalised: ChamferReport,
    /// The minimal sphere enclosing the ground-truth vertices.
    pub gt_bounding_sphere: BoundingSphere,
}

/// Distance from each query point to its nearest target point (kd-tree, queries in parallel).
pub fn nearest_distances(queries: &[DVec3], targets: &[DVec3]) -> Result<Vec<f64>, EvalError> {
    Ok(nearest(queries, targets)?
        .into_iter()
        .map(|(_, d)| d)
        .collect())
}

/// Index of each query point's nearest target point and the distance to it.
fn nearest(queries: &[DVec3], targets: &[DVec3]) -> Result<Vec<(usize, f64)>, EvalError> {
    check_points("nearest-distance queries", queries)?;
    check_points("nearest-distance targets", targets)?;
    let coordinates: Vec<[f64; 3]> = targets.iter().map(|p| p.to_array()).collect();
    let tree: ImmutableKdTree<f64, 3> = ImmutableKdTree::new_from_slice(&coordinates)
        .map_err(|_| EvalError::Empty("nearest-distance targets"))?;
    Ok(queries
        .par_iter()
        .map(|p| {
            let hit = tree
                .query(&p.to_array())
                .nearest_one::<SquaredEuclidean<f64>>()
                .execute();
            (hit.item as usize, hit.distance.sqrt())
        })
        .collect())
}

/// Whether the prediction sits outside or inside the ground truth: each predicted point's distance to its nearest
/// ground-truth sample, signed by that sample's outward normal (positive outside). A surface grown (or shrunk)
/// everywhere shows as a mean offset near its Chamfer distance and an outside fraction near 1 (or 0); noise about
/// the right surface as a mean near 0 and a fraction near ½.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SurfaceOffset {
    /// Mean signed distance.
    pub mean: f64,
    /// Median signed distance.
    pub median: f64,
    /// Fraction of predicted points outside the ground truth.
    pub outside_fraction: f64,
}

impl SurfaceOffset {
    /// The same offsets divided by `unit`.
    pub fn in_units_of(&self, unit: f64) -> Self {
        Self {
            mean: self.mean / unit,
            median: self.median / unit,
            ..*self
        }
    }
}

/// [`SurfaceOffset`] of `prediction` against ground-truth samples `truth` with outward unit normals
/// `truth_normals`.
pub fn surface_offset(
    prediction: &[DVec3],
    truth: &[DVec3],
    truth_normals: &[DVec3],
) -> Result<SurfaceOffset, EvalError> {
    if truth_normals.len() != truth.len() {
        return Err(EvalError::BadParameter {
            what: "ground-truth normals per sample",
            rule: "one per ground-truth sample",
            value: truth_normals.len() as f64,
        });
    }
    let mut signed: Vec<f64> = nearest(prediction, truth)?
        .into_iter()
        .zip(prediction)
        .map(|((i, d), p)| {
            if (*p - truth[i]).dot(truth_normals[i]) >= 0.0 {
                d
            } else {
                -d
            }
        })
        .collect();
    let n = signed.len() as f64;
    let mean = signed.iter().sum::<f64>() / n;
    let outside_fraction = signed.iter().filter(|&&d| d > 0.0).count() as f64 / n;
    signed.sort_unstable_by(f64::total_cmp);
    Ok(SurfaceOffset {
        mean,
        median: signed[signed.len() / 2],
        outside_fraction,
    })
}

/// Chamfer distance and F-score at `threshold` between two point sets.
pub fn chamfer(
    prediction: &[DVec3],
    ground_truth: &[DVec3],
    threshold: f64,
) -> Result<ChamferReport, EvalError> {
    if !(threshold.is_finite() && threshold >= 0.0) {
        return Err(EvalError::BadParameter {
            what: "F-score threshold",
            rule: "finite and >= 0",
            value: threshold,
        });
    }
    let to_gt = nearest_distances(prediction, ground_truth)?;
    let to_prediction = nearest_distances(ground_truth, prediction)?;
    let mean = |d: &[f64]| d.iter().sum::<f64>() / d.len() as f64;
    let within = |d: &[f64]| d.iter().filter(|&&x| x < threshold).count() as f64 / d.len() as f64;
    let (accuracy, completeness) = (mean(&to_gt), mean(&to_prediction));
    let (precision, recall) = (within(&to_gt), within(&to_prediction));
    let f_score = if precision + recall > 0.0 {
        2.0 * precision * recall / (precision + recall)
    } else {
        0.0
    };
    Ok(ChamferReport {
        accuracy,
        completeness,
        chamfer: (accuracy + completeness) / 2.0,
        threshold,
        precision,
        recall,
        f_score,
    })
}

/// The mesh protocol: Chamfer between surface samples of the prediction and of the ground truth (the caller draws
/// them area-uniformly, 10⁵ each), in world units and divided by the radius of the minimal sphere enclosing the
/// ground-truth vertices. The F-score threshold is `threshold_fraction` of that radius.
pub fn mesh_chamfer(
    prediction_samples: &[DVec3],
    ground_truth_samples: &[DVec3],
    ground_truth_vertices: &[DVec3],
    threshold_fraction: f64,
) -> Result<MeshChamfer, EvalError> {
    let sphere = bounding_sphere(ground_truth_vertices)?;
    if sphere.radius <= 0.0 {
        return Err(EvalError::BadParameter {
            what: "ground-truth bounding-sphere radius",
            rule: "positive",
            value: sphere.radius,
        });
    }
    let world = chamfer(
        prediction_samples,
        ground_truth_samples,
        threshold_fraction * sphere.radius,
    )?;
    Ok(MeshChamfer {
        world,
        normalised: world.in_units_of(sphere.radius),
        gt_bounding_sphere: sphere,
    })
}

fn check_points(what: &'static str, points: &[DVec3]) -> Result<(), EvalError> {
    if points.is_empty() {
        return Err(EvalError::Empty(what));
    }
    match points.iter().position(|p| !p.is_finite()) {
        Some(index) => Err(EvalError::NotFinite { what, index }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` points on the sphere of `radius` about the origin (a Fibonacci spiral) and their outward normals.
    fn sphere_points(n: usize, radius: f64) -> (Vec<DVec3>, Vec<DVec3>) {
        let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        let normals: Vec<DVec3> = (0..n)
            .map(|i| {
                let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
                let r = (1.0 - z * z).sqrt();
                let a = golden * i as f64;
                DVec3::new(r * a.cos(), r * a.sin(), z)
            })
            .collect();
        (normals.iter().map(|n| *n * radius).collect(), normals)
    }

    #[test]
    fn surface_offset_tells_a_grown_surface_from_a_shrunk_one() {
        let (truth, normals) = sphere_points(200_000, 1.0);
        let (grown, _) = sphere_points(3_000, 1.02);
        let offset = surface_offset(&grown, &truth, &normals).unwrap();
        assert!((offset.mean - 0.02).abs() < 2e-3, "{offset:?}");
        assert!((offset.median - 0.02).abs() < 2e-3, "{offset:?}");
        assert_eq!(offset.outside_fraction, 1.0);
        let (shrunk, _) = sphere_points(3_000, 0.97);
        let offset = surface_offset(&shrunk, &truth, &normals).unwrap();
        assert!((offset.mean + 0.03).abs() < 2e-3, "{offset:?}");
        assert_eq!(offset.outside_fraction, 0.0);
        assert_eq!(offset.in_units_of(0.5).mean, 2.0 * offset.mean);
        let err = surface_offset(&grown, &truth, &normals[1..]).unwrap_err();
        assert!(err.to_string().contains("normals"), "{err}");
    }

    /// A regular 3-D lattice with spacing `step`.
    fn lattice(n: usize, step: f64) -> Vec<DVec3> {
        let mut points = Vec::new();
        for z in 0..n {
            for y in 0..n {
                for x in 0..n {
                    points.push(DVec3::new(x as f64, y as f64, z as f64) * step);
                }
            }
        }
        points
    }

    #[test]
    fn shifted_copy_has_the_known_chamfer() {
        // Shifting a lattice of spacing 1 by 0.1 along x: every nearest neighbour is the shifted twin.
        let gt = lattice(12, 1.0);
        let offset = DVec3::new(0.1, 0.0, 0.0);
        let prediction: Vec<DVec3> = gt.iter().map(|&p| p + offset).collect();
        let r = chamfer(&prediction, &gt, 0.05).unwrap();
        assert!((r.accuracy - 0.1).abs() < 1e-12 && (r.completeness - 0.1).abs() < 1e-12);
        assert!((r.chamfer - 0.1).abs() < 1e-12);
        assert_eq!((r.precision, r.recall, r.f_score), (0.0, 0.0, 0.0));
        let r = chamfer(&prediction, &gt, 0.2).unwrap();
        assert_eq!((r.precision, r.recall, r.f_score), (1.0, 1.0, 1.0));
        assert_eq!(chamfer(&gt, &gt, 0.01).unwrap().chamfer, 0.0);
    }

    #[test]
    fn one_sided_extra_points_affect_accuracy_only() {
        let gt = lattice(5, 1.0);
        let mut prediction = gt.clone();
        // An outlier 10 units from the lattice's corner: accuracy grows by 10 / (n + 1), completeness stays 0.
        prediction.push(DVec3::new(14.0, 4.0, 4.0));
        let r = chamfer(&prediction, &gt, 0.5).unwrap();
        assert!(
            (r.accuracy - 10.0 / prediction.len() as f64).abs() < 1e-12,
            "{}",
            r.accuracy
        );
        assert_eq!(r.completeness, 0.0);
        assert!((r.precision - 125.0 / 126.0).abs() < 1e-12);
        assert_eq!(r.recall, 1.0);
    }

    #[test]
    fn mesh_protocol_normalises_by_the_gt_radius() {
        let gt = lattice(6, 2.0);
        let prediction: Vec<DVec3> = gt.iter().map(|&p| p + DVec3::new(0.0, 0.0, 0.3)).collect();
        let corners: Vec<DVec3> = gt
            .iter()
            .copied()
            .filter(|p| p.max_element() <= 10.0)
            .collect();
        let m = mesh_chamfer(&prediction, &gt, &corners, 0.1).unwrap();
        let radius = (3.0f64 * 100.0).sqrt() / 2.0;
        assert!((m.gt_bounding_sphere.radius - radius).abs() < 1e-9);
        assert!((m.world.chamfer - 0.3).abs() < 1e-12);
        assert!((m.normalised.chamfer - 0.3 / radius).abs() < 1e-12);
        assert!(
            (m.world.threshold - 0.1 * radius).abs() < 1e-12
                && (m.normalised.threshold - 0.1).abs() < 1e-12
        );
        assert_eq!(m.world.f_score, 1.0);
    }

    #[test]
    fn bad_point_sets_are_reported() {
        let gt = lattice(2, 1.0);
        assert_eq!(
            chamfer(&[], &gt, 0.1).unwrap_err(),
            EvalError::Empty("nearest-distance queries")
        );
        let bad = vec![DVec3::ZERO, DVec3::new(f64::NAN, 0.0, 0.0)];
        assert_eq!(
            chamfer(&bad, &gt, 0.1).unwrap_err(),
            EvalError::NotFinite {
                what: "nearest-distance queries",
                index: 1
            }
        );
        assert!(matches!(
            chamfer(&gt, &gt, -1.0),
            Err(EvalError::BadParameter { .. })
        ));
    }
}
