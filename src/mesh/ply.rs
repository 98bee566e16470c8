//! PLY, ASCII and binary (either byte order), with any extra elements and properties.

use super::text::{fan, Tokens};
use super::{MeshError, TriMesh};

const FORMAT: &str = "PLY";

#[derive(Clone, Copy, PartialEq)]
enum Encoding {
    Ascii,
    Little,
    Big,
}

#[derive(Clone, Copy)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

enum Property {
    Scalar(String, Scalar),
    List(String, Scalar, Scalar),
}

struct Element {
    name: String,
    count: usize,
    properties: Vec<Property>,
}

/// Parses a PLY file: the `vertex` element's x, y, z and the `face` element's index list.
pub fn read_ply(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    let header_end = find_header_end(bytes)?;
    let (encoding, elements) = parse_header(&bytes[..header_end])?;
    let body = &bytes[header_end..];
    let mut reader = match encoding {
        Encoding::Ascii => Body::Ascii(Tokens::new(FORMAT, body, None)?),
        _ => Body::Binary { bytes: body, pos: 0, big: encoding == Encoding::Big },
    };
    let mut mesh = TriMesh::default();
    for element in &elements {
        read_element(element, &mut reader, &mut mesh)?;
    }
    Ok(mesh)
}

fn find_header_end(bytes: &[u8]) -> Result<usize, MeshError> {
    if !bytes.starts_with(b"ply") {
        return Err(MeshError::header(FORMAT, "the file does not start with 'ply'"));
    }
    let marker = b"end_header";
    let at = bytes
        .windows(marker.len())
        .position(|w| w == marker)
        .ok_or_else(|| MeshError::truncated(FORMAT, "no 'end_header' line"))?;
    let mut end = at + marker.len();
    while end < bytes.len() && bytes[end] != b'\n' {
        end += 1;
    }
    Ok((end + 1).min(bytes.len()))
}

fn parse_header(header: &[u8]) -> Result<(Encoding, Vec<Element>), MeshError> {
    let text = String::from_utf8_lossy(header);
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let words: Vec<&str> = line.split_whitespace().collect();
        let bad = || MeshError::parse(FORMAT, i + 1, format!("cannot read header line '{line}'"));
        match words.as_slice() {
            ["format", "ascii", _] => encoding = Some(Encoding::Ascii),
            ["format", "binary_little_endian", _] => encoding = Some(Encoding::Little),
            ["format", "binary_big_endian", _] => encoding = Some(Encoding::Big),
            ["element", name, count] => elements.push(Element {
                name: name.to_string(),
                count: count.parse().map_err(|_| bad())?,
                properties: Vec::new(),
            }),
            ["property", "list", n, item, name] => {
                let p = Property::List(name.to_string(), scalar(n).ok_or_else(bad)?, scalar(item).ok_or_else(bad)?);
                elements.last_mut().ok_or_else(bad)?.properties.push(p);
            }
            ["property", ty, name] => {
                let p = Property::Scalar(name.to_string(), scalar(ty).ok_or_else(bad)?);
                elements.last_mut().ok_or_else(bad)?.properties.push(p);
            }
            ["ply"] | ["end_header"] | [] => {}
            ["comment", ..] | ["obj_info", ..] => {}
            _ => return Err(bad()),
        }
    }
    let encoding = encoding.ok_or_else(|| MeshError::header(FORMAT, "no 'format' line"))?;
    Ok((encoding, elements))
}

fn scalar(name: &str) -> Option<Scalar> {
    Some(match name {
        "char" | "int8" => Scalar::I8,
        "uchar" | "uint8" => Scalar::U8,
        "short" | "int16" => Scalar::I16,
        "ushort" | "uint16" => Scalar::U16,
        "int" | "int32" => Scalar::I32,
        "uint" | "uint32" => Scalar::U32,
        "float" | "float32" => Scalar::F32,
        "double" | "float64" => Scalar::F64,
        _ => return None,
    })
}

fn size_of(s: Scalar) -> usize {
    match s {
        Scalar::I8 | Scalar::U8 => 1,
        Scalar::I16 | Scalar::U16 => 2,
        Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
        Scalar::F64 => 8,
    }
}

enum Body<'a> {
    Ascii(Tokens<'a>),
    Binary { bytes: &'a [u8], pos: usize, big: bool },
}

impl Body<'_> {
    fn value(&mut self, s: Scalar) -> Result<f64, MeshError> {
        match self {
            Body::Ascii(t) => t.number::<f64>("a property value"),
            Body::Binary { bytes, pos, big } => {
                let n = size_of(s);
                let raw = bytes
                    .get(*pos..*pos + n)
                    .ok_or_else(|| MeshError::truncated(FORMAT, format!("data ends at byte {pos}")))?;
                *pos += n;
                Ok(decode(raw, s, *big))
            }
        }
    }

    fn remaining(&self) -> usize {
        match self {
            Body::Ascii(t) => t.remaining_bytes(),
            Body::Binary { bytes, pos, .. } => bytes.len() - *pos,
        }
    }
}

fn decode(raw: &[u8], s: Scalar, big: bool) -> f64 {
    let mut b = [0u8; 8];
    b[..raw.len()].copy_from_slice(raw);
    if big {
        b[..raw.len()].reverse();
    }
    match s {
        Scalar::I8 => b[0] as i8 as f64,
        Scalar::U8 => b[0] as f64,
        Scalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
        Scalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
        Scalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        Scalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        Scalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        Scalar::F64 => f64::from_le_bytes(b),
    }
}

fn read_element(element: &Element, body: &mut Body, mesh: &mut TriMesh) -> Result<(), MeshError> {
    // Every record takes at least one byte: refuse counts the file cannot hold.
    if element.count > body.remaining() {
        return Err(MeshError::truncated(FORMAT, format!("{} {} records declared", element.count, element.name)));
    }
    let is_vertex = element.name == "vertex";
    let is_face = element.name == "face";
    let mut list = Vec::new();
    for _ in 0..element.count {
        let mut xyz = [0.0; 3];
        for property in &element.properties {
            match property {
                Property::Scalar(name, s) => {
                    let v = body.value(*s)?;
                    if let Some(axis) = ["x", "y", "z"].iter().position(|a| a == name) {
                        xyz[axis] = v;
                    }
                }
                Property::List(name, n, item) => {
                    let len = body.value(*n)?;
                    if !(0.0..=body.remaining() as f64).contains(&len) {
                        return Err(MeshError::truncated(FORMAT, format!("a list of {len} items")));
                    }
                    list.clear();
                    for _ in 0..len as usize {
                        list.push(body.value(*item)?);
                    }
                    if is_face && (name == "vertex_indices" || name == "vertex_index") {
                        push_polygon(&list, mesh)?;
                    }
                }
            }
        }
        if is_vertex {
            mesh.positions.push(xyz);
        }
    }
    Ok(())
}

fn push_polygon(list: &[f64], mesh: &mut TriMesh) -> Result<(), MeshError> {
    let face = mesh.faces.len();
    let corners: Vec<u32> = list
        .iter()
        .map(|&i| {
            if i >= 0.0 && i <= u32::MAX as f64 && i.fract() == 0.0 {
                Ok(i as u32)
            } else {
                Err(MeshError::IndexOutOfRange { face, index: i.max(0.0) as u64, count: mesh.positions.len() })
            }
        })
        .collect::<Result<_, _>>()?;
    fan(&corners, &mut mesh.faces);
    Ok(())
}
