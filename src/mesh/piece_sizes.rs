use super::LoadedMesh;
use nalgebra::Vector3;

/// #P: each connected piece's size — twice the farthest of its vertices from their mean — as a
/// share of the whole mesh's; unlike a bounding box's, whatever the frame's pose.
pub fn piece_sizes(mesh: &LoadedMesh) -> Vec<f64> {
    let positions: Vec<Vector3<f64>> = mesh.welded.mesh.positions.iter().map(|&p| Vector3::from(p)).collect();
    let mut points = vec![Vec::new(); mesh.topology.components];
    for (v, &piece) in mesh.topology.vertex_component.iter().enumerate() {
        points[piece as usize].push(positions[v]);
    }
    let size = |ps: &[Vector3<f64>]| {
        let mean = ps.iter().sum::<Vector3<f64>>() / ps.len().max(1) as f64;
        2.0 * ps.iter().map(|p| (p - mean).norm()).fold(0.0, f64::max)
    };
    let whole = size(&positions).max(f64::MIN_POSITIVE);
    points.iter().map(|ps| size(ps) / whole).collect()
}
