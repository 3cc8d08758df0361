//! The scene description: TOML file format (every key documented in docs/SYNTH.md) and the built-in presets.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::SynthError;

/// A whole scene: geometry, material, lighting, cameras and render settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneDesc {
    /// Seed of every random choice (sampling, procedural textures are seed-independent).
    #[serde(default = "defaults::seed")]
    pub seed: u64,
    /// The object.
    pub geometry: GeometryDesc,
    /// Its material.
    #[serde(default)]
    pub material: MaterialDesc,
    /// Training and relighting environment maps.
    #[serde(default)]
    pub lighting: LightingDesc,
    /// Camera rig.
    #[serde(default)]
    pub cameras: CameraDesc,
    /// Path tracer settings.
    #[serde(default)]
    pub render: RenderDesc,
}

/// Built-in procedural shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Shape {
    /// A sphere with two bulges, a dimple and a ripple: non-convex, star-shaped, closed.
    Blob,
    /// A (2, 3) torus knot tube: strongly non-convex with self-occlusion.
    TorusKnot,
    /// A plain sphere.
    Sphere,
}

/// The axis that points up in a mesh file (the world is z-up).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum UpAxis {
    /// The file is y-up (most scanned meshes, e.g. the Stanford bunny); rotated +90° about x.
    Y,
    /// The file is already z-up.
    #[default]
    Z,
}

/// The object: a procedural shape or a mesh file, normalised into a sphere of `radius` about the origin.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometryDesc {
    /// A built-in shape (exclusive with `mesh`).
    pub shape: Option<Shape>,
    /// An OBJ or PLY file (relative paths are resolved against the TOML file's folder).
    pub mesh: Option<PathBuf>,
    /// Radius of the sphere the object is scaled into (world units).
    #[serde(default = "defaults::radius")]
    pub radius: f64,
    /// Up axis of the mesh file.
    #[serde(default)]
    pub up: UpAxis,
    /// Tessellation of procedural shapes (segments around).
    #[serde(default = "defaults::tessellation")]
    pub tessellation: u32,
}

/// A quantity that varies over the surface, evaluated at the object-space position.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum Field<T> {
    /// The same value everywhere.
    Constant(T),
    /// A 3D checkerboard of cubes of side `cell` alternating `a` and `b`.
    Checker {
        /// First value.
        a: T,
        /// Second value.
        b: T,
        /// Cube side (world units).
        cell: f32,
    },
    /// Smooth 3D value noise blending `a` (noise 0) and `b` (noise 1), `scale` features per world unit.
    Noise {
        /// Value at noise 0.
        a: T,
        /// Value at noise 1.
        b: T,
        /// Spatial frequency.
        scale: f32,
    },
}

/// Material: diffuse albedo, specular albedo (Schlick F₀) and roughness (α = roughness²), all linear.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialDesc {
    /// Diffuse albedo a (RGB).
    #[serde(default = "defaults::diffuse")]
    pub diffuse: Field<[f32; 3]>,
    /// Specular albedo s (RGB).
    #[serde(default = "defaults::specular")]
    pub specular: Field<[f32; 3]>,
    /// Roughness r.
    #[serde(default = "defaults::roughness")]
    pub roughness: Field<f32>,
    /// Use the mesh file's per-vertex colours (read as sRGB, converted to linear, interpolated over each
    /// triangle) as the diffuse albedo instead of `diffuse`.
    #[serde(default)]
    pub diffuse_from_mesh: bool,
}

impl Default for MaterialDesc {
    fn default() -> Self {
        MaterialDesc {
            diffuse: defaults::diffuse(),
            specular: defaults::specular(),
            roughness: defaults::roughness(),
            diffuse_from_mesh: false,
        }
    }
}

/// The two environment maps.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightingDesc {
    /// Lights the training and test views.
    #[serde(default = "defaults::train_env")]
    pub train: EnvDesc,
    /// Lights the relit test views.
    #[serde(default = "defaults::relight_env")]
    pub relight: EnvDesc,
}

impl Default for LightingDesc {
    fn default() -> Self {
        LightingDesc {
            train: defaults::train_env(),
            relight: defaults::relight_env(),
        }
    }
}

