//! Triangle meshes: the one mesh type every crate passes around, with OBJ/PLY readers and writers and validation.
//!
//! Readers accept OBJ (`v`, `f` with `i`, `i/t`, `i//n`, `i/t/n` and negative indices; polygons are fan
//! triangulated) and PLY (`ascii 1.0` and `binary_little_endian 1.0`; a `vertex` element with `x y z` and a `face`
//! element with a `vertex_indices`/`vertex_index` list; optional `red green blue` vertex colours, also read from
//! OBJ `v x y z r g b` lines by [`TriMesh::load_with_colours`]). [`TriMesh::load`] validates what it read, so a mesh that
//! comes out of it has faces, finite positions, in-range indices and no edge shared by more than two triangles.

use std::collections::HashMap;
use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use glam::DVec3;

/// An indexed triangle mesh. Positions are in whatever frame the owner documents (world or normalised).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub positions: Vec<DVec3>,
    /// Triangles as indices into `positions`, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

/// Why a mesh could not be read, written or accepted. Every variant names the file.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file could not be opened, read or written.
    #[error("{path}: {error}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        error: std::io::Error,
    },
    /// The file extension is neither `.obj` nor `.ply`.
    #[error("{path}: unsupported mesh format (expected .obj or .ply)")]
    UnsupportedFormat {
        /// The file.
        path: PathBuf,
    },
    /// The file is not well formed.
    #[error("{path}: line {line}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line (0 for binary payloads).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The mesh was read but is unusable.
    #[error("{path}: invalid mesh: {message}")]
    Invalid {
        /// The file (or a description of the mesh's origin).
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// One RGB colour per vertex, as stored in the file (values in [0, 1]).
pub type VertexColours = Vec<[f32; 3]>;

/// PLY payload encodings this module reads and writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlyEncoding {
    /// `format ascii 1.0`.
    Ascii,
    /// `format binary_little_endian 1.0`.
    BinaryLittleEndian,
}

impl TriMesh {
    /// Reads an OBJ or PLY file (by extension) and validates it (see [`TriMesh::validate`]).
    pub fn load(path: &Path) -> Result<TriMesh, MeshError> {
        Self::load_with_colours(path).map(|(mesh, _)| mesh)
    }

    /// Like [`TriMesh::load`], plus per-vertex colours when the file has them for every vertex: PLY `red green
    /// blue` properties (integers scaled to [0, 1], floats as stored) or OBJ `v x y z r g b` lines. The values
    /// are returned as stored (usually sRGB-encoded).
    pub fn load_with_colours(path: &Path) -> Result<(TriMesh, Option<VertexColours>), MeshError> {
        let bytes = fs::read(path).map_err(|error| MeshError::Io {
            path: path.to_path_buf(),
            error,
        })?;
        Self::parse_with_colours(path, &bytes)
    }

