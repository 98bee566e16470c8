use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use nalgebra::DMatrix;

/// op(a)·op(b) (op: transposed when asked), in double or single precision, by faer's blocked,
/// SIMD matrix product, which in wasm is several times nalgebra's on the tall products of
/// correspondence (#V×k).
pub fn product<T: Real>(a: &DMatrix<T>, transpose_a: bool, b: &DMatrix<T>, transpose_b: bool) -> DMatrix<T> {
    let (a, b) = (view(a, transpose_a), view(b, transpose_b));
    let mut out = DMatrix::zeros(a.nrows(), b.ncols());
    let (rows, cols) = (out.nrows(), out.ncols());
    matmul(MatMut::from_column_major_slice_mut(out.as_mut_slice(), rows, cols), Accum::Replace, a, b, T::one(), Par::Seq);
    out
}

/// f64 or f32, as both libraries take them.
pub trait Real: faer::traits::RealField + nalgebra::RealField + Copy {}
impl Real for f64 {}
impl Real for f32 {}

fn view<T: Real>(m: &DMatrix<T>, transpose: bool) -> MatRef<'_, T> {
    let r = MatRef::from_column_major_slice(m.as_slice(), m.nrows(), m.ncols());
    if transpose { r.transpose() } else { r }
}

/// aᵀ·b for a product known to be symmetric (a, b #n×k → k×k): faer computes the lower
/// half only, about half the work, and it is mirrored.
pub fn symmetric_product(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    use faer::linalg::matmul::triangular::{matmul, BlockStructure};
    let k = a.ncols();
    let mut out = DMatrix::zeros(k, k);
    let dst = MatMut::from_column_major_slice_mut(out.as_mut_slice(), k, k);
    let rect = BlockStructure::Rectangular;
    matmul(dst, BlockStructure::TriangularLower, Accum::Replace, view(a, true), rect, view(b, false), rect, 1.0, Par::Seq);
    for j in 0..k {
        for i in 0..j {
            out[(i, j)] = out[(j, i)];
        }
    }
    out
}
