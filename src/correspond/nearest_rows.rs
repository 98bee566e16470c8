use super::product;
use nalgebra::DMatrix;

/// For each row of `queries` (#Q×d), the index of the nearest row of `points` (#P×d) in
/// Euclidean distance: |q|² − 2 q·p + |p|² by blocks of matrix products. #Q indices.
pub fn nearest_rows(queries: &DMatrix<f64>, points: &DMatrix<f64>) -> Vec<usize> {
    let p_norms: Vec<f64> = points.row_iter().map(|r| r.norm_squared()).collect();
    let mut out = Vec::with_capacity(queries.nrows());
    for start in (0..queries.nrows()).step_by(BLOCK) {
        let rows = BLOCK.min(queries.nrows() - start);
        let dots = product(&queries.rows(start, rows).into_owned(), false, points, true);
        for r in 0..rows {
            let best = (0..points.nrows())
                .map(|j| p_norms[j] - 2.0 * dots[(r, j)])
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
                .map_or(0, |(j, _)| j);
            out.push(best);
        }
    }
    out
}

/// Query rows per matrix product: bounds the distance block's memory (BLOCK × #P).
const BLOCK: usize = 512;
