//! Shared test data, compiled in so that the same tests run natively and in wasm under Node.
#![allow(dead_code)]

macro_rules! shared {
    ($path:literal) => {
        include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/", $path)).as_slice()
    };
}
#[allow(unused_imports)]
pub(crate) use shared;

pub const PSB_IDS: [u32; 10] = [41, 42, 43, 44, 45, 46, 47, 48, 49, 50];

pub fn psb_off(id: u32) -> &'static [u8] {
    match id {
        41 => shared!("psb-glasses/off/41.off"),
        42 => shared!("psb-glasses/off/42.off"),
        43 => shared!("psb-glasses/off/43.off"),
        44 => shared!("psb-glasses/off/44.off"),
        45 => shared!("psb-glasses/off/45.off"),
        46 => shared!("psb-glasses/off/46.off"),
        47 => shared!("psb-glasses/off/47.off"),
        48 => shared!("psb-glasses/off/48.off"),
        49 => shared!("psb-glasses/off/49.off"),
        50 => shared!("psb-glasses/off/50.off"),
        _ => panic!("no PSB glasses model {id}"),
    }
}

pub fn load(name: &str, bytes: &[u8]) -> lunette::mesh::LoadedMesh {
    lunette::mesh::load_mesh(name, bytes, &lunette::mesh::NoFiles, Default::default())
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}
