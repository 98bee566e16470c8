use crate::mesh::{front_view, touching_pieces, LoadedMesh};
use nalgebra::{Rotation3, Vector3};

/// `mesh` with each arm — connected pieces whose area is mostly of `temple` in `truth` (#F
/// welded faces), joined where they touch (a tip sleeve on its wire) — turned outward by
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
    let is_temple: Vec<bool> = temple_excess.iter().map(|&a| a > 0.0).collect();
    let mut out = mesh.clone();
    for vertices in arms(mesh, &is_temple) {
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

/// The vertices of each arm: the `temple` pieces (#P) joined where they touch
/// (`touching_pieces`).
fn arms(mesh: &LoadedMesh, temple: &[bool]) -> Vec<Vec<usize>> {
    let touching = touching_pieces(mesh);
    let mut arm: Vec<usize> = (0..temple.len()).collect();
    for a in (0..temple.len()).filter(|&a| temple[a]) {
        for &b in touching[a].iter().filter(|&&b| temple[b]) {
            let (from, to) = (arm[b], arm[a]);
            arm.iter_mut().filter(|k| **k == from).for_each(|k| *k = to);
        }
    }
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); temple.len()];
    for v in 0..mesh.welded.mesh.vertex_count() {
        let k = mesh.topology.vertex_component[v] as usize;
        if temple[k] {
            out[arm[k]].push(v);
        }
    }
    out.retain(|vs| !vs.is_empty());
    out
}
