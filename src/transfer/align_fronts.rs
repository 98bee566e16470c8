use super::{align, align_sampled, fit_distance, Similarity};
use crate::mesh::{folded_temple_pieces, temple_pieces, TriMesh};
use crate::segment::Segmenter;

/// The fronts' own fit is taken only when it lays them this near (`fit_distance`): PSB fronts
/// on each other 0.08–0.16; the real frames' fronts, of other designs, 0.52–0.61, where the whole
/// frames' fit carried labels better (docs/transfer.md, "Temples opened flat").
const FRONTS_FIT: f64 = 0.25;
/// The fronts are fitted and compared from this many samples of each, a quarter of a whole
/// fit's: the second fit costs the transfer a quarter as much.
const FRONT_SAMPLES: usize = 1000;

/// The similarity that brings `target` (a welded mesh) onto `template`'s, and its residual
/// (`align`): of the fit of the whole frames and the fit of their fronts alone
/// (`without_temples`), the fronts' when it lays them near (`FRONTS_FIT`) and nearer than the
/// whole fit does. Temples turn on their hinges and files hold them at any angle (PSB 46 and 47
/// open flat), and the whole fit then lays one frame's temples on the other's front; where the
/// poses agree, the temples tell front from back, which a front alone barely does.
/// `target_front`: `without_temples` of the target, found once for every template.
pub fn align_fronts(template: &Segmenter, target: &TriMesh, target_front: Option<&TriMesh>) -> (Similarity, f64) {
    let whole = align(&template.mesh.welded.mesh, target);
    let (Some(front_s), Some(front_t)) = (without_temples(template), target_front) else { return whole };
    let fronts = align_sampled(&front_s, front_t, FRONT_SAMPLES);
    let distance = |sim: &Similarity| fit_distance(sim, &front_s, front_t, FRONT_SAMPLES);
    let near = distance(&fronts.0);
    if near <= FRONTS_FIT && near < distance(&whole.0) { fronts } else { whole }
}

/// The faces of `s`'s welded mesh (#V×3 positions kept) but those of its pieces shaped as
/// temples, open or folded (`temple_pieces`, `folded_temple_pieces`); `None` when no piece is a
/// temple or nothing else is left.
pub fn without_temples(s: &Segmenter) -> Option<TriMesh> {
    let mesh = &s.mesh.welded.mesh;
    let (open, folded) = (temple_pieces(&s.mesh, &s.areas), folded_temple_pieces(&s.mesh, &s.areas));
    let piece = s.mesh.face_pieces();
    let faces: Vec<[u32; 3]> = (0..piece.len()).filter(|&f| !open[piece[f]] && !folded[piece[f]]).map(|f| mesh.faces[f]).collect();
    (!faces.is_empty() && faces.len() < piece.len()).then(|| TriMesh { positions: mesh.positions.clone(), faces })
}
