//! glTF extensions, each on a small file made here: Draco geometry decodes to the uncompressed
//! mesh, extensions about materials, textures and lights open with the same faces, and
//! geometry extensions that are not read are refused by name.

use base64::Engine;
use draco_core::{DataType, EncoderBuffer, EncoderOptions, FaceIndex, GeometryAttributeType, MeshEncoder, PointAttribute, PointIndex};
use lunette::mesh::{load_mesh, FileMap, LoadedMesh, MeshError, NoFiles, TriMesh};
use serde_json::{json, Value};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// An n×n grid of vertices on a wavy sheet, every vertex distinct: 2(n−1)² faces.
fn wavy_sheet(n: usize) -> TriMesh {
    let positions = (0..n * n).map(|i| {
        let (x, y) = ((i % n) as f64 * 0.1, (i / n) as f64 * 0.1);
        [x, y, 0.05 * (7.0 * x).sin() * (5.0 * y).cos()]
    });
    let mut faces = Vec::new();
    for r in 0..n - 1 {
        for c in 0..n - 1 {
            let v = (r * n + c) as u32;
            faces.push([v, v + 1, v + n as u32 + 1]);
            faces.push([v, v + n as u32 + 1, v + n as u32]);
        }
    }
    TriMesh { positions: positions.collect(), faces }
}

/// `mesh` Draco-encoded by draco-core: `edgebreaker` (reordering faces, positions quantized to
/// 14 bits) or sequential (faces kept in order, positions stored as they are). Returns the
/// stream and the Draco id of its POSITION attribute.
fn draco_stream(mesh: &TriMesh, edgebreaker: bool) -> (Vec<u8>, u32) {
    let mut position = PointAttribute::new();
    position.init(GeometryAttributeType::Position, 3, DataType::Float32, false, mesh.positions.len());
    let flat: Vec<f32> = mesh.positions.iter().flatten().map(|&c| c as f32).collect();
    let bytes: Vec<u8> = flat.iter().flat_map(|v| v.to_le_bytes()).collect();
    position.buffer_mut().write(0, &bytes);
    let mut draco = draco_core::Mesh::new();
    let id = draco.add_attribute(position);
    draco.set_num_faces(mesh.faces.len());
    for (f, face) in mesh.faces.iter().enumerate() {
        draco.set_face(FaceIndex(f as u32), face.map(PointIndex));
    }
    let mut options = EncoderOptions::new();
    options.set_encoding_method(if edgebreaker { 1 } else { 0 });
    if edgebreaker {
        options.set_attribute_quantization(id, 14);
    }
    let mut encoder = MeshEncoder::new();
    encoder.set_mesh(draco);
    let mut out = EncoderBuffer::new();
    encoder.encode(&options, &mut out).expect("draco-core encodes the sheet");
    (out.data().to_vec(), id as u32)
}

fn data_uri(bytes: &[u8]) -> String {
    format!("data:application/octet-stream;base64,{}", base64::engine::general_purpose::STANDARD.encode(bytes))
}

