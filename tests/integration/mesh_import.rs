//! Every shared mesh loads, welding recovers OFF connectivity, and each format reads right.

use crate::common::{load, psb_off, shared, PSB_IDS};
use lunette::mesh::{load_mesh, read_mesh, FileMap, MeshError, NoFiles};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn counts(m: &lunette::mesh::LoadedMesh) -> (usize, usize) {
    (m.welded.mesh.vertex_count(), m.welded.mesh.face_count())
}

#[test]
fn every_psb_off_is_one_closed_manifold_piece() {
    for id in PSB_IDS {
        let s = load(&format!("{id}.off"), psb_off(id)).summary();
        assert_eq!((s.components, s.boundary_edges, s.nonmanifold_edges, s.dropped_faces), (1, 0, 0, 0), "{id}");
        assert!(s.faces >= 3710 && s.faces <= 14836, "{id}: {} faces", s.faces);
        let handles4 = s.faces as i64 - (2 * s.vertices as i64 - 4); // closed: F = 2V - 4 + 4g
        assert!(handles4 >= 0 && handles4 % 4 == 0, "{id}: not a closed surface");
    }
}

#[test]
fn glb_matches_off() {
    assert_eq!(counts(&load("41.glb", shared!("psb-glasses/gltf/41.glb"))), counts(&load("41.off", psb_off(41))));
    assert_eq!(counts(&load("46.glb", shared!("psb-glasses/gltf/46.glb"))), counts(&load("46.off", psb_off(46))));
}

#[test]
fn split_glb_welds_to_off_connectivity() {
    let split = load("42-split.glb", shared!("psb-glasses/gltf/42-split.glb"));
    let (raw, parts) = read_mesh("42-split.glb", shared!("psb-glasses/gltf/42-split.glb"), &NoFiles, Default::default()).unwrap();
    assert_eq!(parts.iter().map(|p| p.faces.len()).sum::<usize>(), raw.face_count());
    assert_eq!(raw.vertex_count(), 3 * raw.face_count(), "the split file really is split");
    assert_eq!(counts(&split), counts(&load("42.off", psb_off(42))));
    assert_eq!(split.summary().boundary_edges, 0);
}

#[test]
fn gltf_with_external_buffers_matches_off() {
    let files = FileMap(vec![
        ("gltf_buffer_0.bin".into(), shared!("psb-glasses/gltf/gltf_buffer_0.bin").to_vec()),
        ("gltf_buffer_1.bin".into(), shared!("psb-glasses/gltf/gltf_buffer_1.bin").to_vec()),
    ]);
    let m = load_mesh("43.gltf", shared!("psb-glasses/gltf/43.gltf"), &files, Default::default()).unwrap();
    assert_eq!(counts(&m), counts(&load("43.off", psb_off(43))));
}

#[test]
fn gltf_without_its_buffers_names_the_missing_file() {
    let err = load_mesh("43.gltf", shared!("psb-glasses/gltf/43.gltf"), &NoFiles, Default::default()).unwrap_err();
    assert!(matches!(err, MeshError::MissingFile(ref f) if f == "43.bin"), "{err}");
}

