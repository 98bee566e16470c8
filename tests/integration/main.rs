//! Every Rust test as modules of one binary, natively and in wasm under Node: one compile and
//! one link instead of one per file.

mod common;

mod archive;
mod bad_input;
mod cli;
mod clicks;
mod correspond;
mod generate;
mod gltf_extensions;
mod mesh_import;
mod model;
mod real_frames;
mod segment;
mod spectral;
mod template_set;
mod transfer;
