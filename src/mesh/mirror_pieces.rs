use super::{front_view, BoundingBox, LoadedMesh, TriMesh};
use nalgebra::{Matrix3, Vector3};

/// Pieces this alike in area may be mirror images of each other.
const AREA_RATIO: f64 = 0.7;
/// How far (share of the bounding box's diagonal) a piece's mirrored centroid may lie from its
/// partner's.
const CENTROID_GAP: f64 = 0.05;

/// #P connected pieces: the piece each one mirrors across the frame's plane of symmetry
/// (`mirror_plane`), when the two are each other's nearest of alike area
/// and neither lies on the plane; `None` otherwise. `areas`: #F welded-face areas.
pub fn mirror_pieces(mesh: &LoadedMesh, areas: &[f64]) -> Vec<Option<usize>> {
    let (view, middle) = mirror_plane(&mesh.welded.mesh, areas);
    let pieces = mesh.face_pieces();
    let n = mesh.topology.components;
    let (mut area, mut moment) = (vec![0.0; n], vec![Vector3::zeros(); n]);
    for (f, c) in mesh.welded.mesh.centroids().into_iter().enumerate() {
        area[pieces[f]] += areas[f];
        moment[pieces[f]] += view * Vector3::from(c) * areas[f];
    }
    let centre: Vec<Vector3<f64>> = (0..n).map(|k| moment[k] / area[k].max(f64::MIN_POSITIVE)).collect();
    let reach = CENTROID_GAP * BoundingBox::of(&mesh.welded.mesh.positions).map_or(0.0, |b| b.diagonal());
    let partner = |k: usize| {
        let mirrored = Vector3::new(2.0 * middle - centre[k].x, centre[k].y, centre[k].z);
        (0..n)
            .filter(|&j| j != k && area[j].min(area[k]) >= AREA_RATIO * area[j].max(area[k]))
            .map(|j| (j, (centre[j] - mirrored).norm()))
            .filter(|&(_, d)| d <= reach)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(j, _)| j)
    };
    let nearest: Vec<Option<usize>> = (0..n).map(partner).collect();
    (0..n).map(|k| nearest[k].filter(|&j| nearest[j] == Some(k) && (centre[k].x - middle).abs() > reach)).collect()
}

/// A frame's plane of symmetry: its front view (rows: x, y, z in model coordinates) and the
/// view's x the plane lies at, the surface's area-weighted mean. `areas`: #F face areas.
pub fn mirror_plane(mesh: &TriMesh, areas: &[f64]) -> (Matrix3<f64>, f64) {
    let view = front_view(mesh);
    let centroids = mesh.centroids();
    let x: f64 = centroids.iter().zip(areas).map(|(&c, a)| (view * Vector3::from(c)).x * a).sum();
    (view, x / areas.iter().sum::<f64>().max(f64::MIN_POSITIVE))
}
