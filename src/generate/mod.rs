//! Synthetic meshes with known labels, for tests, benchmarks and the page's sample.

mod ellipsoid;
mod frame;
mod frame_in_pieces;
mod icosphere;
mod lens_plate;
mod mesh_field;
mod sdf;
mod tube;

pub use frame::{generate_frame, FrameParams, LabelledMesh};
pub use frame_in_pieces::{generate_frame_in_pieces, generate_frame_in_pieces_varied, FrameInPieces, PiecesStyle, PIECE_CLASSES};
pub use icosphere::{icosphere, subdivide};
