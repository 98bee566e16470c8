//! Rigid alignment with scale: normalise, try every principal-axis frame (signs and axis orders,
//! mirrors included) that brings plane of symmetry onto plane of symmetry, refine each with
//! point-to-plane ICP on the nearest samples, keep the one that leaves the least distance both
//! ways (target to template and back).

use crate::mesh::trimesh::{cross, norm, sub};
use crate::mesh::TriMesh;
use crate::mesh::PointIndex;
use super::mirror_axis::mirror_axis;
use nalgebra::{Matrix3, Matrix6, SymmetricEigen, Vector3, Vector6};

/// x ↦ scale·R·x + t, R orthogonal (a reflection when det R = −1).
#[derive(Debug, Clone, Copy)]
pub struct Similarity {
    pub scale: f64,
    pub rotation: Matrix3<f64>,
    pub translation: Vector3<f64>,
}

impl Similarity {
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let v = self.rotation * Vector3::from(p) * self.scale + self.translation;
        [v.x, v.y, v.z]
    }
}

/// Area-weighted face samples of a mesh: centroids and unit normals.
pub(super) struct Samples {
    pub(super) points: Vec<Vector3<f64>>,
    pub(super) normals: Vec<Vector3<f64>>,
}

/// Samples of each frame in a whole fit.
pub const MAX_SAMPLES: usize = 4000;
pub(super) const ICP_ITERATIONS: usize = 30;
const COARSE_ITERATIONS: usize = 8;
/// Coarse candidates refined in full: near-symmetric frames leave several close contenders.
const FINALISTS: usize = 6;
/// The fit follows, and is ranked by, the nearest this share of each frame's samples: the rest
/// may lie where the other frame has nothing (a temple turned another way on its hinge, a
/// frame in one piece against a template's nose pads), and would pull the fronts apart.
pub(super) const KEPT: f64 = 0.7;

/// Samples spread by area, not by face count: real frames put half their faces into tiny
/// screws and hinges, which would otherwise decide the axes and the fit.
fn samples(mesh: &TriMesh, most: usize) -> Samples {
    let mut cumulative = Vec::with_capacity(mesh.face_count());
    let mut total = 0.0;
    for f in 0..mesh.face_count() {
        let [a, b, c] = mesh.corners(f);
        total += norm(cross(sub(b, a), sub(c, a)));
        cumulative.push(total);
    }
    let count = most.min(mesh.face_count());
    let mut out = Samples { points: Vec::new(), normals: Vec::new() };
    for i in 0..count {
        let f = cumulative.partition_point(|&c| c < (i as f64 + 0.5) / count as f64 * total).min(mesh.face_count() - 1);
        let [a, b, c] = mesh.corners(f);
        let n = cross(sub(b, a), sub(c, a));
        let len = norm(n);
        if len > 0.0 {
            out.points.push(Vector3::from(std::array::from_fn::<f64, 3, _>(|k| (a[k] + b[k] + c[k]) / 3.0)));
            out.normals.push(Vector3::from(n) / len);
        }
    }
    out
}

/// Centroid and RMS radius of points.
fn frame(points: &[Vector3<f64>]) -> (Vector3<f64>, f64, Matrix3<f64>) {
    let n = points.len().max(1) as f64;
    let c = points.iter().sum::<Vector3<f64>>() / n;
    let rms = (points.iter().map(|p| (p - c).norm_squared()).sum::<f64>() / n).sqrt().max(1e-300);
    let cov = points.iter().map(|p| (p - c) * (p - c).transpose()).sum::<Matrix3<f64>>() / n;
    let eig = SymmetricEigen::new(cov);
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let axes = Matrix3::from_columns(&order.map(|i| eig.eigenvectors.column(i).into_owned()));
    (c, rms, axes)
}

/// What a rigid fit needs of one frame, found once however many frames it is fitted to: its
/// area-weighted samples, their centroid, RMS radius and principal axes (columns, by
/// decreasing variance), the axis across which it mirrors itself, if one, and its upward
/// direction, where known (a unit 3-vector).
pub struct FitFrame {
    samples: Samples,
    centroid: Vector3<f64>,
    rms: f64,
    axes: Matrix3<f64>,
    mirror: Option<usize>,
    up: Option<Vector3<f64>>,
}

impl FitFrame {
    /// The fit frame of `mesh` from at most `most` samples; `up`, the frame's upward direction
    /// where it is known.
    pub fn new(mesh: &TriMesh, most: usize, up: Option<Vector3<f64>>) -> Self {
        let samples = samples(mesh, most);
        let (centroid, rms, axes) = frame(&samples.points);
        let mirror = mirror_axis(&samples, centroid, rms, &axes);
        FitFrame { samples, centroid, rms, axes, mirror, up }
    }
}

/// The similarity that brings the target of fit frame `target` onto the template of fit frame
/// `template` (each `FitFrame::new` with at most `MAX_SAMPLES`, or fewer), and its RMS
/// point-to-plane residual relative to the template's size.
pub fn align_frames(template: &FitFrame, target: &FitFrame) -> (Similarity, f64) {
    let search = FitSearch::new(template, target);
    let sim = upright_among_tied(&search.finalists, template, target).unwrap_or(search.coarse_best);
    (sim, search.residual(&sim))
}

