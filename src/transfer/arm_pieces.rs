use crate::mesh::{hinge_sides, temple_pieces, HingeSide};
use crate::segment::Segmenter;
use nalgebra::{DMatrix, Vector3};

/// Gives every piece of `target` shaped as a temple (`temple_pieces`) the arm label (of
/// `arms`: the templates' temple labels, `arm_parts`) carried most onto it, or the first arm
/// label if none was, in `p` (#F×K, changed in place). A rigid fit askew (a template whose
/// temples open flat, onto a frame whose temples do not) carries a straight temple as front.
/// Then by `hinge_sides`: a face of a piece ahead of the hinges (an end piece, a rim, a nose
/// pad) carried as an arm takes the other label carried most onto all such pieces, `lenses`
/// (#F, from `lens_faces`) aside: the front's. And a piece well behind them (a temple tip) takes the arm label carried most
/// onto it, or its nearest temple's.
pub fn arm_pieces(target: &Segmenter, lenses: &[bool], arms: &[u32], p: &mut DMatrix<f64>) {
    let Some(&first) = arms.first() else { return };
    let temple = temple_pieces(&target.mesh, &target.areas);
    if !temple.contains(&true) {
        return;
    }
    let piece = target.mesh.face_pieces();
    let mut carried = DMatrix::<f64>::zeros(temple.len(), p.ncols());
    for f in (0..piece.len()).filter(|&f| !lenses.get(f).copied().unwrap_or(false)) {
        let mut row = carried.row_mut(piece[f]);
        row += p.row(f) * target.areas[f];
    }
    let is_arm = |l: u32| arms.contains(&l);
    let most = |held: &[f64], keep: &dyn Fn(u32) -> bool| (0..held.len() as u32).filter(|&l| keep(l) && held[l as usize] > 0.0).max_by(|&a, &b| held[a as usize].total_cmp(&held[b as usize]));
    let held = |k: usize| carried.row(k).iter().copied().collect::<Vec<f64>>();
    let side = hinge_sides(&target.mesh, &target.areas, &temple);
    let front: Vec<f64> = (0..p.ncols()).map(|l| (0..side.len()).filter(|&k| side[k] == HingeSide::Ahead).map(|k| carried[(k, l)]).sum()).collect();
    let front_label = most(&front, &|l| !is_arm(l));
    let mut arm_label: Vec<Option<u32>> = (0..side.len()).map(|k| (side[k] == HingeSide::Temple).then(|| most(&held(k), &is_arm).unwrap_or(first))).collect();
    for k in (0..side.len()).filter(|&k| side[k] == HingeSide::Behind) {
        arm_label[k] = most(&held(k), &is_arm).or_else(|| arm_label[nearest_temple(target, &piece, &temple, k)]);
    }
    for f in 0..piece.len() {
        let k = piece[f];
        if let Some(label) = arm_label[k] {
            p.row_mut(f).fill(0.0);
            p[(f, label as usize)] = 1.0;
        } else if let (HingeSide::Ahead, Some(other)) = (side[k], front_label) {
            arms.iter().for_each(|&a| p[(f, a as usize)] = 0.0);
            if p.row(f).sum() <= 0.0 {
                p[(f, other as usize)] = 1.0;
            }
        }
    }
}

/// The temple piece (of `temple`, #P) whose area-weighted centroid is nearest piece `k`'s
/// (`piece`: #F welded faces' pieces).
fn nearest_temple(target: &Segmenter, piece: &[usize], temple: &[bool], k: usize) -> usize {
    let mut sums = vec![(Vector3::zeros(), 0.0); temple.len()];
    for (f, c) in target.mesh.welded.mesh.centroids().into_iter().enumerate() {
        let s = &mut sums[piece[f]];
        (s.0, s.1) = (s.0 + Vector3::from(c) * target.areas[f], s.1 + target.areas[f]);
    }
    let centre = |j: usize| sums[j].0 / sums[j].1.max(f64::MIN_POSITIVE);
    (0..temple.len()).filter(|&j| temple[j]).min_by(|&a, &b| (centre(a) - centre(k)).norm().total_cmp(&(centre(b) - centre(k)).norm())).unwrap_or(k)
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
