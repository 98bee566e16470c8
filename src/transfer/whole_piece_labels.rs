use super::small_parts_of_pieces::{piece_label_areas, PRESENT, SMALL_PART};
use super::transfer_labels::ONE_PIECE_SHARE;
use crate::segment::Segmenter;
use nalgebra::DMatrix;

/// K flags, K = `classes`: whether the template (`s`, #F welded-face `labels`) draws each label
/// only as whole pieces of its own, never as a part of a piece, lenses aside (a real frame's
/// nose pads, screws, hinges). A label it does not hold counts as such: it says nothing
/// against another template's.
pub fn whole_piece_labels(s: &Segmenter, labels: &[u32], classes: usize) -> Vec<bool> {
    let lens = s.lenses();
    let held = piece_label_areas(s, &lens, labels, classes);
    (0..classes)
        .map(|l| {
            let shares = held.row_iter().filter(|h| h.sum() > 0.0).map(|h| h[l] / h.sum());
            shares.filter(|&share| share >= PRESENT).all(|share| share >= 1.0 - PRESENT)
        })
        .collect()
}

/// On a piece holding nearly all of `target` (`ONE_PIECE_SHARE`, lenses aside: a frame in one
/// piece, which has no pieces of its own for such labels), the labels of `only_whole` (K: `whole_piece_labels` of every template)
/// carried onto a small part of it are cleared from `p` (#F×K, changed in place): the templates
/// have them only as pieces of their own, so a patch of one on a larger piece is a rigid fit's
/// neighbour, not a part (a template's nose pads behind a one-piece front's bridge). Rows left
/// empty say no label is clear there; the segmentation fills them from around. `lenses`: #F.
pub fn clear_whole_piece_labels(target: &Segmenter, lenses: &[bool], only_whole: &[bool], p: &mut DMatrix<f64>) {
    let pieces = target.mesh.face_pieces();
    let mut carried = DMatrix::<f64>::zeros(target.mesh.topology.components, p.ncols());
    let open = |f: usize| !lenses.get(f).copied().unwrap_or(false);
    for f in (0..pieces.len()).filter(|&f| open(f)) {
        let mut row = carried.row_mut(pieces[f]);
        row += p.row(f) * target.areas[f];
    }
    let total = carried.sum();
    let cleared = |k: usize, l: usize| {
        let own = carried.row(k).sum();
        only_whole.get(l).copied().unwrap_or(false) && own >= ONE_PIECE_SHARE * total && carried[(k, l)] <= SMALL_PART * own
    };
    for f in (0..pieces.len()).filter(|&f| open(f)) {
        for l in (0..p.ncols()).filter(|&l| cleared(pieces[f], l)) {
            p[(f, l)] = 0.0;
        }
    }
}
