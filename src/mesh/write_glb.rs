use super::TriMesh;
use serde_json::json;

/// A label for export: its name and RGB colour in [0,1].
#[derive(Debug, Clone)]
pub struct ExportLabel {
    pub name: String,
    pub color: [f32; 3],
}

/// Writes `mesh` as a binary glTF. With `labels` (#F label indices into `names`), each label
/// becomes its own primitive with a material named after it, COLOR_0 and a `_FEATURE_ID_0`
/// attribute described by `EXT_mesh_features`; without, one plain primitive.
pub fn write_glb(mesh: &TriMesh, labelling: Option<(&[u32], &[ExportLabel])>) -> Vec<u8> {
    let groups: Vec<(Option<usize>, Vec<usize>)> = match labelling {
        None => vec![(None, (0..mesh.faces.len()).collect())],
        Some((labels, names)) => (0..names.len())
            .map(|l| (Some(l), (0..mesh.faces.len()).filter(|&f| labels[f] as usize == l).collect::<Vec<_>>()))
            .filter(|(_, faces)| !faces.is_empty())
            .collect(),
    };
    let mut chunks = Chunks::default();
    let mut primitives = Vec::new();
    for (label, faces) in &groups {
        let (pos, idx, count) = chunks.push_triangles(mesh, faces.iter().copied());
        let mut attributes = json!({"POSITION": pos});
        let mut primitive = json!({"indices": idx, "mode": 4});
        if let (Some(l), Some((_, names))) = (label, labelling) {
            let c = names[*l].color;
            attributes["COLOR_0"] = json!(chunks.push(f32_bytes((0..count).flat_map(|_| c.map(f64::from))), json!({
                "componentType": 5126, "type": "VEC3", "count": count})));
            attributes["_FEATURE_ID_0"] = json!(chunks.push(f32_bytes((0..count).map(|_| *l as f64)), json!({
                "componentType": 5126, "type": "SCALAR", "count": count})));
            primitive["material"] = json!(l);
            primitive["extensions"] = json!({"EXT_mesh_features": {"featureIds": [{"featureCount": names.len(), "attribute": 0, "label": "part"}]}});
        }
        primitive["attributes"] = attributes;
        primitives.push(primitive);
    }
    let mut doc = json!({
        "asset": {"version": "2.0", "generator": "Lunette"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": primitives}],
        "buffers": [{"byteLength": chunks.bin.len()}], "bufferViews": chunks.views, "accessors": chunks.accessors,
    });
    if let Some((_, names)) = labelling {
        doc["materials"] = names.iter().map(|n| json!({"name": n.name, "pbrMetallicRoughness": {
            "baseColorFactor": [n.color[0], n.color[1], n.color[2], 1.0], "metallicFactor": 0.0}})).collect();
        doc["extensionsUsed"] = json!(["EXT_mesh_features"]);
    }
    glb_container(&doc.to_string(), chunks.bin)
}

/// A GLB's binary chunk as it is filled, with its buffer views and accessors.
#[derive(Default)]
pub(super) struct Chunks {
    pub bin: Vec<u8>,
    pub views: Vec<serde_json::Value>,
    pub accessors: Vec<serde_json::Value>,
}

impl Chunks {
    /// Appends `data` (4-byte aligned) as a view with `accessor` on it; returns the accessor's index.
    pub fn push(&mut self, data: Vec<u8>, mut accessor: serde_json::Value) -> usize {
        while self.bin.len() % 4 != 0 {
            self.bin.push(0);
        }
        self.views.push(json!({"buffer": 0, "byteOffset": self.bin.len(), "byteLength": data.len()}));
        self.bin.extend(data);
        accessor["bufferView"] = json!(self.views.len() - 1);
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }

    /// Appends `faces` of `mesh` as unindexed triangles: (positions accessor, indices accessor,
    /// corner count).
    pub fn push_triangles(&mut self, mesh: &TriMesh, faces: impl Iterator<Item = usize>) -> (usize, usize, usize) {
        let corners: Vec<[f64; 3]> = faces.flat_map(|f| mesh.corners(f)).collect();
        let (lo, hi) = bounds(&corners);
        let position = self.push(f32_bytes(corners.iter().flatten().copied()), json!({
            "componentType": 5126, "type": "VEC3", "count": corners.len(), "min": lo, "max": hi}));
        let indices = self.push((0..corners.len() as u32).flat_map(u32::to_le_bytes).collect(), json!({
            "componentType": 5125, "type": "SCALAR", "count": corners.len()}));
        (position, indices, corners.len())
    }
}

fn f32_bytes(values: impl Iterator<Item = f64>) -> Vec<u8> {
    values.flat_map(|v| (v as f32).to_le_bytes()).collect()
}

fn bounds(points: &[[f64; 3]]) -> ([f32; 3], [f32; 3]) {
    let mut lo = [f32::MAX; 3];
    let mut hi = [f32::MIN; 3];
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k] as f32);
            hi[k] = hi[k].max(p[k] as f32);
        }
    }
    (lo, hi)
}

pub(super) fn glb_container(json: &str, mut bin: Vec<u8>) -> Vec<u8> {
    let mut json = json.as_bytes().to_vec();
    while json.len() % 4 != 0 {
        json.push(b' ');
    }
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend(b"glTF");
    out.extend(2u32.to_le_bytes());
    out.extend((total as u32).to_le_bytes());
    out.extend((json.len() as u32).to_le_bytes());
    out.extend(b"JSON");
    out.extend(json);
    out.extend((bin.len() as u32).to_le_bytes());
    out.extend(b"BIN\0");
    out.extend(bin);
    out
}
