//! The OBJ and PLY writers, which share one crash-safe way of putting a file in place.

use std::fs;
use std::io::{BufWriter, Write};
use std::path::Path;

use super::{MeshError, PlyEncoding, TriMesh};

impl TriMesh {
    /// Writes an OBJ file (`v` and `f` lines, 1-based indices).
    pub fn write_obj(&self, path: &Path) -> Result<(), MeshError> {
        write_with(path, |w| {
            for p in &self.positions {
                writeln!(w, "v {} {} {}", p.x, p.y, p.z)?;
            }
            for t in &self.triangles {
                writeln!(w, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1)?;
            }
            Ok(())
        })
    }

    /// Writes a PLY file with float vertex positions and `uchar`-counted `int` face lists.
    pub fn write_ply(&self, path: &Path, encoding: PlyEncoding) -> Result<(), MeshError> {
        write_with(path, |w| {
            let format = match encoding {
                PlyEncoding::Ascii => "ascii",
                PlyEncoding::BinaryLittleEndian => "binary_little_endian",
            };
            write!(
                w,
                "ply\nformat {format} 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
                 element face {}\nproperty list uchar int vertex_indices\nend_header\n",
                self.positions.len(),
                self.triangles.len()
            )?;
            match encoding {
                PlyEncoding::Ascii => {
                    for p in &self.positions {
                        writeln!(w, "{} {} {}", p.x as f32, p.y as f32, p.z as f32)?;
                    }
                    for t in &self.triangles {
                        writeln!(w, "3 {} {} {}", t[0], t[1], t[2])?;
                    }
                }
                PlyEncoding::BinaryLittleEndian => {
                    for p in &self.positions {
                        for c in [p.x, p.y, p.z] {
                            w.write_all(&(c as f32).to_le_bytes())?;
                        }
                    }
                    for t in &self.triangles {
                        w.write_all(&[3])?;
                        for &i in t {
                            w.write_all(&(i as i32).to_le_bytes())?;
                        }
                    }
                }
            }
            Ok(())
        })
    }
}

/// Runs `body` on a buffered temporary sibling of `path` and renames it into place, naming `path` on failure.
fn write_with(
    path: &Path,
    body: impl FnOnce(&mut BufWriter<fs::File>) -> std::io::Result<()>,
) -> Result<(), MeshError> {
    let io = |error| MeshError::Io {
        path: path.to_path_buf(),
        error,
    };
    // Written under a temporary sibling name and renamed, so an interrupted write never leaves a truncated mesh.
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(".tmp");
    let temporary = std::path::PathBuf::from(temporary);
    let mut w = BufWriter::new(fs::File::create(&temporary).map_err(io)?);
    body(&mut w).map_err(io)?;
    w.flush().map_err(io)?;
    drop(w);
    fs::rename(&temporary, path).map_err(io)
}
