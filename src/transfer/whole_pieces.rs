use crate::segment::Segmenter;
use nalgebra::DMatrix;

/// A piece holding more than this share of the frame's area (lenses aside) may be several
/// parts modelled as one (a front with its temples), and keeps what was carried onto it.
const MAX_WHOLE_PIECE: f64 = 0.5;
/// A label is carried onto a piece when it holds at least this share of it.
const HOLDS: f64 = 0.01;

/// On a frame in many pieces, gives each connected piece of `target` (its faces that are not
/// `lenses`, #F) the one label most of its area is carried as, in `p` (#F×K, changed in
/// place). A real frame's separate pieces — a temple, a rim, a nose pad, a hinge — are each one
/// part, but a rigid copy carries the template's nearest part onto whatever lies near it (a
/// template's nose pads onto a front that has none). The largest pieces are left alone, and
/// so is a piece carried partly as a label the templates draw as a small part of pieces of its
/// most carried label (`small`, K×K: `small_parts_of_pieces`; a bridge on a one-piece front
/// must not go to the rims). A piece and its mirror image (`mirror`, #P: `mirror_pieces`) vote
/// together when every label carried onto either is drawn alike on both sides (`symmetric`, K),
/// so a frame's two temples go the same way (a template fitted askew carried one as temple and
/// the other as front).
/// Returns #F in [0, 1]: how clearly each face's piece was carried as its label (the share of
/// its area carried so, less the next label's), 1 where no piece was made whole.
pub fn whole_pieces(target: &Segmenter, lenses: &[bool], small: &DMatrix<bool>, mirror: &[Option<usize>], symmetric: &[bool], p: &mut DMatrix<f64>) -> Vec<f64> {
    let mesh = &target.mesh;
    let piece = mesh.face_pieces();
    let open = |f: usize| !lenses.get(f).copied().unwrap_or(false);
    let mut carried = DMatrix::<f64>::zeros(mesh.topology.components, p.ncols());
    for f in (0..piece.len()).filter(|&f| open(f)) {
        let mut row = carried.row_mut(piece[f]);
        row += p.row(f) * target.areas[f];
    }
    let total = carried.sum();
    let row = |k: usize| carried.row(k).iter().copied().collect::<Vec<f64>>();
    let alike = |held: &[f64]| {
        let sum: f64 = held.iter().sum();
        held.iter().zip(symmetric).all(|(&a, &s)| s || a < HOLDS * sum)
    };
    let verdicts: Vec<Option<(usize, f64)>> = (0..carried.nrows())
        .map(|k| {
            let own = row(k);
            let votes = match mirror.get(k).copied().flatten() {
                Some(j) if alike(&own) && alike(&row(j)) => own.iter().zip(row(j)).map(|(a, b)| a + b).collect(),
                _ => own.clone(),
            };
            verdict(&votes, own.iter().sum(), total, small)
        })
        .collect();
    let mut clear = vec![1.0; piece.len()];
    for f in (0..piece.len()).filter(|&f| open(f)) {
        if let Some((label, margin)) = verdicts[piece[f]] {
            clear[f] = margin;
            p.row_mut(f).fill(0.0);
            p[(f, label)] = 1.0;
        }
    }
    clear
}

/// The label a piece of area `own` voted for as `held` (area per label) takes, and by what
/// margin (its share less the next label's); none for a piece too large, empty, or carrying a
/// small part of its winner.
fn verdict(held: &[f64], own: f64, total: f64, small: &DMatrix<bool>) -> Option<(usize, f64)> {
    let sum: f64 = held.iter().sum();
    if own <= 0.0 || own > MAX_WHOLE_PIECE * total {
        return None;
    }
    let mut shares: Vec<(usize, f64)> = held.iter().map(|&a| a / sum).enumerate().collect();
    shares.sort_by(|a, b| b.1.total_cmp(&a.1));
    let winner = shares[0].0;
    if shares.iter().skip(1).any(|&(l, share)| share >= HOLDS && small[(winner, l)]) {
        return None;
    }
    Some((winner, shares[0].1 - shares.get(1).map_or(0.0, |s| s.1)))
}
