use super::trimesh::{cross, norm, sub};
use super::TriMesh;
use nalgebra::{Matrix3, SymmetricEigen, Vector3};

/// When the frame's height (or depth) is this close to the file's +y (+z), the file's own
/// sense of it is kept.
const FILE_AXIS_TRUSTED: f64 = 0.7;

/// Depth and height variances this alike leave their axes to chance (a front with its temples
/// folded behind it: 0.98 on a generated one): the file's forward decides between them.
const AMBIGUOUS_DEPTH: f64 = 0.8;

/// The skewness along a long axis above which a frame has temples: 0.53–2.8 on the PSB and real
/// frames, 1.6 on the generated one with temples, 0.17 on its front alone.
const TEMPLES_SKEW: f64 = 0.35;

/// The rotation (rows: the view's x, y, z in model coordinates) that shows a glasses frame from
/// the front: its width along x, its height along y, its temples going away from a viewer on
/// +z. Of the surface's principal axes (by area), the depth is the long one the temples make
/// lopsided, or for a front alone the thinnest; the width is the longer of the other two. The file's up and forward are kept where they are near; else the temples (the depth's
/// long tail, hinged at the top of the front) tell them. Identity for a mesh with no area.
pub fn front_view(mesh: &TriMesh) -> Matrix3<f64> {
    let faces = face_samples(mesh);
    let total: f64 = faces.iter().map(|s| s.area).sum();
    if total <= 0.0 {
        return Matrix3::identity();
    }
    let mean = faces.iter().map(|s| s.centroid * s.area).sum::<Vector3<f64>>() / total;
    let cov = faces.iter().map(|s| (s.centroid - mean) * (s.centroid - mean).transpose() * s.area).sum::<Matrix3<f64>>() / total;
    let eig = SymmetricEigen::new(cov);
    let mut axes: Vec<(f64, Vector3<f64>)> = (0..3).map(|i| (eig.eigenvalues[i], eig.eigenvectors.column(i).into_owned())).collect();
    axes.sort_by(|a, b| b.0.total_cmp(&a.0));
    let moment = |a: &Vector3<f64>, power: i32| faces.iter().map(|s| (s.centroid - mean).dot(a).powi(power) * s.area).sum::<f64>() / total;
    let skew = |(variance, a): &(f64, Vector3<f64>)| moment(a, 3) / variance.max(f64::MIN_POSITIVE).powf(1.5);
    // Temples make one of the two long axes lopsided; a front alone is thinnest in depth.
    let lopsided = if skew(&axes[0]).abs() > skew(&axes[1]).abs() { 0 } else { 1 };
    let depth_index = if skew(&axes[lopsided]).abs() >= TEMPLES_SKEW { lopsided } else { 2 };
    let (depth, height) = file_forward_if_ambiguous(&axes, depth_index).unwrap_or((axes[depth_index].1, axes[if depth_index == 2 { 1 } else { 2 }].1));
    // The viewer looks from the end opposite the temples' long tail, unless the file says.
    let z = match depth.dot(&Vector3::z()) {
        d if d.abs() >= FILE_AXIS_TRUSTED => depth * d.signum(),
        _ if moment(&depth, 3) > 0.0 => -depth,
        _ => depth,
    };
    let y = match height.dot(&Vector3::y()) {
        d if d.abs() >= FILE_AXIS_TRUSTED => height * d.signum(),
        _ => {
            // Temples hinge on the top of the front: behind the middle, the surface sits high.
            let behind: f64 = faces.iter().filter(|s| (s.centroid - mean).dot(&z) < 0.0).map(|s| (s.centroid - mean).dot(&height) * s.area).sum();
            if behind < 0.0 { -height } else { height }
        }
    };
    let x = y.cross(&z);
    Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()])
}

/// (depth, height) from the file's forward within the plane of the two principal axes beside
/// the width (`axes`, by variance, descending) when the depth is one of them and their
/// variances are alike — temples folded behind a front make them so, and leave the axes in
/// that plane to chance — if the forward lies near that plane.
fn file_forward_if_ambiguous(axes: &[(f64, Vector3<f64>)], depth_index: usize) -> Option<(Vector3<f64>, Vector3<f64>)> {
    if depth_index == 0 || axes[2].0 < AMBIGUOUS_DEPTH * axes[1].0 {
        return None;
    }
    let forward = Vector3::z() - axes[0].1 * axes[0].1.dot(&Vector3::z());
    (forward.norm() >= FILE_AXIS_TRUSTED).then(|| {
        let depth = forward.normalize();
        (depth, depth.cross(&axes[0].1))
    })
}

/// The extent of `mesh` along the x (width) of `view` (from `front_view`): the frame's width
/// when its temples do not splay (`front_width` leaves them out).
pub(crate) fn width_across(mesh: &TriMesh, view: &Matrix3<f64>) -> f64 {
    let across = view.row(0).transpose();
    let xs = mesh.positions.iter().map(|&p| Vector3::from(p).dot(&across));
    let (lo, hi) = xs.fold((f64::MAX, f64::MIN), |(lo, hi), x| (lo.min(x), hi.max(x)));
    (hi - lo).max(0.0)
}

/// A face's area and centroid.
struct FaceSample {
    area: f64,
    centroid: Vector3<f64>,
}

fn face_samples(mesh: &TriMesh) -> Vec<FaceSample> {
    (0..mesh.face_count())
        .filter_map(|f| {
            let [a, b, c] = mesh.corners(f);
            let area = norm(cross(sub(b, a), sub(c, a))) / 2.0;
            (area > 0.0).then(|| FaceSample {
                area,
                centroid: Vector3::from(std::array::from_fn::<f64, 3, _>(|k| (a[k] + b[k] + c[k]) / 3.0)),
            })
        })
        .collect()
}
