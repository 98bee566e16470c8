use super::FaceGraph;

/// Connected regions of equal label over `graph`: #F region ids (`labels` #F) and their count.
pub fn label_regions(graph: &FaceGraph, labels: &[u32]) -> (Vec<u32>, usize) {
    let mut region = vec![u32::MAX; labels.len()];
    let mut count = 0u32;
    let mut stack = Vec::new();
    for start in 0..labels.len() {
        if region[start] != u32::MAX {
            continue;
        }
        region[start] = count;
        stack.push(start);
        while let Some(f) = stack.pop() {
            for &(g, _) in &graph.neighbours[f] {
                let g = g as usize;
                if region[g] == u32::MAX && labels[g] == labels[f] {
                    region[g] = count;
                    stack.push(g);
                }
            }
        }
        count += 1;
    }
    (region, count as usize)
}
