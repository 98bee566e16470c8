use super::{part_label_regions, FaceGraph};
use crate::mesh::PointIndex;
use std::collections::HashMap;

/// Keeps a label that names a part from spilling out of it: when every seed of a label lies in
/// one part (`face_parts`: the file's, or a file's lenses) and that part holds no other label's seed (a lens seeded on its own
/// primitive), a region of that label in another part that holds seeds, none of that label,
/// and that borders the label's part in `graph`, takes the label of its part's faces nearest it
/// (by centroid; those not of that label): a lens welded to its rim otherwise spills across the
/// part border onto a ring of the rim, and a rim's lip met at vertices only is nearest the rim.
/// Parts without seeds may take any label (a temple seeded on one side only), and so may a
/// region the label reached through other parts. `part`: #F welded faces' part; `seeds`:
/// (face, label); `labels`: #F, changed in place.
pub fn confine_part_labels(graph: &FaceGraph, part: &[u32], seeds: &[(usize, u32)], labels: &mut [u32]) {
    let parts = part.iter().map(|&p| p as usize + 1).max().unwrap_or(0);
    let classes = seeds.iter().map(|s| s.1 as usize + 1).chain(labels.iter().map(|&l| l as usize + 1)).max().unwrap_or(0);
    let mut count = vec![vec![0usize; classes]; parts];
    seeds.iter().for_each(|&(f, l)| count[part[f] as usize][l as usize] += 1);
    let home: Vec<Option<usize>> = (0..classes).map(|l| home_part(&count, l)).collect();
    let seeded: Vec<bool> = count.iter().map(|c| c.iter().any(|&n| n > 0)).collect();
    let (members, _) = part_label_regions(graph, part, labels);
    let mut others = HashMap::new();
    for faces in members {
        let (p, l) = (part[faces[0]] as usize, labels[faces[0]] as usize);
        let Some(h) = home[l] else { continue };
        let borders_home = || faces.iter().any(|&f| graph.neighbours[f].iter().any(|&(g, _)| part[g as usize] as usize == h));
        if h != p && seeded[p] && count[p][l] == 0 && borders_home() {
            let (p, l) = (p as u32, l as u32);
            let (faces_of, tree) = others.entry((p, l)).or_insert_with(|| faces_of_other_labels(graph, part, labels, p, l));
            if let Some(m) = nearest_label(graph, labels, faces_of, tree, &faces) {
                faces.iter().for_each(|&f| labels[f] = m);
            }
        }
    }
}

/// The faces of part `p` not labelled `l` and a spatial index of their centroids: built once
/// per part and label, however many spills of that label the part holds.
fn faces_of_other_labels(graph: &FaceGraph, part: &[u32], labels: &[u32], p: u32, l: u32) -> (Vec<usize>, PointIndex) {
    let faces: Vec<usize> = (0..labels.len()).filter(|&f| part[f] == p && labels[f] != l).collect();
    let tree = PointIndex::new(&faces.iter().map(|&f| graph.centroids[f]).collect::<Vec<_>>());
    (faces, tree)
}

/// The label most of `faces` find on their nearest face among `others` (indexed by `tree`), if
/// there is any.
fn nearest_label(graph: &FaceGraph, labels: &[u32], others: &[usize], tree: &PointIndex, faces: &[usize]) -> Option<u32> {
    if others.is_empty() {
        return None;
    }
    let mut votes = HashMap::<u32, usize>::new();
    faces.iter().for_each(|&f| *votes.entry(labels[others[tree.nearest(graph.centroids[f])]]).or_default() += 1);
    votes.into_iter().max_by_key(|&(label, n)| (n, std::cmp::Reverse(label))).map(|(label, _)| label)
}

/// The one part holding every seed of `label` and no other label's, if there is one.
fn home_part(count: &[Vec<usize>], label: usize) -> Option<usize> {
    let mut holding = (0..count.len()).filter(|&p| count[p][label] > 0);
    let p = holding.next()?;
    let alone = holding.next().is_none() && count[p].iter().enumerate().all(|(l, &c)| l == label || c == 0);
    alone.then_some(p)
}
