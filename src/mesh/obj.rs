//! Wavefront OBJ through `tobj`; polygons are triangulated, every object and group kept.

use super::parts::{push_part, Part};
use super::{MeshError, TriMesh};

/// Parses OBJ text into one mesh holding all its objects, and one part per object or group.
pub fn read_obj(bytes: &[u8]) -> Result<(TriMesh, Vec<Part>), MeshError> {
    let options = tobj::LoadOptions { triangulate: true, single_index: false, ..Default::default() };
    let mut reader = std::io::Cursor::new(bytes);
    let (models, _materials) = tobj::load_obj_buf(&mut reader, &options, |_| {
        Err(tobj::LoadError::OpenFileFailed) // materials are irrelevant to segmentation
    })
    .map_err(|e| MeshError::parse("OBJ", 0, e.to_string()))?;
    let mut mesh = TriMesh::default();
    let mut parts = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let part = TriMesh {
            positions: m.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect(),
            faces: m.indices.chunks_exact(3).map(|f| [f[0], f[1], f[2]]).collect(),
        };
        part.validate()?;
        push_part(&mut parts, model.name.clone(), part.faces.len(), false);
        mesh.append(&part);
    }
    Ok((mesh, parts))
}
