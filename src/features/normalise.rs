use nalgebra::DMatrix;

/// Rescales each column of `m` to [0, 1] in place; constant columns become 0.
pub fn min_max_columns(m: &mut DMatrix<f64>) {
    for mut col in m.column_iter_mut() {
        let (lo, hi) = col.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| (lo.min(x), hi.max(x)));
        let span = hi - lo;
        for x in col.iter_mut() {
            *x = if span > 1e-300 { (*x - lo) / span } else { 0.0 };
        }
    }
}
