use super::{label_regions, FaceGraph};

/// Relabels every connected region of one label that holds no seed with the label it shares
/// the longest border with (by edge weight), until none is left: a seeded user asked for
/// exactly the parts they seeded. `labels`: #F, changed in place.
pub fn merge_seedless_regions(graph: &FaceGraph, labels: &mut [u32], seeds: &[(usize, u32)]) {
    for _ in 0..8 {
        let (region, count) = label_regions(graph, labels);
        let mut has_seed = vec![false; count];
        for &(f, l) in seeds {
            if labels[f] == l {
                has_seed[region[f] as usize] = true;
            }
        }
        if has_seed.iter().all(|&s| s) {
            return;
        }
        // Border weight from each seedless region to each neighbouring label.
        let mut border: Vec<std::collections::BTreeMap<u32, f64>> = vec![Default::default(); count];
        for (f, ns) in graph.neighbours.iter().enumerate() {
            let r = region[f] as usize;
            if has_seed[r] {
                continue;
            }
            for &(g, w) in ns {
                if labels[g as usize] != labels[f] {
                    *border[r].entry(labels[g as usize]).or_default() += w + 1e-12;
                }
            }
        }
        let target: Vec<Option<u32>> = border
            .iter()
            .map(|b| b.iter().max_by(|x, y| x.1.total_cmp(y.1)).map(|(&l, _)| l))
            .collect();
        for f in 0..labels.len() {
            if let Some(l) = target[region[f] as usize].filter(|_| !has_seed[region[f] as usize]) {
                labels[f] = l;
            }
        }
    }
}
