//! glTF and GLB on arbitrary bytes (the first byte picks which); a .gltf may name an external
//! buffer, so the same bytes are offered under a plausible name.
#![no_main]
use libfuzzer_sys::fuzz_target;
use lunette::mesh::{load_mesh, FileMap, ReadOptions};

fuzz_target!(|data: &[u8]| {
    let Some((&pick, bytes)) = data.split_first() else { return };
    let name = if pick % 2 == 0 { "m.glb" } else { "m.gltf" };
    let files = FileMap(vec![("m.bin".into(), bytes.to_vec())]);
    let _ = load_mesh(name, bytes, &files, ReadOptions { max_faces: 100_000 }).map(|m| m.summary());
});
