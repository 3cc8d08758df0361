//! Camera rigs: views spread over a sphere band (Fibonacci spiral in azimuth, area-uniform in elevation), all
//! looking at the origin with +z up.

use glam::{DMat4, DVec3, DVec4};
use scene::camera::{Camera, Intrinsics};

use crate::desc::CameraDesc;

/// Golden angle, radians: successive views turn by it.
const GOLDEN_ANGLE: f64 = 2.399_963_229_728_653;
/// Test views must be at least this far (radians, seen from the origin) from every training view.
const MIN_TEST_SEPARATION: f64 = 0.02;

/// A pinhole camera at `position` looking at the origin, OpenCV axes (x right, y down, z forward), z-up world.
pub fn look_at_origin(position: DVec3, intrinsics: Intrinsics) -> Camera {
    let forward = (-position).normalize();
    let right = forward.cross(DVec3::Z).try_normalize().unwrap_or(DVec3::X);
    let down = forward.cross(right);
    let camera_to_world = DMat4::from_cols(
        right.extend(0.0),
        down.extend(0.0),
        forward.extend(0.0),
        DVec4::new(position.x, position.y, position.z, 1.0),
    );
    Camera {
        intrinsics,
        distortion: None,
        camera_to_world,
    }
}

/// Square intrinsics for the rig: horizontal FoV, principal point at the image centre ((W − 1)/2 in OpenCV
/// pixel centres, which is W/2 in the corner convention of NeRF/COLMAP).
pub fn rig_intrinsics(desc: &CameraDesc) -> Intrinsics {
    let size = desc.resolution;
    let focal = 0.5 * f64::from(size) / (0.5 * desc.fov_deg.to_radians()).tan();
    let centre = 0.5 * (f64::from(size) - 1.0);
    Intrinsics {
        fx: focal,
        fy: focal,
        cx: centre,
        cy: centre,
        width: size,
        height: size,
    }
}

/// Positions of `count` views on the band; `phase` ∈ [0, 1) shifts both the spiral and the elevation steps.
fn band_positions(desc: &CameraDesc, count: usize, phase: f64) -> Vec<DVec3> {
    let (s0, s1) = (
        desc.elevation_min_deg.to_radians().sin(),
        desc.elevation_max_deg.to_radians().sin(),
    );
    (0..count)
        .map(|i| {
            let s = s0 + (s1 - s0) * ((i as f64 + 0.5 + phase) / count as f64).min(1.0);
            let azimuth = GOLDEN_ANGLE * i as f64 + phase * std::f64::consts::TAU;
            let c = (1.0 - s * s).max(0.0).sqrt();
            desc.radius * DVec3::new(c * azimuth.cos(), c * azimuth.sin(), s)
        })
        .collect()
}

/// The training cameras and the test cameras; no test view coincides with a training view.
pub fn rig(desc: &CameraDesc) -> (Vec<Camera>, Vec<Camera>) {
    let k = rig_intrinsics(desc);
    let train = band_positions(desc, desc.views, 0.0);
    // Deterministic search for a phase whose views all keep clear of the training views.
    let mut phase = 0.5;
    let test = loop {
        let candidate = band_positions(desc, desc.test_views, phase);
        let clear = candidate.iter().all(|t| {
            train
                .iter()
                .all(|p| t.angle_between(*p) > MIN_TEST_SEPARATION)
        });
        if clear || phase > 0.99 {
            break candidate;
        }
        phase += 0.0137;
    };
    let cams = |ps: Vec<DVec3>| ps.into_iter().map(|p| look_at_origin(p, k)).collect();
    (cams(train), cams(test))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cameras_look_at_the_origin_and_tests_avoid_training_views() {
        let desc = CameraDesc {
            views: 60,
            test_views: 20,
            ..CameraDesc::default()
        };
        let (train, test) = rig(&desc);
        assert_eq!((train.len(), test.len()), (60, 20));
        for cam in train.iter().chain(&test) {
            let centre = cam.project(DVec3::ZERO).unwrap();
            assert!(
                (centre.x - cam.intrinsics.cx).abs() < 1e-9
                    && (centre.y - cam.intrinsics.cy).abs() < 1e-9
            );
            // World up projects above the centre (smaller y) since the camera's y axis points down.
            let up = cam.project(DVec3::Z * 0.1).unwrap();
            assert!(up.y < centre.y);
            let elevation = (cam.centre().z / desc.radius)
                .clamp(-1.0, 1.0)
                .asin()
                .to_degrees();
            assert!(
                elevation >= desc.elevation_min_deg - 1e-9
                    && elevation <= desc.elevation_max_deg + 1e-9
            );
        }
        for t in &test {
            for p in &train {
                assert!(t.centre().angle_between(p.centre()) > MIN_TEST_SEPARATION);
            }
        }
    }
}
