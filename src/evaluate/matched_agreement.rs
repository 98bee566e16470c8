use pathfinding::kuhn_munkres::kuhn_munkres;
use pathfinding::matrix::Matrix;

/// Area is counted in these units so that the assignment runs on integers.
const AREA_UNITS: f64 = 1e12;

/// The fraction of surface area on which two labellings of the same faces agree once each label
/// of one is matched to at most one label of the other, the matching chosen to agree most
/// (Kuhn–Munkres): how two people's segmentations compare when their label ids mean nothing.
/// `a`, `b`, `areas`: #F.
pub fn matched_agreement(a: &[u32], b: &[u32], areas: &[f64]) -> f64 {
    let total: f64 = areas.iter().sum();
    if total <= 0.0 || a.is_empty() {
        return 0.0;
    }
    let size = |l: &[u32]| l.iter().copied().max().unwrap_or(0) as usize + 1;
    let (rows, columns) = (size(a), size(b));
    let mut overlap = vec![0.0; rows * columns];
    for f in 0..a.len().min(b.len()) {
        overlap[a[f] as usize * columns + b[f] as usize] += areas[f];
    }
    // Square, so that either labelling may have more labels than the other.
    let n = rows.max(columns);
    let weights = Matrix::from_fn(n, n, |(r, c)| {
        if r < rows && c < columns { (overlap[r * columns + c] / total * AREA_UNITS).round() as i64 } else { 0 }
    });
    let (agreed, _) = kuhn_munkres(&weights);
    agreed as f64 / AREA_UNITS
}
