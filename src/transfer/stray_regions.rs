use crate::segment::{label_regions, merge_seedless_regions, FaceGraph, Segmenter};

/// A region below this share of a template's surface is speckle, not a part of it.
const SPECKLE_SHARE: f64 = 0.002;
/// On the target, a region of a one-region label this much smaller than the label's largest
/// region is a stray (0.25 and 0.5 measured alike, docs/transfer.md, "Stray regions").
const STRAY_SHARE: f64 = 0.25;

/// Per label < `classes`: whether it is one connected region (speckle aside) in this template
/// (`s`, #F `labels`).
pub fn one_region_labels(s: &Segmenter, labels: &[u32], classes: usize) -> Vec<bool> {
    let (region, count) = label_regions(&s.graph, labels);
    let (area, label) = region_areas(&region, count, labels, &s.areas);
    let total: f64 = area.iter().sum();
    let mut regions = vec![0; classes];
    for r in (0..count).filter(|&r| area[r] >= SPECKLE_SHARE * total) {
        if let Some(n) = regions.get_mut(label[r] as usize) {
            *n += 1;
        }
    }
    regions.iter().map(|&n| n == 1).collect()
}

/// Relabels the strays of every label `one_region` marks (#F `labels`, `areas` of `graph`'s
/// faces, changed in place): its regions far smaller than its largest, which a map left on
/// another part (a patch of front on a longer temple), take the label they border most, as a
/// seedless region does when segmenting (`merge_seedless_regions`); then a small patch of
/// another label that cuts such a label in two joins it (`mend_split_labels`). Returns whether
/// any face changed.
pub fn merge_stray_regions(graph: &FaceGraph, areas: &[f64], labels: &mut [u32], one_region: &[bool]) -> bool {
    let (region, count) = label_regions(graph, labels);
    let (area, label) = region_areas(&region, count, labels, areas);
    let mut largest = vec![0.0f64; one_region.len()];
    for r in 0..count {
        if let Some(a) = largest.get_mut(label[r] as usize) {
            *a = a.max(area[r]);
        }
    }
    let stray = |r: usize| {
        let l = label[r] as usize;
        one_region.get(l) == Some(&true) && area[r] < largest[l] && area[r] <= STRAY_SHARE * largest[l]
    };
    // Every other region anchors its label; the strays are then seedless regions to merge.
    let mut anchors = Vec::new();
    let mut seen = vec![false; count];
    for (f, &r) in region.iter().enumerate() {
        let r = r as usize;
        if !stray(r) && !std::mem::replace(&mut seen[r], true) {
            anchors.push((f, label[r]));
        }
    }
    let before = labels.to_vec();
    merge_seedless_regions(graph, labels, &anchors);
    mend_split_labels(graph, areas, labels, one_region);
    labels != before.as_slice()
}

/// Relabels each small region of a label of several regions that splits a one-region label in
/// two: a patch of temple the maps left across the bridge cuts the front, which no template
/// has in pieces, while a true temple borders the front at one place only.
fn mend_split_labels(graph: &FaceGraph, areas: &[f64], labels: &mut [u32], one_region: &[bool]) {
    let (region, count) = label_regions(graph, labels);
    let (area, label) = region_areas(&region, count, labels, areas);
    let is_one = |r: usize| one_region.get(label[r] as usize) == Some(&true);
    // Per region: the regions of one-region labels across its border.
    let mut touches: Vec<std::collections::BTreeSet<usize>> = vec![Default::default(); count];
    for (f, ns) in graph.neighbours.iter().enumerate() {
        for &(g, _) in ns {
            let (r, q) = (region[f] as usize, region[g as usize] as usize);
            if is_one(q) && label[r] != label[q] {
                touches[r].insert(q);
            }
        }
    }
    let mut relabel = vec![None; count];
    for r in (0..count).filter(|&r| !is_one(r)) {
        // Per one-region label across the border: how many of its regions, and their area.
        let mut split = std::collections::BTreeMap::<u32, (usize, f64)>::new();
        for &q in &touches[r] {
            let entry = split.entry(label[q]).or_default();
            *entry = (entry.0 + 1, entry.1 + area[q]);
        }
        relabel[r] = split.into_iter().find(|&(_, (n, whole))| n >= 2 && area[r] <= STRAY_SHARE * whole).map(|(l, _)| l);
    }
    for (f, &r) in region.iter().enumerate() {
        if let Some(l) = relabel[r as usize] {
            labels[f] = l;
        }
    }
}

/// Each of `count` regions' area and label, from #F `region` ids, `labels` and `areas`.
fn region_areas(region: &[u32], count: usize, labels: &[u32], areas: &[f64]) -> (Vec<f64>, Vec<u32>) {
    let mut area = vec![0.0; count];
    let mut label = vec![0u32; count];
    for (f, &r) in region.iter().enumerate() {
        area[r as usize] += areas[f];
        label[r as usize] = labels[f];
    }
    (area, label)
}
