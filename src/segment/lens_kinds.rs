use nalgebra::DMatrix;

/// Keeps lens labels on lenses and the other labels off them: where `seeds` (face, label)
/// name both a label seeded on lenses only (`lenses`, #F) and one seeded off them only, each
/// face's probabilities (`p`, #F×K) of the labels of the other kind are zeroed. A lens is a
/// part of its own (a see-through primitive, or found by shape), so a lens's walk stops at its
/// rim however weak the crease there, and a rim's walk at its lens. A label seeded on both
/// kinds, or none, is left free; so is everything when only one kind is seeded. Returns
/// whether the labels were kept apart.
pub fn keep_lens_labels_on_lenses(p: &mut DMatrix<f64>, lenses: &[bool], seeds: &[(usize, u32)]) -> bool {
    let kinds = label_kinds(lenses, seeds, p.ncols());
    let both = kinds.contains(&Some(true)) && kinds.contains(&Some(false));
    if !both {
        return false;
    }
    for f in 0..p.nrows() {
        for (k, kind) in kinds.iter().enumerate() {
            if kind.is_some_and(|lens| lens != lenses[f]) {
                p[(f, k)] = 0.0;
            }
        }
    }
    true
}

/// Per label (#K): Some(true) if all its seeds lie on lenses, Some(false) if none does, None
/// if it has none or both.
fn label_kinds(lenses: &[bool], seeds: &[(usize, u32)], classes: usize) -> Vec<Option<bool>> {
    let (mut on, mut off) = (vec![0usize; classes], vec![0usize; classes]);
    for &(f, l) in seeds {
        if lenses[f] { on[l as usize] += 1 } else { off[l as usize] += 1 }
    }
    (0..classes)
        .map(|k| match (on[k] > 0, off[k] > 0) {
            (true, false) => Some(true),
            (false, true) => Some(false),
            _ => None,
        })
        .collect()
}
