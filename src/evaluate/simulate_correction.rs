use crate::segment::FaceGraph;
use std::collections::VecDeque;

/// The click a careful user makes to correct `labels` against `truth` (#F each, welded faces):
/// in the largest wrong region (connected faces of one true and one wrong label, by area in
/// `areas`, #F), the face most steps from its rim, with its true label. None if all are right.
pub fn simulate_correction(graph: &FaceGraph, areas: &[f64], labels: &[u32], truth: &[u32]) -> Option<(usize, u32)> {
    let region = largest_wrong_region(graph, areas, labels, truth)?;
    let face = deepest_face(graph, &region);
    Some((face, truth[face]))
}

/// The faces of the largest wrong region (by area).
fn largest_wrong_region(graph: &FaceGraph, areas: &[f64], labels: &[u32], truth: &[u32]) -> Option<Vec<usize>> {
    let same = |a: usize, b: usize| labels[a] == labels[b] && truth[a] == truth[b];
    let mut seen = vec![false; labels.len()];
    let mut best: Option<(f64, Vec<usize>)> = None;
    for start in 0..labels.len() {
        if seen[start] || labels[start] == truth[start] {
            continue;
        }
        seen[start] = true;
        let mut region = vec![start];
        let mut next = 0;
        while next < region.len() {
            let f = region[next];
            next += 1;
            for &(g, _) in &graph.neighbours[f] {
                let g = g as usize;
                if !seen[g] && same(f, g) {
                    seen[g] = true;
                    region.push(g);
                }
            }
        }
        let area: f64 = region.iter().map(|&f| areas[f]).sum();
        if best.as_ref().is_none_or(|(a, _)| area > *a) {
            best = Some((area, region));
        }
    }
    best.map(|(_, region)| region)
}

/// The face of `region` most graph steps from a face outside it (its first face if all are
/// equally deep).
fn deepest_face(graph: &FaceGraph, region: &[usize]) -> usize {
    let inside: std::collections::HashSet<usize> = region.iter().copied().collect();
    let mut depth: std::collections::HashMap<usize, usize> = std::collections::HashMap::new();
    let mut queue = VecDeque::new();
    for &f in region {
        let on_rim = graph.neighbours[f].iter().any(|&(g, _)| !inside.contains(&(g as usize))) || graph.neighbours[f].is_empty();
        if on_rim {
            depth.insert(f, 0);
            queue.push_back(f);
        }
    }
    if queue.is_empty() {
        return region[0];
    }
    while let Some(f) = queue.pop_front() {
        let d = depth[&f];
        for &(g, _) in &graph.neighbours[f] {
            let g = g as usize;
            if inside.contains(&g) && !depth.contains_key(&g) {
                depth.insert(g, d + 1);
                queue.push_back(g);
            }
        }
    }
    region.iter().copied().max_by_key(|f| (depth.get(f).copied().unwrap_or(0), std::cmp::Reverse(*f))).unwrap_or(region[0])
}
