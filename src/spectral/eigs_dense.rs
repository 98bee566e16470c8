use nalgebra::{DMatrix, SymmetricEigen};
use nalgebra_sparse::CscMatrix;

/// All eigenpairs of L x = λ M x by a dense solve, for small matrices and as the reference the
/// tests check the Lanczos solver against. `l`: #V×#V, `mass`: #V diagonal. Returns ascending
/// eigenvalues (#V) and M-orthonormal eigenvectors (#V×#V, one per column).
pub fn eigs_dense(l: &CscMatrix<f64>, mass: &[f64]) -> (Vec<f64>, DMatrix<f64>) {
    let n = mass.len();
    let inv_sqrt: Vec<f64> = mass.iter().map(|m| 1.0 / m.sqrt()).collect();
    let mut c = DMatrix::zeros(n, n);
    for (i, j, &v) in l.triplet_iter() {
        c[(i, j)] += v * inv_sqrt[i] * inv_sqrt[j];
    }
    let eig: SymmetricEigen<f64, nalgebra::Dyn> = SymmetricEigen::new(c);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let values = order.iter().map(|&i| eig.eigenvalues[i]).collect();
    let vectors = DMatrix::from_fn(n, n, |r, c| eig.eigenvectors[(r, order[c])] * inv_sqrt[r]);
    (values, vectors)
}
