use crate::segment::{crease_distance, CreaseSteps, FaceGraph};

/// Where a clicking user puts the first clicks, as interactive segmentation is judged (Xu et
/// al. 2016; NoC in point-cloud work): per label of `truth` (#F), one click at the centre of
/// its largest connected region — the face farthest along the surface (`surface`: steps of
/// plain length) from the region's rim — with that label. Labels in ascending order.
pub fn first_clicks(graph: &FaceGraph, surface: &CreaseSteps, areas: &[f64], truth: &[u32]) -> Vec<(usize, u32)> {
    let regions = regions_of(graph, truth, |f| Some(truth[f]));
    let labels = truth.iter().copied().max().map_or(0, |m| m + 1);
    (0..labels)
        .filter_map(|label| {
            let region = regions.iter().filter(|r| truth[r[0]] == label).max_by(|a, b| area(a, areas).total_cmp(&area(b, areas)))?;
            Some((centre_face(graph, surface, region), label))
        })
        .collect()
}

/// The click that corrects `labels` against `truth` (#F each): the centre (as in
/// [`first_clicks`]) of the largest wrong region, connected faces of one label and one true
/// label (by area, `areas` #F), with its true label. None if every face is right.
pub fn correcting_click(graph: &FaceGraph, surface: &CreaseSteps, areas: &[f64], labels: &[u32], truth: &[u32]) -> Option<(usize, u32)> {
    let key = |f: usize| (labels[f] != truth[f]).then_some(labels[f] * 65_536 + truth[f]);
    let regions = regions_of(graph, labels, key);
    let region = regions.iter().max_by(|a, b| area(a, areas).total_cmp(&area(b, areas)))?;
    let face = centre_face(graph, surface, region);
    Some((face, truth[face]))
}

fn area(region: &[usize], areas: &[f64]) -> f64 {
    region.iter().map(|&f| areas[f]).sum()
}

/// Connected sets of faces of equal `key` (faces whose key is None belong to none), each in
/// breadth-first order from its first face. `labels` only sizes the walk.
fn regions_of(graph: &FaceGraph, labels: &[u32], key: impl Fn(usize) -> Option<u32>) -> Vec<Vec<usize>> {
    let mut seen = vec![false; labels.len()];
    let mut out = Vec::new();
    for start in 0..labels.len() {
        let Some(k) = key(start) else { continue };
        if seen[start] {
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
                if !seen[g] && key(g) == Some(k) {
                    seen[g] = true;
                    region.push(g);
                }
            }
        }
        out.push(region);
    }
    out
}

/// The face of `region` farthest along the surface from its rim (faces with a neighbour outside
/// it, or an open edge); a region with no rim (a whole closed piece) is centred on the face
/// nearest its centroid instead. Ties go to the lowest face index.
fn centre_face(graph: &FaceGraph, surface: &CreaseSteps, region: &[usize]) -> usize {
    let mut inside = vec![false; graph.neighbours.len()];
    region.iter().for_each(|&f| inside[f] = true);
    let rim: Vec<usize> = region.iter().copied().filter(|&f| graph.neighbours[f].len() < 3 || graph.neighbours[f].iter().any(|&(g, _)| !inside[g as usize])).collect();
    if rim.is_empty() {
        return nearest_centroid(graph, region);
    }
    let depth = crease_distance(surface, &rim);
    let mut best = region[0];
    for &f in region {
        if depth[f] > depth[best] || (depth[f] == depth[best] && f < best) {
            best = f;
        }
    }
    best
}

fn nearest_centroid(graph: &FaceGraph, region: &[usize]) -> usize {
    let c = &graph.centroids;
    let mean: [f64; 3] = std::array::from_fn(|k| region.iter().map(|&f| c[f][k]).sum::<f64>() / region.len() as f64);
    let d = |f: usize| (0..3).map(|k| (c[f][k] - mean[k]).powi(2)).sum::<f64>();
    region.iter().copied().min_by(|&a, &b| d(a).total_cmp(&d(b)).then(a.cmp(&b))).unwrap_or(region[0])
}
