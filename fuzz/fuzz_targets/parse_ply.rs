//! The PLY parser, welding and topology on arbitrary bytes.
#![no_main]
use libfuzzer_sys::fuzz_target;
use lunette::mesh::{load_mesh, NoFiles, ReadOptions};

fuzz_target!(|data: &[u8]| {
    let _ = load_mesh("m.ply", data, &NoFiles, ReadOptions { max_faces: 100_000 }).map(|m| m.summary());
});