/// `align_frames` for a target that may be a copy of the template (posed, mirrored,
/// re-meshed): of the finalists, the one of least residual, which undoes a mirror exactly where
/// `align_frames` may take the frame's own left–right symmetry, a near-tie.
pub fn align_copy(template: &FitFrame, target: &FitFrame) -> (Similarity, f64) {
    let search = FitSearch::new(template, target);
    let fits = search.finalists.iter().map(|&(sim, _)| (sim, search.residual(&sim)));
    fits.min_by(|a, b| a.1.total_cmp(&b.1)).unwrap_or((search.coarse_best, search.residual(&search.coarse_best)))
}

/// Every principal-axis frame of a target tried on a template: the best after a coarse
/// refinement, and the finalists refined in full with their distances both ways.
struct FitSearch<'a> {
    src: &'a Samples,
    dst: &'a Samples,
    tree: PointIndex,
    rms: f64,
    coarse_best: Similarity,
    finalists: Vec<(Similarity, f64)>,
}

impl<'a> FitSearch<'a> {
    fn new(template: &'a FitFrame, target: &'a FitFrame) -> Self {
        let (src, dst) = (&target.samples, &template.samples);
        let scale = template.rms / target.rms;
        let tree = PointIndex::new(&dst.points.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>());
        // Bilateral symmetry is the one thing every frame's pose keeps: where both frames show it,
        // only frames that bring one plane of symmetry onto the other are tried.
        let keeps_symmetry = |perm: &[usize; 3]| match (target.mirror, template.mirror) {
            (Some(a), Some(b)) => perm[a] == b,
            _ => true,
        };
        // Every candidate gets a quick, coarse refinement; only the winner a full one.
        let coarse = Samples {
            points: src.points.iter().step_by(4).copied().collect(),
            normals: src.normals.iter().step_by(4).copied().collect(),
        };
        let mut candidates: Vec<(Similarity, f64)> = Vec::new();
        for perm in [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]].into_iter().filter(keeps_symmetry) {
            for signs in 0..8 {
                let s = Matrix3::from_diagonal(&Vector3::from(std::array::from_fn::<f64, 3, _>(|k| if signs >> k & 1 == 1 { -1.0 } else { 1.0 })));
                let p = Matrix3::from_columns(&perm.map(|i| template.axes.column(i).into_owned()));
                let rotation = p * s * target.axes.transpose();
                let start = Similarity { scale, rotation, translation: template.centroid - rotation * target.centroid * scale };
                candidates.push(icp(start, &coarse, dst, &tree, COARSE_ITERATIONS));
            }
        }
        candidates.sort_by(|a, b| a.1.total_cmp(&b.1));
        // The finalists are ranked both ways: a target may lie snugly on a part of the template
        // (a thin frame turned sideways along another's front) while leaving the rest of it bare.
        let finalists: Vec<(Similarity, f64)> = candidates
            .iter()
            .take(FINALISTS)
            .map(|&(start, _)| icp(start, src, dst, &tree, ICP_ITERATIONS))
            .map(|(sim, r)| (sim, r.hypot(back_distance(&sim, src, dst, KEPT))))
            .collect();
        FitSearch { src, dst, tree, rms: template.rms, coarse_best: candidates[0].0, finalists }
    }

    /// The residual over every sample, relative to the template's size: how far carried seeds
    /// must keep from borders.
    fn residual(&self, sim: &Similarity) -> f64 {
        plane_residual(sim, self.src, self.dst, &self.tree) / self.rms
    }
}

/// Finalists this near the best (relative distance) count as tied.
const TIED: f64 = 0.01;

/// Of the `finalists` (fits of the target onto the template and their distances), the nearest
/// that keeps the frames' up directions together among those tied with the best, else the
/// nearest. Fits within a hair of the best are a front's near-symmetries (a front is nearly
/// symmetric up and down), which the distance decides by noise.
fn upright_among_tied(finalists: &[(Similarity, f64)], template: &FitFrame, target: &FitFrame) -> Option<Similarity> {
    let least = finalists.iter().map(|f| f.1).fold(f64::INFINITY, f64::min);
    let upright = |sim: &Similarity| match (target.up, template.up) {
        (Some(t), Some(s)) => (sim.rotation * t).dot(&s) > 0.0,
        _ => true,
    };
    let passed_over = |&(sim, distance): &(Similarity, f64)| !(distance <= least * (1.0 + TIED) && upright(&sim));
    finalists.iter().min_by(|a, b| passed_over(a).cmp(&passed_over(b)).then(a.1.total_cmp(&b.1))).map(|f| f.0)
}

