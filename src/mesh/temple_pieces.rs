use super::principal_spreads::principal_spreads;
use super::front_view::width_across;
use super::{front_view, LoadedMesh};

/// A temple is thin: its second principal spread at most this share of its first (the shared
/// real frames' temples 0.11–0.13; their fronts, lenses and hinges 0.33 and over) ...
const MOST_ASPECT: f64 = 0.25;
/// ... runs from front to back, or as far as 60° from that: |cos| of its long axis with the
/// front view's depth at least this (temples 0.97–0.99, turned 45° inward 0.65–0.73; fronts and
/// lenses 0.25 and under, thin pieces across the front 0.05). Turned further in, a temple is
/// folded (`folded_temple_pieces`) ...
const LEAST_ALONG: f64 = 0.5;
/// ... and is long: 4 × its first spread at least this share of the frame's width (temples
/// 0.94–1.19; temple tips, pieces of their own, 0.40; docs/transfer.md, "Temple pieces").
const LEAST_LENGTH: f64 = 0.6;
/// A piece holding more than this share of the surface is no temple (a frame in one piece).
const MOST_SHARE: f64 = 0.5;

/// #P connected pieces of `mesh` (its `face_pieces`; `areas`: #F welded faces): whether each is
/// shaped and placed as a temple — long and thin, running from the front backwards, at most
/// half the surface. Temples folded across the front are not.
pub fn temple_pieces(mesh: &LoadedMesh, areas: &[f64]) -> Vec<bool> {
    let m = &mesh.welded.mesh;
    let view = front_view(m);
    let (width, depth) = (width_across(m, &view), view.row(2).transpose());
    let centroids = m.centroids();
    let total: f64 = areas.iter().sum();
    let mut faces = vec![Vec::new(); mesh.topology.components];
    for (f, piece) in mesh.face_pieces().into_iter().enumerate() {
        faces[piece].push(f);
    }
    faces
        .iter()
        .map(|fs| {
            let s = principal_spreads(fs, areas, &centroids);
            let share = fs.iter().map(|&f| areas[f]).sum::<f64>() / total.max(f64::MIN_POSITIVE);
            share <= MOST_SHARE
                && width > 0.0 && s.aspect() <= MOST_ASPECT && s.axes[0].dot(&depth).abs() >= LEAST_ALONG && 4.0 * s.spread[0] >= LEAST_LENGTH * width
        })
        .collect()
}
