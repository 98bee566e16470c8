use crate::correspond::{align_frames, fit_distance, FitFrame, Similarity, MAX_SAMPLES};
use crate::mesh::{folded_temple_pieces, temple_pieces, temples_up, TriMesh};
use crate::segment::Segmenter;

/// The fronts' own fit is taken only when it lays them this near (`fit_distance`): PSB fronts
/// on each other 0.08–0.16; the real frames' fronts, of other designs, 0.52–0.61, where the whole
/// frames' fit carried labels better (docs/transfer.md, "Temples opened flat").
const FRONTS_FIT: f64 = 0.25;
/// The fronts are fitted and compared from this many samples of each, a quarter of a whole
/// fit's: the second fit costs the transfer a quarter as much.
const FRONT_SAMPLES: usize = 1000;

/// The similarity that brings `target`'s welded mesh onto `template`'s, and its residual
/// (`align_frames`): of the fit of the whole frames and the fit of their fronts alone
/// (`without_temples`), the fronts' when it lays them near (`FRONTS_FIT`) and nearer than the
/// whole fit does. Temples turn on their hinges and files hold them at any angle (PSB 46 and 47
/// open flat), and the whole fit then lays one frame's temples on the other's front; where the
/// poses agree, the temples tell front from back, which a front alone barely does.
pub fn align_fronts(template: &Segmenter, target: &Segmenter) -> (Similarity, f64) {
    let ((whole_s, front_s), (whole_t, front_t)) = (fit_frames(template), fit_frames(target));
    let whole = align_frames(whole_s, whole_t);
    let (Some(front_s), Some(front_t)) = (front_s, front_t) else { return whole };
    let fronts = align_frames(front_s, front_t);
    let distance = |sim: &Similarity| fit_distance(sim, front_s, front_t);
    let near = distance(&fronts.0);
    if near <= FRONTS_FIT && near < distance(&whole.0) { fronts } else { whole }
}

/// The fit frames of `s`'s whole welded mesh and of its front alone (`without_temples`), found
/// once per frame: a library's template meets every frame of a catalogue, and a target every
/// template.
pub(super) fn fit_frames(s: &Segmenter) -> &(FitFrame, Option<FitFrame>) {
    s.fit_frames(|s| {
        // The temples tell the whole frame's up and its front's.
        let up = temples_up(&s.mesh, &s.areas);
        (FitFrame::new(&s.mesh.welded.mesh, MAX_SAMPLES, up), without_temples(s).map(|f| FitFrame::new(&f, FRONT_SAMPLES, up)))
    })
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
