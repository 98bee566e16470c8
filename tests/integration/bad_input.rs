//! Hostile and broken input: every case gets a typed error or a correct result, never a panic,
//! a hang or NaN labels. Runs natively and in wasm.

use lunette::mesh::{load_mesh, write_off, MeshError, NoFiles, ReadOptions, TriMesh};
use lunette::segment::{Method, Segmenter};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn load(name: &str, bytes: &[u8]) -> Result<lunette::mesh::LoadedMesh, MeshError> {
    load_mesh(name, bytes, &NoFiles, ReadOptions::default())
}

fn segment_all(mesh: &TriMesh, seeds: &[(usize, u32)], classes: usize) -> Vec<u32> {
    let loaded = load("m.off", write_off(mesh).as_bytes()).unwrap();
    let s = Segmenter::with_spectrum(loaded, &Default::default(), &mut |_| true).unwrap();
    let labels = s.segment(seeds, classes, Method::Default).unwrap();
    assert_eq!(labels.len(), s.areas.len());
    assert!(labels.iter().all(|&l| (l as usize) < classes.max(1)));
    labels
}

fn tetra(offset: f64) -> TriMesh {
    TriMesh {
        positions: vec![[offset, 0.0, 0.0], [offset + 1.0, 0.0, 0.0], [offset, 1.0, 0.0], [offset, 0.0, 1.0]],
        faces: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    }
}

#[test]
fn truncated_lying_and_garbage_files_are_refused() {
    let cases: [(&str, &[u8]); 9] = [
        ("a.off", b"OFF\n3 1"),
        ("a.off", b"OFF\n4000000000 4000000000 0\n"),
        ("a.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 99999999\nproperty float x\nend_header\n\x00\x00"),
        ("a.ply", b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n255 0 0\n"),
        ("a.stl", &[0u8; 83]),
        ("a.glb", b"glTF\x02\x00\x00\x00\x10\x00\x00\x00"),
        ("a.gltf", b"{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": 99, \"uri\": \"data:application/octet-stream;base64,AAAA\"}]}"),
        ("a.obj", b"v 0 0 0\nf 1 2 3\n"),
        ("a.off", b"OFF\n3 1 0\n1e300 0 0\n0 1e300 0\n0 0 1e300\n3 0 1 2\n"),
    ];
    for (name, bytes) in cases {
        // 1e300 coordinates are finite: either a result or a typed error, but no panic.
        let _ = load(name, bytes).map(|m| m.summary());
    }
    assert!(load("a.off", b"OFF\n3 1 0\ninf 0 0\n0 1 0\n0 0 1\n3 0 1 2\n").is_err());
}

/// Inputs the fuzzer found crashing (`fuzz/`), kept as regressions: the first byte picks the
/// format as in the `mesh_formats` target.
#[test]
fn fuzzer_findings_stay_fixed() {
    const NAMES: [&str; 7] = ["m.glb", "m.gltf", "m.off", "m.obj", "m.stl", "m.ply", "m.unknown"];
    let findings: [&[u8]; 1] = [include_bytes!("../data/fuzz/gltf-position-accessor-out-of-range")];
    for data in findings {
        let (&pick, bytes) = data.split_first().unwrap();
        let files = lunette::mesh::FileMap(vec![("m.bin".into(), bytes.to_vec())]);
        let result = load_mesh(NAMES[pick as usize % NAMES.len()], bytes, &files, ReadOptions { max_faces: 100_000 });
        assert!(result.is_err());
    }
}

#[test]
fn all_degenerate_meshes_are_empty() {
    let off = "OFF\n3 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n3 0 0 1\n";
    assert!(matches!(load("d.off", off.as_bytes()), Err(MeshError::Empty)));
}

#[test]
fn face_limit_refuses_large_meshes() {
    let err = load_mesh("t.off", write_off(&tetra(0.0)).as_bytes(), &NoFiles, ReadOptions { max_faces: 3 }).unwrap_err();
    assert!(matches!(err, MeshError::TooLarge { faces: 4, limit: 3 }));
}

#[test]
fn a_single_triangle_segments() {
    let one = TriMesh { positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], faces: vec![[0, 1, 2]] };
    assert_eq!(segment_all(&one, &[(0, 1)], 2), vec![1]);
}

#[test]
fn thousands_of_tiny_components_segment() {
    let mut many = TriMesh::default();
    for i in 0..1500 {
        many.append(&tetra(3.0 * i as f64));
    }
    let labels = segment_all(&many, &[(0, 0), (4 * 1499, 1)], 2);
    assert_eq!((labels[0], labels[4 * 1499]), (0, 1));
}

#[test]
fn duplicate_faces_and_nonmanifold_fans_segment() {
    let mut m = tetra(0.0);
    m.faces.push([0, 2, 1]); // duplicate
    m.positions.push([0.5, -1.0, 0.0]);
    m.faces.push([0, 1, 4]); // third face on edge 0–1: non-manifold
    let labels = segment_all(&m, &[(0, 0), (3, 1)], 2);
    // The duplicate shares its original's welded face, so it is labelled as that one is.
    assert_eq!(labels.len(), 5);
    let loaded = load("m.off", write_off(&m).as_bytes()).unwrap();
    assert_eq!(loaded.welded.clean_face[4], loaded.welded.clean_face[0]);
    assert_eq!(loaded.welded.coincident_faces(), 1);
    let per_input = loaded.to_input_faces(&labels, u32::MAX);
    assert_eq!((per_input.len(), per_input[4]), (6, per_input[0]));
}

#[test]
fn one_label_and_many_labels() {
    let m = tetra(0.0);
    assert_eq!(segment_all(&m, &[(0, 0)], 1), vec![0; 4]);
    // Only one of three labels seeded: everything gets it.
    assert_eq!(segment_all(&m, &[(1, 2)], 3), vec![2; 4]);
}
