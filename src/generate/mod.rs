//! Synthetic meshes with known labels, for tests, benchmarks and the page's sample.

mod frame;
mod sdf;

pub use frame::{generate_frame, FrameParams, LabelledMesh};
