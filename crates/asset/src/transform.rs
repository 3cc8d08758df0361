//! Similarity transforms of meshes, e.g. from the normalised unit-sphere frame to world units.

use glam::{DMat4, DVec3};
use scene::mesh::TriMesh;

/// Errors building a transform.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TransformError {
    /// A mirror or collapse would break the outward winding; only positive finite scales are allowed.
    #[error("similarity scale must be finite and positive, got {0}")]
    BadScale(f64),
    /// The translation must be finite.
    #[error("similarity translation must be finite, got {0}")]
    BadTranslation(DVec3),
    /// The matrix has rotation, shear, non-uniform scale or projective parts.
    #[error("matrix is not a uniform scale plus translation: {0}")]
    NotSimilarity(Box<DMat4>),
}

/// Relative tolerance when reading a uniform scale from a matrix (entries are often stored as text).
const MATRIX_TOLERANCE: f64 = 1e-9;

/// `p ↦ scale · p + translation`, the normalised → world map of NeuS-style datasets (`scale_mat`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Similarity {
    scale: f64,
    translation: DVec3,
}

impl Similarity {
    /// A similarity with a positive uniform scale (so winding and outward normals survive).
    pub fn new(scale: f64, translation: DVec3) -> Result<Self, TransformError> {
        if !(scale.is_finite() && scale > 0.0) {
            return Err(TransformError::BadScale(scale));
        }
        if !translation.is_finite() {
            return Err(TransformError::BadTranslation(translation));
        }
        Ok(Self { scale, translation })
    }

    /// Reads a `scale_mat`-style 4 × 4 matrix `[[s,0,0,tx],[0,s,0,ty],[0,0,s,tz],[0,0,0,1]]`.
    pub fn from_matrix(m: DMat4) -> Result<Self, TransformError> {
        let s = m.x_axis.x;
        let expected = DMat4::from_cols_array(&[
            s, 0.0, 0.0, 0.0, 0.0, s, 0.0, 0.0, 0.0, 0.0, s, 0.0, 0.0, 0.0, 0.0, 1.0,
        ]);
        let linear_part = DMat4::from_cols(m.x_axis, m.y_axis, m.z_axis, glam::DVec4::W);
        if !linear_part.abs_diff_eq(expected, MATRIX_TOLERANCE * s.abs().max(1.0))
            || m.w_axis.w != 1.0
        {
            return Err(TransformError::NotSimilarity(Box::new(m)));
        }
        Self::new(s, m.w_axis.truncate())
    }

    /// The uniform scale.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The translation.
    pub fn translation(&self) -> DVec3 {
        self.translation
    }

    /// Maps one point.
    pub fn apply_point(&self, p: DVec3) -> DVec3 {
        self.scale * p + self.translation
    }

    /// The inverse map (world → normalised).
    pub fn inverse(&self) -> Self {
        Self {
            scale: 1.0 / self.scale,
            translation: -self.translation / self.scale,
        }
    }

    /// Maps every vertex; triangles are unchanged.
    pub fn apply(&self, mesh: &TriMesh) -> TriMesh {
        TriMesh {
            positions: mesh
                .positions
                .iter()
                .map(|&p| self.apply_point(p))
                .collect(),
            triangles: mesh.triangles.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::enclosed_volume;

    #[test]
    fn similarity_scales_volume_and_inverts() {
        let mesh = TriMesh {
            positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z],
            triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        };
        let map = Similarity::new(3.0, DVec3::new(1.0, -2.0, 0.5)).unwrap();
        let world = map.apply(&mesh);
        assert_eq!(world.positions[1], DVec3::new(4.0, -2.0, 0.5));
        assert!((enclosed_volume(&world) - 27.0 * enclosed_volume(&mesh)).abs() < 1e-12);
        let back = map.inverse().apply(&world);
        for (a, b) in back.positions.iter().zip(&mesh.positions) {
            assert!((*a - *b).length() < 1e-12);
        }
        assert_eq!(
            Similarity::new(-1.0, DVec3::ZERO).unwrap_err(),
            TransformError::BadScale(-1.0)
        );
        assert!(Similarity::new(1.0, DVec3::splat(f64::NAN)).is_err());
        let matrix = DMat4::from_scale_rotation_translation(
            DVec3::splat(3.0),
            glam::DQuat::IDENTITY,
            map.translation(),
        );
        assert_eq!(Similarity::from_matrix(matrix).unwrap(), map);
        let stretched = DMat4::from_scale(DVec3::new(1.0, 2.0, 1.0));
        assert_eq!(
            Similarity::from_matrix(stretched).unwrap_err(),
            TransformError::NotSimilarity(Box::new(stretched))
        );
    }
}
