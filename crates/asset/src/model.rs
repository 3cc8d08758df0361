//! The exported surface as the files hold it: a textured mesh in the asset frame (vertices split along UV seams),
//! its OBJ + MTL writer, and a PLY writer with vertex normals and colours.

use std::io::{BufWriter, Write};
use std::path::Path;

use scene::error::{SceneError, write_atomically};

/// A triangle mesh with one normal and one texture coordinate per vertex (glTF's layout).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TexturedMesh {
    /// Positions in the asset frame.
    pub positions: Vec<[f32; 3]>,
    /// Unit normals.
    pub normals: Vec<[f32; 3]>,
    /// MikkTSpace tangents (glTF's TANGENT: unit xyz, w = ±1 the bitangent's sign; see `tangents`).
    pub tangents: Vec<[f32; 4]>,
    /// Texture coordinates, (0, 0) at the image's top-left corner (glTF's convention).
    pub uvs: Vec<[f32; 2]>,
    /// Triangles, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

impl TexturedMesh {
    /// Checks that every vertex has a normal, a tangent and a texture coordinate, values are finite, indices are
    /// in range and there is at least one triangle.
    pub fn check(&self) -> Result<(), String> {
        let n = self.positions.len();
        if self.normals.len() != n || self.tangents.len() != n || self.uvs.len() != n {
            return Err(format!(
                "{n} positions but {} normals, {} tangents and {} texture coordinates",
                self.normals.len(),
                self.tangents.len(),
                self.uvs.len()
            ));
        }
        if self.triangles.is_empty() {
            return Err("the mesh has no triangles".into());
        }
        let finite = self
            .positions
            .iter()
            .chain(&self.normals)
            .flatten()
            .chain(self.uvs.iter().flatten())
            .chain(self.tangents.iter().flatten())
            .all(|v| v.is_finite());
        if !finite {
            return Err(
                "the mesh has a non-finite position, normal, tangent or texture coordinate".into(),
            );
        }
        if let Some(t) = self
            .triangles
            .iter()
            .position(|t| t.iter().any(|&i| i as usize >= n))
        {
            return Err(format!(
                "triangle {t} indexes a vertex beyond the {n} vertices"
            ));
        }
        Ok(())
    }

    /// The per-axis minimum and maximum of the positions (glTF's POSITION accessor needs them).
    pub fn bounds(&self) -> ([f32; 3], [f32; 3]) {
        self.positions.iter().fold(
            ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]),
            |(lo, hi), p| {
                (
                    [0, 1, 2].map(|a| lo[a].min(p[a])),
                    [0, 1, 2].map(|a| hi[a].max(p[a])),
                )
            },
        )
    }

    /// Writes `obj` (with `v`, `vt`, `vn` and `f v/vt/vn` lines) and the material file `mtl` beside it, naming the
    /// texture files of `material`. OBJ's texture origin is the bottom-left corner, so `vt` holds (u, 1 − v).
    pub fn write_obj(
        &self,
        obj: &Path,
        mtl: &Path,
        material: &ObjMaterial<'_>,
    ) -> Result<(), SceneError> {
        self.check().map_err(|e| SceneError::new(obj, e))?;
        let mtl_name = mtl
            .file_name()
            .ok_or_else(|| SceneError::new(mtl, "material path has no file name"))?
            .to_string_lossy();
        write_text(mtl, |w| {
            writeln!(w, "# {}", material.comment)?;
            writeln!(w, "newmtl {OBJ_MATERIAL}")?;
            writeln!(w, "Ka 0 0 0\nKd 1 1 1\nillum 2")?;
            writeln!(w, "map_Kd {}", material.base_colour)?;
            // The PBR extension of MTL (Blender's importer reads it): the values multiply the maps.
            writeln!(w, "Pr 1\nmap_Pr {}", material.roughness)?;
            writeln!(w, "Pm 1\nmap_Pm {}", material.metallic)?;
            // The tangent-space normal map: `norm` is the PBR extension's name, `map_Bump` with `-bm` the one
            // Blender's importer turns into a Normal Map node (Blender computes the same MikkTSpace tangents).
            writeln!(w, "norm {}", material.normal)?;
            writeln!(w, "map_Bump -bm 1 {}", material.normal)
        })?;
        write_text(obj, |w| {
            writeln!(w, "# {}", material.comment)?;
            writeln!(w, "mtllib {mtl_name}\nusemtl {OBJ_MATERIAL}")?;
            for p in &self.positions {
                writeln!(w, "v {} {} {}", p[0], p[1], p[2])?;
            }
            for t in &self.uvs {
                writeln!(w, "vt {} {}", t[0], 1.0 - t[1])?;
            }
            for n in &self.normals {
                writeln!(w, "vn {} {} {}", n[0], n[1], n[2])?;
            }
            for t in &self.triangles {
                let [a, b, c] = t.map(|i| i + 1);
                writeln!(w, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}")?;
            }
            Ok(())
        })
    }
}

/// The name of the one material of an exported OBJ.
const OBJ_MATERIAL: &str = "surface";

