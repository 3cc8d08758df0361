//! The staging folder an export writes into and renames into place.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use asset::textures::Encoding;

use super::description::MapJson;

/// The staging folder's files as they are written, and the maps among them for `asset.json`.
pub(super) struct Output {
    pub(super) dir: PathBuf,
    pub(super) files: Vec<&'static str>,
    pub(super) maps: Vec<MapJson>,
}

impl Output {
    /// Writes `bytes` as `name`.
    pub(super) fn write(&mut self, name: &'static str, bytes: &[u8]) -> Result<()> {
        let path = self.dir.join(name);
        std::fs::write(&path, bytes).with_context(|| format!("cannot write {}", path.display()))?;
        self.files.push(name);
        Ok(())
    }

    /// Writes the encoded map `png` as `name` and records what it holds; returns its bytes.
    pub(super) fn map(
        &mut self,
        name: &'static str,
        content: &'static str,
        encoding: Encoding,
        png: std::result::Result<Vec<u8>, String>,
    ) -> Result<Vec<u8>> {
        let png = png
            .map_err(anyhow::Error::msg)
            .with_context(|| format!("encoding {name}"))?;
        self.write(name, &png)?;
        self.maps.push(MapJson {
            file: name,
            content,
            colour_space: encoding.name(),
        });
        Ok(png)
    }
}

/// A temporary folder beside the output that becomes the output on [`Staging::commit`] and is removed otherwise.
pub(super) struct Staging {
    path: PathBuf,
    out: PathBuf,
    committed: bool,
}

impl Staging {
    pub(super) fn new(out: &Path) -> Result<Self> {
        let name = out
            .file_name()
            .with_context(|| format!("{} has no folder name", out.display()))?
            .to_string_lossy()
            .into_owned();
        let parent = out
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        std::fs::create_dir_all(parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
        let path = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if path.exists() {
            std::fs::remove_dir_all(&path)
                .with_context(|| format!("cannot clear {}", path.display()))?;
        }
        std::fs::create_dir(&path).with_context(|| format!("cannot create {}", path.display()))?;
        Ok(Self {
            path,
            out: out.to_path_buf(),
            committed: false,
        })
    }

    pub(super) fn path(&self) -> &Path {
        &self.path
    }

    /// Puts the staged folder in the output's place (an earlier export there is moved aside, then removed).
    pub(super) fn commit(mut self) -> Result<()> {
        let old = self.path.with_file_name(format!(
            "{}.old",
            self.path.file_name().unwrap_or_default().to_string_lossy()
        ));
        let replacing = self.out.exists();
        if replacing {
            std::fs::rename(&self.out, &old)
                .with_context(|| format!("cannot move the earlier {} aside", self.out.display()))?;
        }
        std::fs::rename(&self.path, &self.out).with_context(|| {
            format!(
                "cannot rename {} to {}",
                self.path.display(),
                self.out.display()
            )
        })?;
        self.committed = true;
        if replacing {
            std::fs::remove_dir_all(&old)
                .with_context(|| format!("cannot remove {}", old.display()))?;
        }
        Ok(())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            // Best effort: an export that failed leaves no partial folder behind.
            let _ = std::fs::remove_dir_all(&self.path);
        }
    }
}
