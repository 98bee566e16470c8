use super::{touching_pieces, LoadedMesh};

/// #P connected pieces of `mesh`: `pieces` (#P) with every other piece that touches one of them
/// and nothing else (`touching_pieces`: a rubber tip on a temple's wire; a hinge touching the
/// front too does not count).
pub fn with_hanging_pieces(mesh: &LoadedMesh, pieces: &[bool]) -> Vec<bool> {
    if !pieces.contains(&true) {
        return pieces.to_vec();
    }
    let touching = touching_pieces(mesh);
    (0..pieces.len()).map(|k| pieces[k] || (!touching[k].is_empty() && touching[k].iter().all(|&j| pieces[j]))).collect()
}
