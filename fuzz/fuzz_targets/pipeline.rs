//! The whole pipeline on tiny meshes: parse as OFF, spectrum, features, every method and the
//! segmentation of carried seeds.
#![no_main]
use libfuzzer_sys::fuzz_target;
use lunette::mesh::{load_mesh, NoFiles, ReadOptions};
use lunette::segment::{Method, Segmenter};
use lunette::spectral::EigsOptions;

fuzz_target!(|data: &[u8]| {
    let Ok(mesh) = load_mesh("m.off", data, &NoFiles, ReadOptions { max_faces: 300 }) else { return };
    let faces = mesh.welded.mesh.face_count();
    let Ok(s) = Segmenter::with_spectrum(mesh, &EigsOptions { k: 8, ..Default::default() }, &mut |_| true) else { return };
    let seeds = [(0, 0), (faces - 1, 1)];
    let results = Method::ALL.iter().map(|&method| s.segment(&seeds, 2, method)).chain([s.segment_carried(&seeds, 2)]);
    for labels in results.flatten() {
        assert_eq!(labels.len(), faces);
        assert!(labels.iter().all(|&l| l < 2));
    }
});
