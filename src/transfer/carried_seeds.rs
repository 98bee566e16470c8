use crate::evaluate::simulate_seeds;
use crate::segment::FaceGraph;
use crate::mesh::TriMesh;
use nalgebra::DMatrix;

/// Seeds (face, label) where carried label probabilities are clear: per label, up to
/// `per_label` faces spread by farthest-point sampling over the faces whose most probable label
/// it is by a margin of at least `CLEAR_MARGIN` — the seeds a careful user would place, away
/// from the uncertain band where templates and target differ in proportion. A label clear
/// nowhere (a small part, such as a bridge, blurred across several templates) is seeded where
/// it is most probable. `p`: #F×K.
pub fn carried_seeds(mesh: &TriMesh, graph: &FaceGraph, p: &DMatrix<f64>, per_label: usize) -> Vec<(usize, u32)> {
    let classes = p.ncols();
    let unclear = classes as u32;
    let mut pseudo: Vec<u32> = p.row_iter().map(|row| clear_label(&row.iter().copied().collect::<Vec<_>>()).unwrap_or(unclear)).collect();
    for l in 0..classes {
        if pseudo.contains(&(l as u32)) {
            continue;
        }
        let top = p.column(l).max();
        if top > ABSENT {
            for f in 0..pseudo.len() {
                if p[(f, l)] >= MOST_PROBABLE * top {
                    pseudo[f] = l as u32;
                }
            }
        }
    }
    simulate_seeds(mesh, graph, &pseudo, per_label, 0).into_iter().filter(|s| s.1 != unclear).collect()
}

/// The label ahead of every other by `CLEAR_MARGIN`, if any.
fn clear_label(row: &[f64]) -> Option<u32> {
    let best = (0..row.len()).max_by(|&a, &b| row[a].total_cmp(&row[b]).then(b.cmp(&a)))?;
    let second = (0..row.len()).filter(|&k| k != best).map(|k| row[k]).fold(0.0, f64::max);
    (row[best] - second >= CLEAR_MARGIN).then_some(best as u32)
}

/// How far ahead of the runner-up a carried label must be to seed (probabilities).
const CLEAR_MARGIN: f64 = 0.5;
/// A label carried nowhere above this probability is taken as absent from the target.
const ABSENT: f64 = 0.05;
/// Share of a blurred label's highest probability that still seeds it.
const MOST_PROBABLE: f64 = 0.8;
