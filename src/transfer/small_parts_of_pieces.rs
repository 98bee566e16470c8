use crate::segment::Segmenter;
use nalgebra::DMatrix;

/// A label is on a piece when it holds at least this share of it (a stray face at a border
/// holds far less) ...
pub(super) const PRESENT: f64 = 0.01;
/// ... and a small part of it up to this share: a bridge drawn on a one-piece front holds
/// 2–8 % of it; a PSB frame's front and temples, one piece, hold 0.3–0.7 each.
pub(super) const SMALL_PART: f64 = 0.25;

/// K×K, K = `classes`: entry (a, b) is true when the template (`s`, #F welded-face `labels`)
/// draws b as a small part of a connected piece that is otherwise mostly a (lenses aside, which
/// many files weld to their rims): (rim, bridge) on a one-piece front. Making such a piece
/// whole would wipe the small part out.
pub fn small_parts_of_pieces(s: &Segmenter, labels: &[u32], classes: usize) -> DMatrix<bool> {
    let held = piece_label_areas(s, s.lenses(), labels, classes);
    let mut small = DMatrix::from_element(classes, classes, false);
    for piece in held.row_iter() {
        let total = piece.sum();
        let Some(most) = (0..classes).max_by(|&a, &b| piece[a].total_cmp(&piece[b])) else { continue };
        for part in (0..classes).filter(|&l| l != most && total > 0.0) {
            let share = piece[part] / total;
            small[(most, part)] |= (PRESENT..=SMALL_PART).contains(&share);
        }
    }
    small
}

/// #P×K: the area each label (`labels`, #F, below `classes`) holds on each piece of `s`,
/// lenses (`lens`, #F) aside.
pub(super) fn piece_label_areas(s: &Segmenter, lens: &[bool], labels: &[u32], classes: usize) -> DMatrix<f64> {
    let mut held = DMatrix::<f64>::zeros(s.mesh.topology.components, classes);
    for (f, piece) in s.mesh.face_pieces().into_iter().enumerate() {
        if !lens[f] && (labels[f] as usize) < classes {
            held[(piece, labels[f] as usize)] += s.areas[f];
        }
    }
    held
}
