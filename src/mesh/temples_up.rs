use super::{front_view, temple_pieces, LoadedMesh};
use nalgebra::{Matrix3, Vector3};

/// Faces at least this share of the temples' reach behind the front's centre make the fit: the
/// temples' run and their ends, not the front nor its nose pads.
const FROM_REACH: f64 = 0.25;
/// The temples' ends bending this far (the fitted curve's bow over their reach, as a share of
/// the frame's height) say which way is up.
const LEAST_BEND: f64 = 0.05;

/// The frame's upward direction from its temples, whatever the file's axes: temples bend down
/// over the ears. The surface behind the front (as far back as the temples reach) is fitted a
/// height quadratic in the distance back; its bow says which way the ends bend. A bow, not a
/// slope: the front view's axes are not known to a degree, and a straight temple's slope is
/// less than that. `None` without open temple pieces (`temple_pieces`) or when they run
/// straight. `areas`: #F welded faces.
pub fn temples_up(mesh: &LoadedMesh, areas: &[f64]) -> Option<Vector3<f64>> {
    let temples = temple_pieces(mesh, areas);
    let m = &mesh.welded.mesh;
    let view = front_view(m);
    let (height, depth) = (view.row(1).transpose(), view.row(2).transpose());
    let pieces = mesh.face_pieces();
    let centroids: Vec<Vector3<f64>> = m.centroids().into_iter().map(Vector3::from).collect();
    let is_temple = |f: usize| temples[pieces[f]];
    let centre = weighted_mean(areas, &centroids, |f| !is_temple(f))?;
    // Backwards: the way the temples go from the front's centre.
    let back = depth * (weighted_mean(areas, &centroids, is_temple)? - centre).dot(&depth).signum();
    let behind = |f: usize| (centroids[f] - centre).dot(&back);
    let reach = (0..centroids.len()).map(behind).fold(0.0, f64::max);
    let heights: Vec<f64> = m.positions.iter().map(|&p| Vector3::from(p).dot(&height)).collect();
    let (low, high) = heights.iter().fold((f64::MAX, f64::MIN), |(lo, hi), &h| (lo.min(h), hi.max(h)));
    let fitted: Vec<(f64, f64, f64)> = (0..centroids.len())
        .filter(|&f| reach > 0.0 && behind(f) >= FROM_REACH * reach)
        .map(|f| (behind(f) / reach, centroids[f].dot(&height), areas[f]))
        .collect();
    let bow = quadratic_term(&fitted)? / (high - low).max(f64::MIN_POSITIVE);
    (bow.abs() >= LEAST_BEND).then(|| -height * bow.signum())
}

/// The area-weighted mean of the `centroids` of the faces `kept`; `None` when they have no area.
fn weighted_mean(areas: &[f64], centroids: &[Vector3<f64>], kept: impl Fn(usize) -> bool) -> Option<Vector3<f64>> {
    let (sum, area) = (0..areas.len()).filter(|&f| kept(f)).fold((Vector3::zeros(), 0.0), |(s, a), f| (s + centroids[f] * areas[f], a + areas[f]));
    (area > 0.0).then(|| sum / area)
}

/// c of the weighted least-squares fit y ≈ a + b·s + c·s² to (s, y, weight) points; `None` when
/// they do not fix it.
fn quadratic_term(points: &[(f64, f64, f64)]) -> Option<f64> {
    let (mut normal, mut rhs) = (Matrix3::zeros(), Vector3::zeros());
    for &(s, y, w) in points {
        let row = Vector3::new(1.0, s, s * s);
        normal += row * row.transpose() * w;
        rhs += row * (y * w);
    }
    normal.lu().solve(&rhs).map(|abc| abc[2])
}
