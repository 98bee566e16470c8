use super::write_glb::{glb_container, Chunks};
use super::{Part, TriMesh};
use serde_json::json;

/// Writes `mesh` as a binary glTF keeping its `parts` (in file order, covering every face):
/// one node named after each part, holding one primitive whose material is named after it too
/// and blended where the part is see-through, as try-on assets mark lenses. Faces keep their order.
pub fn write_glb_parts(mesh: &TriMesh, parts: &[Part]) -> Vec<u8> {
    let mut chunks = Chunks::default();
    let (mut nodes, mut meshes, mut materials) = (Vec::new(), Vec::new(), Vec::new());
    for (i, part) in parts.iter().enumerate() {
        let (position, indices, _) = chunks.push_triangles(mesh, part.faces.clone());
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
        "buffers": [{"byteLength": chunks.bin.len()}], "bufferViews": chunks.views, "accessors": chunks.accessors,
    });
    glb_container(&doc.to_string(), chunks.bin)
}
