use nalgebra::DMatrix;

/// The most probable label of each row of `p` (#F×K label probabilities): #F labels, ties to
/// the lower label.
pub fn argmax(p: &DMatrix<f64>) -> Vec<u32> {
    p.row_iter()
        .map(|row| (0..row.len()).max_by(|&a, &b| row[a].total_cmp(&row[b]).then(b.cmp(&a))).unwrap_or(0) as u32)
        .collect()
}
