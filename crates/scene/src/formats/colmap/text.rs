//! Text model files.

use std::collections::HashMap;
use std::path::Path;

use glam::DVec3;

use super::convert::{MODELS, camera_from_params};
use super::{ColmapCamera, ColmapImage, SparsePoint};
use crate::error::{Result, SceneError};

/// Non-comment lines with their 1-based line numbers (empty lines kept: an image's point list may be empty).
fn lines(path: &Path) -> Result<Vec<(usize, String)>> {
    let text = crate::error::read_text(path)?;
    Ok(text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.starts_with('#'))
        .map(|(i, l)| (i + 1, l.trim().to_string()))
        .collect())
}

/// A field as a number, or an error naming the line, the field and what it stands for.
fn number<T: std::str::FromStr>(path: &Path, line: usize, field: &str, what: &str) -> Result<T> {
    field.parse().map_err(|_| {
        SceneError::new(
            path,
            format!("line {line}: {what} `{field}` is not a number"),
        )
    })
}

/// `cameras.txt`: one camera per line, keyed by its id.
pub(super) fn cameras(path: &Path) -> Result<HashMap<i64, ColmapCamera>> {
    let mut out = HashMap::new();
    for (n, line) in lines(path)?.into_iter().filter(|(_, l)| !l.is_empty()) {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 4 {
            return Err(SceneError::new(
                path,
                format!("line {n}: expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]"),
            ));
        }
        let &(_, _, count) = MODELS.iter().find(|m| m.1 == f[1]).ok_or_else(|| {
            SceneError::new(
                path,
                format!("line {n}: camera model {} is not supported", f[1]),
            )
        })?;
        if f.len() != 4 + count {
            return Err(SceneError::new(
                path,
                format!(
                    "line {n}: {} needs {count} parameters, found {}",
                    f[1],
                    f.len() - 4
                ),
            ));
        }
        let params = f[4..]
            .iter()
            .map(|v| number(path, n, v, "parameter"))
            .collect::<Result<Vec<f64>>>()?;
        let camera = camera_from_params(
            f[1],
            number(path, n, f[2], "width")?,
            number(path, n, f[3], "height")?,
            &params,
        )
        .map_err(|e| SceneError::new(path, format!("line {n}: {e}")))?;
        out.insert(number(path, n, f[0], "camera id")?, camera);
    }
    Ok(out)
}

/// `images.txt`: two lines per image, of which only the first (id, pose, camera, name) matters here.
pub(super) fn images(path: &Path) -> Result<Vec<ColmapImage>> {
    let all = lines(path)?;
    let mut out = Vec::new();
    let mut rows = all.iter();
    while let Some((n, line)) = rows.next() {
        if line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 10 {
            return Err(SceneError::new(
                path,
                format!(
                    "line {n}: expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME (file truncated?)"
                ),
            ));
        }
        let v = |i: usize, what: &str| number::<f64>(path, *n, f[i], what);
        out.push(ColmapImage {
            id: number(path, *n, f[0], "image id")?,
            quaternion: [v(1, "QW")?, v(2, "QX")?, v(3, "QY")?, v(4, "QZ")?],
            translation: [v(5, "TX")?, v(6, "TY")?, v(7, "TZ")?],
            camera_id: number(path, *n, f[8], "camera id")?,
            name: f[9..].join(" "),
        });
        // The second line of each image lists its 2-D points, which the loader does not need.
        let _points = rows.next();
    }
    Ok(out)
}

/// `points3D.txt`: one point per line with its track of observing images.
pub(super) fn points(path: &Path) -> Result<Vec<SparsePoint>> {
    let mut out = Vec::new();
    for (n, line) in lines(path)?.into_iter().filter(|(_, l)| !l.is_empty()) {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 8 || !(f.len() - 8).is_multiple_of(2) {
            return Err(SceneError::new(
                path,
                format!(
                    "line {n}: expected POINT3D_ID X Y Z R G B ERROR TRACK[] with (IMAGE_ID, POINT2D_IDX) \
                     pairs (file truncated?)"
                ),
            ));
        }
        let track = f[8..]
            .iter()
            .step_by(2)
            .map(|v| number(path, n, v, "track image id"))
            .collect::<Result<Vec<i64>>>()?;
        out.push(SparsePoint {
            position: DVec3::new(
                number(path, n, f[1], "X")?,
                number(path, n, f[2], "Y")?,
                number(path, n, f[3], "Z")?,
            ),
            error: number(path, n, f[7], "ERROR")?,
            track,
        });
    }
    Ok(out)
}
