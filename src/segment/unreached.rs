use crate::mesh::PointIndex;
use nalgebra::DMatrix;

/// Gives every face no walk reached (a piece with no seed and no link to one: its row of `p`,
/// #F×K label probabilities, is all zero) the label of the nearest reached face, by centroid
/// (`centroids`: #F×3), so that no piece takes a label by accident. Returns how many faces
/// were labelled that way.
pub fn label_unreached(p: &mut DMatrix<f64>, centroids: &[[f64; 3]]) -> usize {
    let (reached, unreached): (Vec<usize>, Vec<usize>) = (0..p.nrows()).partition(|&f| p.row(f).sum() > UNREACHED);
    if reached.is_empty() || unreached.is_empty() {
        return 0;
    }
    let tree = PointIndex::new(&reached.iter().map(|&f| centroids[f]).collect::<Vec<_>>());
    for &f in &unreached {
        let source = reached[tree.nearest(centroids[f])];
        let label = (0..p.ncols()).max_by(|&a, &b| p[(source, a)].total_cmp(&p[(source, b)])).unwrap_or(0);
        p.row_mut(f).fill(0.0);
        p[(f, label)] = 1.0;
    }
    unreached.len()
}

/// A walk's probabilities sum to 1 where it arrives; below this, it never did.
const UNREACHED: f64 = 1e-6;
