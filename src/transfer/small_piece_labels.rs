use super::small_parts_of_pieces::piece_label_areas;
use super::Template;
use crate::mesh::{BoundingBox, LoadedMesh};
use crate::segment::Segmenter;
use nalgebra::{DMatrix, DVector};

/// A label drawn only as pieces of its own no longer than this share of the frame's diagonal
/// (the eyeglasses' nose pads with their arms 0.06, the plastic sunglasses' hinges and screws
/// 0.03; a rim 0.3, a temple 0.6) ...
const SMALL_PIECE: f64 = 0.1;
/// ... is carried onto no target piece longer than this many times the longest of them.
const LONGER: f64 = 2.0;
/// A piece is drawn as a label when the label holds this share of its area.
pub(super) const WHOLLY: f64 = 0.9;

/// K (`classes`): for each label that every template drawing it draws only as small pieces of
/// its own (nose pads, screws), the longest a target piece carried as it may be, as a share of
/// the target's diagonal; `None` for any other label.
pub fn small_piece_labels(templates: &[Template], classes: usize) -> Vec<Option<f64>> {
    let mut longest = vec![Some(0.0_f64); classes];
    for t in templates {
        let s = t.segmenter;
        let held = piece_label_areas(s, &vec![false; s.areas.len()], t.labels, classes);
        let extents = piece_extents(&s.mesh);
        for (piece, row) in held.row_iter().enumerate() {
            let total = row.sum();
            for c in (0..classes).filter(|&c| row[c] > 0.0) {
                let small = row[c] >= WHOLLY * total && extents[piece] <= SMALL_PIECE;
                longest[c] = longest[c].filter(|_| small).map(|l| l.max(extents[piece]));
            }
        }
    }
    longest.into_iter().map(|l| l.filter(|&l| l > 0.0).map(|l| LONGER * l)).collect()
}

/// Takes, in `p` (#F×K, rows scaled back to sum 1), each label with a bound in `longest` (K,
/// from `small_piece_labels`) off the faces of every target piece longer than it, lenses
/// (`lenses`, #F) aside: a browline's lower wire nearest the eyeglasses' nose pads is no nose
/// pad. A face carried as nothing else takes what the rest of its piece is carried as; a piece
/// carried as nothing else keeps what it was carried as.
pub fn drop_small_piece_labels(target: &Segmenter, lenses: &[bool], longest: &[Option<f64>], p: &mut DMatrix<f64>) {
    if longest.iter().all(Option::is_none) {
        return;
    }
    let extents = piece_extents(&target.mesh);
    for (piece, faces) in target.mesh.piece_faces().into_iter().enumerate() {
        let drop: Vec<usize> = (0..longest.len()).filter(|&c| longest[c].is_some_and(|l| extents[piece] > l)).collect();
        let faces: Vec<usize> = faces.into_iter().filter(|&f| !lenses[f]).collect();
        let mut rest = DVector::zeros(longest.len());
        faces.iter().for_each(|&f| rest += p.row(f).transpose() * target.areas[f]);
        drop.iter().for_each(|&c| rest[c] = 0.0);
        let kept = rest.sum();
        if drop.is_empty() || kept == 0.0 {
            continue;
        }
        for &f in &faces {
            drop.iter().for_each(|&c| p[(f, c)] = 0.0);
            let sum = p.row(f).sum();
            let row = if sum > 0.0 { p.row(f) / sum } else { rest.transpose() / kept };
            p.set_row(f, &row);
        }
    }
}

/// #P: each connected piece's bounding-box diagonal, as a share of the whole mesh's.
fn piece_extents(mesh: &LoadedMesh) -> Vec<f64> {
    let positions = &mesh.welded.mesh.positions;
    let whole = BoundingBox::of(positions).map_or(0.0, |b| b.diagonal()).max(f64::MIN_POSITIVE);
    let mut points = vec![Vec::new(); mesh.topology.components];
    for (v, &piece) in mesh.topology.vertex_component.iter().enumerate() {
        points[piece as usize].push(positions[v]);
    }
    points.iter().map(|p| BoundingBox::of(p).map_or(0.0, |b| b.diagonal()) / whole).collect()
}
