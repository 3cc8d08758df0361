//! `factored-neus inspect DATA`: load a dataset, print its cameras and region of interest, write diagnostics.
//!
//! With `--json`, stdout holds exactly one JSON object (logs go to stderr): the format, the normalisation
//! (world = scale · normalised + center) and every frame's size, intrinsics (OpenCV pixel centres: pixel (0,0)'s
//! centre at 0,0), distortion and camera-to-world matrix (row-major, OpenCV axes, world units of the input).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use glam::{DVec2, DVec3};
use scene::camera::Camera;
use scene::dataset::{Dataset, LoadOptions, Split};
use scene::formats::DatasetFormat;
use scene::image::{self, RgbImage};
use scene::roi::{self, Sphere};
use serde_json::json;

/// Frustum depth drawn in cameras.ply, as a fraction of the camera's distance to the ROI centre.
const FRUSTUM_DEPTH_FRACTION: f64 = 0.2;
/// Points sampled along the ROI outline in roi.png.
const OUTLINE_SAMPLES: usize = 4096;
/// Half-width in pixels of the outline stroke in roi.png.
const OUTLINE_HALF_WIDTH: i64 = 1;
/// The `--downscale` factors whose memory the summary lists.
const MEMORY_DOWNSCALES: [u32; 4] = [1, 2, 4, 8];
/// Colour of the outline (linear red).
const OUTLINE_COLOUR: [f32; 3] = [1.0, 0.0, 0.0];

/// Options of `inspect`.
#[derive(clap::Args)]
pub struct Args {
    /// Dataset folder (NeuS/IDR, NeRF-synthetic, instant-ngp/nerfstudio or COLMAP).
    pub data: PathBuf,
    /// Read as this format instead of detecting it: neus, blender, ngp or colmap.
    #[arg(long)]
    pub format: Option<DatasetFormat>,
    /// Print one JSON object to stdout instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Also write cameras.ply (camera frusta as line segments) and roi.png (the ROI outline on the first frame).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Frames whose images are missing are an error instead of a warning.
    #[arg(long)]
    pub strict: bool,
    /// Region of interest in world units, `cx,cy,cz,r`, instead of the automatic one.
    #[arg(long, value_parser = crate::dataset_args::parse_roi, allow_hyphen_values = true)]
    pub roi: Option<Sphere>,
    /// Compare the cameras with those of another dataset of the same photos (frames matched by name) after the
    /// best similarity: rotation and centre errors, e.g. of a `prepare`d dataset against shipped poses.
    #[arg(long)]
    pub compare_to: Option<PathBuf>,
    /// Read the --compare-to dataset as this format instead of detecting it.
    #[arg(long, requires = "compare_to")]
    pub compare_format: Option<DatasetFormat>,
}

/// Runs `inspect`.
pub fn run(args: Args) -> Result<()> {
    let options = LoadOptions {
        format: args.format,
        strict: args.strict,
        roi: args.roi,
        // Pixels are not needed for the summary; masks are, for the visual-hull ROI.
        pixels: false,
        ..LoadOptions::default()
    };
    let dataset = Dataset::load(&args.data, &options)?;
    let comparison = match &args.compare_to {
        Some(reference) => Some(compare(&dataset, reference, args.compare_format)?),
        None => None,
    };
    if args.json {
        // The summary lists warnings itself; with --json they go to stderr so stdout stays one JSON object.
        for warning in &dataset.warnings {
            tracing::warn!("{warning}");
        }
        let mut value = to_json(&dataset);
        if let Some(c) = &comparison {
            value["comparison"] = serde_json::to_value(c)?;
        }
        println!("{}", serde_json::to_string_pretty(&value)?);
    } else {
        print!("{}", summary(&dataset));
        if let Some(c) = &comparison {
            println!(
                "poses       vs {}: {} cameras, rotation error median {:.3}° (max {:.3}°), centre error median \
                 {:.2} % (max {:.2} %) of the orbit radius {:.4}, up differs by {:.2}°",
                args.compare_to
                    .as_deref()
                    .unwrap_or(Path::new(""))
                    .display(),
                c.cameras,
                c.median_rotation_error_deg,
                c.max_rotation_error_deg,
                100.0 * c.median_centre_error_fraction,
                100.0 * c.max_centre_error_fraction,
                c.orbit_radius,
                c.up_error_deg
            );
        }
    }
    if let Some(out) = &args.out {
        std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
        write_cameras_ply(&dataset, &out.join("cameras.ply"))?;
        write_roi_png(&dataset, &out.join("roi.png"))?;
        tracing::info!(
            "wrote {} and {}",
            out.join("cameras.ply").display(),
            out.join("roi.png").display()
        );
    }
    Ok(())
}

