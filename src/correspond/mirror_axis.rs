use super::align::{back_distance, icp, there_distance, Samples, Similarity, ICP_ITERATIONS, KEPT};
use crate::mesh::PointIndex;
use nalgebra::{Matrix3, SymmetricEigen, Vector3};

/// A frame mirrors itself across a principal plane when its samples and their mirror images lie
/// this near (relative to its RMS radius): the shared frames' planes of symmetry 0.020–0.030, any
/// other plane 0.055 or more.
const MIRROR_FIT: f64 = 0.05;

/// The principal axis (of `axes`, columns) across which the samples mirror themselves (their
/// centroid `c`, RMS radius `r`), if one does within `MIRROR_FIT`: the plane through `c` across
/// each axis, refined by ICP, the nearest kept if it is still that axis's.
pub(super) fn mirror_axis(s: &Samples, c: Vector3<f64>, r: f64, axes: &Matrix3<f64>) -> Option<usize> {
    let tree = PointIndex::new(&s.points.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>());
    let coarse = Samples { points: s.points.iter().step_by(2).copied().collect(), normals: s.normals.iter().step_by(2).copied().collect() };
    let fits: Vec<(f64, usize)> = (0..3)
        .map(|k| {
            let a = axes.column(k).into_owned();
            let rotation = Matrix3::identity() - a * a.transpose() * 2.0;
            let (sim, _) = icp(Similarity { scale: 1.0, rotation, translation: c - rotation * c }, &coarse, s, &tree, ICP_ITERATIONS);
            (there_distance(&sim, &coarse, s, &tree).hypot(back_distance(&sim, &coarse, s, KEPT)) / r, nearest_axis(&sim.rotation, axes))
        })
        .collect();
    let best = (0..3).min_by(|&a, &b| fits[a].0.total_cmp(&fits[b].0))?;
    (fits[best].0 < MIRROR_FIT && fits[best].1 == best).then_some(best)
}

/// The column of `axes` nearest the direction a reflection `rotation` reverses.
fn nearest_axis(rotation: &Matrix3<f64>, axes: &Matrix3<f64>) -> usize {
    let e = SymmetricEigen::new((Matrix3::identity() * 2.0 - rotation - rotation.transpose()) * 0.25);
    let reversed = (0..3).max_by(|&a, &b| e.eigenvalues[a].total_cmp(&e.eigenvalues[b])).unwrap_or(0);
    let n = e.eigenvectors.column(reversed).into_owned();
    (0..3).max_by(|&a, &b| axes.column(a).dot(&n).abs().total_cmp(&axes.column(b).dot(&n).abs())).unwrap_or(0)
}
