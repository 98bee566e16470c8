/// Per class of `classes`, intersection over union by area of #F `labels` against `truth`
/// (`areas`: #F); None where the class is in neither labelling.
pub fn class_iou(labels: &[u32], truth: &[u32], areas: &[f64], classes: usize) -> Vec<Option<f64>> {
    (0..classes as u32)
        .map(|c| {
            let (mut inter, mut union) = (0.0, 0.0);
            for f in 0..labels.len() {
                let (a, b) = (labels[f] == c, truth[f] == c);
                if a && b {
                    inter += areas[f];
                }
                if a || b {
                    union += areas[f];
                }
            }
            (union > 0.0).then(|| inter / union)
        })
        .collect()
}