/// RMS point-to-plane distance from the samples `src` moved by `sim` to the nearest of `dst`
/// (`tree` over them).
fn plane_residual(sim: &Similarity, src: &Samples, dst: &Samples, tree: &PointIndex) -> f64 {
    let sum: f64 = src.points.iter().map(|p| {
        let x = sim.rotation * p * sim.scale + sim.translation;
        let q = tree.nearest([x.x, x.y, x.z]);
        (x - dst.points[q]).dot(&dst.normals[q]).powi(2)
    }).sum();
    (sum / src.points.len().max(1) as f64).sqrt()
}

/// How far apart `target` moved by `sim` and `template` lie: the RMS of the distances from
/// each one's samples to the nearest of the other's (the template's nearest `KEPT`), relative
/// to the template's size.
pub fn fit_distance(sim: &Similarity, template: &FitFrame, target: &FitFrame) -> f64 {
    let (src, dst) = (&target.samples, &template.samples);
    let tree = PointIndex::new(&dst.points.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>());
    there_distance(sim, src, dst, &tree).hypot(back_distance(sim, src, dst, KEPT)) / template.rms
}

/// RMS distance from the samples `src` moved by `sim` to the nearest of `dst` (`tree` over them).
pub(super) fn there_distance(sim: &Similarity, src: &Samples, dst: &Samples, tree: &PointIndex) -> f64 {
    let sum: f64 = src.points.iter().map(|p| {
        let x = sim.rotation * p * sim.scale + sim.translation;
        (dst.points[tree.nearest([x.x, x.y, x.z])] - x).norm_squared()
    }).sum();
    (sum / src.points.len().max(1) as f64).sqrt()
}

/// RMS distance from the nearest share `keep` of the template's samples `dst` to the nearest of
/// the target's `src` moved by `sim`.
pub(super) fn back_distance(sim: &Similarity, src: &Samples, dst: &Samples, keep: f64) -> f64 {
    let moved: Vec<[f64; 3]> = src.points.iter().map(|p| sim.apply([p.x, p.y, p.z])).collect();
    let tree = PointIndex::new(&moved);
    let d: Vec<f64> = dst.points.iter().map(|q| (Vector3::from(moved[tree.nearest([q.x, q.y, q.z])]) - q).norm_squared()).collect();
    let limit = quantile(d.clone(), keep);
    let kept: Vec<f64> = d.into_iter().filter(|&x| x <= limit).collect();
    (kept.iter().sum::<f64>() / kept.len().max(1) as f64).sqrt()
}

/// Point-to-plane ICP from `start`, each step on the nearest share `KEPT` of the samples `src`;
/// returns the refined transform and the RMS residual over those.
pub(super) fn icp(start: Similarity, src: &Samples, dst: &Samples, tree: &PointIndex, iterations: usize) -> (Similarity, f64) {
    let mut sim = start;
    let mut residual = f64::INFINITY;
    for _ in 0..iterations {
        let mut ata = Matrix6::<f64>::zeros();
        let mut atb = Vector6::<f64>::zeros();
        let pairs: Vec<(Vector3<f64>, usize, f64)> = src.points.iter().map(|p| {
            let x = sim.rotation * p * sim.scale + sim.translation;
            let nearest = tree.nearest([x.x, x.y, x.z]);
            (x, nearest, (x - dst.points[nearest]).norm_squared())
        }).collect();
        let limit = quantile(pairs.iter().map(|t| t.2).collect(), KEPT);
        let mut sum = 0.0;
        let mut kept = 0usize;
        for &(x, nearest, d2) in &pairs {
            if d2 > limit { continue; }
            kept += 1;
            let (q, n) = (dst.points[nearest], dst.normals[nearest]);
            let r = (x - q).dot(&n);
            sum += r * r;
            let row = Vector6::new(x.cross(&n).x, x.cross(&n).y, x.cross(&n).z, n.x, n.y, n.z);
            ata += row * row.transpose();
            atb -= row * r;
        }
        residual = (sum / kept.max(1) as f64).sqrt();
        let Some(step) = (ata + Matrix6::identity() * 1e-12).cholesky().map(|c| c.solve(&atb)) else { break };
        let (w, t) = (Vector3::new(step[0], step[1], step[2]), Vector3::new(step[3], step[4], step[5]));
        let delta = small_rotation(w);
        sim = Similarity { scale: sim.scale, rotation: delta * sim.rotation, translation: delta * sim.translation + t };
        if w.norm() < 1e-7 && t.norm() < 1e-9 {
            break;
        }
    }
    (sim, residual)
}

/// The value below which a share `keep` of `values` lie (all of them at 1).
fn quantile(mut values: Vec<f64>, keep: f64) -> f64 {
    if keep >= 1.0 || values.is_empty() {
        return f64::INFINITY;
    }
    let k = ((values.len() as f64 * keep) as usize).min(values.len() - 1);
    *values.select_nth_unstable_by(k, |a, b| a.total_cmp(b)).1
}

/// The rotation by the small angle vector w, orthonormalised.
fn small_rotation(w: Vector3<f64>) -> Matrix3<f64> {
    let angle = w.norm();
    if angle < 1e-300 {
        return Matrix3::identity();
    }
    nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(w), angle).into_inner()
}