/// The texture files an MTL names (relative to it) and a comment line for both files.
#[derive(Clone, Copy, Debug)]
pub struct ObjMaterial<'a> {
    /// Base colour map (sRGB).
    pub base_colour: &'a str,
    /// Roughness map (grey, linear).
    pub roughness: &'a str,
    /// Metalness map (grey, linear).
    pub metallic: &'a str,
    /// Tangent-space normal map (linear).
    pub normal: &'a str,
    /// What the files are, for their first line.
    pub comment: &'a str,
}

/// Writes a binary little-endian PLY with float positions and normals, `uchar` RGB colours and `int` triangle
/// lists.
pub fn write_coloured_ply(
    path: &Path,
    positions: &[[f32; 3]],
    normals: &[[f32; 3]],
    colours: &[[u8; 3]],
    triangles: &[[u32; 3]],
) -> Result<(), SceneError> {
    if normals.len() != positions.len() || colours.len() != positions.len() {
        return Err(SceneError::new(
            path,
            format!(
                "{} positions but {} normals and {} colours",
                positions.len(),
                normals.len(),
                colours.len()
            ),
        ));
    }
    write_text(path, |w| {
        write!(
            w,
            "ply\nformat binary_little_endian 1.0\nelement vertex {}\n\
             property float x\nproperty float y\nproperty float z\n\
             property float nx\nproperty float ny\nproperty float nz\n\
             property uchar red\nproperty uchar green\nproperty uchar blue\n\
             element face {}\nproperty list uchar int vertex_indices\nend_header\n",
            positions.len(),
            triangles.len()
        )?;
        for ((p, n), c) in positions.iter().zip(normals).zip(colours) {
            for v in p.iter().chain(n) {
                w.write_all(&v.to_le_bytes())?;
            }
            w.write_all(c)?;
        }
        for t in triangles {
            w.write_all(&[3])?;
            for &i in t {
                w.write_all(&(i as i32).to_le_bytes())?;
            }
        }
        Ok(())
    })
}

/// Writes a file through `body` on a buffered writer, under a temporary name then renamed.
fn write_text(
    path: &Path,
    body: impl FnOnce(&mut BufWriter<std::fs::File>) -> std::io::Result<()>,
) -> Result<(), SceneError> {
    write_atomically(path, |tmp| {
        let mut w = BufWriter::new(std::fs::File::create(tmp).map_err(|e| e.to_string())?);
        body(&mut w).map_err(|e| e.to_string())?;
        w.flush().map_err(|e| e.to_string())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use scene::mesh::TriMesh;

    fn triangle() -> TexturedMesh {
        TexturedMesh {
            positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            normals: vec![[0.0, 0.0, 1.0]; 3],
            tangents: vec![[1.0, 0.0, 0.0, 1.0]; 3],
            uvs: vec![[0.0, 0.0], [1.0, 0.0], [0.0, 0.25]],
            triangles: vec![[0, 1, 2]],
        }
    }

    #[test]
    fn obj_and_mtl_name_the_maps_and_flip_v() {
        let dir = tempfile::tempdir().unwrap();
        let (obj, mtl) = (dir.path().join("m.obj"), dir.path().join("m.mtl"));
        let material = ObjMaterial {
            base_colour: "base.png",
            roughness: "rough.png",
            metallic: "metal.png",
            normal: "normal.png",
            comment: "test",
        };
        triangle().write_obj(&obj, &mtl, &material).unwrap();
        let obj_text = std::fs::read_to_string(&obj).unwrap();
        assert!(obj_text.contains("mtllib m.mtl\nusemtl surface\n"));
        assert!(obj_text.contains("vt 0 0.75\n") && obj_text.contains("f 1/1/1 2/2/2 3/3/3"));
        let mtl_text = std::fs::read_to_string(&mtl).unwrap();
        for line in [
            "map_Kd base.png",
            "map_Pr rough.png",
            "map_Pm metal.png",
            "norm normal.png",
            "map_Bump -bm 1 normal.png",
        ] {
            assert!(mtl_text.contains(line), "{mtl_text}");
        }
        // The project's own reader takes the OBJ back.
        let read = TriMesh::load(&obj).unwrap();
        assert_eq!(read.triangles, vec![[0, 1, 2]]);
        let mut bad = triangle();
        bad.triangles[0][2] = 7;
        let err = bad
            .write_obj(&obj, &mtl, &material)
            .unwrap_err()
            .to_string();
        assert!(err.contains("m.obj") && err.contains("triangle 0"), "{err}");
    }

    #[test]
    fn the_coloured_ply_reads_back_with_its_colours() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("c.ply");
        let mesh = triangle();
        let colours = [[255, 0, 0], [0, 255, 0], [0, 0, 255]];
        write_coloured_ply(
            &path,
            &mesh.positions,
            &mesh.normals,
            &colours,
            &mesh.triangles,
        )
        .unwrap();
        let (read, read_colours) = TriMesh::load_with_colours(&path).unwrap();
        assert_eq!(read.positions.len(), 3);
        assert_eq!(read_colours.unwrap()[1], [0.0, 1.0, 0.0]);
        assert!(
            write_coloured_ply(&path, &mesh.positions, &[], &colours, &mesh.triangles).is_err()
        );
    }
}