    /// [`TriMesh::load_with_colours`] on a file's content already in memory: `path` picks the format by its
    /// extension and is named in errors.
    pub fn parse_with_colours(
        path: &Path,
        bytes: &[u8],
    ) -> Result<(TriMesh, Option<VertexColours>), MeshError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let (mesh, colours) = match ext.as_deref() {
            Some("obj") => parse_obj(path, bytes)?,
            Some("ply") => parse_ply(path, bytes)?,
            _ => {
                return Err(MeshError::UnsupportedFormat {
                    path: path.to_path_buf(),
                });
            }
        };
        mesh.validate(path)?;
        let colours =
            (!colours.is_empty() && colours.len() == mesh.positions.len()).then_some(colours);
        Ok((mesh, colours))
    }

    /// Checks that the mesh has faces, finite positions, in-range indices, no degenerate index triples and no
    /// edge shared by more than two triangles; `origin` names the mesh in the error.
    pub fn validate(&self, origin: &Path) -> Result<(), MeshError> {
        let invalid = |message: String| MeshError::Invalid {
            path: origin.to_path_buf(),
            message,
        };
        if self.triangles.is_empty() {
            return Err(invalid("the mesh has no faces".into()));
        }
        if let Some(i) = self.positions.iter().position(|p| !p.is_finite()) {
            return Err(invalid(format!(
                "vertex {i} is not finite ({:?})",
                self.positions[i]
            )));
        }
        let n = self.positions.len() as u64;
        let mut edge_uses: HashMap<(u32, u32), u32> =
            HashMap::with_capacity(self.triangles.len() * 3 / 2);
        for (f, t) in self.triangles.iter().enumerate() {
            if let Some(&i) = t.iter().find(|&&i| u64::from(i) >= n) {
                return Err(invalid(format!(
                    "face {f} uses vertex {i} but there are only {n} vertices"
                )));
            }
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                return Err(invalid(format!("face {f} repeats a vertex ({t:?})")));
            }
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let count = edge_uses.entry((a.min(b), a.max(b))).or_insert(0);
                *count += 1;
                if *count > 2 {
                    return Err(invalid(format!(
                        "non-manifold edge ({}, {}): shared by more than two faces (face {f} is the third)",
                        a.min(b),
                        a.max(b)
                    )));
                }
            }
        }
        Ok(())
    }

    /// Centre and radius of the axis-aligned bounding box's circumscribed sphere.
    pub fn bounding_sphere(&self) -> (DVec3, f64) {
        let (lo, hi) = self.positions.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        let centre = 0.5 * (lo + hi);
        let radius = self
            .positions
            .iter()
            .map(|p| p.distance(centre))
            .fold(0.0, f64::max);
        (centre, radius)
    }

    /// Translates and scales the mesh so that it fits in the sphere of `radius` about the origin (bounding-box
    /// centre to the origin, farthest vertex at `radius`).
    pub fn normalise_into_sphere(&mut self, radius: f64) {
        let (centre, r) = self.bounding_sphere();
        let scale = if r > 0.0 { radius / r } else { 1.0 };
        for p in &mut self.positions {
            *p = (*p - centre) * scale;
        }
    }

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

fn parse_error(path: &Path, line: usize, message: impl Into<String>) -> MeshError {
    MeshError::Parse {
        path: path.to_path_buf(),
        line,
        message: message.into(),
    }
}

/// A parsed mesh and the per-vertex colours found (possibly fewer than the vertices).
type Parsed = (TriMesh, Vec<[f32; 3]>);

fn parse_obj(path: &Path, bytes: &[u8]) -> Result<Parsed, MeshError> {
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
                if polygon.len() < 3 {
                    return Err(parse_error(path, line_no, "face needs at least 3 vertices"));
                }
                for k in 1..polygon.len() - 1 {
                    mesh.triangles
                        .push([polygon[0], polygon[k], polygon[k + 1]]);
                }
            }
            _ => {}
        }
    }
    Ok((mesh, colours))
}

/// A PLY scalar type.
#[derive(Clone, Copy, Debug)]
enum PlyScalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl PlyScalar {
    fn parse(name: &str) -> Option<PlyScalar> {
        Some(match name {
            "char" | "int8" => PlyScalar::I8,
            "uchar" | "uint8" => PlyScalar::U8,
            "short" | "int16" => PlyScalar::I16,
            "ushort" | "uint16" => PlyScalar::U16,
            "int" | "int32" => PlyScalar::I32,
            "uint" | "uint32" => PlyScalar::U32,
            "float" | "float32" => PlyScalar::F32,
            "double" | "float64" => PlyScalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            PlyScalar::I8 | PlyScalar::U8 => 1,
            PlyScalar::I16 | PlyScalar::U16 => 2,
            PlyScalar::I32 | PlyScalar::U32 | PlyScalar::F32 => 4,
            PlyScalar::F64 => 8,
        }
    }

    /// Full-scale value of an integer colour channel (1 for floats).
    fn colour_scale(self) -> f64 {
        match self {
            PlyScalar::U8 | PlyScalar::I8 => 255.0,
            PlyScalar::U16 | PlyScalar::I16 => 65535.0,
            PlyScalar::I32 | PlyScalar::U32 => f64::from(u32::MAX),
            PlyScalar::F32 | PlyScalar::F64 => 1.0,
        }
    }

    fn read_le(self, b: &[u8]) -> f64 {
        match self {
            PlyScalar::I8 => b[0] as i8 as f64,
            PlyScalar::U8 => b[0] as f64,
            PlyScalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
            PlyScalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
            PlyScalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            PlyScalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            PlyScalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            PlyScalar::F64 => f64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]),
        }
    }
}

#[derive(Debug)]
enum PlyProperty {
    Scalar {
        name: String,
        ty: PlyScalar,
    },
    List {
        name: String,
        count: PlyScalar,
        item: PlyScalar,
    },
}

