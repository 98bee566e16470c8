use super::{face_average, min_max_columns};
use crate::mesh::TriMesh;
use crate::spectral::Eigen;
use nalgebra::DMatrix;

/// `count` times log-spaced over Sun et al.'s range [4 ln10 / λ_max, 4 ln10 / λ_1] (λ_1 the
/// first non-zero eigenvalue).
pub fn hks_times(eigen: &Eigen, count: usize) -> Vec<f64> {
    let positive: Vec<f64> = eigen.values.iter().copied().filter(|&l| l > 1e-8 * eigen.values.last().copied().unwrap_or(1.0)).collect();
    let (first, last) = match (positive.first(), positive.last()) {
        (Some(&a), Some(&b)) if b > a => (a, b),
        _ => (1.0, 10.0),
    };
    let (t_min, t_max) = ((4.0 * 10f64.ln() / last).ln(), (4.0 * 10f64.ln() / first).ln());
    (0..count).map(|i| (t_min + (t_max - t_min) * i as f64 / (count.max(2) - 1) as f64).exp()).collect()
}

/// Heat Kernel Signature HKS(x, t) = Σ_i e^(−λ_i t) φ_i(x)² at `times`, rescaled to [0,1] per
/// time, averaged per face. #F×times.
pub fn hks(mesh: &TriMesh, eigen: &Eigen, times: &[f64]) -> DMatrix<f64> {
    let n = eigen.vectors.nrows();
    let mut v = DMatrix::zeros(n, times.len());
    for (c, &t) in times.iter().enumerate() {
        for (i, &lambda) in eigen.values.iter().enumerate() {
            let decay = (-lambda.max(0.0) * t).exp();
            for r in 0..n {
                v[(r, c)] += decay * eigen.vectors[(r, i)].powi(2);
            }
        }
    }
    min_max_columns(&mut v);
    face_average(mesh, &v)
}
