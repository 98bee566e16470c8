//! Thick-restart Lanczos (Krylov–Schur for a symmetric operator) in the M-inner product, with
//! full reorthogonalisation (classical Gram–Schmidt, twice) and one matrix product per restart.

use super::SpectralError;
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use nalgebra::{DMatrix, SymmetricEigen};
use rand_core::{Rng, SeedableRng};

pub struct LanczosOptions {
    /// Basis size (ARPACK's ncv); at least k + 2.
    pub basis: usize,
    /// Relative residual a Ritz pair must reach: ‖op y − θ y‖_M ≤ tol·|θ|.
    pub tolerance: f64,
    pub max_restarts: usize,
    pub seed: u64,
}

/// The k largest eigenpairs of a linear operator `op` that is self-adjoint in the inner
/// product ⟨x, y⟩ = xᵀ diag(mass) y. Returns descending θ (k) and the M-orthonormal Ritz
/// vectors (#V×k column-major). `progress(converged)` is called after each restart and may
/// return false to cancel.
pub fn lanczos(
    op: &dyn Fn(&[f64], &mut [f64]),
    mass: &[f64],
    k: usize,
    options: &LanczosOptions,
    progress: &mut dyn FnMut(usize) -> bool,
) -> Result<(Vec<f64>, Vec<f64>), SpectralError> {
    let n = mass.len();
    let m = options.basis.clamp(k + 2, n);
    let mut basis = Basis::new(n, m, mass);
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(options.seed);
    let mut t = DMatrix::<f64>::zeros(m, m);
    basis.set_random(0, &mut rng);
    let mut kept = 0;
    for restart in 0..=options.max_restarts {
        let beta = extend(op, &mut basis, &mut t, kept, &mut rng);
        let (thetas, y) = ritz(&t);
        let residual = |i: usize| (beta * y[(m - 1, i)]).abs();
        let converged = (0..k).take_while(|&i| residual(i) <= options.tolerance * thetas[i].abs()).count();
        if converged >= k {
            let vectors = basis.combine(&y, k);
            return Ok((thetas[..k].to_vec(), vectors));
        }
        if !progress(converged) {
            return Err(SpectralError::Cancelled);
        }
        if restart == options.max_restarts {
            return Err(SpectralError::NotConverged { converged, wanted: k, restarts: restart });
        }
        kept = (k + converged.min((m - k) / 2)).max(k).min(m - 2);
        restart_basis(&mut basis, &mut t, &thetas, &y, kept, beta);
    }
    unreachable!("the loop returns at its last restart")
}

/// Extends the M-orthonormal basis from column `from` to a full m columns, filling T = VᵀM·op·V.
/// Column `from` must already hold the next basis vector. Returns the final residual norm β.
fn extend(
    op: &dyn Fn(&[f64], &mut [f64]),
    basis: &mut Basis,
    t: &mut DMatrix<f64>,
    from: usize,
    rng: &mut impl Rng,
) -> f64 {
    let m = basis.m;
    let mut w = vec![0.0; basis.n];
    let mut beta = 0.0;
    for j in from..m {
        op(basis.col(j), &mut w);
        // The previous off-diagonal, when column j − 1 is in the recurrence (not a kept Ritz vector).
        let previous = if j > from { t[(j - 1, j)] } else { 0.0 };
        let alpha = basis.recurrence(&mut w, j, previous);
        let mut h = basis.orthogonalise(&mut w, j + 1);
        h[j] += alpha;
        if j > from {
            h[j - 1] += previous;
        }
        for i in 0..=j {
            t[(i, j)] = h[i];
            t[(j, i)] = h[i];
        }
        beta = basis.m_norm(&w);
        if j + 1 == m {
            basis.residual = w.iter().map(|x| x / beta.max(f64::MIN_POSITIVE)).collect();
            break;
        }
        let scale = h.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        if beta <= 1e-12 * scale.max(f64::MIN_POSITIVE) {
            // An invariant subspace: continue with a fresh direction, which is also how
            // repeated eigenvalues get more than one eigenvector.
            basis.set_random(j + 1, rng);
            t[(j + 1, j)] = 0.0;
            t[(j, j + 1)] = 0.0;
        } else {
            basis.set_col(j + 1, w.iter().map(|x| x / beta));
            t[(j + 1, j)] = beta;
            t[(j, j + 1)] = beta;
        }
    }
    beta
}

/// Eigenpairs of the projected matrix, θ descending.
fn ritz(t: &DMatrix<f64>) -> (Vec<f64>, DMatrix<f64>) {
    let eig: SymmetricEigen<f64, nalgebra::Dyn> = SymmetricEigen::new(t.clone());
    let mut order: Vec<usize> = (0..t.nrows()).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let thetas = order.iter().map(|&i| eig.eigenvalues[i]).collect();
    let y = DMatrix::from_fn(t.nrows(), t.ncols(), |r, c| eig.eigenvectors[(r, order[c])]);
    (thetas, y)
}

