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
/// shaped and placed as a temple — long and thin, at most half the surface, running from the
/// front backwards or up to 60° from that, or lying wholly beside the front (`opened_out`).
/// Temples folded across the front are not.
pub fn temple_pieces(mesh: &LoadedMesh, areas: &[f64]) -> Vec<bool> {
    let m = &mesh.welded.mesh;
    let view = front_view(m);
    let centroids = m.centroids();
    let (width, depth) = (front_width(mesh, &view, areas, &centroids), view.row(2).transpose());
    let total: f64 = areas.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let pieces: Vec<(Spreads, f64)> = mesh.piece_faces().iter().map(|fs| (principal_spreads(fs, areas, &centroids), fs.iter().map(|&f| areas[f]).sum::<f64>() / total)).collect();
    let span = bulky_span(&pieces, &view.row(0).transpose());
    pieces
        .iter()
        .map(|(s, share)| {
            let open = width > 0.0 && shaped_as_open_temple(s, *share, &depth) && 4.0 * s.spread[0] >= LEAST_LENGTH * width;
            open || span.is_some_and(|span| opened_out(s, *share, &view.row(0).transpose(), span))
        })
        .collect()
}

/// Whether a thin piece of these spreads and `share` of the surface lies wholly beside the
/// bulky pieces' `span` along the view's `across` and is long beside it: a temple opened flat or
/// raised, whose direction the depth test cannot see (PSB 46, 47).
fn opened_out(s: &Spreads, share: f64, across: &Vector3<f64>, (lo, hi): (f64, f64)) -> bool {
    let (x, reach, overlap) = (s.mean.dot(across), half_extent(s, across), TOUCHING * (hi - lo));
    let beside = (x > hi && x - reach >= hi - overlap) || (x < lo && x + reach <= lo + overlap);
    share <= MOST_SHARE && s.aspect() <= MOST_ASPECT && beside && 4.0 * s.spread[0] >= LEAST_LENGTH * (hi - lo)
}

/// A piece beside the front may reach this share of the front's width back over it (at its
/// hinge end).
const TOUCHING: f64 = 0.1;

/// The extent along `across` of the pieces that are not thin (fronts, lenses, rims): from their
/// centres ± `half_extent`. `None` when every piece is thin.
fn bulky_span(pieces: &[(Spreads, f64)], across: &Vector3<f64>) -> Option<(f64, f64)> {
    let spans = pieces.iter().filter(|(s, _)| s.aspect() > MOST_ASPECT).map(|(s, _)| {
        let (x, half) = (s.mean.dot(across), half_extent(s, across));
        (x - half, x + half)
    });
    spans.reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)))
}

/// √3 × a piece's spread along `across`: half its extent that way were it a uniform strip.
fn half_extent(s: &Spreads, across: &Vector3<f64>) -> f64 {
    3f64.sqrt() * (0..3).map(|i| (s.spread[i] * s.axes[i].dot(across)).powi(2)).sum::<f64>().sqrt()
}

/// Whether a piece of these principal spreads, holding `share` of the surface, is thin and runs
/// within 60° of the front view's `depth`, as an open temple (of any length).
pub(crate) fn shaped_as_open_temple(s: &Spreads, share: f64, depth: &Vector3<f64>) -> bool {
    share <= MOST_SHARE && s.aspect() <= MOST_ASPECT && s.axes[0].dot(depth).abs() >= LEAST_ALONG
}
