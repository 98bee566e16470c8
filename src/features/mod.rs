//! Per-face features from the spectrum: the report's |φ| features, the Heat Kernel Signature,
//! and the spectral embedding the default method uses.

mod embedding;
mod face_average;
mod hks;
mod normalise;
mod abs_eigenfunctions;

pub use abs_eigenfunctions::abs_eigenfunctions;
pub use embedding::spectral_embedding;
pub use face_average::face_average;
pub use hks::{hks, hks_times};
pub use normalise::min_max_columns;
