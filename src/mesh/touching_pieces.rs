use super::{BoundingBox, LoadedMesh, PointIndex};
use std::collections::BTreeSet;

/// Pieces this close (a share of the diagonal) touch: a tip sleeve on its wire, a screw in its
/// hinge.
const TOUCHING: f64 = 0.005;

/// #P connected pieces of `mesh`: for each, the other pieces it touches (a vertex of each
/// within `TOUCHING` of the diagonal), ascending.
pub fn touching_pieces(mesh: &LoadedMesh) -> Vec<Vec<usize>> {
    let m = &mesh.welded.mesh;
    let component = &mesh.topology.vertex_component;
    let mut touching = vec![BTreeSet::new(); mesh.topology.components];
    if mesh.topology.components < 2 {
        return vec![Vec::new(); mesh.topology.components];
    }
    let gap = TOUCHING * BoundingBox::of(&m.positions).map_or(0.0, |b| b.diagonal());
    let index = PointIndex::new(&m.positions);
    for (v, &p) in m.positions.iter().enumerate() {
        let own = component[v] as usize;
        for u in index.all_within(p, gap).filter(|&u| component[u] as usize != own) {
            touching[own].insert(component[u] as usize);
        }
    }
    touching.into_iter().map(|s| s.into_iter().collect()).collect()
}
