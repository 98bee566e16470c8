use super::front_view::width_across;
use super::principal_spreads::principal_spreads;
use super::temple_pieces::shaped_as_open_temple;
use super::LoadedMesh;
use nalgebra::Matrix3;

/// The frame's width along the x of `view` (from `front_view`; `areas`, `centroids`: #F welded
/// faces): the extent of every piece but those shaped as open temples, whose far ends reach out
/// sideways when the temples splay (30° out, the whole mesh is 1.9 times as wide as the front).
/// The whole mesh's extent when no other piece is left.
pub(crate) fn front_width(mesh: &LoadedMesh, view: &Matrix3<f64>, areas: &[f64], centroids: &[[f64; 3]]) -> f64 {
    let m = &mesh.welded.mesh;
    let depth = view.row(2).transpose();
    let total: f64 = areas.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let across = view.row(0).transpose();
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for faces in mesh.piece_faces() {
        let share = faces.iter().map(|&f| areas[f]).sum::<f64>() / total;
        if shaped_as_open_temple(&principal_spreads(&faces, areas, centroids), share, &depth) {
            continue;
        }
        for x in faces.iter().flat_map(|&f| m.corners(f)).map(|p| nalgebra::Vector3::from(p).dot(&across)) {
            (lo, hi) = (lo.min(x), hi.max(x));
        }
    }
    if hi >= lo { hi - lo } else { width_across(m, view) }
}
