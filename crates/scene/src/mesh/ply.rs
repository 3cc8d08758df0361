//! The PLY reader: ascii and binary little-endian payloads of any element layout, of which it keeps vertex
//! positions and colours and face lists.

use std::path::Path;

use glam::DVec3;

use super::{MeshError, Parsed, PlyEncoding, parse_error};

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

impl<'a> PlyCursor<'a> {
    /// Where the records start; an ascii payload is tokenised up front, so it must be text.
    fn new(path: &Path, encoding: PlyEncoding, payload: &'a [u8]) -> Result<Self, MeshError> {
        Ok(match encoding {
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
        })
    }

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

    /// Reads one list property into `into` (cleared first), refusing lengths and indices no mesh can have.
    fn read_indices(
        &mut self,
        count: PlyScalar,
        item: PlyScalar,
        path: &Path,
        into: &mut Vec<u32>,
    ) -> Result<(), MeshError> {
        let n = self.next(count, path)?;
        if !(0.0..=1e6).contains(&n) {
            return Err(parse_error(path, 0, format!("bad list length {n}")));
        }
        into.clear();
        for _ in 0..n as usize {
            let index = self.next(item, path)?;
            if index < 0.0 || index > f64::from(u32::MAX) {
                return Err(parse_error(path, 0, format!("bad vertex index {index}")));
            }
            into.push(index as u32);
        }
        Ok(())
    }
}

/// What a PLY header announces: how the payload is encoded, its elements in file order, and where it starts.
struct PlyHeader {
    encoding: PlyEncoding,
    elements: Vec<PlyElement>,
    payload_start: usize,
}

/// Reads the header, then every element's records in file order (each element checked as it comes, so errors
/// follow the file).
pub(super) fn parse_ply(path: &Path, bytes: &[u8]) -> Result<Parsed, MeshError> {
    let header = parse_header(path, bytes)?;
    let payload = &bytes[header.payload_start..];
    let mut cursor = PlyCursor::new(path, header.encoding, payload)?;
    let mut parsed = Parsed::default();
    for element in &header.elements {
        let layout = ElementLayout::new(path, element)?;
        // A property-less record takes no payload bytes: a huge count of them is skipped, not spun over.
        if element.properties.is_empty() {
            continue;
        }
        element.check_fits(path, header.encoding, payload.len())?;
        layout.read_records(&mut cursor, path, &mut parsed)?;
    }
    Ok(parsed)
}

/// Splits the file at its `end_header` line: the header text and the offset where the payload starts.
fn split_header<'a>(path: &Path, bytes: &'a [u8]) -> Result<(&'a str, usize), MeshError> {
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
    Ok((header, payload_start))
}

/// Reads the format, element and property lines; lines it has no use for (comments, `obj_info`) are skipped.
fn parse_header(path: &Path, bytes: &[u8]) -> Result<PlyHeader, MeshError> {
    let (header, payload_start) = split_header(path, bytes)?;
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
                let element = last_element(&mut elements, path, line_no)?;
                element.properties.push(PlyProperty::List {
                    name: name.to_string(),
                    count: scalar_type(path, line_no, count)?,
                    item: scalar_type(path, line_no, item)?,
                });
            }
            ["property", ty, name] => {
                let element = last_element(&mut elements, path, line_no)?;
                element.properties.push(PlyProperty::Scalar {
                    name: name.to_string(),
                    ty: scalar_type(path, line_no, ty)?,
                });
            }
            _ => {}
        }
    }
    let encoding = encoding.ok_or_else(|| parse_error(path, 2, "missing format line"))?;
    Ok(PlyHeader {
        encoding,
        elements,
        payload_start,
    })
}

/// The element a property line belongs to: the last one declared above it.
fn last_element<'e>(
    elements: &'e mut [PlyElement],
    path: &Path,
    line_no: usize,
) -> Result<&'e mut PlyElement, MeshError> {
    elements
        .last_mut()
        .ok_or_else(|| parse_error(path, line_no, "property before element"))
}

/// A property's type name, refused with its header line when this reader does not know it.
fn scalar_type(path: &Path, line_no: usize, name: &str) -> Result<PlyScalar, MeshError> {
    PlyScalar::parse(name)
        .ok_or_else(|| parse_error(path, line_no, format!("unknown PLY type {name:?}")))
}

impl PlyElement {
    /// Every record takes at least a minimum of payload bytes, so a count the file cannot hold is refused before
    /// reading (and allocating) anything.
    fn check_fits(
        &self,
        path: &Path,
        encoding: PlyEncoding,
        payload_len: usize,
    ) -> Result<(), MeshError> {
        let min_record: usize = match encoding {
            PlyEncoding::Ascii => self.properties.len(),
            PlyEncoding::BinaryLittleEndian => self
                .properties
                .iter()
                .map(|p| match p {
                    PlyProperty::Scalar { ty, .. } => ty.size(),
                    PlyProperty::List { count, .. } => count.size(),
                })
                .sum(),
        };
        if self.count.saturating_mul(min_record) > payload_len {
            return Err(parse_error(
                path,
                0,
                format!(
                    "element {} announces {} records, more than the {}-byte payload can hold",
                    self.name, self.count, payload_len
                ),
            ));
        }
        Ok(())
    }
}

/// Vertex properties the PLY reader keeps: position, then colour.
const VERTEX_SLOTS: [&str; 6] = ["x", "y", "z", "red", "green", "blue"];

/// One element and where each of its properties lands among [`VERTEX_SLOTS`] (`None`: read and dropped).
struct ElementLayout<'e> {
    element: &'e PlyElement,
    slots: Vec<Option<usize>>,
    has_colour: bool,
}

impl<'e> ElementLayout<'e> {
    /// Finds the kept properties; a `vertex` element without a full position is refused.
    fn new(path: &Path, element: &'e PlyElement) -> Result<Self, MeshError> {
        let slots: Vec<Option<usize>> = element
            .properties
            .iter()
            .map(|p| match p {
                PlyProperty::Scalar { name, .. } => VERTEX_SLOTS.iter().position(|a| a == name),
                PlyProperty::List { .. } => None,
            })
            .collect();
        let has_colour = slots.iter().flatten().filter(|&&s| s >= 3).count() == 3;
        if element.name == "vertex" && slots.iter().flatten().filter(|&&s| s < 3).count() != 3 {
            return Err(parse_error(
                path,
                0,
                "vertex element lacks x, y, z properties",
            ));
        }
        Ok(Self {
            element,
            slots,
            has_colour,
        })
    }

    /// Reads the element's records: vertices and `vertex_indices` face lists are kept, everything else read past.
    fn read_records(
        &self,
        cursor: &mut PlyCursor<'_>,
        path: &Path,
        parsed: &mut Parsed,
    ) -> Result<(), MeshError> {
        let (mesh, colours) = parsed;
        let element = self.element;
        let mut face_list: Vec<u32> = Vec::new();
        for _ in 0..element.count {
            let mut values = [0.0; VERTEX_SLOTS.len()];
            for (property, slot) in element.properties.iter().zip(&self.slots) {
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
                        cursor.read_indices(*count, *item, path, &mut face_list)?;
                        let is_face = element.name == "face"
                            && (name == "vertex_indices" || name == "vertex_index");
                        if is_face {
                            mesh.push_polygon(path, 0, &face_list)?;
                        }
                    }
                }
            }
            if element.name == "vertex" {
                mesh.positions
                    .push(DVec3::new(values[0], values[1], values[2]));
                if self.has_colour {
                    colours.push([values[3] as f32, values[4] as f32, values[5] as f32]);
                }
            }
        }
        Ok(())
    }
}
