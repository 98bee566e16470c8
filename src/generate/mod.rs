//! Synthetic meshes with known labels, for tests, benchmarks and the page's sample.

mod frame;
mod icosphere;
mod sdf;

pub use icosphere::{icosphere, subdivide};
pub use frame::{generate_frame, FrameParams, LabelledMesh};