/// The cameras of `dataset` against those of the dataset in `reference`, frames matched by name.
fn compare(
    dataset: &Dataset,
    reference: &Path,
    format: Option<DatasetFormat>,
) -> Result<eval::poses::PoseComparison> {
    let options = LoadOptions {
        format,
        pixels: false,
        masks: false,
        ..LoadOptions::default()
    };
    let other = Dataset::load(reference, &options)?;
    let pose = |c: &Camera| eval::poses::Pose {
        rotation: c.rotation(),
        centre: c.centre(),
    };
    let (estimated, truth): (Vec<_>, Vec<_>) = dataset
        .frames
        .iter()
        .filter_map(|f| {
            let r = other.frames.iter().find(|r| r.name == f.name)?;
            Some((pose(&f.camera), pose(&r.camera)))
        })
        .unzip();
    eval::poses::compare_poses(&estimated, &truth).with_context(|| {
        format!(
            "{}: only {} frame names in common with {} (at least 3 needed, with distinct camera centres)",
            reference.display(),
            estimated.len(),
            dataset.root.display()
        )
    })
}

/// The JSON description of a dataset (see the module docs).
fn to_json(d: &Dataset) -> serde_json::Value {
    let frames: Vec<serde_json::Value> = d
        .frames
        .iter()
        .map(|f| {
            let k = f.camera.intrinsics;
            let pose = f.camera.camera_to_world.transpose().to_cols_array_2d();
            json!({
                "name": f.name,
                "split": f.split.name(),
                "width": k.width,
                "height": k.height,
                "fx": k.fx, "fy": k.fy, "cx": k.cx, "cy": k.cy,
                "distortion": f.camera.distortion.map(|d| json!({"k1": d.k1, "k2": d.k2, "p1": d.p1, "p2": d.p2, "k3": d.k3})),
                "camera_to_world": pose,
                "has_mask": f.mask.is_some(),
            })
        })
        .collect();
    json!({
        "format": d.format.name(),
        "normalization": { "scale": d.normalization.scale, "center": d.normalization.center.to_array() },
        "roi_source": d.roi_source,
        "colour_space": d.colour_space,
        "warnings": d.warnings,
        "frames": frames,
    })
}

/// The human-readable summary.
fn summary(d: &Dataset) -> String {
    let mut s = String::new();
    let count = |split| d.indices(split).len();
    let _ = writeln!(s, "dataset     {} ({})", d.root.display(), d.format);
    let _ = writeln!(
        s,
        "frames      {} (train {}, val {}, test {})",
        d.frames.len(),
        count(Split::Train),
        count(Split::Val),
        count(Split::Test)
    );
    let first = d.frames[0].camera;
    let k = first.intrinsics;
    let same_size = d
        .frames
        .iter()
        .all(|f| (f.camera.intrinsics.width, f.camera.intrinsics.height) == (k.width, k.height));
    let _ = writeln!(
        s,
        "resolution  {}×{}{}",
        k.width,
        k.height,
        if same_size {
            ""
        } else {
            " (first frame; sizes vary)"
        }
    );
    let shared = d
        .frames
        .iter()
        .all(|f| f.camera.intrinsics == k && f.camera.distortion == first.distortion);
    let _ = writeln!(
        s,
        "intrinsics  fx {:.3} fy {:.3} cx {:.3} cy {:.3} (OpenCV pixel centres){}",
        k.fx,
        k.fy,
        k.cx,
        k.cy,
        if shared {
            ", shared"
        } else {
            ", first frame; they vary"
        }
    );
    let distortion = match first.distortion {
        Some(q) => format!(
            "k1 {} k2 {} p1 {} p2 {} k3 {}",
            q.k1, q.k2, q.p1, q.p2, q.k3
        ),
        None => "none".into(),
    };
    let _ = writeln!(s, "distortion  {distortion}");
    let masks = d.frames.iter().filter(|f| f.mask.is_some()).count();
    let _ = writeln!(s, "masks       {masks} of {}", d.frames.len());
    let _ = writeln!(s, "colour      {:?}", d.colour_space);
    let roi = d.roi();
    let c = roi.center;
    let _ = writeln!(
        s,
        "roi         centre ({:.4}, {:.4}, {:.4}) radius {:.4} world units, from the {}",
        c.x,
        c.y,
        c.z,
        roi.radius,
        d.roi_source.describe()
    );
    let sizes: Vec<(u32, u32)> = d
        .frames
        .iter()
        .map(|f| (f.camera.intrinsics.width, f.camera.intrinsics.height))
        .collect();
    let memory: Vec<String> = MEMORY_DOWNSCALES
        .iter()
        .map(|&k| {
            let bytes = scene::dataset::pixel_bytes(&sizes, k, masks > 0);
            format!("{k}: {}", pipeline::machine::gigabytes(bytes))
        })
        .collect();
    let _ = writeln!(
        s,
        "memory      images held by training at --downscale {} (available now: {})",
        memory.join(", "),
        pipeline::machine::available_memory_bytes()
            .map_or("unknown".into(), pipeline::machine::gigabytes)
    );
    let _ = writeln!(s, "warnings    {}", d.warnings.len());
    for w in &d.warnings {
        let _ = writeln!(s, "  - {w}");
    }
    s
}

