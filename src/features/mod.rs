//! Per-face features from the spectrum: the report's |φ| features and the Heat Kernel Signature.

mod face_average;
mod hks;
mod normalise;
mod abs_eigenfunctions;

pub use abs_eigenfunctions::abs_eigenfunctions;
pub use face_average::face_average;
pub use hks::{hks, hks_times};
pub use normalise::min_max_columns;
