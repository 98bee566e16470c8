//! Lunette: label every face of a glasses-frame mesh from a few seeded faces.
//!
//! The core (`mesh`, `spectral`, `features`, `learn`, `segment`, `correspond`, `transfer`,
//! `evaluate`) is plain Rust; `web` holds the
//! wasm-bindgen layer and `cli` the command line shared by the native and wasm builds.

pub mod features;
pub mod learn;
pub mod mesh;
pub mod cli;
pub mod correspond;
pub mod evaluate;
pub mod generate;
#[cfg(target_arch = "wasm32")]
pub mod render;
#[cfg(target_arch = "wasm32")]
pub mod web;
pub mod spectral;
pub mod segment;
pub mod transfer;
