use crate::mesh::temple_pieces;
use crate::segment::Segmenter;
use nalgebra::DMatrix;

/// Gives every piece of `target` shaped as a temple (`temple_pieces`) the arm label (of
/// `arms`: the templates' temple labels, `arm_parts`) carried most onto it, or the first arm
/// label if none was, in `p` (#F×K, changed in place). A rigid fit askew (a template whose
/// temples open flat, onto a frame whose temples do not) carries a straight temple as front.
pub fn arm_pieces(target: &Segmenter, arms: &[u32], p: &mut DMatrix<f64>) {
    let Some(&first) = arms.first() else { return };
    let temple = temple_pieces(&target.mesh, &target.areas);
    if !temple.contains(&true) {
        return;
    }
    let piece = target.mesh.face_pieces();
    let mut carried = DMatrix::<f64>::zeros(temple.len(), p.ncols());
    for f in (0..piece.len()).filter(|&f| temple[piece[f]]) {
        let mut row = carried.row_mut(piece[f]);
        row += p.row(f) * target.areas[f];
    }
    let most = |k: usize| arms.iter().copied().filter(|&a| carried[(k, a as usize)] > 0.0).max_by(|&a, &b| carried[(k, a as usize)].total_cmp(&carried[(k, b as usize)]));
    let label: Vec<u32> = (0..temple.len()).map(|k| most(k).unwrap_or(first)).collect();
    for f in (0..piece.len()).filter(|&f| temple[piece[f]]) {
        p.row_mut(f).fill(0.0);
        p[(f, label[piece[f]] as usize)] = 1.0;
    }
}

/// The labels a template (`s`, #F welded-face `labels` over `classes`) draws on its pieces
/// shaped as temples (`temple_pieces`): each such piece's most held label.
pub fn temple_piece_labels(s: &Segmenter, labels: &[u32], classes: usize) -> Vec<u32> {
    let temple = temple_pieces(&s.mesh, &s.areas);
    let mut held = DMatrix::<f64>::zeros(temple.len(), classes);
    for (f, piece) in s.mesh.face_pieces().into_iter().enumerate() {
        if temple[piece] && (labels[f] as usize) < classes {
            held[(piece, labels[f] as usize)] += s.areas[f];
        }
    }
    let mut out: Vec<u32> = (0..temple.len())
        .filter(|&k| temple[k])
        .filter_map(|k| (0..classes).max_by(|&a, &b| held[(k, a)].total_cmp(&held[(k, b)])).map(|l| l as u32))
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}
