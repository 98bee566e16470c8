use super::filled_share::filled_share;
use super::principal_spreads::principal_spreads;
use super::front_width::front_width;
use super::{front_view, LoadedMesh};
use nalgebra::Vector3;

/// The shape of an opaque lens, told from everything else on the shared real frames (their
/// see-through marks cleared; docs/transfer.md, "Opaque lenses"). Round or oval: second
/// principal spread over the first at least this (lenses 0.61–0.85; a shield across both eyes
/// cannot be told from a front, so is not sought) ...
const LEAST_ASPECT: f64 = 0.4;
/// ... a sheet: third spread over the first at most this (lenses 0.04–0.08; nose pads, hinges
/// and screws 0.13–0.43) ...
const MOST_THINNESS: f64 = 0.15;
/// ... facing the viewer: |cos| of its thin axis with the front view's depth (lenses 0.98–0.99,
/// nose pads 0.15–0.6) ...
const LEAST_FACING: f64 = 0.8;
/// ... a fifth to two thirds of the front's width (`front_width`) (4 × its first spread; lenses
/// 0.34–0.47, pads and screws under 0.12, fronts 0.9 and over) ...
const WIDTH_SHARE: std::ops::RangeInclusive<f64> = 0.2..=0.7;
/// ... and filled, not a ring: the share of its hull it covers (lenses 1.0, rims 0.08–0.45).
const LEAST_FILLED: f64 = 0.9;

/// What a region of a frame is measured against to tell whether it is a lens.
pub(crate) struct OpaqueLens<'a> {
    mesh: &'a LoadedMesh,
    areas: &'a [f64],
    centroids: &'a [[f64; 3]],
    /// The front view's depth axis.
    depth: Vector3<f64>,
    /// The frame's width along the front view's x.
    width: f64,
}

impl<'a> OpaqueLens<'a> {
    /// For `mesh`, with its #F welded faces' `areas` and `centroids`.
    pub fn new(mesh: &'a LoadedMesh, areas: &'a [f64], centroids: &'a [[f64; 3]]) -> Self {
        let view = front_view(&mesh.welded.mesh);
        let width = front_width(mesh, &view, areas, centroids);
        OpaqueLens { mesh, areas, centroids, depth: view.row(2).transpose(), width }
    }

    /// Whether the welded faces `region` are shaped and placed as a lens.
    pub fn is_lens(&self, region: &[usize]) -> bool {
        let s = principal_spreads(region, self.areas, self.centroids);
        s.aspect() >= LEAST_ASPECT
            && s.thinness() <= MOST_THINNESS
            && s.axes[2].dot(&self.depth).abs() >= LEAST_FACING
            && self.width > 0.0
            && WIDTH_SHARE.contains(&(4.0 * s.spread[0] / self.width))
            && filled_share(&self.mesh.welded.mesh, region, &s) >= LEAST_FILLED
    }
}