#[derive(Debug)]
struct PlyElement {
    name: String,
    count: usize,
    properties: Vec<PlyProperty>,
}

/// Sequential reader over a PLY payload, ascii tokens or little-endian binary.
enum PlyCursor<'a> {
    Ascii {
        tokens: std::iter::Peekable<std::str::SplitAsciiWhitespace<'a>>,
    },
    Binary {
        bytes: &'a [u8],
        at: usize,
    },
}

impl PlyCursor<'_> {
    fn next(&mut self, ty: PlyScalar, path: &Path) -> Result<f64, MeshError> {
        match self {
            PlyCursor::Ascii { tokens } => {
                let word = tokens
                    .next()
                    .ok_or_else(|| parse_error(path, 0, "PLY payload ends early"))?;
                word.parse()
                    .map_err(|_| parse_error(path, 0, format!("bad PLY number {word:?}")))
            }
            PlyCursor::Binary { bytes, at } => {
                let end = *at + ty.size();
                let chunk = bytes
                    .get(*at..end)
                    .ok_or_else(|| parse_error(path, 0, "PLY payload ends early"))?;
                *at = end;
                Ok(ty.read_le(chunk))
            }
        }
    }
}

fn parse_ply(path: &Path, bytes: &[u8]) -> Result<Parsed, MeshError> {
    const END_HEADER: &[u8] = b"end_header";
    let header_end = bytes
        .windows(END_HEADER.len())
        .position(|w| w == END_HEADER)
        .ok_or_else(|| parse_error(path, 1, "no end_header line"))?;
    let payload_start = bytes[header_end..]
        .iter()
        .position(|&b| b == b'\n')
        .map(|p| header_end + p + 1)
        .unwrap_or(bytes.len());
    let header = std::str::from_utf8(&bytes[..header_end])
        .map_err(|_| parse_error(path, 1, "header is not text"))?;
    let mut lines = header.lines().enumerate();
    if lines.next().map(|(_, l)| l.trim()) != Some("ply") {
        return Err(parse_error(path, 1, "missing 'ply' magic line"));
    }
    let mut encoding = None;
    let mut elements: Vec<PlyElement> = Vec::new();
    for (i, line) in lines {
        let line_no = i + 1;
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["format", "ascii", _] => encoding = Some(PlyEncoding::Ascii),
            ["format", "binary_little_endian", _] => {
                encoding = Some(PlyEncoding::BinaryLittleEndian)
            }
            ["format", other, ..] => {
                return Err(parse_error(
                    path,
                    line_no,
                    format!("unsupported PLY format {other:?}"),
                ));
            }
            ["element", name, count] => elements.push(PlyElement {
                name: name.to_string(),
                count: count
                    .parse()
                    .map_err(|_| parse_error(path, line_no, "bad element count"))?,
                properties: Vec::new(),
            }),
            ["property", "list", count, item, name] => {
                let element = elements
                    .last_mut()
                    .ok_or_else(|| parse_error(path, line_no, "property before element"))?;
                let ty = |t: &str| {
                    PlyScalar::parse(t).ok_or_else(|| {
                        parse_error(path, line_no, format!("unknown PLY type {t:?}"))
                    })
                };
                element.properties.push(PlyProperty::List {
                    name: name.to_string(),
                    count: ty(count)?,
                    item: ty(item)?,
                });
            }
            ["property", ty, name] => {
                let element = elements
                    .last_mut()
                    .ok_or_else(|| parse_error(path, line_no, "property before element"))?;
                let ty = PlyScalar::parse(ty).ok_or_else(|| {
                    parse_error(path, line_no, format!("unknown PLY type {ty:?}"))
                })?;
                element.properties.push(PlyProperty::Scalar {
                    name: name.to_string(),
                    ty,
                });
            }
            _ => {}
        }
    }
    let encoding = encoding.ok_or_else(|| parse_error(path, 2, "missing format line"))?;
    let payload = &bytes[payload_start..];
    let mut cursor = match encoding {
        PlyEncoding::Ascii => {
            let text = std::str::from_utf8(payload)
                .map_err(|_| parse_error(path, 0, "ascii payload is not text"))?;
            PlyCursor::Ascii {
                tokens: text.split_ascii_whitespace().peekable(),
            }
        }
        PlyEncoding::BinaryLittleEndian => PlyCursor::Binary {
            bytes: payload,
            at: 0,
        },
    };
    let mut mesh = TriMesh::default();
    let mut colours = Vec::new();
    let mut face_list: Vec<u32> = Vec::new();
    for element in &elements {
        let position_slots: Vec<Option<usize>> = element
            .properties
            .iter()
            .map(|p| match p {
                PlyProperty::Scalar { name, .. } => VERTEX_SLOTS.iter().position(|a| a == name),
                PlyProperty::List { .. } => None,
            })
            .collect();
        let has_colour = position_slots.iter().flatten().filter(|&&s| s >= 3).count() == 3;
        if element.name == "vertex"
            && position_slots.iter().flatten().filter(|&&s| s < 3).count() != 3
        {
            return Err(parse_error(
                path,
                0,
                "vertex element lacks x, y, z properties",
            ));
        }
        // Every record takes at least this many payload bytes, so a count the file cannot hold is refused before
        // the loop (a huge count of property-less records would otherwise spin without reading anything).
        let min_record: usize = match encoding {
            PlyEncoding::Ascii => element.properties.len(),
            PlyEncoding::BinaryLittleEndian => element
                .properties
                .iter()
                .map(|p| match p {
                    PlyProperty::Scalar { ty, .. } => ty.size(),
                    PlyProperty::List { count, .. } => count.size(),
                })
                .sum(),
        };
        if element.properties.is_empty() {
            continue;
        }
        if element.count.saturating_mul(min_record) > payload.len() {
            return Err(parse_error(
                path,
                0,
                format!(
                    "element {} announces {} records, more than the {}-byte payload can hold",
                    element.name,
                    element.count,
                    payload.len()
                ),
            ));
        }
        for _ in 0..element.count {
            let mut values = [0.0; VERTEX_SLOTS.len()];
            for (property, slot) in element.properties.iter().zip(&position_slots) {
                match property {
                    PlyProperty::Scalar { ty, .. } => {
                        let value = cursor.next(*ty, path)?;
                        if let Some(s) = slot {
                            values[*s] = if *s >= 3 {
                                value / ty.colour_scale()
                            } else {
                                value
                            };
                        }
                    }
                    PlyProperty::List { name, count, item } => {
                        let n = cursor.next(*count, path)?;
                        if !(0.0..=1e6).contains(&n) {
                            return Err(parse_error(path, 0, format!("bad list length {n}")));
                        }
                        face_list.clear();
                        for _ in 0..n as usize {
                            let index = cursor.next(*item, path)?;
                            if index < 0.0 || index > f64::from(u32::MAX) {
                                return Err(parse_error(
                                    path,
                                    0,
                                    format!("bad vertex index {index}"),
                                ));
                            }
                            face_list.push(index as u32);
                        }
                        let is_face = element.name == "face"
                            && (name == "vertex_indices" || name == "vertex_index");
                        if is_face {
                            if face_list.len() < 3 {
                                return Err(parse_error(path, 0, "face needs at least 3 vertices"));
                            }
                            for k in 1..face_list.len() - 1 {
                                mesh.triangles
                                    .push([face_list[0], face_list[k], face_list[k + 1]]);
                            }
                        }
                    }
                }
            }
            if element.name == "vertex" {
                mesh.positions
                    .push(DVec3::new(values[0], values[1], values[2]));
                if has_colour {
                    colours.push([values[3] as f32, values[4] as f32, values[5] as f32]);
                }
            }
        }
    }
    Ok((mesh, colours))
}

