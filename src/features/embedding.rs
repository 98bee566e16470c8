use super::face_average;
use crate::mesh::TriMesh;
use crate::spectral::Eigen;
use nalgebra::DMatrix;

/// Signed eigenfunctions scaled by 1/√λ (Rustamov's Global Point Signature): within one mesh
/// there are no sign flips to fear, and the signs are what tell left from right. The constant
/// eigenfunctions (λ ≈ 0) are skipped. #F×(k − #zero eigenvalues), unit overall scale.
pub fn spectral_embedding(mesh: &TriMesh, eigen: &Eigen) -> DMatrix<f64> {
    let top = eigen.values.last().copied().unwrap_or(1.0).abs().max(1e-300);
    let keep: Vec<usize> = (0..eigen.values.len()).filter(|&i| eigen.values[i] > 1e-9 * top).collect();
    let n = eigen.vectors.nrows();
    let mut v = DMatrix::from_fn(n, keep.len(), |r, c| eigen.vectors[(r, keep[c])] / eigen.values[keep[c]].sqrt());
    let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt();
    if rms > 0.0 {
        v /= rms;
    }
    face_average(mesh, &v)
}
