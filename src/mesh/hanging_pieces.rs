use super::{BoundingBox, LoadedMesh, PointIndex};

/// Pieces this close (a share of the diagonal) touch.
const TOUCHING: f64 = 0.005;

/// #P connected pieces of `mesh`: `pieces` (#P) with every other piece that touches one of them
/// and nothing else (a rubber tip on a temple's wire; a hinge touching the front too does not
/// count), found by vertices within `TOUCHING` of the diagonal.
pub fn with_hanging_pieces(mesh: &LoadedMesh, pieces: &[bool]) -> Vec<bool> {
    if !pieces.contains(&true) {
        return pieces.to_vec();
    }
    let m = &mesh.welded.mesh;
    let gap = TOUCHING * BoundingBox::of(&m.positions).map_or(0.0, |b| b.diagonal());
    let component = &mesh.topology.vertex_component;
    let points_of = |keep: &dyn Fn(usize) -> bool| -> Vec<[f64; 3]> {
        (0..m.positions.len()).filter(|&v| keep(component[v] as usize)).map(|v| m.positions[v]).collect()
    };
    let touches = |points: &[[f64; 3]], index: &PointIndex| points.iter().any(|&p| index.any_within(p, gap));
    let held = PointIndex::new(&points_of(&|k| pieces[k]));
    let mut out = pieces.to_vec();
    for k in (0..pieces.len()).filter(|&k| !pieces[k]) {
        let own = points_of(&|j| j == k);
        if !touches(&own, &held) {
            continue;
        }
        let rest = points_of(&|j| j != k && !pieces[j]);
        out[k] = rest.is_empty() || !touches(&own, &PointIndex::new(&rest));
    }
    out
}
