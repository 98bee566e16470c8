use super::{crease_distance_from, crease_distance_inside, crease_distance_within, CreaseSteps, FaceGraph};

/// What a change of seeds opens, as #F flags.
pub struct Clicked {
    /// The connected regions of the labels on screen that the changed seeds lie in.
    pub regions: Vec<bool>,
    /// The faces of those regions the changed seeds contest: all of a region a seed was
    /// removed from, and around an added seed the faces within `reach` times its distance from
    /// its region's rim. The rest of a region keeps its label, as the user saw it.
    pub contested: Vec<bool>,
    /// The contested faces and every face within the band around them.
    pub open: Vec<bool>,
}

/// What a change of seeds from `before` to `after` (welded face, label) may relabel, the rest
/// of `labels` (#F, on screen) being the user's accepted state. A seed added where `labels`
/// differs from its label contests the faces of its region (connected faces of one label) no
/// farther from it than `reach` × its distance from the region's rim (a click at the centre of
/// a wrong region names that region, however far its label runs on) and, where those reach
/// the region's border with the seed's label, every face of the region as near that border
/// (a click on a sliver along a border moves the whole border); a seed removed contests its
/// whole region; a seed added where its label already is contests nothing. `band`: how
/// far around the contested faces borders may move too. Distances along `surface`.
pub fn clicked_regions(graph: &FaceGraph, surface: &CreaseSteps, labels: &[u32], before: &[(usize, u32)], after: &[(usize, u32)], reach: f64, band: f64) -> Clicked {
    let added: Vec<(usize, u32)> = after.iter().copied().filter(|s| !before.contains(s) && labels[s.0] != s.1).collect();
    let removed: Vec<usize> = before.iter().filter(|s| !after.contains(s)).map(|s| s.0).collect();
    let regions = grow_regions(graph, labels, added.iter().map(|s| s.0).chain(removed.iter().copied()));
    let mut contested = grow_regions(graph, labels, removed.iter().copied());
    let rim: Vec<usize> = (0..labels.len()).filter(|&f| regions[f] && graph.neighbours[f].iter().any(|&(g, _)| !regions[g as usize])).collect();
    let depth = if added.is_empty() { Vec::new() } else { crease_distance_inside(surface, &rim, &regions) };
    // One search from every added seed, each starting as far below zero as it reaches.
    let starts: Vec<(usize, f64)> = added.iter().map(|&(c, _)| (c, -reach * depth[c].min(f64::MAX))).collect();
    let near = crease_distance_from(surface, &starts, 0.0);
    let ball = |f: usize| regions[f] && near[f] <= 0.0;
    (0..labels.len()).filter(|&f| ball(f)).for_each(|f| contested[f] = true);
    added.iter().for_each(|&(c, _)| contested[c] = true);
    for label in distinct(added.iter().map(|s| s.1)) {
        let clicks: Vec<usize> = added.iter().filter(|s| s.1 == label).map(|s| s.0).collect();
        let region = grow_regions(graph, labels, clicks.iter().copied());
        let border: Vec<usize> = (0..labels.len()).filter(|&f| region[f] && graph.neighbours[f].iter().any(|&(g, _)| labels[g as usize] == label)).collect();
        // A click near its label's region says that border is wrong, all along it.
        if border.iter().any(|&f| ball(f)) {
            let width = clicks.iter().map(|&c| reach * depth[c]).fold(0.0, f64::max);
            let strip = crease_distance_within(surface, &border, width);
            (0..labels.len()).filter(|&f| region[f] && strip[f].is_finite()).for_each(|f| contested[f] = true);
        }
    }
    let mut open = contested.clone();
    let faces: Vec<usize> = (0..labels.len()).filter(|&f| contested[f]).collect();
    if band > 0.0 && !faces.is_empty() {
        let near = crease_distance_within(surface, &faces, band);
        near.iter().enumerate().filter(|(_, d)| d.is_finite()).for_each(|(f, _)| open[f] = true);
    }
    Clicked { regions, contested, open }
}

fn distinct(labels: impl Iterator<Item = u32>) -> Vec<u32> {
    let mut v: Vec<u32> = labels.collect();
    v.sort_unstable();
    v.dedup();
    v
}

/// #F flags of the connected regions of equal label in `labels` that hold the `starts` faces.
fn grow_regions(graph: &FaceGraph, labels: &[u32], starts: impl Iterator<Item = usize>) -> Vec<bool> {
    let mut inside = vec![false; labels.len()];
    let mut stack: Vec<usize> = starts.collect();
    stack.iter().for_each(|&f| inside[f] = true);
    while let Some(f) = stack.pop() {
        for &(g, _) in &graph.neighbours[f] {
            let g = g as usize;
            if !inside[g] && labels[g] == labels[f] {
                inside[g] = true;
                stack.push(g);
            }
        }
    }
    inside
}
