use crate::mesh::{folded_temple_pieces, hinge_sides, temple_pieces, HingeSide};
use crate::segment::Segmenter;
use nalgebra::{DMatrix, Vector3};

/// Gives every piece of `target` shaped as a temple, open or folded (`temple_pieces`,
/// `folded_temple_pieces`), the arm label (of
/// `arms`: the templates' temple labels, `arm_parts`) carried most onto it, or the first arm
/// label if none was, in `p` (#F×K, changed in place). A rigid fit askew (a template whose
/// temples open flat, onto a frame whose temples do not) carries a straight temple as front.
/// Then by `hinge_sides`: a piece well behind the hinges (a temple tip) takes the arm label
/// carried most onto it, or its nearest temple's; a face of a piece ahead of them (an end
/// piece, a rim, a nose pad) carried as an arm takes the other label carried most onto all
/// such pieces, `lenses` (#F, from `lens_faces`) aside: the front's.
pub fn arm_pieces(target: &Segmenter, lenses: &[bool], arms: &[u32], p: &mut DMatrix<f64>) {
    let Some(&first) = arms.first() else { return };
    let temple = temple_pieces(&target.mesh, &target.areas);
    let folded = folded_temple_pieces(&target.mesh, &target.areas);
    if !temple.contains(&true) && !folded.contains(&true) {
        return;
    }
    let piece = target.mesh.face_pieces();
    let mut carried = DMatrix::<f64>::zeros(temple.len(), p.ncols());
    for f in (0..piece.len()).filter(|&f| !lenses.get(f).copied().unwrap_or(false)) {
        let mut row = carried.row_mut(piece[f]);
        row += p.row(f) * target.areas[f];
    }
    let mut side = hinge_sides(&target.mesh, &target.areas, &temple);
    (0..side.len()).filter(|&k| folded[k]).for_each(|k| side[k] = HingeSide::Temple);
    let arm_label = arm_labels(target, &piece, &side, &carried, arms, first);
    let front: Vec<f64> = (0..p.ncols()).map(|l| (0..side.len()).filter(|&k| side[k] == HingeSide::Ahead).map(|k| carried[(k, l)]).sum()).collect();
    let front_label = most(&front, &|l| !arms.contains(&l));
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

/// The label among `held` (area per label) that `keep` allows and holds most, if any holds some.
pub(super) fn most(held: &[f64], keep: &dyn Fn(u32) -> bool) -> Option<u32> {
    (0..held.len() as u32).filter(|&l| keep(l) && held[l as usize] > 0.0).max_by(|&a, &b| held[a as usize].total_cmp(&held[b as usize]))
}

/// #P: the arm label each temple piece and each piece behind the hinges (`side`) takes, from
/// what was `carried` onto it (#P×K areas), else the `first` arm label or, behind the hinges,
/// its nearest temple's; `None` for the other pieces. `piece`: #F welded faces' pieces.
fn arm_labels(target: &Segmenter, piece: &[usize], side: &[HingeSide], carried: &DMatrix<f64>, arms: &[u32], first: u32) -> Vec<Option<u32>> {
    let held = |k: usize| carried.row(k).iter().copied().collect::<Vec<f64>>();
    let is_arm = |l: u32| arms.contains(&l);
    let mut label: Vec<Option<u32>> = (0..side.len()).map(|k| (side[k] == HingeSide::Temple).then(|| most(&held(k), &is_arm).unwrap_or(first))).collect();
    if side.contains(&HingeSide::Behind) {
        let centres = piece_centres(target, piece, side.len());
        let temples: Vec<usize> = (0..side.len()).filter(|&j| side[j] == HingeSide::Temple).collect();
        for k in (0..side.len()).filter(|&k| side[k] == HingeSide::Behind) {
            let nearest = temples.iter().copied().min_by(|&a, &b| (centres[a] - centres[k]).norm().total_cmp(&(centres[b] - centres[k]).norm()));
            label[k] = most(&held(k), &is_arm).or_else(|| nearest.and_then(|j| label[j]));
        }
    }
    label
}

/// #P area-weighted centroids of the `count` pieces (`piece`: #F welded faces' pieces).
fn piece_centres(target: &Segmenter, piece: &[usize], count: usize) -> Vec<Vector3<f64>> {
    let mut sums = vec![(Vector3::zeros(), 0.0); count];
    for (f, c) in target.mesh.welded.mesh.centroids().into_iter().enumerate() {
        let s = &mut sums[piece[f]];
        (s.0, s.1) = (s.0 + Vector3::from(c) * target.areas[f], s.1 + target.areas[f]);
    }
    sums.into_iter().map(|(m, a)| m / a.max(f64::MIN_POSITIVE)).collect()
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
