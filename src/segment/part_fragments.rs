use super::{label_regions, FaceGraph};

/// Gives each fragment of one of the file's parts (faces of one part joined in `graph`) that
/// holds no seed and took a label none of its part's seeded fragments hold the label those
/// hold most, by area. A rim's inner lip, joined to the rest of its rim only at a vertex, is
/// reached by the walk across its lens's edge alone and took the lens label; it belongs with
/// its part. `part`: #F welded faces' part; `labels`: #F, changed in place; `seeds`: (face,
/// label); `areas`: #F.
pub fn label_part_fragments(graph: &FaceGraph, part: &[u32], areas: &[f64], seeds: &[(usize, u32)], labels: &mut [u32]) {
    let (fragment, count) = label_regions(graph, part);
    let mut seeded = vec![false; count];
    seeds.iter().for_each(|&(f, _)| seeded[fragment[f] as usize] = true);
    let parts = part.iter().map(|&p| p as usize + 1).max().unwrap_or(0);
    let classes = labels.iter().map(|&l| l as usize + 1).max().unwrap_or(0);
    // Per part: the area of each label on its seeded fragments.
    let mut held = vec![vec![0.0; classes]; parts];
    for f in (0..labels.len()).filter(|&f| seeded[fragment[f] as usize]) {
        held[part[f] as usize][labels[f] as usize] += areas[f];
    }
    let most: Vec<Option<u32>> = held.iter().map(|h| (0..classes).filter(|&l| h[l] > 0.0).max_by(|&a, &b| h[a].total_cmp(&h[b])).map(|l| l as u32)).collect();
    for f in 0..labels.len() {
        let p = part[f] as usize;
        if let (false, Some(label)) = (seeded[fragment[f] as usize], most[p]) {
            if held[p][labels[f] as usize] == 0.0 {
                labels[f] = label;
            }
        }
    }
}