/// A .gltf of one primitive over `mesh`, its buffer embedded: f32 positions and u32 indices,
/// or, given a Draco stream and its POSITION id, only the stream, under accessors that hold no
/// data (as exporters write them). `patch`'s keys are set over the top level; the primitive
/// takes material 0 when the patch has materials.
fn gltf_file(mesh: &TriMesh, draco: Option<(&[u8], u32)>, patch: Value) -> Vec<u8> {
    let min: Vec<f64> = (0..3).map(|a| mesh.positions.iter().map(|p| p[a] as f32 as f64).fold(f64::MAX, f64::min)).collect();
    let max: Vec<f64> = (0..3).map(|a| mesh.positions.iter().map(|p| p[a] as f32 as f64).fold(f64::MIN, f64::max)).collect();
    let (points, indices) = (mesh.positions.len(), 3 * mesh.faces.len());
    let (buffer, views, mut primitive, position_view, index_view) = match draco {
        Some((stream, id)) => {
            let ext = json!({ "KHR_draco_mesh_compression": { "bufferView": 0, "attributes": { "POSITION": id } } });
            (stream.to_vec(), json!([{ "buffer": 0, "byteLength": stream.len() }]), json!({ "extensions": ext }), None, None)
        }
        None => {
            let mut bytes: Vec<u8> = mesh.positions.iter().flatten().flat_map(|&c| (c as f32).to_le_bytes()).collect();
            bytes.extend(mesh.faces.iter().flatten().flat_map(|i| i.to_le_bytes()));
            let views = json!([{ "buffer": 0, "byteLength": 12 * points }, { "buffer": 0, "byteOffset": 12 * points, "byteLength": 4 * indices }]);
            (bytes, views, json!({}), Some(0), Some(1))
        }
    };
    primitive["attributes"] = json!({ "POSITION": 0 });
    primitive["indices"] = json!(1);
    if patch.get("materials").is_some() {
        primitive["material"] = json!(0);
    }
    let mut position = json!({ "componentType": 5126, "count": points, "type": "VEC3", "min": min, "max": max });
    let mut index = json!({ "componentType": 5125, "count": indices, "type": "SCALAR" });
    if let (Some(p), Some(i)) = (position_view, index_view) {
        position["bufferView"] = json!(p);
        index["bufferView"] = json!(i);
    }
    let mut root = json!({
        "asset": { "version": "2.0" },
        "scene": 0, "scenes": [{ "nodes": [0] }], "nodes": [{ "mesh": 0 }],
        "meshes": [{ "primitives": [primitive] }],
        "accessors": [position, index],
        "bufferViews": views,
        "buffers": [{ "byteLength": buffer.len(), "uri": data_uri(&buffer) }],
    });
    if draco.is_some() {
        root["extensionsUsed"] = json!(["KHR_draco_mesh_compression"]);
        root["extensionsRequired"] = json!(["KHR_draco_mesh_compression"]);
    }
    for (key, value) in patch.as_object().expect("a patch is an object") {
        root[key] = value.clone();
    }
    serde_json::to_vec(&root).unwrap()
}

fn open(bytes: &[u8]) -> Result<LoadedMesh, MeshError> {
    load_mesh("made.gltf", bytes, &NoFiles, Default::default())
}

#[test]
fn a_draco_primitive_decodes_to_the_uncompressed_mesh_face_for_face() {
    let sheet = wavy_sheet(12);
    let (stream, id) = draco_stream(&sheet, false);
    let compressed = open(&gltf_file(&sheet, Some((&stream, id)), json!({}))).unwrap();
    let plain = open(&gltf_file(&sheet, None, json!({}))).unwrap();
    assert_eq!(compressed.input.faces.len(), 242);
    assert_eq!(compressed.input, plain.input);
}

#[test]
fn an_edgebreaker_draco_primitive_has_the_uncompressed_triangles() {
    let sheet = wavy_sheet(12);
    let (stream, id) = draco_stream(&sheet, true);
    assert!(stream.len() < 12 * sheet.positions.len(), "the stream is compressed: {} bytes", stream.len());
    let decoded = open(&gltf_file(&sheet, Some((&stream, id)), json!({}))).unwrap().input;
    assert_eq!(decoded.faces.len(), sheet.faces.len());
    // 14 bits over the sheet's 1.1 extent: within 1e-4 of the original vertex.
    let original_of = |p: [f64; 3]| {
        let near = |q: &[f64; 3]| (0..3).map(|a| (p[a] - q[a]).abs()).fold(0.0, f64::max) < 1e-4;
        let found: Vec<u32> = (0..sheet.positions.len() as u32).filter(|&v| near(&sheet.positions[v as usize])).collect();
        assert_eq!(found.len(), 1, "decoded vertex {p:?} lies on one original vertex");
        found[0]
    };
    // Each triangle as its original vertices, turned to start at the smallest (winding kept).
    let canonical = |f: [u32; 3]| (0..3).map(|k| [f[k], f[(k + 1) % 3], f[(k + 2) % 3]]).min().unwrap();
    let mut got: Vec<[u32; 3]> = decoded.faces.iter().map(|f| canonical(f.map(|v| original_of(decoded.positions[v as usize])))).collect();
    let mut want: Vec<[u32; 3]> = sheet.faces.iter().map(|&f| canonical(f)).collect();
    got.sort();
    want.sort();
    assert_eq!(got, want);
}

#[test]
fn a_broken_draco_stream_is_a_typed_error() {
    let sheet = wavy_sheet(4);
    let (mut stream, id) = draco_stream(&sheet, true);
    stream.truncate(stream.len() / 2);
    let err = open(&gltf_file(&sheet, Some((&stream, id)), json!({}))).unwrap_err();
    assert!(matches!(err, MeshError::Draco { mesh: 0, primitive: 0, .. }), "{err}");
    let err = open(&gltf_file(&sheet, Some((&stream, id + 7)), json!({}))).unwrap_err();
    assert!(err.to_string().contains("Draco"), "{err}");
}

