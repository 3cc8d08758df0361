//! Binary model files (little-endian, as COLMAP's `read_write_model.py`).

use std::collections::HashMap;
use std::path::Path;

use glam::DVec3;

use super::convert::{MODELS, camera_from_params};
use super::{ColmapCamera, ColmapImage, SparsePoint};
use crate::error::{Result, SceneError};

/// A bounds-checked little-endian reader that names the file on truncation.
struct Reader<'a> {
    path: &'a Path,
    bytes: Vec<u8>,
    at: usize,
}

impl<'a> Reader<'a> {
    fn open(path: &'a Path) -> Result<Self> {
        let bytes =
            std::fs::read(path).map_err(|e| SceneError::new(path, format!("cannot read: {e}")))?;
        Ok(Self { path, bytes, at: 0 })
    }

    fn take<const N: usize>(&mut self) -> Result<[u8; N]> {
        let slice = self.bytes.get(self.at..self.at + N).ok_or_else(|| {
            SceneError::new(
                self.path,
                format!("truncated: needs {N} more bytes at offset {}", self.at),
            )
        })?;
        self.at += N;
        Ok(slice.try_into().expect("length checked"))
    }

    fn u64(&mut self) -> Result<u64> {
        self.take().map(u64::from_le_bytes)
    }
    fn i32(&mut self) -> Result<i32> {
        self.take().map(i32::from_le_bytes)
    }
    fn f64(&mut self) -> Result<f64> {
        self.take().map(f64::from_le_bytes)
    }

    /// A count that must fit in the rest of the file at `min_record` bytes per item.
    fn count(&mut self, min_record: usize) -> Result<usize> {
        let n = self.u64()?;
        let left = (self.bytes.len() - self.at) as u64;
        if n.saturating_mul(min_record as u64) > left {
            return Err(SceneError::new(
                self.path,
                format!("truncated: {n} records announced at offset {}", self.at - 8),
            ));
        }
        Ok(n as usize)
    }

    fn skip(&mut self, n: usize) -> Result<()> {
        if self.bytes.len() - self.at < n {
            return Err(SceneError::new(
                self.path,
                format!("truncated: needs {n} more bytes at offset {}", self.at),
            ));
        }
        self.at += n;
        Ok(())
    }

    fn name(&mut self) -> Result<String> {
        let rest = &self.bytes[self.at..];
        let end = rest
            .iter()
            .position(|&b| b == 0)
            .ok_or_else(|| SceneError::new(self.path, "truncated: unterminated image name"))?;
        let name = String::from_utf8_lossy(&rest[..end]).into_owned();
        self.at += end + 1;
        Ok(name)
    }
}

/// `cameras.bin`: a count, then one record per camera, keyed by its id.
pub(super) fn cameras(path: &Path) -> Result<HashMap<i64, ColmapCamera>> {
    let mut r = Reader::open(path)?;
    let mut out = HashMap::new();
    for _ in 0..r.count(24)? {
        let id = r.i32()?;
        let model_id = r.i32()?;
        let (width, height) = (r.u64()?, r.u64()?);
        let &(_, name, count) = MODELS.iter().find(|m| m.0 == model_id).ok_or_else(|| {
            SceneError::new(
                path,
                format!("camera {id}: model id {model_id} is not supported"),
            )
        })?;
        let params = (0..count).map(|_| r.f64()).collect::<Result<Vec<f64>>>()?;
        let camera = camera_from_params(name, width, height, &params)
            .map_err(|e| SceneError::new(path, format!("camera {id}: {e}")))?;
        out.insert(i64::from(id), camera);
    }
    Ok(out)
}

/// `images.bin`: a count, then one record per image; its 2-D points are skipped.
pub(super) fn images(path: &Path) -> Result<Vec<ColmapImage>> {
    let mut r = Reader::open(path)?;
    let n = r.count(73)?;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let id = i64::from(r.i32()?);
        let quaternion = [r.f64()?, r.f64()?, r.f64()?, r.f64()?];
        let translation = [r.f64()?, r.f64()?, r.f64()?];
        let camera_id = i64::from(r.i32()?);
        let name = r.name()?;
        let points = r.count(24)?;
        r.skip(points * 24)?;
        out.push(ColmapImage {
            id,
            quaternion,
            translation,
            camera_id,
            name,
        });
    }
    Ok(out)
}

/// `points3D.bin`: a count, then one record per point with its track of observing images.
pub(super) fn points(path: &Path) -> Result<Vec<SparsePoint>> {
    let mut r = Reader::open(path)?;
    let n = r.count(51)?;
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let _id = r.u64()?;
        let position = DVec3::new(r.f64()?, r.f64()?, r.f64()?);
        r.skip(3)?; // colour
        let error = r.f64()?;
        let length = r.count(8)?;
        let mut track = Vec::with_capacity(length);
        for _ in 0..length {
            track.push(i64::from(r.i32()?));
            r.skip(4)?; // the observation's 2-D point index
        }
        out.push(SparsePoint {
            position,
            error,
            track,
        });
    }
    Ok(out)
}
