use super::arm_pieces::most;
use super::small_parts_of_pieces::piece_label_areas;
use super::small_piece_labels::WHOLLY;
use super::Template;
use crate::mesh::piece_sizes;
use crate::segment::Segmenter;

/// Only pieces this small may be unmatched (sizes as `piece_sizes`, on the shared real and the
/// generated frames: nose pads 0.02–0.05, hinges and screws 0.003–0.04, end pieces 0.03–0.10,
/// a generated temple's wire 0.13) ...
const SMALL: f64 = 0.1;
/// ... and only when this many times smaller than every template piece drawn as their label.
const SMALLER: f64 = 2.0;

/// #P flags over `target`'s pieces: the small ones labelled (`labels`, #F; lenses, `lenses`
/// #F, aside) as a label that no template draws on a piece nearly as small — a frame's nose
/// pads or hinges carried as the front of a template that has none. Labels no template draws
/// as a whole piece (frames in one piece) flag nothing.
pub fn unmatched_pieces(templates: &[Template], classes: usize, target: &Segmenter, lenses: &[bool], labels: &[u32]) -> Vec<bool> {
    let mut smallest = vec![f64::INFINITY; classes];
    for t in templates {
        let held = piece_label_areas(t.segmenter, &vec![false; t.segmenter.areas.len()], t.labels, classes);
        for (row, size) in held.row_iter().zip(piece_sizes(&t.segmenter.mesh)) {
            if let Some(c) = (0..classes).find(|&c| row[c] > 0.0 && row[c] >= WHOLLY * row.sum()) {
                smallest[c] = smallest[c].min(size);
            }
        }
    }
    let held = piece_label_areas(target, lenses, labels, classes);
    held.row_iter()
        .zip(piece_sizes(&target.mesh))
        .map(|(row, size)| {
            let held: Vec<f64> = row.iter().copied().collect();
            size <= SMALL && most(&held, &|_| true).is_some_and(|c| SMALLER * size < smallest[c as usize])
        })
        .collect()
}
