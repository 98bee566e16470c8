//! Every shared real try-on frame opens with every face: one truth line per face read, in
//! the order Lunette reads them (Draco-compressed and spec-gloss frames included).

use crate::common::shared;
use lunette::mesh::{load_mesh, FileMap, NoFiles};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// A frame's file name, bytes, its `scene.bin` when it is a .gltf, and its truth.
pub(crate) type Frame = (&'static str, &'static str, &'static [u8], Option<&'static [u8]>, &'static [u8]);

/// A file of the shared real frame folder `$dir`, compiled in.
macro_rules! frame_file {
    ($dir:literal, $file:literal) => {
        include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/real-frames/", $dir, "/", $file)).as_slice()
    };
}
macro_rules! glb {
    ($dir:literal) => {
        ($dir, "model.glb", frame_file!($dir, "model.glb"), None, frame_file!($dir, "truth.seg"))
    };
}
macro_rules! gltf {
    ($dir:literal) => {
        ($dir, "scene.gltf", frame_file!($dir, "scene.gltf"), Some(frame_file!($dir, "scene.bin")), frame_file!($dir, "truth.seg"))
    };
}

pub(crate) fn frames() -> [Frame; 17] {
    [
        glb!("ahmadtaj-transparent-glasses"),
        glb!("albertvictory-glasses"),
        glb!("apetrova-sunglasses"),
        glb!("dcsngr-white-gold-sunglass"),
        glb!("deepdown-black-sunglasses"),
        glb!("dokono-glasses-09"),
        glb!("drydoctoregg-glasses"),
        gltf!("eyeglasses"),
        gltf!("fchishty-glasses"),
        glb!("jeeliz-mielpops"),
        glb!("jigglesticks-sun-glasses-lowpoly"),
        glb!("juliensinclar-glasses"),
        glb!("lamis-glasses"),
        glb!("logans-sunglasses"),
        glb!("nattsol-glasses"),
        gltf!("plastic-sunglasses"),
        gltf!("sport-b307"),
    ]
}

#[test]
fn every_real_frame_opens_with_one_truth_line_per_face() {
    for (dir, name, bytes, bin, truth) in frames() {
        let files = bin.map_or(FileMap(Vec::new()), |b| FileMap(vec![("scene.bin".into(), b.to_vec())]));
        let m = match bin {
            Some(_) => load_mesh(name, bytes, &files, Default::default()),
            None => load_mesh(name, bytes, &NoFiles, Default::default()),
        };
        let m = m.unwrap_or_else(|e| panic!("{dir}: {e}"));
        let lines = std::str::from_utf8(truth).unwrap().lines().count();
        assert_eq!(m.input.faces.len(), lines, "{dir}");
        assert!(m.welded.mesh.face_count() > lines * 9 / 10, "{dir}: welding kept {} of {lines} faces", m.welded.mesh.face_count());
    }
}

#[test]
fn the_draco_frame_decodes_within_its_accessor_bounds() {
    // dcsngr's primitives sit under identity transforms: the decoded positions of each part
    // span what the file's POSITION accessors say (min/max written before compression).
    let bytes = shared!("real-frames/dcsngr-white-gold-sunglass/model.glb");
    let m = load_mesh("model.glb", bytes, &NoFiles, Default::default()).unwrap();
    // Nodes are read depth-first from the last root, as for every glTF: meshes 2, 1, 0.
    let sizes: Vec<usize> = m.parts.iter().map(|p| p.faces.len()).collect();
    assert_eq!(sizes, [1408, 2432, 83456]);
    let bounds = [
        ([-0.07461404, -0.033085961, -0.16324614], [0.07461404, 0.0079077175, -0.12083224]),
        ([-0.065064296, -0.028519761, -0.010516115], [0.065064304, 0.0072831805, -0.00013927618]),
        ([-0.074051075, -0.029667852, -0.14806505], [0.074051082, 0.010912693, 0.00092588]),
    ];
    for (part, (lo, hi)) in m.parts.iter().zip(bounds) {
        let corners: Vec<[f64; 3]> = part.faces.clone().flat_map(|f| m.input.corners(f)).collect();
        let b = lunette::mesh::BoundingBox::of(&corners).unwrap();
        for a in 0..3 {
            assert!((b.min[a] - lo[a]).abs() < 2e-5 && (b.max[a] - hi[a]).abs() < 2e-5, "{}: {b:?}", part.name);
        }
    }
}
