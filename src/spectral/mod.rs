//! The Laplace–Beltrami spectrum: cotangent Laplacian, lumped mass, and the generalized
//! eigenproblem L x = λ M x solved by shift-invert Lanczos.

mod components;
mod cotmatrix;
mod eigs;
mod eigs_dense;
mod error;
mod fiedler;
mod lanczos;
mod massmatrix;
mod shift_invert;
mod spectrum;

pub use cotmatrix::cotmatrix;
pub use eigs::{eigs, Eigen, EigsOptions, Progress, Timings};
pub use eigs_dense::eigs_dense;
pub use error::SpectralError;
pub use fiedler::fiedler;
pub use massmatrix::massmatrix;
pub use spectrum::{spectrum, SpectrumTimings};
