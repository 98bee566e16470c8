use crate::mesh::{front_view, LoadedMesh};
use nalgebra::{Rotation3, Vector3};

/// `mesh` with each connected piece whose area is mostly of `temple` in `truth` (#F welded
/// faces) turned outward by `degrees` (inward when negative) about the upright axis through
/// its end nearest the front, its hinge: the same frame with its temples opened otherwise.
/// Only the welded positions move; pieces, parts and face order are kept.
pub fn splay_temples(mesh: &LoadedMesh, truth: &[u32], temple: u32, degrees: f64) -> LoadedMesh {
    let view = front_view(&mesh.welded.mesh);
    let areas = mesh.welded.mesh.face_areas();
    let mut temple_excess = vec![0.0; mesh.topology.components];
    for (f, piece) in mesh.face_pieces().into_iter().enumerate() {
        temple_excess[piece] += if truth[f] == temple { areas[f] } else { -areas[f] };
    }
    let mut out = mesh.clone();
    let in_view: Vec<Vector3<f64>> = mesh.welded.mesh.positions.iter().map(|&p| view * Vector3::from(p)).collect();
    for piece in (0..temple_excess.len()).filter(|&k| temple_excess[k] > 0.0) {
        let vertices: Vec<usize> = (0..in_view.len()).filter(|&v| mesh.topology.vertex_component[v] as usize == piece).collect();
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