#[test]
fn khronos_samples_load() {
    let boxes: [(&str, &[u8]); 3] = [
        ("Box.gltf", shared!("gltf-samples/Box-glTF-Embedded/Box.gltf")),
        ("BoxTextured.gltf", shared!("gltf-samples/BoxTextured-glTF-Embedded/BoxTextured.gltf")),
        ("BoxTextured.glb", shared!("gltf-samples/BoxTextured-glTF-Binary/BoxTextured.glb")),
    ];
    for (name, bytes) in boxes {
        assert_eq!(counts(&load(name, bytes)), (8, 12), "{name}");
    }
    let textured = FileMap(vec![("BoxTextured0.bin".into(), shared!("gltf-samples/BoxTextured-glTF/BoxTextured0.bin").to_vec())]);
    let m = load_mesh("BoxTextured.gltf", shared!("gltf-samples/BoxTextured-glTF/BoxTextured.gltf"), &textured, Default::default());
    assert_eq!(counts(&m.unwrap()), (8, 12));
    let morph = FileMap(vec![("AnimatedMorphCube.bin".into(), shared!("gltf-samples/AnimatedMorphCube-glTF/AnimatedMorphCube.bin").to_vec())]);
    let m = load_mesh("AnimatedMorphCube.gltf", shared!("gltf-samples/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf"), &morph, Default::default());
    assert_eq!(counts(&m.unwrap()), (8, 12));
    let engine = load("2CylinderEngine.glb", shared!("gltf-samples/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));
    assert!(engine.summary().components > 1 && engine.summary().faces > 100_000);
}

const QUAD_OBJ: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nf 1 2 3 4\nf 1 2 5\n";

#[test]
fn obj_polygons_are_triangulated() {
    let m = load("q.obj", QUAD_OBJ.as_bytes());
    assert_eq!(counts(&m), (5, 3));
}

fn tetra_ply_ascii() -> String {
    "ply\nformat ascii 1.0\ncomment x\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n\
     element face 4\nproperty list uchar int vertex_indices\nend_header\n\
     0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
        .to_string()
}

fn tetra_ply_binary(big: bool) -> Vec<u8> {
    let order = if big { "binary_big_endian" } else { "binary_little_endian" };
    let mut out = format!(
        "ply\nformat {order} 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n\
         element face 4\nproperty list uchar uint vertex_indices\nend_header\n"
    )
    .into_bytes();
    let points = [[0.0f64, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for p in points {
        for c in p {
            out.extend(if big { c.to_be_bytes() } else { c.to_le_bytes() });
        }
    }
    for f in [[0u32, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]] {
        out.push(3);
        for i in f {
            out.extend(if big { i.to_be_bytes() } else { i.to_le_bytes() });
        }
    }
    out
}

#[test]
fn ply_ascii_and_binary_agree() {
    let ascii = load("t.ply", tetra_ply_ascii().as_bytes()).welded.mesh;
    for big in [false, true] {
        let binary = load("t.ply", &tetra_ply_binary(big)).welded.mesh;
        assert_eq!(binary, ascii, "big endian: {big}");
    }
    assert_eq!(load("t.ply", tetra_ply_ascii().as_bytes()).summary().boundary_edges, 0);
}

fn tetra_stl_binary() -> Vec<u8> {
    let p = [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut out = vec![0u8; 80];
    out.extend(4u32.to_le_bytes());
    for f in [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]] {
        out.extend([0u8; 12]);
        for i in f {
            for c in p[i] {
                out.extend(c.to_le_bytes());
            }
        }
        out.extend([0u8; 2]);
    }
    out
}

#[test]
fn stl_soups_weld_into_a_closed_tetrahedron() {
    let binary = load("t.stl", &tetra_stl_binary());
    assert_eq!((counts(&binary), binary.summary().boundary_edges), ((4, 4), 0));
    let ascii = "solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    assert_eq!(counts(&load("t.stl", ascii.as_bytes())), (3, 1));
}

#[test]
fn degenerate_faces_are_dropped_and_mapped() {
    let off = "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 1 2\n3 0 0 1\n3 0 1 3\n";
    let m = load("d.off", off.as_bytes());
    assert_eq!(m.welded.dropped_faces(), 2);
    assert_eq!(m.welded.clean_face, vec![Some(0), None, None]);
    assert_eq!(m.welded.mesh.vertex_count(), 3, "the unused vertex is gone");
}

#[test]
fn bad_inputs_give_typed_errors() {
    let read = |name: &str, bytes: &[u8]| read_mesh(name, bytes, &NoFiles, Default::default());
    assert!(matches!(read("a.off", b""), Err(MeshError::Truncated { .. })));
    assert!(matches!(read("a.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), Err(MeshError::IndexOutOfRange { index: 7, .. })));
    assert!(matches!(read("a.off", b"OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"), Err(MeshError::NonFinite { vertex: 1 })));
    assert!(matches!(read("a.off", b"OFF\n99999999 1 0\n0 0 0\n"), Err(MeshError::Truncated { .. })));
    assert!(matches!(read("a.glb", b"glTF\x02\0\0\0\xff\xff\xff\xff"), Err(MeshError::Gltf(_))));
    assert!(matches!(read("a.ply", b"plx\n"), Err(MeshError::BadHeader { .. })));
    assert!(matches!(read("a.xyz", b"hello"), Err(MeshError::UnknownFormat(_))));
    let stl = tetra_stl_binary();
    assert!(matches!(read("a.stl", &stl[..stl.len() - 7]), Err(MeshError::Truncated { .. })));
}

#[test]
fn welding_keeps_small_real_faces_whatever_the_unit() {
    let files = FileMap(vec![("scene.bin".into(), shared!("real-frames/plastic-sunglasses/scene.bin").to_vec())]);
    let m = load_mesh("scene.gltf", shared!("real-frames/plastic-sunglasses/scene.gltf"), &files, Default::default()).unwrap();
    assert_eq!(m.input.face_count(), 30168);
    let kept: Vec<usize> = [1e-3, 1.0, 1e3]
        .iter()
        .map(|&scale| {
            let mut input = m.input.clone();
            input.positions.iter_mut().for_each(|p| *p = p.map(|c| c * scale));
            lunette::mesh::weld(&input).unwrap().mesh.face_count()
        })
        .collect();
    assert_eq!(kept, vec![m.welded.mesh.face_count(); 3], "faces kept at ×0.001, ×1, ×1000");
    assert!(m.welded.dropped_faces() <= 30, "{} of 30168 faces dropped", m.welded.dropped_faces());
}

#[test]
fn gltf_parts_keep_their_names_and_faces() {
    let files = FileMap(vec![("scene.bin".into(), shared!("real-frames/plastic-sunglasses/scene.bin").to_vec())]);
    let (mesh, parts) = read_mesh("scene.gltf", shared!("real-frames/plastic-sunglasses/scene.gltf"), &files, Default::default()).unwrap();
    // Sketchfab names the mesh nodes "Object_4"…; the modeller's names are on their wrappers.
    let names: Vec<&str> = parts.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names.len(), 6, "{names:?}");
    assert!(names.contains(&"Circle_0") && names.contains(&"Plane.001_1"), "{names:?}");
    assert_eq!(parts.last().unwrap().faces.end, mesh.face_count());
    assert!(parts.windows(2).all(|w| w[0].faces.end == w[1].faces.start && !w[0].faces.is_empty()));
    let (_, off) = read_mesh("41.off", psb_off(41), &NoFiles, Default::default()).unwrap();
    assert_eq!(off, vec![lunette::mesh::Part { name: "41.off".into(), faces: 0..14028, see_through: false }]);
    let of = lunette::mesh::part_of_faces(&parts, [0, parts[1].faces.start, mesh.face_count() - 1].into_iter());
    assert_eq!(of, vec![0, 1, 5]);
    let loaded = load_mesh("scene.gltf", shared!("real-frames/plastic-sunglasses/scene.gltf"), &files, Default::default()).unwrap();
    assert_eq!((loaded.parts.len(), loaded.summary().parts), (6, 6));
}

#[test]
fn see_through_materials_mark_the_lenses() {
    for frame in ["eyeglasses", "plastic-sunglasses", "sport-b307"] {
        let (gltf, bin, truth) = match frame {
            "eyeglasses" => (shared!("real-frames/eyeglasses/scene.gltf"), shared!("real-frames/eyeglasses/scene.bin"), shared!("real-frames/eyeglasses/truth.seg")),
            "plastic-sunglasses" => (shared!("real-frames/plastic-sunglasses/scene.gltf"), shared!("real-frames/plastic-sunglasses/scene.bin"), shared!("real-frames/plastic-sunglasses/truth.seg")),
            _ => (shared!("real-frames/sport-b307/scene.gltf"), shared!("real-frames/sport-b307/scene.bin"), shared!("real-frames/sport-b307/truth.seg")),
        };
        let files = FileMap(vec![("scene.bin".into(), bin.to_vec())]);
        let (_, parts) = read_mesh("scene.gltf", gltf, &files, Default::default()).unwrap();
        let truth: Vec<u32> = String::from_utf8_lossy(truth).split_whitespace().map(|t| t.parse().unwrap()).collect();
        let marked = lunette::mesh::see_through_faces(&parts, 0..truth.len());
        // Class 2 is the lens: every lens face is marked, and nearly every marked face is lens
        // (sport-b307 also blends a small decal on a temple).
        let lens = (0..truth.len()).filter(|&f| truth[f] == 2);
        assert!(lens.clone().all(|f| marked[f]), "{frame}: a lens face not marked");
        let marked_lens = lens.count() as f64 / marked.iter().filter(|&&m| m).count() as f64;
        assert!(marked_lens > 0.6, "{frame}: {marked_lens} of the marked faces are lens");
    }
    let (_, parts) = read_mesh("41.glb", shared!("psb-glasses/gltf/41.glb"), &NoFiles, Default::default()).unwrap();
    assert!(parts.iter().all(|p| !p.see_through));
}

#[test]
fn a_frame_turned_any_way_is_shown_from_the_front() {
  for temples in [true, false] {
    let frame = lunette::generate::generate_frame(&lunette::generate::FrameParams { resolution: 60, temples, ..Default::default() }).mesh;
    let front = lunette::mesh::front_view(&frame);
    assert!((front - nalgebra::Matrix3::identity()).abs().max() < 0.1, "the generator's frame faces +z, up +y: {front}");
    // The file's up is kept when the frame's height lies near it (so these turns keep it far
    // from ±y, or near +y); a front alone has no temples to tell up from down otherwise.
    let turns: &[(f64, f64, f64)] = if temples { &[(0.0, 2.1, 0.0), (0.1, -0.7, 0.05), (1.3, 0.4, -2.2)] } else { &[(0.0, 2.1, 0.0), (0.1, -0.7, 0.05)] };
    for &angles in turns {
        let q = nalgebra::Rotation3::from_euler_angles(angles.0, angles.1, angles.2);
        let mut turned = frame.clone();
        for p in &mut turned.positions {
            let v = q * nalgebra::Vector3::from(*p);
            *p = [v.x + 5.0, v.y, v.z - 2.0];
        }
        // Turning the model back by q, then by its front view, is the front view.
        let seen = lunette::mesh::front_view(&turned) * q.matrix();
        assert!((seen - front).abs().max() < 0.1, "temples {temples}, {angles:?}: {seen}");
    }
  }
}
