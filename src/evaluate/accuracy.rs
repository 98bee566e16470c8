/// The fraction of surface area whose label matches the truth: #F `labels`, `truth`, `areas`.
pub fn area_accuracy(labels: &[u32], truth: &[u32], areas: &[f64]) -> f64 {
    let total: f64 = areas.iter().sum();
    let right: f64 = (0..labels.len()).filter(|&f| labels[f] == truth[f]).map(|f| areas[f]).sum();
    if total > 0.0 { right / total } else { 0.0 }
}
