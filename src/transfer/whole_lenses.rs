use crate::segment::{label_regions, Segmenter};
use nalgebra::DMatrix;

/// Gives each lens of `target` — each connected region of the faces `lenses` marks (#F, from
/// `lens_faces`) — the one label most of its area is carried as, in `p` (#F×K, changed in
/// place), never one of `arms` (a lens sits in a front, not in a temple) unless only arms were
/// carried there. A lens is one part on every frame; a rigid copy from a frame without lenses
/// of their own (a PSB front holds them) carries the temple's start onto a lens's outer edge.
pub fn whole_lenses(target: &Segmenter, lenses: &[bool], arms: &[u32], p: &mut DMatrix<f64>) {
    if !lenses.contains(&true) {
        return;
    }
    let marks: Vec<u32> = lenses.iter().map(|&s| s as u32).collect();
    let (region, count) = label_regions(&target.graph, &marks);
    let mut carried = DMatrix::<f64>::zeros(count, p.ncols());
    for f in (0..marks.len()).filter(|&f| lenses[f]) {
        let mut row = carried.row_mut(region[f] as usize);
        row += p.row(f) * target.areas[f];
    }
    for f in (0..marks.len()).filter(|&f| lenses[f]) {
        let lens = carried.row(region[f] as usize);
        let most = |keep: &dyn Fn(usize) -> bool| (0..lens.len()).filter(|&l| keep(l) && lens[l] > 0.0).max_by(|&a, &b| lens[a].total_cmp(&lens[b]));
        let best = most(&|l| !arms.contains(&(l as u32))).or_else(|| most(&|_| true)).unwrap_or(0);
        p.row_mut(f).fill(0.0);
        p[(f, best)] = 1.0;
    }
}
