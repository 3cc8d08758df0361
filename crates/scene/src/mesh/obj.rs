//! The OBJ reader: only positions, optional vertex colours and faces matter to a triangle mesh.

use std::path::Path;

use glam::DVec3;

use super::{MeshError, Parsed, TriMesh, parse_error};

/// Reads `v` and `f` lines; other statements (texture coordinates, normals, groups) are skipped.
pub(super) fn parse_obj(path: &Path, bytes: &[u8]) -> Result<Parsed, MeshError> {
    let text =
        std::str::from_utf8(bytes).map_err(|_| parse_error(path, 0, "file is not UTF-8 text"))?;
    let mut mesh = TriMesh::default();
    let mut colours = Vec::new();
    let mut polygon: Vec<u32> = Vec::new();
    for (line_index, line) in text.lines().enumerate() {
        let line_no = line_index + 1;
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                let mut xyz = [0.0; 3];
                for c in &mut xyz {
                    let word = words
                        .next()
                        .ok_or_else(|| parse_error(path, line_no, "vertex needs 3 coordinates"))?;
                    *c = word.parse().map_err(|_| {
                        parse_error(path, line_no, format!("bad vertex coordinate {word:?}"))
                    })?;
                }
                mesh.positions.push(DVec3::from_array(xyz));
                // Optional vertex colour: `v x y z r g b`.
                let rgb: Vec<f32> = words.filter_map(|w| w.parse().ok()).collect();
                if let [r, g, b] = rgb[..] {
                    colours.push([r, g, b]);
                }
            }
            Some("f") => {
                polygon.clear();
                for word in words {
                    // `i`, `i/t`, `i//n` and `i/t/n` all start with the position index.
                    let index_text = word.split('/').next().unwrap_or("");
                    let index: i64 = index_text.parse().map_err(|_| {
                        parse_error(path, line_no, format!("bad face index {word:?}"))
                    })?;
                    let count = mesh.positions.len() as i64;
                    let resolved = if index < 0 { count + index } else { index - 1 };
                    if resolved < 0 || resolved >= count {
                        return Err(parse_error(
                            path,
                            line_no,
                            format!("face index {index} out of range ({count} vertices so far)"),
                        ));
                    }
                    polygon.push(resolved as u32);
                }
                mesh.push_polygon(path, line_no, &polygon)?;
            }
            _ => {}
        }
    }
    Ok((mesh, colours))
}
