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

/// The faces of each connected region of one part (`part`, #F) and one label (`labels`, #F)
/// over `graph`, with each face's region (#F).
pub fn part_label_regions(graph: &FaceGraph, part: &[u32], labels: &[u32]) -> (Vec<Vec<usize>>, Vec<u32>) {
    let classes = labels.iter().map(|&l| l + 1).max().unwrap_or(0);
    let keys: Vec<u32> = (0..labels.len()).map(|f| part[f] * classes + labels[f]).collect();
    let (region, count) = label_regions(graph, &keys);
    let mut members = vec![Vec::new(); count];
    (0..labels.len()).for_each(|f| members[region[f] as usize].push(f));
    (members, region)
}
