use super::{crease_distance_within, CreaseSteps, FaceGraph};

/// The faces (face, label) farther than `width` from every border of `labels` (#F), measured
/// between centroids along the surface: what a first segmentation has settled, leaving a band
/// of that half-width around each border to decide again. `surface`: `graph`'s steps with no
/// crease detour.
pub fn outside_border_band(graph: &FaceGraph, surface: &CreaseSteps, labels: &[u32], width: f64) -> Vec<(usize, u32)> {
    let on_border = |f: usize| graph.neighbours[f].iter().any(|&(g, _)| labels[g as usize] != labels[f]);
    let border: Vec<usize> = (0..labels.len()).filter(|&f| on_border(f)).collect();
    let distance = crease_distance_within(surface, &border, width);
    (0..labels.len()).filter(|&f| distance[f] >= width).map(|f| (f, labels[f])).collect()
}