#[test]
fn corrupt_draco_streams_decode_or_fail_but_never_panic() {
    let sheet = wavy_sheet(4);
    let (stream, id) = draco_stream(&sheet, true);
    let mut opened = 0;
    for at in 0..stream.len() {
        for flip in [0x01u8, 0x80, 0xff] {
            let mut bad = stream.clone();
            bad[at] ^= flip;
            // Whatever a corrupt stream decodes to is validated like any file's triangles.
            opened += usize::from(open(&gltf_file(&sheet, Some((&bad, id)), json!({}))).is_ok());
        }
        assert!(open(&gltf_file(&sheet, Some((&stream[..at], id)), json!({}))).is_err(), "cut at {at}");
    }
    assert!(opened < 3 * stream.len(), "some corruptions are caught");
}

#[test]
fn the_draco_engine_has_the_faces_of_its_uncompressed_export() {
    use crate::common::shared;
    let bin = shared!("gltf-samples/2CylinderEngine-glTF-Draco/2CylinderEngine.bin");
    let files = FileMap(vec![("2CylinderEngine.bin".into(), bin.to_vec())]);
    let draco = load_mesh("e.gltf", shared!("gltf-samples/2CylinderEngine-glTF-Draco/2CylinderEngine.gltf"), &files, Default::default()).unwrap();
    let plain = crate::common::load("e.glb", shared!("gltf-samples/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));
    // 34 primitives, some placed by several nodes: 115 parts.
    assert_eq!((draco.parts.len(), plain.parts.len()), (115, 115));
    // Its Draco encoder left out the degenerate faces (11,160 of 121,496), part by part: the
    // decoded parts hold the uncompressed parts' faces that welding keeps.
    let kept = |part: &lunette::mesh::Part| part.faces.clone().filter(|&f| plain.welded.clean_face[f].is_some()).count();
    let decoded: Vec<usize> = draco.parts.iter().map(|p| p.faces.len()).collect();
    assert_eq!(decoded, plain.parts.iter().map(kept).collect::<Vec<_>>());
    assert_eq!((draco.input.faces.len(), plain.input.faces.len()), (110_336, 121_496));
    let (a, b) = (draco.summary().bbox, plain.summary().bbox);
    let extent = b.diagonal();
    for k in 0..3 {
        assert!((a.min[k] - b.min[k]).abs() < 1e-3 * extent && (a.max[k] - b.max[k]).abs() < 1e-3 * extent, "{a:?} vs {b:?}");
    }
}

/// One small file per extension about looks, as exporters write them.
fn looks_files() -> Vec<(&'static str, Value)> {
    let picture = |mime: &str| json!([{ "uri": data_uri(b"not decoded"), "mimeType": mime }]);
    let sourceless = |ext: &str, mime: &str| {
        json!({
            "images": picture(mime),
            "textures": [{ "extensions": { ext: { "source": 0 } } }],
            "materials": [{ "pbrMetallicRoughness": { "baseColorTexture": { "index": 0 } } }],
        })
    };
    let material = |ext: &str, body: Value| json!({ "materials": [{ "extensions": { ext: body } }] });
    vec![
        ("EXT_texture_webp", sourceless("EXT_texture_webp", "image/webp")),
        ("KHR_texture_basisu", sourceless("KHR_texture_basisu", "image/ktx2")),
        ("MSFT_texture_dds", sourceless("MSFT_texture_dds", "image/vnd-ms.dds")),
        ("EXT_texture_avif", sourceless("EXT_texture_avif", "image/avif")),
        ("KHR_materials_pbrSpecularGlossiness", material("KHR_materials_pbrSpecularGlossiness", json!({ "diffuseFactor": [0.1, 0.1, 0.1, 1.0] }))),
        ("KHR_materials_specular", material("KHR_materials_specular", json!({ "specularFactor": 0.5 }))),
        ("KHR_materials_volume", material("KHR_materials_volume", json!({ "thicknessFactor": 0.002 }))),
        ("KHR_materials_clearcoat", material("KHR_materials_clearcoat", json!({ "clearcoatFactor": 1.0 }))),
        ("KHR_materials_unlit", material("KHR_materials_unlit", json!({}))),
        ("KHR_texture_transform", {
            let mut file = sourceless("KHR_texture_transform", "image/png");
            file["textures"] = json!([{ "source": 0 }]);
            file["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = json!({ "KHR_texture_transform": { "scale": [2.0, 2.0] } });
            file
        }),
        ("KHR_lights_punctual", json!({ "extensions": { "KHR_lights_punctual": { "lights": [{ "type": "point" }] } } })),
    ]
}

#[test]
fn extensions_about_materials_textures_and_lights_open_with_the_same_faces() {
    let sheet = wavy_sheet(5);
    let plain = open(&gltf_file(&sheet, None, json!({}))).unwrap();
    for (name, mut patch) in looks_files() {
        patch["extensionsUsed"] = json!([name]);
        patch["extensionsRequired"] = json!([name]);
        let m = open(&gltf_file(&sheet, None, patch)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(m.input, plain.input, "{name}");
        assert_eq!(m.summary().looks_unread, vec![name.to_string()], "{name}");
    }
    assert!(plain.summary().looks_unread.is_empty());
    // Metadata is not looks: it opens without a word.
    let metadata = json!({ "extensionsUsed": ["KHR_xmp_json_ld", "EXT_structural_metadata"], "extensionsRequired": ["KHR_xmp_json_ld", "EXT_structural_metadata"] });
    let m = open(&gltf_file(&sheet, None, metadata)).unwrap();
    assert_eq!(m.input, plain.input);
    assert!(m.summary().looks_unread.is_empty());
}

#[test]
fn geometry_extensions_not_read_are_refused_by_name() {
    let sheet = wavy_sheet(3);
    for name in ["EXT_meshopt_compression", "KHR_meshopt_compression", "EXT_mesh_gpu_instancing", "VENDOR_made_up"] {
        let err = open(&gltf_file(&sheet, None, json!({ "extensionsUsed": [name], "extensionsRequired": [name] }))).unwrap_err();
        assert!(matches!(err, MeshError::UnsupportedExtension { name: ref n, .. } if n == name), "{name}: {err}");
        assert!(err.to_string().contains(name), "{err}");
    }
    // Only used, not required: the file falls back to its plain geometry and opens.
    let used = open(&gltf_file(&sheet, None, json!({ "extensionsUsed": ["EXT_meshopt_compression"] }))).unwrap();
    assert_eq!(used.input.faces.len(), 8);
}

#[test]
fn quantized_positions_read_as_the_quantizer_meant() {
    // KHR_mesh_quantization: normalised i16 positions, each padded to 8 bytes, scaled back by
    // the node.
    let sheet = wavy_sheet(4);
    let quantize = |c: f64| ((c / 0.3 * 32767.0).round() as i16).to_le_bytes();
    let mut bytes: Vec<u8> = sheet.positions.iter().flat_map(|p| [quantize(p[0]), quantize(p[1]), quantize(p[2]), [0, 0]]).flatten().collect();
    let at = bytes.len();
    bytes.extend(sheet.faces.iter().flatten().flat_map(|i| i.to_le_bytes()));
    let n = sheet.positions.len();
    let file = json!({
        "asset": { "version": "2.0" }, "extensionsUsed": ["KHR_mesh_quantization"], "extensionsRequired": ["KHR_mesh_quantization"],
        "scenes": [{ "nodes": [0] }], "nodes": [{ "mesh": 0, "scale": [0.3, 0.3, 0.3] }],
        "meshes": [{ "primitives": [{ "attributes": { "POSITION": 0 }, "indices": 1 }] }],
        "accessors": [
            { "bufferView": 0, "componentType": 5122, "normalized": true, "count": n, "type": "VEC3", "min": [0, 0, -5462], "max": [32767, 32767, 5462] },
            { "bufferView": 1, "componentType": 5125, "count": 3 * sheet.faces.len(), "type": "SCALAR" },
        ],
        "bufferViews": [{ "buffer": 0, "byteLength": at, "byteStride": 8 }, { "buffer": 0, "byteOffset": at, "byteLength": bytes.len() - at }],
        "buffers": [{ "byteLength": bytes.len(), "uri": data_uri(&bytes) }],
    });
    let m = open(&serde_json::to_vec(&file).unwrap()).unwrap();
    assert_eq!(m.input.faces, sheet.faces);
    assert!(m.summary().looks_unread.is_empty());
    for (got, want) in m.input.positions.iter().zip(&sheet.positions) {
        assert!((0..3).all(|a| (got[a] - want[a]).abs() < 1e-4), "{got:?} vs {want:?}");
    }
}
