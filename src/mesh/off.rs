//! OFF (Object File Format), as the Princeton Segmentation Benchmark ships it.

use super::text::{fan, Tokens};
use super::{MeshError, TriMesh};

const FORMAT: &str = "OFF";

/// Parses OFF text: header `OFF` (or `COFF`, `NOFF`, …), counts, #V×3 positions, polygon faces.
/// Polygons are fanned into triangles.
pub fn read_off(bytes: &[u8]) -> Result<TriMesh, MeshError> {
    let mut t = Tokens::new(FORMAT, bytes, Some('#'))?;
    let magic = t.expect_token("the OFF header")?;
    let (magic, inline_counts) = match magic.find("OFF") {
        Some(i) => (&magic[..i + 3], &magic[i + 3..]),
        None => return Err(MeshError::header(FORMAT, format!("expected 'OFF', found '{magic}'"))),
    };
    if magic.contains('4') || magic.starts_with("n") || !inline_counts.is_empty() {
        return Err(MeshError::Unsupported(format!("OFF variant '{magic}{inline_counts}'")));
    }
    let nv: usize = t.number("the vertex count")?;
    let nf: usize = t.number("the face count")?;
    let _ne: usize = t.number("the edge count")?;
    // Each vertex takes at least 6 bytes ("0 0 0\n"), each face 8: refuse lying counts early.
    if nv.saturating_mul(6).saturating_add(nf.saturating_mul(8)) > t.remaining_bytes() + 8 {
        return Err(MeshError::truncated(FORMAT, format!("header declares {nv} vertices and {nf} faces")));
    }
    let mut mesh = TriMesh { positions: Vec::with_capacity(nv), faces: Vec::with_capacity(nf) };
    let has_extra = magic.len() > 3; // COFF, NOFF carry colours or normals after xyz
    for _ in 0..nv {
        let p = [t.number("x")?, t.number("y")?, t.number("z")?];
        mesh.positions.push(p);
        if has_extra {
            skip_rest_of_line(&mut t);
        }
    }
    let mut corners = Vec::new();
    for _ in 0..nf {
        let n: usize = t.number("a face's corner count")?;
        if n > t.remaining_bytes() {
            return Err(t.error(format!("face with {n} corners")));
        }
        corners.clear();
        for _ in 0..n {
            corners.push(t.number::<u32>("a vertex index")?);
        }
        if n >= 3 {
            fan(&corners, &mut mesh.faces);
        }
        skip_rest_of_line(&mut t); // optional face colour
    }
    Ok(mesh)
}

fn skip_rest_of_line(t: &mut Tokens) {
    t.rest_of_line();
}
