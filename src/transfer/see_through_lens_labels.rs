use crate::mesh::see_through_faces;
use crate::segment::Segmenter;

/// A label lies on lenses when this share of its area does.
const ON_LENSES: f64 = 0.9;

/// K flags, K = `classes`: whether each label of the template (`s`, #F welded-face `labels`)
/// lies for `ON_LENSES` of its area on lenses (`lenses`, #F: `lens_faces`) that its file draws
/// see-through: a lens's own label. A front found to hold opaque lenses by their shape may be
/// labelled front on them (PSB 46 split from its temples: its front is nearly all lens-shaped
/// plate), and is no lens's label.
pub fn see_through_lens_labels(s: &Segmenter, labels: &[u32], lenses: &[bool], classes: usize) -> Vec<bool> {
    let see_through = see_through_faces(&s.mesh.parts, s.mesh.welded.input_face.iter().map(|&f| f as usize));
    let (mut on_lens, mut total) = (vec![0.0; classes], vec![0.0; classes]);
    for f in (0..labels.len()).filter(|&f| (labels[f] as usize) < classes) {
        total[labels[f] as usize] += s.areas[f];
        on_lens[labels[f] as usize] += if lenses[f] && see_through[f] { s.areas[f] } else { 0.0 };
    }
    (0..classes).map(|l| total[l] > 0.0 && on_lens[l] >= ON_LENSES * total[l]).collect()
}