/// Keeps the `kept` best Ritz vectors and the residual direction: T becomes an arrowhead.
fn restart_basis(basis: &mut Basis, t: &mut DMatrix<f64>, thetas: &[f64], y: &DMatrix<f64>, kept: usize, beta: f64) {
    let ritz_vectors = basis.combine(y, kept);
    basis.v[..ritz_vectors.len()].copy_from_slice(&ritz_vectors);
    let residual = std::mem::take(&mut basis.residual);
    basis.set_col(kept, residual.into_iter());
    t.fill(0.0);
    let m = t.nrows();
    for i in 0..kept {
        t[(i, i)] = thetas[i];
        t[(i, kept)] = beta * y[(m - 1, i)];
        t[(kept, i)] = t[(i, kept)];
    }
}

/// An n×m column-major basis, M-orthonormal, and the residual direction after the last column.
struct Basis<'a> {
    n: usize,
    m: usize,
    v: Vec<f64>,
    mass: &'a [f64],
    residual: Vec<f64>,
}

impl<'a> Basis<'a> {
    fn new(n: usize, m: usize, mass: &'a [f64]) -> Self {
        Basis { n, m, v: vec![0.0; n * m], mass, residual: Vec::new() }
    }

    fn col(&self, j: usize) -> &[f64] {
        &self.v[j * self.n..(j + 1) * self.n]
    }

    fn set_col(&mut self, j: usize, values: impl Iterator<Item = f64>) {
        for (dst, x) in self.v[j * self.n..(j + 1) * self.n].iter_mut().zip(values) {
            *dst = x;
        }
    }

    fn m_norm(&self, w: &[f64]) -> f64 {
        w.iter().zip(self.mass).map(|(x, m)| x * x * m).sum::<f64>().sqrt()
    }

    /// Sets column j to a random unit vector M-orthogonal to columns 0..j.
    fn set_random(&mut self, j: usize, rng: &mut impl Rng) {
        let mut w: Vec<f64> = (0..self.n).map(|_| (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 0.5).collect();
        self.orthogonalise(&mut w, j);
        let norm = self.m_norm(&w);
        self.set_col(j, w.iter().map(|x| x / norm));
    }

    /// The three-term recurrence's step: removes β·v_{j−1} (β = 0 when there is none), then
    /// w's M-projection α on v_j; returns α. What is left for full reorthogonalisation is then
    /// small, so its second pass rarely runs.
    fn recurrence(&self, w: &mut [f64], j: usize, beta: f64) -> f64 {
        if beta != 0.0 {
            for (x, v) in w.iter_mut().zip(self.col(j - 1)) {
                *x -= beta * v;
            }
        }
        let vj = self.col(j);
        let alpha: f64 = w.iter().zip(vj).zip(self.mass).map(|((x, v), m)| x * v * m).sum();
        for (x, v) in w.iter_mut().zip(vj) {
            *x -= alpha * v;
        }
        alpha
    }

    /// Removes from w its M-projection on columns 0..cols; returns the coefficients. A second
    /// pass runs only when the first cancelled most of w (the DGKS criterion, as in ARPACK).
    fn orthogonalise(&self, w: &mut [f64], cols: usize) -> Vec<f64> {
        let v = MatRef::from_column_major_slice(&self.v[..self.n * cols], self.n, cols);
        let mut total = vec![0.0; cols];
        let mut before = self.m_norm(w);
        for pass in 0..3 {
            let mw: Vec<f64> = w.iter().zip(self.mass).map(|(x, m)| x * m).collect();
            let mut h = vec![0.0; cols];
            matmul(
                MatMut::from_column_major_slice_mut(&mut h, cols, 1),
                Accum::Replace,
                v.transpose(),
                MatRef::from_column_major_slice(&mw, self.n, 1),
                1.0,
                Par::Seq,
            );
            matmul(MatMut::from_column_major_slice_mut(w, self.n, 1), Accum::Add, v, MatRef::from_column_major_slice(&h, cols, 1), -1.0, Par::Seq);
            for (t, x) in total.iter_mut().zip(&h) {
                *t += x;
            }
            let after = self.m_norm(w);
            if after > std::f64::consts::FRAC_1_SQRT_2 * before || pass == 2 {
                break;
            }
            before = after;
        }
        total
    }

    /// V·Y[:, 0..cols]: the Ritz vectors, #V×cols column-major.
    fn combine(&self, y: &DMatrix<f64>, cols: usize) -> Vec<f64> {
        let mut out = vec![0.0; self.n * cols];
        let y_cols: Vec<f64> = (0..cols).flat_map(|c| (0..self.m).map(move |r| y[(r, c)])).collect();
        matmul(
            MatMut::from_column_major_slice_mut(&mut out, self.n, cols),
            Accum::Replace,
            MatRef::from_column_major_slice(&self.v, self.n, self.m),
            MatRef::from_column_major_slice(&y_cols, self.m, cols),
            1.0,
            Par::Seq,
        );
        out
    }
}
