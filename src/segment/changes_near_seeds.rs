use super::{crease_distance, CreaseSteps, FaceGraph};

/// A click reaches this many times its distance from its label's region: the faces between
/// that region and the click are surely wrong, those beyond may not be (twice as far measured
/// better for clicks in the middle of wrong regions, but let clicks on a sliver's far edge
/// push the border past the truth: docs/transfer.md, "How far a click reaches").
const CLICK_REACH: f64 = 1.0;

/// `proposed` labels (#F) where they differ from `before` (#F) in a connected region of
/// changed faces that holds or borders a face of `seeds`, each face taking a label one of the
/// seeds asked for, no farther from that label's region in `before` than `CLICK_REACH` × the
/// farthest such seed (along `steps`, the surface); `before` everywhere else. A user's
/// correction of a transfer then changes the part they clicked, not parts of the frame the
/// transfer had right and the re-segmentation happened to move, nor past the wrong sliver a
/// click at a border stands for.
pub fn changes_near_seeds(graph: &FaceGraph, steps: &CreaseSteps, before: &[u32], proposed: &[u32], seeds: &[(usize, u32)]) -> Vec<u32> {
    let reach = label_reach(steps, before, seeds);
    let may_change = |f: usize| proposed[f] != before[f] && reach.iter().any(|(l, d, bound)| *l == proposed[f] && d[f] <= *bound);
    let mut kept = vec![false; before.len()];
    let mut stack: Vec<usize> = Vec::new();
    for &(s, _) in seeds {
        stack.push(s);
        stack.extend(graph.neighbours[s].iter().map(|&(g, _)| g as usize));
    }
    stack.retain(|&f| may_change(f));
    for &f in &stack {
        kept[f] = true;
    }
    while let Some(f) = stack.pop() {
        for &(g, _) in &graph.neighbours[f] {
            let g = g as usize;
            if may_change(g) && !kept[g] {
                kept[g] = true;
                stack.push(g);
            }
        }
    }
    (0..before.len()).map(|f| if kept[f] { proposed[f] } else { before[f] }).collect()
}

/// Per label the seeds ask for: the distance (#F) of every face from its region in `before`
/// (infinite everywhere when it has none), and how far from it a change may go.
fn label_reach(steps: &CreaseSteps, before: &[u32], seeds: &[(usize, u32)]) -> Vec<(u32, Vec<f64>, f64)> {
    let mut labels: Vec<u32> = seeds.iter().map(|s| s.1).collect();
    labels.sort_unstable();
    labels.dedup();
    labels
        .into_iter()
        .map(|l| {
            let region: Vec<usize> = (0..before.len()).filter(|&f| before[f] == l).collect();
            let d = crease_distance(steps, &region);
            let bound = CLICK_REACH * seeds.iter().filter(|s| s.1 == l).map(|s| d[s.0]).fold(0.0, f64::max);
            (l, d, bound)
        })
        .collect()
}
