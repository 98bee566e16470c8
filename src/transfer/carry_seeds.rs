use super::Similarity;
use crate::evaluate::simulate_seeds;
use crate::segment::{SegmentError, Segmenter};
use crate::features::abs_eigenfunctions;
use crate::mesh::PointIndex;

/// How a template seed finds its face on the target.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TransferRule {
    /// The target face whose centroid is nearest (after alignment).
    Nearest,
    /// Among the `EIGEN_CANDIDATES` nearest, the face whose first 3 |φ| features match best.
    Eigen,
    /// Every target face copies the label of the nearest template face after alignment.
    Copy,
    /// A functional map between the spectra: labels carried point by point, then made coherent
    /// on the target by the default method from seeds where they are clear.
    Fmap,
    /// Copied after alignment, then, as `Fmap`, seeds where clear and the default method: for
    /// frames in many pieces, where a spectrum is one per piece.
    Aligned,
    /// `Fmap` when the template and the target are each mostly one piece, else `Aligned`.
    Auto,
}

pub const EIGEN_CANDIDATES: usize = 150;

impl TransferRule {
    pub const ALL: [TransferRule; 6] = [TransferRule::Auto, TransferRule::Fmap, TransferRule::Aligned, TransferRule::Copy, TransferRule::Nearest, TransferRule::Eigen];

    pub fn name(self) -> &'static str {
        match self {
            TransferRule::Nearest => "nearest",
            TransferRule::Eigen => "eigen",
            TransferRule::Copy => "copy",
            TransferRule::Fmap => "fmap",
            TransferRule::Aligned => "aligned",
            TransferRule::Auto => "auto",
        }
    }
}

impl std::str::FromStr for TransferRule {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        TransferRule::ALL.into_iter().find(|r| r.name() == s).ok_or_else(|| format!("unknown transfer rule '{s}' (auto, fmap, aligned, copy, nearest, eigen)"))
    }
}

/// Seeds for `target` (welded face, label) from a labelled `template` (`labels`: #F of the
/// template's welded faces), given `alignment` (the similarity bringing the target onto the
/// template and its relative residual, from `align_fronts`): seeds are placed on the template as a
/// careful user would (10 per label, 3 on borders) and carried across.
pub fn transfer_seeds(template: &Segmenter, labels: &[u32], target: &Segmenter, alignment: (Similarity, f64), rule: TransferRule) -> Result<Vec<(usize, u32)>, SegmentError> {
    let (sim, residual) = alignment;
    let moved: Vec<[f64; 3]> = target.mesh.welded.mesh.centroids().into_iter().map(|c| sim.apply(c)).collect();
    let tree = PointIndex::new(&moved);
    let template_seeds = simulate_seeds(&template.mesh.welded.mesh, &template.graph, labels, 10, 3);
    let centroids = template.mesh.welded.mesh.centroids();
    let features = match rule {
        TransferRule::Eigen => Some((abs_eigenfunctions(&template.mesh.welded.mesh, template.spectrum()?), abs_eigenfunctions(&target.mesh.welded.mesh, target.spectrum()?))),
        _ => None,
    };
    let mapped: Vec<(usize, u32)> = template_seeds
        .iter()
        .map(|&(f, label)| {
            let face = match &features {
                None => tree.nearest(centroids[f]),
                Some((from, to)) => {
                    let matching = |g: usize| (1..4.min(from.ncols())).map(|i| (from[(f, i)] - to[(g, i)]).powi(2)).sum::<f64>();
                    tree.nearest_k(centroids[f], EIGEN_CANDIDATES)
                        .into_iter()
                        .min_by(|&a, &b| matching(a).total_cmp(&matching(b)).then(a.cmp(&b)))
                        .unwrap_or(0)
                }
            };
            (face, label)
        })
        .collect();
    let margin = UNCERTAINTY_MARGIN * residual * rms_radius(&centroids);
    Ok(keep_unambiguous(mapped, &moved, &centroids, labels, margin))
}

/// How many alignment residuals a carried seed must stay clear of the template's borders.
const UNCERTAINTY_MARGIN: f64 = 2.0;
const BORDER_SEARCH: usize = 64;

/// Frames of other proportions never align exactly, so a seed placed on a template border can
/// land across the target's border. Keeps the seeds whose aligned position is farther than
/// `margin` from any template face of another label — but every seed of a label that would
/// otherwise lose them all.
fn keep_unambiguous(mapped: Vec<(usize, u32)>, moved: &[[f64; 3]], template_centroids: &[[f64; 3]], labels: &[u32], margin: f64) -> Vec<(usize, u32)> {
    let tree = PointIndex::new(template_centroids);
    let agrees = |&(g, l): &(usize, u32)| {
        tree.nearest_k(moved[g], BORDER_SEARCH)
            .iter()
            .filter(|&&n| labels[n] != l)
            .all(|&n| crate::mesh::trimesh::norm(crate::mesh::trimesh::sub(template_centroids[n], moved[g])) > margin)
    };
    let kept: Vec<(usize, u32)> = mapped.iter().copied().filter(agrees).collect();
    let mut out = kept.clone();
    for label in mapped.iter().map(|s| s.1).collect::<std::collections::BTreeSet<_>>() {
        if !kept.iter().any(|s| s.1 == label) {
            out.extend(mapped.iter().filter(|s| s.1 == label));
        }
    }
    out
}

fn rms_radius(points: &[[f64; 3]]) -> f64 {
    let n = points.len().max(1) as f64;
    let c: [f64; 3] = std::array::from_fn(|k| points.iter().map(|p| p[k]).sum::<f64>() / n);
    (points.iter().map(|p| (0..3).map(|k| (p[k] - c[k]).powi(2)).sum::<f64>()).sum::<f64>() / n).sqrt()
}
