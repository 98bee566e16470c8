use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use nalgebra::DMatrix;

/// op(a)·op(b) (op: transposed when asked) by faer's blocked, SIMD matrix product, which in
/// wasm is several times nalgebra's on the tall products of correspondence (#V×k).
pub fn product(a: &DMatrix<f64>, transpose_a: bool, b: &DMatrix<f64>, transpose_b: bool) -> DMatrix<f64> {
    let (a, b) = (view(a, transpose_a), view(b, transpose_b));
    let mut out = DMatrix::zeros(a.nrows(), b.ncols());
    let (rows, cols) = (out.nrows(), out.ncols());
    matmul(MatMut::from_column_major_slice_mut(out.as_mut_slice(), rows, cols), Accum::Replace, a, b, 1.0, Par::Seq);
    out
}

fn view(m: &DMatrix<f64>, transpose: bool) -> MatRef<'_, f64> {
    let r = MatRef::from_column_major_slice(m.as_slice(), m.nrows(), m.ncols());
    if transpose { r.transpose() } else { r }
}
