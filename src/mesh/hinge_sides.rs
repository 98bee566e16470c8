use super::principal_spreads::principal_spreads;
use super::{front_view, LoadedMesh};
use nalgebra::Vector3;

/// A piece whose centroid lies at most this share of the temples' length behind their front
/// ends is ahead of the hinges. The shared real frames' end pieces (the front's hinge blocks)
/// lie at −0.007 and +0.002, their fronts, lenses and nose pads at +0.06 and more, the nearest
/// piece of a temple at −0.09 (docs/transfer.md, "Nothing ahead of a hinge is temple").
const AHEAD_MARGIN: f64 = 0.03;
/// A piece whose centroid lies more than this share of the temples' length behind their front
/// ends is behind the hinges: the shared frames' temple tips at −0.75, the hinges' own small
/// parts no further than −0.11.
const BEHIND_DEPTH: f64 = 0.25;

/// Where a connected piece lies against a frame's temples.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HingeSide {
    /// One of the temples.
    Temple,
    /// In the front: ahead of the temples' hinges.
    Ahead,
    /// Along the temples, well behind their hinges (a temple tip modelled apart).
    Behind,
    /// About the hinges, or no temple was found.
    Between,
}

/// #P connected pieces of `mesh` (its `face_pieces`; `areas`: #F welded faces), given which
/// are temples (`temple`, #P, from `temple_pieces`): where each lies along the front view's
/// depth against the temples' front ends (their hinges). A temple starts at its hinge, so
/// nothing ahead of one is temple and nothing well behind is front. All `Between` when no
/// piece is a temple.
pub fn hinge_sides(mesh: &LoadedMesh, areas: &[f64], temple: &[bool]) -> Vec<HingeSide> {
    if !temple.contains(&true) {
        return vec![HingeSide::Between; temple.len()];
    }
    let depth = front_view(&mesh.welded.mesh).row(2).transpose();
    let along: Vec<f64> = mesh.welded.mesh.centroids().iter().map(|&c| Vector3::from(c).dot(&depth)).collect();
    let mut area = vec![0.0; temple.len()];
    let mut moment = vec![0.0; temple.len()];
    let mut span = vec![(f64::MAX, f64::MIN); temple.len()];
    for (f, k) in mesh.face_pieces().into_iter().enumerate() {
        area[k] += areas[f];
        moment[k] += areas[f] * along[f];
        span[k] = (span[k].0.min(along[f]), span[k].1.max(along[f]));
    }
    let temples = || (0..temple.len()).filter(|&k| temple[k]);
    let hinge = temples().map(|k| span[k].1).fold(f64::MAX, f64::min);
    let length = temples().map(|k| span[k].1 - span[k].0).fold(0.0, f64::max);
    // Temples opened flat or raised (PSB 46, 47) run beside the front: nothing lies behind them.
    let reach_back = length >= OPEN_REACH * temple_length(mesh, areas, temple);
    (0..temple.len())
        .map(|k| match moment[k] / area[k].max(f64::MIN_POSITIVE) {
            _ if temple[k] => HingeSide::Temple,
            _ if area[k] <= 0.0 => HingeSide::Between,
            d if d >= hinge - AHEAD_MARGIN * length => HingeSide::Ahead,
            d if reach_back && d < hinge - BEHIND_DEPTH * length => HingeSide::Behind,
            _ => HingeSide::Between,
        })
        .collect()
}

/// Temples reaching back along the depth at least this share of their own length are open
/// behind the front (turned 60° out they reach back half their length).
const OPEN_REACH: f64 = 0.4;

/// The longest temple's length: √12 × its first principal spread (a uniform strip's).
fn temple_length(mesh: &LoadedMesh, areas: &[f64], temple: &[bool]) -> f64 {
    let centroids = mesh.welded.mesh.centroids();
    mesh.piece_faces()
        .iter()
        .enumerate()
        .filter(|&(k, _)| temple[k])
        .map(|(_, faces)| 12f64.sqrt() * principal_spreads(faces, areas, &centroids).spread[0])
        .fold(0.0, f64::max)
}
