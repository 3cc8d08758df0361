//! The per-test-view ground-truth maps of `DATA/gt/test/NNN_<map>.exr` (docs/SYNTH.md; `bench/mitsuba_scenes.py`
//! writes the same), read in test-view order.
//!
//! A missing map is not an error: each metric that needs it is left out, and the file and the metric it would have
//! served are listed under `missing` in `metrics.json` and printed, so that one absent file costs its own figures
//! and no others. A map that exists but cannot be read, or has the wrong size, is still an error.

use std::cell::RefCell;
use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use pipeline::Trained;
use scene::image::{RgbImage, read_image};

/// Ground-truth mask values above this are foreground.
const MASK_THRESHOLD: f32 = 0.5;

/// The `gt/test` folder of a dataset and the maps found missing in it so far.
pub struct GroundTruth<'a> {
    dir: PathBuf,
    trained: &'a Trained,
    missing: RefCell<Vec<String>>,
}

impl<'a> GroundTruth<'a> {
    /// The dataset's `gt/test` folder, or `None` when it has none (a real capture).
    pub fn open(trained: &'a Trained) -> Option<Self> {
        let dir = trained.dataset.root.join("gt/test");
        dir.is_dir().then(|| Self {
            dir,
            trained,
            missing: RefCell::new(Vec::new()),
        })
    }

    /// Map `name` of the `k`-th test view (dataset frame `index`), or `None` (noted, with `needed_for`) when the
    /// file is absent.
    pub fn map(
        &self,
        k: usize,
        index: usize,
        name: &str,
        needed_for: &str,
    ) -> Result<Option<RgbImage>> {
        let path = self.dir.join(format!("{k:03}_{name}.exr"));
        if !path.is_file() {
            let note = format!("{}: missing (needed for {needed_for})", path.display());
            eprintln!("warning: {note}");
            self.missing.borrow_mut().push(note);
            return Ok(None);
        }
        read_sized(&path, self.trained, index).map(Some)
    }

    /// The foreground of the `k`-th test view: its `mask` map, or else the frame's own mask (the photo's alpha),
    /// or else `None`.
    pub fn mask(&self, k: usize, index: usize, needed_for: &str) -> Result<Option<Vec<bool>>> {
        if let Some(map) = self.map(k, index, "mask", needed_for)? {
            return Ok(Some(
                first_channel(&map).map(|v| v > MASK_THRESHOLD).collect(),
            ));
        }
        Ok(self.trained.dataset.frames[index]
            .mask
            .as_ref()
            .map(|m| m.data.iter().map(|&v| v > MASK_THRESHOLD).collect()))
    }

    /// Every map found missing, each with the figures it would have served.
    pub fn missing(&self) -> Vec<String> {
        self.missing.borrow().clone()
    }
}

/// Reads a ground-truth map and checks it has the size of test frame `index`.
fn read_sized(path: &Path, trained: &Trained, index: usize) -> Result<RgbImage> {
    let image = read_image(path)?.rgb;
    let k = trained.dataset.normalized_camera(index).intrinsics;
    if (image.width, image.height) != (k.width, k.height) {
        bail!(
            "{}: {}×{}, but the test view is {}×{}",
            path.display(),
            image.width,
            image.height,
            k.width,
            k.height
        );
    }
    Ok(image)
}

/// The pixels of an RGB map.
pub fn pixels_of(image: &RgbImage) -> impl Iterator<Item = [f32; 3]> + '_ {
    image.data.chunks_exact(3).map(|c| [c[0], c[1], c[2]])
}

/// The first channel of each pixel (single-channel maps repeat their value in R, G, B).
pub fn first_channel(image: &RgbImage) -> impl Iterator<Item = f32> + '_ {
    image.data.chunks_exact(3).map(|c| c[0])
}
