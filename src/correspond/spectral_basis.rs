use crate::spectral::{massmatrix, Eigen};
use crate::mesh::TriMesh;
use nalgebra::DMatrix;

/// A mesh's eigenbasis rescaled to unit surface area, so that two meshes of different size
/// (or unit) have comparable eigenvalues and descriptors.
#[derive(Debug, Clone)]
pub struct SpectralBasis {
    /// k eigenvalues × area, ascending.
    pub values: Vec<f64>,
    /// #V×k eigenvectors × √area: orthonormal against `mass`.
    pub vectors: DMatrix<f64>,
    /// #V lumped mass ÷ area (sums to 1).
    pub mass: Vec<f64>,
}

impl SpectralBasis {
    /// The unit-area basis of `mesh` (welded, #V vertices) from its `eigen` pairs.
    pub fn new(mesh: &TriMesh, eigen: &Eigen) -> Self {
        let mass = massmatrix(mesh);
        let area: f64 = mass.iter().sum::<f64>().max(f64::MIN_POSITIVE);
        SpectralBasis {
            values: eigen.values.iter().map(|l| l * area).collect(),
            vectors: &eigen.vectors * area.sqrt(),
            mass: mass.iter().map(|m| m / area).collect(),
        }
    }

    /// The first `k` basis functions (#V×k).
    pub fn first(&self, k: usize) -> DMatrix<f64> {
        self.vectors.columns(0, k.min(self.vectors.ncols())).into_owned()
    }

    /// Coefficients (k×d) of #V×d per-vertex functions in the first `k` basis functions:
    /// Φᵀ M f.
    pub fn project(&self, functions: &DMatrix<f64>, k: usize) -> DMatrix<f64> {
        let phi = self.first(k);
        let weighted = DMatrix::from_fn(functions.nrows(), functions.ncols(), |r, c| functions[(r, c)] * self.mass[r]);
        super::product(&phi, true, &weighted, false)
    }
}
