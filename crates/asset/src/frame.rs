//! The frame of an exported asset: the normalised scene (the region of interest's sphere has radius 1) turned
//! from the project's z-up axes to glTF's y-up ones.
//!
//! The turn is the one Blender's glTF exporter makes: asset (X, Y, Z) = normalised (x, z, −y), a rotation (no
//! mirror, so windings and outward normals survive). Blender's importer turns it back, so the asset lands in
//! Blender in the scene's own orientation.
//!
//! The environment light's lat-long image needs no resampling: the project's mapping (docs/SYNTH.md, z up: the
//! centre column looks along +x, a quarter from the left along +y, row 0 at the zenith) seen through this turn is
//! the y-up mapping of three.js and the Khronos sample viewer, u = ½ + atan2(Z, X)/2π, v = acos(Y)/π (row 0 at
//! +Y). [`asset_latlong_direction`] is that mapping, and a test checks the two agree at every pixel.

use glam::{DMat3, DMat4, DVec3, Vec3};

use crate::transform::Similarity;

/// The y-up mapping of an environment image, in words (for `asset.json`).
pub const LATLONG_MAPPING: &str = "equirectangular, width = 2 × height, row 0 at the top; the centre of pixel \
    (col, row) of a W×H image has u = (col + 0.5)/W, v = (row + 0.5)/H and looks along (X, Y, Z) = \
    (−cos 2πu · sin πv, cos πv, −sin 2πu · sin πv) of the asset frame (y up; u = 0.5 looks along +X, u = 0.75 \
    along +Z), i.e. u = 0.5 + atan2(Z, X)/2π, v = acos(Y)/π as three.js and the Khronos sample viewer read it";

/// The rotation from the project's z-up axes to the asset's y-up ones.
pub fn z_up_to_y_up() -> DMat3 {
    DMat3::from_cols(DVec3::X, -DVec3::Z, DVec3::Y)
}

/// Maps a point or direction of the normalised (z-up) frame into the asset frame.
pub fn normalised_to_asset(v: DVec3) -> DVec3 {
    z_up_to_y_up() * v
}

/// The 4 × 4 similarity that maps the dataset's world coordinates into the asset frame: world → normalised (the
/// inverse of `normalised_to_world`), then the turn to y up.
pub fn world_to_asset(normalised_to_world: &Similarity) -> DMat4 {
    let to_normalised = normalised_to_world.inverse();
    DMat4::from_mat3(z_up_to_y_up())
        * DMat4::from_scale_rotation_translation(
            DVec3::splat(to_normalised.scale()),
            glam::DQuat::IDENTITY,
            to_normalised.translation(),
        )
}

/// The direction of the asset frame that lat-long coordinates (u, v) look along ([`LATLONG_MAPPING`]).
pub fn asset_latlong_direction(u: f32, v: f32) -> Vec3 {
    let (su, cu) = (std::f32::consts::TAU * u).sin_cos();
    let (sv, cv) = (std::f32::consts::PI * v).sin_cos();
    Vec3::new(-cu * sv, cv, -su * sv)
}

#[cfg(test)]
mod tests {
    use super::*;
    use scene::envmap::pixel_direction;

    #[test]
    fn the_project_lat_long_image_is_the_y_up_one_through_the_turn() {
        let (w, h) = (64, 32);
        for row in 0..h {
            for col in 0..w {
                let z_up = pixel_direction(col, row, w, h).as_dvec3();
                let turned = normalised_to_asset(z_up).as_vec3();
                let (u, v) = ((col as f32 + 0.5) / w as f32, (row as f32 + 0.5) / h as f32);
                let y_up = asset_latlong_direction(u, v);
                assert!((turned - y_up).length() < 1e-5, "({col}, {row})");
                // And the viewers' inverse formula finds the pixel again.
                let back_u =
                    (0.5 + turned.z.atan2(turned.x) / std::f32::consts::TAU).rem_euclid(1.0);
                let back_v = turned.y.clamp(-1.0, 1.0).acos() / std::f32::consts::PI;
                assert!((back_u - u).abs() < 1e-4 || (back_u - u).abs() > 1.0 - 1e-4);
                assert!((back_v - v).abs() < 1e-4);
            }
        }
        assert!((asset_latlong_direction(0.5, 0.5) - Vec3::X).length() < 1e-6);
        assert!((asset_latlong_direction(0.75, 0.5) - Vec3::Z).length() < 1e-6);
    }

    #[test]
    fn world_to_asset_normalises_then_turns_z_up_into_y_up() {
        let to_world = Similarity::new(2.0, DVec3::new(1.0, -3.0, 0.5)).unwrap();
        let m = world_to_asset(&to_world);
        let world = to_world.apply_point(DVec3::new(0.1, 0.2, 0.3));
        let asset = m.transform_point3(world);
        assert!((asset - DVec3::new(0.1, 0.3, -0.2)).length() < 1e-12);
        // The scene's up (+z) becomes +Y, and the turn keeps handedness.
        assert!((normalised_to_asset(DVec3::Z) - DVec3::Y).length() < 1e-12);
        assert!((z_up_to_y_up().determinant() - 1.0).abs() < 1e-12);
    }
}