/// One environment map: exactly one of `sky`, `sgs`, `exr`, `constant`, then rotated about +z.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvDesc {
    /// Rotation about +z, degrees (the map's content moves towards increasing azimuth).
    #[serde(default)]
    pub rotation_deg: f32,
    /// Width of procedural maps in pixels (height = width/2).
    #[serde(default = "defaults::env_width")]
    pub width: u32,
    /// Procedural sky: gradient, ground and sun lobes.
    pub sky: Option<SkyDesc>,
    /// A mixture of spherical Gaussians.
    pub sgs: Option<Vec<SgLobe>>,
    /// A lat-long EXR/HDR file (relative to the TOML file's folder).
    pub exr: Option<PathBuf>,
    /// A constant radiance (white-furnace tests).
    pub constant: Option<[f32; 3]>,
}

impl Default for EnvDesc {
    /// No source chosen yet (invalid until one is set), default width, no rotation.
    fn default() -> Self {
        EnvDesc {
            rotation_deg: 0.0,
            width: defaults::env_width(),
            sky: None,
            sgs: None,
            exr: None,
            constant: None,
        }
    }
}

/// Sky gradient + ground + sun lobes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SkyDesc {
    /// Radiance straight up.
    pub zenith: [f32; 3],
    /// Radiance at the horizon.
    pub horizon: [f32; 3],
    /// Radiance below the horizon.
    pub ground: [f32; 3],
    /// Up to a few sun-like lobes.
    #[serde(default)]
    pub suns: Vec<SunDesc>,
}

/// A sun-like lobe: peak radiance · exp(sharpness·(cos γ − 1)) around its direction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SunDesc {
    /// Elevation above the horizon, degrees.
    pub elevation_deg: f32,
    /// Azimuth from +x towards +y, degrees.
    pub azimuth_deg: f32,
    /// Peak radiance (RGB).
    pub radiance: [f32; 3],
    /// Lobe sharpness λ (larger is smaller).
    pub sharpness: f32,
}

/// A spherical Gaussian μ·exp(λ(ω·ξ − 1)).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SgLobe {
    /// Lobe axis ξ (normalised at use).
    pub axis: [f32; 3],
    /// Sharpness λ.
    pub sharpness: f32,
    /// Amplitude μ (RGB).
    pub amplitude: [f32; 3],
}

/// Cameras on a sphere band around the origin, looking at it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraDesc {
    /// Training views.
    #[serde(default = "defaults::views")]
    pub views: usize,
    /// Test views (never at a training position).
    #[serde(default = "defaults::test_views")]
    pub test_views: usize,
    /// Distance from the origin.
    #[serde(default = "defaults::camera_radius")]
    pub radius: f64,
    /// Lowest elevation, degrees.
    #[serde(default = "defaults::elevation_min")]
    pub elevation_min_deg: f64,
    /// Highest elevation, degrees.
    #[serde(default = "defaults::elevation_max")]
    pub elevation_max_deg: f64,
    /// Horizontal field of view, degrees.
    #[serde(default = "defaults::fov")]
    pub fov_deg: f64,
    /// Image width and height, pixels.
    #[serde(default = "defaults::resolution")]
    pub resolution: u32,
}

impl Default for CameraDesc {
    fn default() -> Self {
        CameraDesc {
            views: defaults::views(),
            test_views: defaults::test_views(),
            radius: defaults::camera_radius(),
            elevation_min_deg: defaults::elevation_min(),
            elevation_max_deg: defaults::elevation_max(),
            fov_deg: defaults::fov(),
            resolution: defaults::resolution(),
        }
    }
}

/// Path tracer settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RenderDesc {
    /// Samples per pixel of the training views.
    #[serde(default = "defaults::spp")]
    pub spp: u32,
    /// Samples per pixel of the test and relit test views, the references every metric compares with (`None`:
    /// [`TEST_SPP_FACTOR`] × `spp`). Their own Monte Carlo noise bounds the PSNR any model can reach against them;
    /// eight times the samples lower that noise by 9 dB.
    #[serde(default)]
    pub test_spp: Option<u32>,
    /// Surface interactions per path (≥ 4).
    #[serde(default = "defaults::max_bounces")]
    pub max_bounces: u32,
    /// Russian roulette starts after this many interactions.
    #[serde(default = "defaults::roulette_depth")]
    pub roulette_depth: u32,
}

