use super::SpectralError;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{SparseColMat, Triplet};
use faer::{MatMut, Side};
use nalgebra_sparse::CscMatrix;

/// The shift-invert operator x ↦ (L − σM)⁻¹ M x, with (L − σM) factorised once by a sparse
/// Cholesky under faer's AMD fill-reducing ordering.
pub struct ShiftInvert {
    llt: Llt<u32, f64>,
    mass: Vec<f64>,
}

impl ShiftInvert {
    /// Factorises L − σM for #V×#V `l`, #V `mass` and a shift σ below the spectrum (σ < 0).
    pub fn new(l: &CscMatrix<f64>, mass: &[f64], sigma: f64) -> Result<Self, SpectralError> {
        let n = mass.len();
        let mut entries: Vec<Triplet<u32, u32, f64>> = l
            .triplet_iter()
            .filter(|(i, j, _)| i >= j)
            .map(|(i, j, &v)| Triplet::new(i as u32, j as u32, v))
            .collect();
        entries.extend(mass.iter().enumerate().map(|(i, &m)| Triplet::new(i as u32, i as u32, -sigma * m)));
        let fail = |e: &dyn std::fmt::Debug| SpectralError::Factorisation(format!("{e:?}"));
        let k = SparseColMat::<u32, f64>::try_new_from_triplets(n, n, &entries).map_err(|e| fail(&e))?;
        let symbolic = SymbolicLlt::try_new(k.symbolic(), Side::Lower).map_err(|e| fail(&e))?;
        let llt = Llt::try_new_with_symbolic(symbolic, k.as_ref(), Side::Lower).map_err(|e| fail(&e))?;
        Ok(ShiftInvert { llt, mass: mass.to_vec() })
    }

    /// out = (L − σM)⁻¹ M x, for #V vectors.
    pub fn apply(&self, x: &[f64], out: &mut [f64]) {
        for ((o, xi), m) in out.iter_mut().zip(x).zip(&self.mass) {
            *o = xi * m;
        }
        let n = out.len();
        self.llt.solve_in_place(MatMut::from_column_major_slice_mut(out, n, 1));
    }
}
