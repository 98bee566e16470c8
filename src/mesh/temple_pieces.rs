use super::front_width::front_width;
use super::principal_spreads::{principal_spreads, Spreads};
use super::{front_view, LoadedMesh};
use nalgebra::Vector3;

/// A temple is thin: its second principal spread at most this share of its first (the shared
/// real frames' temples 0.11–0.13; their fronts, lenses and hinges 0.33 and over) ...
const MOST_ASPECT: f64 = 0.25;
/// ... runs from front to back, or as far as 60° from that: |cos| of its long axis with the
/// front view's depth at least this (temples 0.97–0.99, turned 45° inward 0.65–0.73; fronts and
/// lenses 0.25 and under, thin pieces across the front 0.05). Turned further in, a temple is
/// folded (`folded_temple_pieces`) ...
const LEAST_ALONG: f64 = 0.5;
/// ... and is long: 4 × its first spread at least this share of the front's width (temples
/// 0.94–1.19; temple tips, pieces of their own, 0.40; docs/transfer.md, "Temple pieces").
const LEAST_LENGTH: f64 = 0.6;
/// A piece holding more than this share of the surface is no temple (a frame in one piece).
const MOST_SHARE: f64 = 0.5;

/// #P connected pieces of `mesh` (its `face_pieces`; `areas`: #F welded faces): whether each is
/// shaped and placed as a temple — long and thin, running from the front backwards or up to 60°
/// from that, at most half the surface. Temples folded across the front are not.
pub fn temple_pieces(mesh: &LoadedMesh, areas: &[f64]) -> Vec<bool> {
    let m = &mesh.welded.mesh;
    let view = front_view(m);
    let centroids = m.centroids();
    let (width, depth) = (front_width(mesh, &view, areas, &centroids), view.row(2).transpose());
    let total: f64 = areas.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    mesh.piece_faces()
        .iter()
        .map(|fs| {
            let s = principal_spreads(fs, areas, &centroids);
            let share = fs.iter().map(|&f| areas[f]).sum::<f64>() / total;
            width > 0.0 && shaped_as_open_temple(&s, share, &depth) && 4.0 * s.spread[0] >= LEAST_LENGTH * width
        })
        .collect()
}

/// Whether a piece of these principal spreads, holding `share` of the surface, is thin and runs
/// within 60° of the front view's `depth`, as an open temple (of any length).
pub(crate) fn shaped_as_open_temple(s: &Spreads, share: f64, depth: &Vector3<f64>) -> bool {
    share <= MOST_SHARE && s.aspect() <= MOST_ASPECT && s.axes[0].dot(depth).abs() >= LEAST_ALONG
}
