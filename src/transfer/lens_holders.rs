use crate::mesh::PointIndex;
use crate::segment::Segmenter;

/// K entries, K = `classes`: for each lens label of the template (`lens_label`, K flags from
/// `see_through_lens_labels`), the other label holding most of the area of the faces nearest
/// its faces — the rim a lens sits in; `None` for the other labels. `labels`: #F welded faces
/// of `s`.
pub fn lens_holders(s: &Segmenter, labels: &[u32], lens_label: &[bool], classes: usize) -> Vec<Option<u32>> {
    let is_lens = |f: usize| lens_label.get(labels[f] as usize).copied().unwrap_or(false);
    let centroids = s.mesh.welded.mesh.centroids();
    let others: Vec<usize> = (0..labels.len()).filter(|&f| !is_lens(f)).collect();
    if others.is_empty() {
        return vec![None; classes];
    }
    let tree = PointIndex::new(&others.iter().map(|&f| centroids[f]).collect::<Vec<_>>());
    let mut held = vec![vec![0.0; classes]; classes];
    for f in (0..labels.len()).filter(|&f| is_lens(f)) {
        let holder = labels[others[tree.nearest(centroids[f])]] as usize;
        if holder < classes {
            held[labels[f] as usize][holder] += s.areas[f];
        }
    }
    held.iter()
        .map(|h| (0..classes).filter(|&l| h[l] > 0.0).max_by(|&a, &b| h[a].total_cmp(&h[b])).map(|l| l as u32))
        .collect()
}
