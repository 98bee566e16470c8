use super::FaceGraph;

/// `proposed` labels (#F) where they differ from `before` (#F) in a connected region of
/// changed faces that holds or borders a face of `seeds`; `before` everywhere else. A user's
/// correction of a transfer then changes the part they clicked, not parts of the frame the
/// transfer had right and the re-segmentation happened to move.
pub fn changes_near_seeds(graph: &FaceGraph, before: &[u32], proposed: &[u32], seeds: &[(usize, u32)]) -> Vec<u32> {
    let changed = |f: usize| proposed[f] != before[f];
    let mut kept = vec![false; before.len()];
    let mut stack: Vec<usize> = Vec::new();
    for &(s, _) in seeds {
        stack.push(s);
        stack.extend(graph.neighbours[s].iter().map(|&(g, _)| g as usize));
    }
    stack.retain(|&f| changed(f));
    for &f in &stack {
        kept[f] = true;
    }
    while let Some(f) = stack.pop() {
        for &(g, _) in &graph.neighbours[f] {
            let g = g as usize;
            if changed(g) && !kept[g] {
                kept[g] = true;
                stack.push(g);
            }
        }
    }
    (0..before.len()).map(|f| if kept[f] { proposed[f] } else { before[f] }).collect()
}
