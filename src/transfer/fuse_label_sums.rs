use nalgebra::DMatrix;

/// The fused per-face label distribution (#F×K) of several templates, from the sum `p` of
/// theirs (#F×K) and `drawn` (K: how many of the `templates` draw each label). Each label is
/// averaged over the templates that draw it: the others cannot say it, so their silence is no
/// vote against it (where the one template with nose pads of three says pad, 1, and the
/// others front, 2/3, the face is 0.6 pad; docs/transfer.md, "Labels only some templates
/// draw"). Rows are then scaled to sum to 1; with every label drawn by all, the plain mean.
pub fn fuse_label_sums(p: &mut DMatrix<f64>, drawn: &[usize], templates: usize) {
    if drawn.iter().all(|&n| n == templates) {
        *p /= templates as f64;
        return;
    }
    for (c, &n) in drawn.iter().enumerate() {
        let mut column = p.column_mut(c);
        column /= n.max(1) as f64;
    }
    for mut row in p.row_iter_mut() {
        let sum = row.sum();
        if sum > 0.0 {
            row /= sum;
        }
    }
}

/// How many of the templates' label lists (#F each) hold each of `classes` labels (K).
pub fn drawn_labels<'a>(labels: impl Iterator<Item = &'a [u32]>, classes: usize) -> Vec<usize> {
    let mut drawn = vec![0; classes];
    for l in labels {
        let mut has = vec![false; classes];
        l.iter().filter(|&&c| (c as usize) < classes).for_each(|&c| has[c as usize] = true);
        drawn.iter_mut().zip(has).for_each(|(d, h)| *d += h as usize);
    }
    drawn
}
