use super::{align_frames, fit_distance, FitFrame, Similarity, MAX_SAMPLES};
use crate::mesh::{folded_temple_pieces, temple_pieces, TriMesh};
use crate::segment::Segmenter;

/// The fronts' own fit is taken only when it lays them this near (`fit_distance`): PSB fronts
/// on each other 0.08–0.16; the real frames' fronts, of other designs, 0.52–0.61, where the whole
/// frames' fit carried labels better (docs/transfer.md, "Temples opened flat").
const FRONTS_FIT: f64 = 0.25;
/// The fronts are fitted and compared from this many samples of each, a quarter of a whole
/// fit's: the second fit costs the transfer a quarter as much.
const FRONT_SAMPLES: usize = 1000;

/// A target's fit frames, found once for every template: of the whole frame and of its front
/// alone (`without_temples`).
pub struct TargetFit {
    whole: FitFrame,
    front: Option<FitFrame>,
}

impl TargetFit {
    /// The fit frames of `target` (a welded mesh) and of `front`, its `without_temples`.
    pub fn new(target: &TriMesh, front: Option<&TriMesh>) -> Self {
        TargetFit { whole: FitFrame::new(target, MAX_SAMPLES), front: front.map(|f| FitFrame::new(f, FRONT_SAMPLES)) }
    }
}

/// The similarity that brings the target of `fit` onto `template`'s welded mesh, and its
/// residual (`align_frames`): of the fit of the whole frames and the fit of their fronts alone
/// (`without_temples`), the fronts' when it lays them near (`FRONTS_FIT`) and nearer than the
/// whole fit does. Temples turn on their hinges and files hold them at any angle (PSB 46 and 47
/// open flat), and the whole fit then lays one frame's temples on the other's front; where the
/// poses agree, the temples tell front from back, which a front alone barely does.
pub fn align_fronts(template: &Segmenter, fit: &TargetFit) -> (Similarity, f64) {
    let whole = align_frames(&FitFrame::new(&template.mesh.welded.mesh, MAX_SAMPLES), &fit.whole);
    let (Some(front_s), Some(front_t)) = (without_temples(template), fit.front.as_ref()) else { return whole };
    let front_s = FitFrame::new(&front_s, FRONT_SAMPLES);
    let fronts = align_frames(&front_s, front_t);
    let distance = |sim: &Similarity| fit_distance(sim, &front_s, front_t);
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
