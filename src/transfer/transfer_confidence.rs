use crate::segment::{crease_distance_within, CreaseSteps, FaceGraph};
use nalgebra::DMatrix;

/// #F confidence in [0, 1] of `labels` (#F) given carried label probabilities `p` (#F×K): the
/// probability carried for each face's final label, averaged with its neighbours' twice (a lone
/// face in an uncertain patch is not trusted), and lowered near a border, within
/// `BORDER_BAND`·√area: templates and targets differ most in where their parts meet, so most
/// wrong faces lie there; but not a lens's edge (`lenses`: #F from `lens_faces`, or empty),
/// which the file draws. `surface`: the graph's steps with no crease detour; `areas`: #F.
pub fn transfer_confidence(graph: &FaceGraph, surface: &CreaseSteps, areas: &[f64], lenses: &[bool], p: &DMatrix<f64>, labels: &[u32]) -> Vec<f64> {
    let mut c: Vec<f64> = (0..labels.len()).map(|f| p[(f, labels[f] as usize)].clamp(0.0, 1.0)).collect();
    for _ in 0..SMOOTHING_ROUNDS {
        c = (0..c.len())
            .map(|f| {
                let ns = &graph.neighbours[f];
                (c[f] + ns.iter().map(|&(g, _)| c[g as usize]).sum::<f64>()) / (1 + ns.len()) as f64
            })
            .collect();
    }
    let lens = |f: usize| lenses.get(f).copied().unwrap_or(false);
    let across = |f: usize, g: usize| labels[g] != labels[f] && lens(g) == lens(f);
    let border: Vec<usize> = (0..labels.len()).filter(|&f| graph.neighbours[f].iter().any(|&(g, _)| across(f, g as usize))).collect();
    let width = BORDER_BAND * areas.iter().sum::<f64>().sqrt();
    // Confidence is at most 1, so only faces nearer than `width` to a border are lowered.
    let distance = crease_distance_within(surface, &border, width);
    (0..c.len()).map(|f| c[f].min(distance[f] / width)).collect()
}

const SMOOTHING_ROUNDS: usize = 2;
/// Half-width of the band of lowered confidence around borders, as a share of √(surface area)
/// (docs/transfer.md: at 0.05 the faces below 0.5 hold 56 % of the errors on 5 % of the surface).
const BORDER_BAND: f64 = 0.05;
