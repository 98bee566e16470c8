use super::{face_average, min_max_columns};
use crate::mesh::TriMesh;
use crate::spectral::Eigen;

/// The report's features: |φ_i| per vertex, rescaled to [0,1] per eigenfunction (which removes
/// sign flips), averaged over each face's vertices. #F×k.
pub fn abs_eigenfunctions(mesh: &TriMesh, eigen: &Eigen) -> nalgebra::DMatrix<f64> {
    let mut v = eigen.vectors.abs();
    min_max_columns(&mut v);
    face_average(mesh, &v)
}
