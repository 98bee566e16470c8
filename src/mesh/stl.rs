//! STL, ASCII and binary. STL stores each triangle's corners separately: weld afterwards.

use super::text::Tokens;
use super::{MeshError, TriMesh};

const FORMAT: &str = "STL";

/// Parses binary or ASCII STL into a soup: #F×3 corners, each its own vertex.
pub fn read_stl(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    if is_binary(bytes) {
        read_binary(bytes)
    } else if bytes.trim_ascii_start().starts_with(b"solid") {
        read_ascii(bytes)
    } else if bytes.len() < 84 {
        Err(MeshError::truncated(FORMAT, format!("{} bytes, a binary STL has at least 84", bytes.len())))
    } else {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]);
        Err(MeshError::truncated(FORMAT, format!("header declares {n} triangles but {} bytes follow", bytes.len() - 84)))
    }
}

fn is_binary(bytes: &[u8]) -> bool {
    if bytes.len() < 84 {
        return false;
    }
    let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
    84 + 50 * n == bytes.len() as u64
}

fn read_binary(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    let mut mesh = TriMesh::default();
    for record in bytes[84..].chunks_exact(50) {
        let base = mesh.positions.len() as u32;
        for corner in 0..3 {
            let at = 12 + corner * 12;
            let p: [f64; 3] = std::array::from_fn(|k| {
                let o = at + 4 * k;
                f32::from_le_bytes([record[o], record[o + 1], record[o + 2], record[o + 3]]) as f64
            });
            mesh.positions.push(p);
        }
        mesh.faces.push([base, base + 1, base + 2]);
    }
    Ok(mesh)
}

fn read_ascii(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    let mut t = Tokens::new(FORMAT, bytes, None)?;
    let mut mesh = TriMesh::default();
    let mut pending = 0;
    while let Some(token) = t.next_token() {
        match token {
            "vertex" => {
                mesh.positions.push([t.number("x")?, t.number("y")?, t.number("z")?]);
                pending += 1;
            }
            "endloop" => {
                if pending != 3 {
                    return Err(t.error(format!("a facet with {pending} vertices; STL facets are triangles")));
                }
                let base = mesh.positions.len() as u32 - 3;
                mesh.faces.push([base, base + 1, base + 2]);
                pending = 0;
            }
            _ => {}
        }
    }
    if pending != 0 {
        return Err(MeshError::truncated(FORMAT, "the last facet is incomplete"));
    }
    Ok(mesh)
}