/// How many times the training views' samples per pixel the test views get when `render.test_spp` is not set.
pub const TEST_SPP_FACTOR: u32 = 8;

impl RenderDesc {
    /// Samples per pixel of the test and relit test views.
    pub fn test_spp(&self) -> u32 {
        self.test_spp
            .unwrap_or(self.spp.saturating_mul(TEST_SPP_FACTOR))
    }
}

impl Default for RenderDesc {
    fn default() -> Self {
        RenderDesc {
            spp: defaults::spp(),
            test_spp: None,
            max_bounces: defaults::max_bounces(),
            roulette_depth: defaults::roulette_depth(),
        }
    }
}

mod defaults {
    use super::*;
    pub fn seed() -> u64 {
        0
    }
    pub fn radius() -> f64 {
        1.0
    }
    pub fn tessellation() -> u32 {
        128
    }
    pub fn diffuse() -> Field<[f32; 3]> {
        Field::Constant([0.5, 0.5, 0.5])
    }
    pub fn specular() -> Field<[f32; 3]> {
        Field::Constant([0.04, 0.04, 0.04])
    }
    pub fn roughness() -> Field<f32> {
        Field::Constant(0.5)
    }
    pub fn env_width() -> u32 {
        256
    }
    pub fn train_env() -> EnvDesc {
        EnvDesc {
            sky: Some(SkyDesc {
                zenith: [0.35, 0.5, 0.9],
                horizon: [0.9, 0.9, 0.85],
                ground: [0.25, 0.2, 0.15],
                suns: vec![
                    SunDesc {
                        elevation_deg: 45.0,
                        azimuth_deg: 30.0,
                        radiance: [60.0, 55.0, 45.0],
                        sharpness: 400.0,
                    },
                    SunDesc {
                        elevation_deg: 15.0,
                        azimuth_deg: 200.0,
                        radiance: [4.0, 5.0, 8.0],
                        sharpness: 20.0,
                    },
                ],
            }),
            ..EnvDesc::default()
        }
    }
    pub fn relight_env() -> EnvDesc {
        EnvDesc {
            sky: Some(SkyDesc {
                zenith: [0.9, 0.6, 0.4],
                horizon: [1.0, 0.7, 0.5],
                ground: [0.15, 0.15, 0.2],
                suns: vec![SunDesc {
                    elevation_deg: 20.0,
                    azimuth_deg: 250.0,
                    radiance: [80.0, 40.0, 20.0],
                    sharpness: 300.0,
                }],
            }),
            ..EnvDesc::default()
        }
    }
    pub fn views() -> usize {
        60
    }
    pub fn test_views() -> usize {
        20
    }
    pub fn camera_radius() -> f64 {
        3.5
    }
    pub fn elevation_min() -> f64 {
        -15.0
    }
    pub fn elevation_max() -> f64 {
        65.0
    }
    pub fn fov() -> f64 {
        40.0
    }
    pub fn resolution() -> u32 {
        256
    }
    pub fn spp() -> u32 {
        64
    }
    pub fn max_bounces() -> u32 {
        6
    }
    pub fn roulette_depth() -> u32 {
        3
    }
}

/// Names of the built-in presets.
pub const PRESETS: [&str; 5] = [
    "glossy-sphere-blob",
    "glossy-mesh",
    "textured-mid",
    "diffuse",
    "metal",
];