/// Frustum corners of a camera in world space at `depth` along its axis (pixel corners, distortion included).
fn frustum_corners(camera: &Camera, depth: f64) -> [DVec3; 4] {
    let (w, h) = (
        f64::from(camera.intrinsics.width) - 0.5,
        f64::from(camera.intrinsics.height) - 0.5,
    );
    [
        DVec2::new(-0.5, -0.5),
        DVec2::new(w, -0.5),
        DVec2::new(w, h),
        DVec2::new(-0.5, h),
    ]
    .map(|p| {
        let dir = camera.camera_direction(p);
        camera.centre() + camera.rotation() * (dir * (depth / dir.z))
    })
}

/// Writes the camera frusta as an ASCII PLY of vertices and edges (world units).
fn write_cameras_ply(d: &Dataset, path: &Path) -> Result<()> {
    let roi = d.roi();
    let mut vertices = Vec::with_capacity(5 * d.frames.len());
    let mut edges = Vec::with_capacity(8 * d.frames.len());
    for f in &d.frames {
        let depth = FRUSTUM_DEPTH_FRACTION * (roi.center - f.camera.centre()).length();
        let base = vertices.len();
        vertices.push(f.camera.centre());
        vertices.extend(frustum_corners(&f.camera, depth));
        for i in 0..4 {
            edges.push((base, base + 1 + i));
            edges.push((base + 1 + i, base + 1 + (i + 1) % 4));
        }
    }
    let mut text = format!(
        "ply\nformat ascii 1.0\ncomment camera frusta of {}\nelement vertex {}\nproperty double x\nproperty double y\n\
         property double z\nelement edge {}\nproperty int vertex1\nproperty int vertex2\nend_header\n",
        d.root.display(),
        vertices.len(),
        edges.len()
    );
    for v in &vertices {
        let _ = writeln!(text, "{} {} {}", v.x, v.y, v.z);
    }
    for (a, b) in &edges {
        let _ = writeln!(text, "{a} {b}");
    }
    scene::error::write_atomically(path, |tmp| {
        std::fs::write(tmp, text).map_err(|e| e.to_string())
    })?;
    Ok(())
}

/// Writes the first frame's image with the ROI sphere's outline drawn on it.
fn write_roi_png(d: &Dataset, path: &Path) -> Result<()> {
    let frame = &d.frames[0];
    let mut picture: RgbImage = image::read_image(&frame.image_path)?.rgb;
    let k = frame.camera.intrinsics;
    if (picture.width, picture.height) != (k.width, k.height) {
        bail!(
            "{}: image size changed while inspecting",
            frame.image_path.display()
        );
    }
    let outline = roi::silhouette(&frame.camera, d.roi(), OUTLINE_SAMPLES);
    if outline.is_empty() {
        tracing::warn!(
            "frame {} is inside the region of interest; roi.png shows no outline",
            frame.name
        );
    }
    for p in outline.iter().filter_map(|p| frame.camera.project(*p)) {
        let (x, y) = (p.x.round() as i64, p.y.round() as i64);
        for dy in -OUTLINE_HALF_WIDTH..=OUTLINE_HALF_WIDTH {
            for dx in -OUTLINE_HALF_WIDTH..=OUTLINE_HALF_WIDTH {
                let (px, py) = (x + dx, y + dy);
                if (0..i64::from(k.width)).contains(&px) && (0..i64::from(k.height)).contains(&py) {
                    picture.set_pixel(px as u32, py as u32, OUTLINE_COLOUR);
                }
            }
        }
    }
    image::write_png(path, &picture, None)?;
    Ok(())
}
