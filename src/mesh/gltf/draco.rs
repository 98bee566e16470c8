//! KHR_draco_mesh_compression: a primitive's triangles decoded from its Draco stream with
//! draco-core, which decodes the same faces and positions as Google's own decoder.

use super::accessor::normalise;
use super::buffers::view_bytes;
use crate::mesh::{MeshError, TriMesh};
use draco_core::{DecodeLimits, DecoderBuffer, Mesh, MeshDecoder};
use std::collections::BTreeMap;

const EXTENSION: &str = "KHR_draco_mesh_compression";

/// The extension's object on a primitive: the view holding the stream, and the Draco
/// attribute id of each glTF attribute (POSITION, NORMAL, TEXCOORD_0, …).
#[derive(serde::Deserialize)]
struct Compressed {
    #[serde(rename = "bufferView")]
    buffer_view: usize,
    attributes: BTreeMap<String, u32>,
}

/// Whether `primitive`'s geometry is to be decoded from Draco: it has the extension and its
/// POSITION accessor holds no uncompressed copy (a file that keeps one, for viewers without
/// Draco, reads as before, in the copy's face order).
pub fn is_compressed(primitive: &gltf::Primitive) -> bool {
    let uncompressed = primitive.get(&gltf::Semantic::Positions).is_some_and(|p| p.view().is_some());
    primitive.extension_value(EXTENSION).is_some() && !uncompressed
}

/// Decodes the Draco stream of `primitive` (primitive `index` of mesh `mesh` in `document`,
/// whose buffers are `buffers`): #V×3 positions and #F×3 faces in the stream's order, the
/// order every Draco decoder gives. Normals and texture coordinates are decoded with them
/// and left unread, as for uncompressed files. At most `max_faces` faces are decoded.
pub fn read_compressed(
    document: &gltf::Document,
    primitive: &gltf::Primitive,
    (mesh, index): (usize, usize),
    buffers: &[Vec<u8>],
    max_faces: usize,
) -> Result<TriMesh, MeshError> {
    let fail = |detail: String| MeshError::Draco { mesh, primitive: index, detail };
    let value = primitive.extension_value(EXTENSION).cloned().unwrap_or_default();
    let compressed: Compressed = serde_json::from_value(value).map_err(|e| fail(format!("its {EXTENSION} object: {e}")))?;
    let view = document
        .views()
        .nth(compressed.buffer_view)
        .ok_or_else(|| fail(format!("it names buffer view {}, which the file does not have", compressed.buffer_view)))?;
    let stream = view_bytes(buffers, &view)?;
    let limits = DecodeLimits::default().with_max_faces(max_faces as u64);
    let mut decoded = Mesh::new();
    MeshDecoder::new()
        .decode(&mut DecoderBuffer::new(stream).with_limits(limits), &mut decoded)
        .map_err(|e| fail(e.to_string()))?;
    let id = *compressed.attributes.get("POSITION").ok_or_else(|| fail("it has no POSITION attribute".into()))?;
    let attribute = decoded.attribute_by_unique_id(id).ok_or_else(|| fail(format!("its stream has no attribute {id} for POSITION")))?;
    if attribute.num_components() != 3 {
        return Err(fail(format!("its POSITION has {} components, not 3", attribute.num_components())));
    }
    let flat = attribute.read_f32s(decoded.num_points(), 3);
    // Quantized files (KHR_mesh_quantization) store normalised integers, as their accessor says.
    let accessor = primitive.get(&gltf::Semantic::Positions);
    let scale = |v: f32| match &accessor {
        Some(a) if a.normalized() => normalise(v as f64, a.data_type()),
        _ => v as f64,
    };
    let positions = flat.chunks_exact(3).map(|p| [scale(p[0]), scale(p[1]), scale(p[2])]).collect();
    let faces = decoded.faces().iter().map(|f| f.map(|p| p.0)).collect();
    Ok(TriMesh { positions, faces })
}
