use super::front_width::front_width;
use super::hanging_pieces::with_hanging_pieces;
use super::principal_spreads::principal_spreads;
use super::{front_view, LoadedMesh};
use nalgebra::Vector3;

/// A temple is thin: its second principal spread at most this share of its first (folded on
/// the shared real frames, 0.10–0.13) ...
const MOST_ASPECT: f64 = 0.25;
/// ... folded, it runs across the frame, or within 37° of that: |cos| of its long axis with the
/// front view's width at least this (0.96–0.98; the pieces `temple_pieces` takes for open
/// temples lie within 60° of the depth, so every angle between is one or the other) ...
const LEAST_ACROSS: f64 = 0.8;
/// ... nearly its whole width: 4 × its first spread at least this share of it (0.94–1.10; the
/// eyeglasses' rims, thin pieces across the front, 0.53) ...
const LEAST_LENGTH: f64 = 0.8;
/// ... and lies apart from the front: its mean depth at least this share of the width from
/// that of the rest (0.09–0.22), where a brow bar lies in the front.
const LEAST_APART: f64 = 0.05;
/// A piece holding more than this share of the surface is no temple.
const MOST_SHARE: f64 = 0.5;

/// #P connected pieces of `mesh` (its `face_pieces`; `areas`: #F welded faces): whether each is
/// a temple folded behind the front — long and thin, running across nearly the frame's whole
/// width, apart in depth from the other pieces — with the pieces hanging on such a temple alone
/// (`with_hanging_pieces`: its tips). The depth's sign is not read: a folded frame's front view
/// may face either way. All false on a frame whose temples are open.
pub fn folded_temple_pieces(mesh: &LoadedMesh, areas: &[f64]) -> Vec<bool> {
    let m = &mesh.welded.mesh;
    let view = front_view(m);
    let centroids = m.centroids();
    let (width, across, depth) = (front_width(mesh, &view, areas, &centroids), view.row(0).transpose(), view.row(2).transpose());
    let total: f64 = areas.iter().sum();
    let faces = mesh.piece_faces();
    let shaped: Vec<bool> = faces
        .iter()
        .map(|fs| {
            let s = principal_spreads(fs, areas, &centroids);
            let share = fs.iter().map(|&f| areas[f]).sum::<f64>() / total.max(f64::MIN_POSITIVE);
            share <= MOST_SHARE && width > 0.0 && s.aspect() <= MOST_ASPECT && s.axes[0].dot(&across).abs() >= LEAST_ACROSS && 4.0 * s.spread[0] >= LEAST_LENGTH * width
        })
        .collect();
    let depth_of = |fs: &mut dyn Iterator<Item = &usize>| {
        let (moment, area) = fs.fold((0.0, 0.0), |(m, a), &f| (m + Vector3::from(centroids[f]).dot(&depth) * areas[f], a + areas[f]));
        moment / area.max(f64::MIN_POSITIVE)
    };
    let front = depth_of(&mut (0..faces.len()).filter(|&k| !shaped[k]).flat_map(|k| faces[k].iter()));
    let folded: Vec<bool> = (0..faces.len()).map(|k| shaped[k] && (depth_of(&mut faces[k].iter()) - front).abs() >= LEAST_APART * width).collect();
    with_hanging_pieces(mesh, &folded)
}