impl SceneDesc {
    /// A built-in preset; `glossy-mesh` needs `mesh`.
    pub fn preset(name: &str, mesh: Option<&Path>) -> Result<SceneDesc, SynthError> {
        let procedural = |shape| GeometryDesc {
            shape: Some(shape),
            mesh: None,
            radius: defaults::radius(),
            up: UpAxis::Z,
            tessellation: defaults::tessellation(),
        };
        let (geometry, material) = match name {
            "glossy-sphere-blob" => (
                procedural(Shape::Blob),
                MaterialDesc {
                    diffuse: Field::Constant([0.55, 0.22, 0.12]),
                    specular: Field::Constant([0.3, 0.3, 0.3]),
                    roughness: Field::Constant(0.25),
                    diffuse_from_mesh: false,
                },
            ),
            "glossy-mesh" => {
                let path = mesh.ok_or_else(|| SynthError::Config {
                    origin: "preset glossy-mesh".into(),
                    message: "needs --mesh PATH (an OBJ or PLY file)".into(),
                })?;
                (
                    GeometryDesc {
                        shape: None,
                        mesh: Some(path.to_path_buf()),
                        up: UpAxis::Y,
                        ..procedural(Shape::Blob)
                    },
                    MaterialDesc {
                        diffuse: Field::Constant([0.2, 0.35, 0.6]),
                        specular: Field::Constant([0.25, 0.25, 0.25]),
                        roughness: Field::Constant(0.15),
                        diffuse_from_mesh: false,
                    },
                )
            }
            "textured-mid" => (
                procedural(Shape::Blob),
                MaterialDesc {
                    diffuse: Field::Checker {
                        a: [0.7, 0.6, 0.2],
                        b: [0.1, 0.3, 0.5],
                        cell: 0.35,
                    },
                    specular: Field::Noise {
                        a: [0.04, 0.04, 0.04],
                        b: [0.2, 0.2, 0.2],
                        scale: 3.0,
                    },
                    roughness: Field::Noise {
                        a: 0.3,
                        b: 0.7,
                        scale: 2.5,
                    },
                    diffuse_from_mesh: false,
                },
            ),
            "diffuse" => (
                procedural(Shape::Blob),
                MaterialDesc {
                    diffuse: Field::Constant([0.6, 0.6, 0.55]),
                    specular: Field::Constant([0.02, 0.02, 0.02]),
                    roughness: Field::Constant(0.9),
                    diffuse_from_mesh: false,
                },
            ),
            "metal" => (
                procedural(Shape::TorusKnot),
                MaterialDesc {
                    diffuse: Field::Constant([0.0, 0.0, 0.0]),
                    specular: Field::Constant([0.95, 0.64, 0.54]),
                    roughness: Field::Constant(0.3),
                    diffuse_from_mesh: false,
                },
            ),
            other => {
                return Err(SynthError::Config {
                    origin: "--preset".into(),
                    message: format!("unknown preset {other:?} (known: {})", PRESETS.join(", ")),
                });
            }
        };
        if mesh.is_some() && name != "glossy-mesh" {
            return Err(SynthError::Config {
                origin: "--mesh".into(),
                message: format!("only the glossy-mesh preset takes a mesh, not {name}"),
            });
        }
        Ok(SceneDesc {
            seed: defaults::seed(),
            geometry,
            material,
            lighting: LightingDesc::default(),
            cameras: CameraDesc::default(),
            render: RenderDesc::default(),
        })
    }

    /// Reads a TOML scene file; relative `mesh`/`exr` paths are resolved against its folder.
    pub fn from_toml_file(path: &Path) -> Result<SceneDesc, SynthError> {
        let text = std::fs::read_to_string(path).map_err(|error| SynthError::Io {
            path: path.into(),
            error,
        })?;
        let mut desc: SceneDesc = toml::from_str(&text).map_err(|e| SynthError::Config {
            origin: path.display().to_string(),
            message: e.to_string(),
        })?;
        let base = path.parent().unwrap_or(Path::new("."));
        let resolve = |p: &mut PathBuf| {
            if p.is_relative() {
                *p = base.join(&*p);
            }
        };
        if let Some(m) = desc.geometry.mesh.as_mut() {
            resolve(m);
        }
        for env in [&mut desc.lighting.train, &mut desc.lighting.relight] {
            if let Some(e) = env.exr.as_mut() {
                resolve(e);
            }
        }
        desc.validate(&path.display().to_string())?;
        Ok(desc)
    }

