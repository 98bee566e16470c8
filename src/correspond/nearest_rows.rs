use super::product;
use nalgebra::DMatrix;

/// For each row of `queries` (#Q×d), the index of the nearest row of `points` (#P×d) in
/// Euclidean distance (the lowest index among equals). #Q indices.
///
/// |q|² − 2 q·p + |p|² is screened by blocks of single-precision matrix products (twice the
/// SIMD lanes of double, in wasm too); every point within the screen's rounding of the best
/// is then measured exactly in double, so the answer is the double-precision one.
pub fn nearest_rows(queries: &DMatrix<f64>, points: &DMatrix<f64>) -> Vec<usize> {
    let p_norms: Vec<f64> = points.row_iter().map(|r| r.norm_squared()).collect();
    let points32 = points.map(|x| x as f32);
    let largest = p_norms.iter().copied().fold(0.0, f64::max);
    let mut out = Vec::with_capacity(queries.nrows());
    let mut candidates = Vec::new();
    for start in (0..queries.nrows()).step_by(BLOCK) {
        let rows = BLOCK.min(queries.nrows() - start);
        let block = queries.rows(start, rows).map(|x| x as f32);
        // Points × queries: each query's dot products are one contiguous column.
        let dots = product(&points32, false, &block, true);
        for (r, column) in dots.column_iter().enumerate() {
            let q = queries.row(start + r);
            let slack = SCREEN_ROUNDING * (largest + q.norm_squared());
            // One pass: every point within the slack of the best so far, pruned at the end.
            let mut best = f64::INFINITY;
            candidates.clear();
            for (j, (&n, &d)) in p_norms.iter().zip(column.iter()).enumerate() {
                let screened = n - 2.0 * d as f64;
                if screened <= best + slack {
                    best = best.min(screened);
                    candidates.push((j, screened));
                }
            }
            candidates.retain(|&(_, s)| s <= best + slack);
            let exact = |j: usize| (points.row(j) - q).norm_squared();
            let nearest = candidates.iter().map(|&(j, _)| (exact(j), j)).min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            out.push(nearest.map_or(0, |(_, j)| j));
        }
    }
    out
}

/// Query rows per matrix product: bounds the distance block's memory (BLOCK × #P).
const BLOCK: usize = 512;
/// Bound on the single-precision screen's error, relative to |p|² + |q|²: a dot product of d
/// terms rounds by about d·2⁻²⁴ of it; 1e-4 covers d up to about 1,500.
const SCREEN_ROUNDING: f64 = 1e-4;