/// Vertex properties the PLY reader keeps: position, then colour.
const VERTEX_SLOTS: [&str; 6] = ["x", "y", "z", "red", "green", "blue"];

#[cfg(test)]
mod tests {
    use super::*;

    fn tetrahedron() -> TriMesh {
        TriMesh {
            positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z],
            triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        }
    }

    #[test]
    fn ply_and_obj_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let mesh = tetrahedron();
        let writers: [(&str, PlyEncoding, bool); 3] = [
            ("a.ply", PlyEncoding::Ascii, false),
            ("b.ply", PlyEncoding::BinaryLittleEndian, false),
            ("c.obj", PlyEncoding::Ascii, true),
        ];
        for (name, encoding, obj) in writers {
            let path = dir.path().join(name);
            if obj {
                mesh.write_obj(&path).unwrap()
            } else {
                mesh.write_ply(&path, encoding).unwrap()
            }
            assert_eq!(TriMesh::load(&path).unwrap(), mesh, "{name}");
        }
    }

    #[test]
    fn obj_polygons_and_index_forms() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("quad.obj");
        let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3//1 -1\n";
        fs::write(&path, text).unwrap();
        let mesh = TriMesh::load(&path).unwrap();
        assert_eq!(mesh.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    }

    #[test]
    fn bad_meshes_are_rejected_with_the_file_named() {
        let dir = tempfile::tempdir().unwrap();
        let cases = [
            ("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"),
            (
                "nan.obj",
                "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                "not finite",
            ),
            (
                "range.obj",
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
                "out of range",
            ),
            (
                "fin.obj",
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 -1 0\nf 1 2 3\nf 1 2 4\nf 1 2 5\n",
                "non-manifold",
            ),
        ];
        for (name, text, expected) in cases {
            let path = dir.path().join(name);
            fs::write(&path, text).unwrap();
            let message = TriMesh::load(&path).unwrap_err().to_string();
            assert!(
                message.contains(expected) && message.contains(name),
                "{name}: {message}"
            );
        }
        let missing = TriMesh::load(&dir.path().join("missing.ply"))
            .unwrap_err()
            .to_string();
        assert!(missing.contains("missing.ply"), "{missing}");
    }

    #[test]
    fn ply_counts_the_payload_cannot_hold_are_refused_at_once() {
        let header = |vertices: &str, extra: &str| {
            format!(
                "ply\nformat binary_little_endian 1.0\nelement vertex {vertices}\nproperty float x\n\
                 property float y\nproperty float z\n{extra}element face 1\n\
                 property list uchar int vertex_indices\nend_header\n"
            )
        };
        let path = Path::new("huge.ply");
        // A vertex count far beyond the 12 payload bytes: refused before reading (or allocating) anything.
        let bytes = [header("4000000000000", "").as_bytes(), &[0; 12]].concat();
        let message = TriMesh::parse_with_colours(path, &bytes)
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("huge.ply") && message.contains("announces 4000000000000 records"),
            "{message}"
        );
        // An element without properties takes no bytes: a huge count of it is skipped, not looped over.
        let mut bytes = header("3", "element note 18446744073709551615\n").into_bytes();
        for v in [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
            v.iter().for_each(|c| bytes.extend(c.to_le_bytes()));
        }
        bytes.push(3);
        [0i32, 1, 2]
            .iter()
            .for_each(|i| bytes.extend(i.to_le_bytes()));
        let (mesh, _) = TriMesh::parse_with_colours(path, &bytes).unwrap();
        assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
    }

    #[test]
    fn vertex_colours_are_read_from_ply_and_obj() {
        let dir = tempfile::tempdir().unwrap();
        let ply = dir.path().join("c.ply");
        let header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n\
                      property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n\
                      property list uchar int vertex_indices\nend_header\n";
        fs::write(
            &ply,
            format!("{header}0 0 0 255 0 51\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n"),
        )
        .unwrap();
        let (mesh, colours) = TriMesh::load_with_colours(&ply).unwrap();
        assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
        assert_eq!(colours.unwrap()[0], [1.0, 0.0, 0.2]);
        let obj = dir.path().join("c.obj");
        fs::write(
            &obj,
            "v 0 0 0 0.5 0.25 1\nv 1 0 0 0 0 0\nv 0 1 0 1 1 1\nf 1 2 3\n",
        )
        .unwrap();
        assert_eq!(
            TriMesh::load_with_colours(&obj).unwrap().1.unwrap()[0],
            [0.5, 0.25, 1.0]
        );
        let plain = dir.path().join("p.obj");
        fs::write(&plain, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        assert_eq!(TriMesh::load_with_colours(&plain).unwrap().1, None);
    }

    #[test]
    fn normalise_puts_the_farthest_vertex_on_the_sphere() {
        let mut mesh = tetrahedron();
        mesh.normalise_into_sphere(2.0);
        let (_, r) = mesh.bounding_sphere();
        let farthest = mesh
            .positions
            .iter()
            .map(|p| p.length())
            .fold(0.0, f64::max);
        assert!((farthest - 2.0).abs() < 1e-12 && (r - 2.0).abs() < 1e-12);
    }
}
