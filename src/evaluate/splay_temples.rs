use crate::mesh::{front_view, BoundingBox, LoadedMesh, PointIndex};
use nalgebra::{Rotation3, Vector3};

/// `mesh` with each arm — connected pieces whose area is mostly of `temple` in `truth` (#F
/// welded faces), with those touching it (a tip sleeve on its wire) — turned outward by
/// `degrees` (inward when negative) about the upright axis through its end nearest the front,
/// its hinge: the same frame with its temples opened otherwise. Only the welded positions
/// move; pieces, parts and face order are kept.
pub fn splay_temples(mesh: &LoadedMesh, truth: &[u32], temple: u32, degrees: f64) -> LoadedMesh {
    let view = front_view(&mesh.welded.mesh);
    let areas = mesh.welded.mesh.face_areas();
    let mut temple_excess = vec![0.0; mesh.topology.components];
    for (f, piece) in mesh.face_pieces().into_iter().enumerate() {
        temple_excess[piece] += if truth[f] == temple { areas[f] } else { -areas[f] };
    }
    let in_view: Vec<Vector3<f64>> = mesh.welded.mesh.positions.iter().map(|&p| view * Vector3::from(p)).collect();
    let pieces: Vec<Vec<usize>> = (0..temple_excess.len())
        .filter(|&k| temple_excess[k] > 0.0)
        .map(|k| (0..in_view.len()).filter(|&v| mesh.topology.vertex_component[v] as usize == k).collect())
        .collect();
    let gap = ARM_GAP * BoundingBox::of(&mesh.welded.mesh.positions).map_or(0.0, |b| b.diagonal());
    let mut out = mesh.clone();
    for vertices in arms(&pieces, &mesh.welded.mesh.positions, gap) {
        // The view looks from +z; temples go towards −z from their hinges.
        let Some(hinge) = vertices.iter().map(|&v| in_view[v]).max_by(|a, b| a.z.total_cmp(&b.z)) else { continue };
        let outward = if hinge.x < 0.0 { 1.0 } else { -1.0 };
        let turn = Rotation3::from_axis_angle(&Vector3::y_axis(), outward * degrees.to_radians());
        for &v in &vertices {
            let p = view.transpose() * (turn * (in_view[v] - hinge) + hinge);
            out.welded.mesh.positions[v] = [p.x, p.y, p.z];
        }
    }
    out
}

/// Pieces within this share of the diagonal of each other are one arm.
const ARM_GAP: f64 = 0.005;

/// The vertices of each arm: `pieces` (vertex lists) joined where a vertex of one lies within
/// `gap` of another's.
fn arms(pieces: &[Vec<usize>], positions: &[[f64; 3]], gap: f64) -> Vec<Vec<usize>> {
    let mut arm: Vec<usize> = (0..pieces.len()).collect();
    let indices: Vec<PointIndex> = pieces.iter().map(|vs| PointIndex::new(&vs.iter().map(|&v| positions[v]).collect::<Vec<_>>())).collect();
    for a in 0..pieces.len() {
        for b in a + 1..pieces.len() {
            if pieces[b].iter().any(|&v| indices[a].any_within(positions[v], gap)) {
                let (from, to) = (arm[b], arm[a]);
                arm.iter_mut().filter(|k| **k == from).for_each(|k| *k = to);
            }
        }
    }
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); pieces.len()];
    for (k, vs) in pieces.iter().enumerate() {
        out[arm[k]].extend(vs);
    }
    out.retain(|vs| !vs.is_empty());
    out
}
