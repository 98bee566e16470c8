use super::write_glb::{bounds, f32_bytes, glb_container};
use super::{Part, TriMesh};
use serde_json::json;

/// Writes `mesh` as a binary glTF keeping its `parts` (in file order, covering every face):
/// one node named after each part, holding one primitive whose material is named after it too
/// and blended where the part is see-through, as try-on assets mark lenses. Faces keep their order.
pub fn write_glb_parts(mesh: &TriMesh, parts: &[Part]) -> Vec<u8> {
    let mut bin: Vec<u8> = Vec::new();
    let (mut views, mut accessors) = (Vec::new(), Vec::new());
    let mut push = |bin: &mut Vec<u8>, data: Vec<u8>, mut accessor: serde_json::Value| -> usize {
        while bin.len() % 4 != 0 {
            bin.push(0);
        }
        views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": data.len()}));
        bin.extend(data);
        accessor["bufferView"] = json!(views.len() - 1);
        accessors.push(accessor);
        accessors.len() - 1
    };
    let (mut nodes, mut meshes, mut materials) = (Vec::new(), Vec::new(), Vec::new());
    for (i, part) in parts.iter().enumerate() {
        let corners: Vec<[f64; 3]> = part.faces.clone().flat_map(|f| mesh.corners(f)).collect();
        let (lo, hi) = bounds(&corners);
        let position = push(&mut bin, f32_bytes(corners.iter().flatten().copied()), json!({
            "componentType": 5126, "type": "VEC3", "count": corners.len(), "min": lo, "max": hi}));
        let indices = push(&mut bin, (0..corners.len() as u32).flat_map(u32::to_le_bytes).collect(), json!({
            "componentType": 5125, "type": "SCALAR", "count": corners.len()}));
        meshes.push(json!({"primitives": [{"attributes": {"POSITION": position}, "indices": indices, "mode": 4, "material": i}]}));
        nodes.push(json!({"name": part.name, "mesh": i}));
        let mut material = json!({"name": part.name, "pbrMetallicRoughness": {"baseColorFactor": [0.6, 0.6, 0.65, 1.0]}});
        if part.see_through {
            material["alphaMode"] = json!("BLEND");
            material["pbrMetallicRoughness"]["baseColorFactor"] = json!([0.3, 0.3, 0.35, 0.4]);
        }
        materials.push(material);
    }
    // The reader takes a scene's nodes depth-first from the last (as the real frames' truth
    // files were made): listed last first, the file reads back in the mesh's face order.
    let doc = json!({
        "asset": {"version": "2.0", "generator": "Lunette"},
        "scene": 0, "scenes": [{"nodes": (0..parts.len()).rev().collect::<Vec<_>>()}], "nodes": nodes,
        "meshes": meshes, "materials": materials,
        "buffers": [{"byteLength": bin.len()}], "bufferViews": views, "accessors": accessors,
    });
    glb_container(&doc.to_string(), bin)
}
