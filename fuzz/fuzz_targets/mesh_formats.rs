//! Every mesh parser on arbitrary bytes: the first byte picks the format.
#![no_main]
use libfuzzer_sys::fuzz_target;
use lunette::mesh::{load_mesh, FileMap, ReadOptions};

const NAMES: [&str; 7] = ["m.glb", "m.gltf", "m.off", "m.obj", "m.stl", "m.ply", "m.unknown"];

fuzz_target!(|data: &[u8]| {
    let Some((&pick, bytes)) = data.split_first() else { return };
    let name = NAMES[pick as usize % NAMES.len()];
    // A .gltf may name an external buffer: offer the same bytes under a plausible name.
    let files = FileMap(vec![("m.bin".into(), bytes.to_vec())]);
    let _ = load_mesh(name, bytes, &files, ReadOptions { max_faces: 100_000 }).map(|m| m.summary());
});