    /// Checks the ranges and exclusive choices; `origin` names the description in errors.
    pub fn validate(&self, origin: &str) -> Result<(), SynthError> {
        let fail = |message: String| {
            Err(SynthError::Config {
                origin: origin.into(),
                message,
            })
        };
        let g = &self.geometry;
        if g.shape.is_some() == g.mesh.is_some() {
            return fail("geometry needs exactly one of `shape` and `mesh`".into());
        }
        if g.radius.is_nan() || g.radius <= 0.0 || g.tessellation < 8 {
            return fail("geometry.radius must be > 0 and geometry.tessellation ≥ 8".into());
        }
        if self.material.diffuse_from_mesh && g.mesh.is_none() {
            return fail(
                "material.diffuse_from_mesh needs geometry.mesh (a file with vertex colours)"
                    .into(),
            );
        }
        for (name, env) in [
            ("lighting.train", &self.lighting.train),
            ("lighting.relight", &self.lighting.relight),
        ] {
            let sources = [
                env.sky.is_some(),
                env.sgs.is_some(),
                env.exr.is_some(),
                env.constant.is_some(),
            ];
            if sources.iter().filter(|&&s| s).count() != 1 {
                return fail(format!(
                    "{name} needs exactly one of `sky`, `sgs`, `exr`, `constant`"
                ));
            }
            if env.width < 8 {
                return fail(format!("{name}.width must be ≥ 8"));
            }
        }
        let c = &self.cameras;
        if c.views == 0
            || c.test_views == 0
            || c.resolution == 0
            || !(c.fov_deg > 0.0 && c.fov_deg < 170.0)
        {
            return fail(
                "cameras.views, cameras.test_views and cameras.resolution must be > 0, cameras.fov_deg in (0, 170)"
                    .into(),
            );
        }
        if !(c.elevation_min_deg <= c.elevation_max_deg
            && c.elevation_min_deg >= -90.0
            && c.elevation_max_deg <= 90.0)
        {
            return fail("cameras.elevation_min_deg ≤ elevation_max_deg, both in [−90, 90]".into());
        }
        if c.radius <= g.radius {
            return fail(format!(
                "cameras.radius ({}) must exceed geometry.radius ({})",
                c.radius, g.radius
            ));
        }
        let r = &self.render;
        if r.spp == 0 || r.test_spp == Some(0) || r.max_bounces < 4 {
            return fail(
                "render.spp and render.test_spp must be > 0 and render.max_bounces ≥ 4".into(),
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_parses_and_unknown_keys_are_rejected() {
        let dir = tempfile::tempdir().unwrap();
        let good = dir.path().join("good.toml");
        std::fs::write(
            &good,
            "seed = 3\n[geometry]\nshape = \"blob\"\n[material]\nroughness = { noise = { a = 0.2, b = 0.6, scale = 2.0 } }\n\
             [lighting.train]\nconstant = [1.0, 1.0, 1.0]\n[cameras]\nviews = 4\n",
        )
        .unwrap();
        let desc = SceneDesc::from_toml_file(&good).unwrap();
        assert_eq!(desc.seed, 3);
        assert_eq!(desc.cameras.views, 4);
        assert_eq!(
            desc.material.roughness,
            Field::Noise {
                a: 0.2,
                b: 0.6,
                scale: 2.0
            }
        );
        let bad = dir.path().join("bad.toml");
        std::fs::write(&bad, "[geometry]\nshape = \"blob\"\ncolour = 3\n").unwrap();
        let message = SceneDesc::from_toml_file(&bad).unwrap_err().to_string();
        assert!(
            message.contains("bad.toml") && message.contains("colour"),
            "{message}"
        );
    }

    #[test]
    fn every_preset_validates_and_unknown_ones_fail() {
        for name in PRESETS {
            let mesh = (name == "glossy-mesh").then_some(Path::new("x.obj"));
            SceneDesc::preset(name, mesh)
                .unwrap()
                .validate(name)
                .unwrap();
        }
        assert!(
            SceneDesc::preset("shiny", None)
                .unwrap_err()
                .to_string()
                .contains("unknown preset")
        );
        assert!(SceneDesc::preset("glossy-mesh", None).is_err());
    }

    #[test]
    fn test_views_default_to_eight_times_the_samples_and_zero_is_refused() {
        let mut desc = SceneDesc::preset("diffuse", None).unwrap();
        desc.render.spp = 16;
        assert_eq!(desc.render.test_spp(), 128);
        desc.render.test_spp = Some(24);
        assert_eq!(desc.render.test_spp(), 24);
        desc.render.test_spp = Some(0);
        let message = desc.validate("scene.toml").unwrap_err().to_string();
        assert!(
            message.contains("scene.toml") && message.contains("test_spp"),
            "{message}"
        );
    }
}
