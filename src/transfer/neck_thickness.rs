use super::neck_cut::NeckCut;
use crate::mesh::principal_spreads;
use nalgebra::Vector3;
use std::collections::VecDeque;

/// The faces within this share of the area of the cut set the neck's thinnest axis.
const AXIS_SHARE: f64 = 0.1;
/// Thickness is the spread of the faces within this share of the area of each entry.
const WINDOW: f64 = 0.004;

/// Per entry of `cut.faces`: how thick the region is there, as the spread of the entries'
/// centres (`centroids`, #F×3) along the neck's thinnest axis over the entries within `WINDOW`
/// of its position; `areas` #F. A bridge is a bar thinner front to back than the rims that hold
/// the lenses, which the level sets' lengths do not show where the front narrows gradually.
pub fn neck_thickness(cut: &NeckCut, areas: &[f64], centroids: &[[f64; 3]]) -> Vec<f64> {
    let near: Vec<usize> = cut.faces.iter().zip(&cut.position)
        .filter(|&(_, &x)| (x - cut.at).abs() <= AXIS_SHARE)
        .map(|(&f, _)| f)
        .collect();
    let spreads = principal_spreads(&near, areas, centroids);
    let depth: Vec<f64> = cut.faces.iter().map(|&f| spreads.axes[2].dot(&Vector3::from(centroids[f]))).collect();
    let highest = sliding_extreme(&cut.position, &depth, |a, b| a >= b);
    let lowest = sliding_extreme(&cut.position, &depth, |a, b| a <= b);
    highest.iter().zip(&lowest).map(|(h, l)| h - l).collect()
}

/// Per entry: the extreme of `values` (by `keeps(a, b)`: a wins over b) among the entries whose
/// `positions` (ascending) lie within `WINDOW` of its own, with a monotone queue.
fn sliding_extreme(positions: &[f64], values: &[f64], keeps: impl Fn(f64, f64) -> bool) -> Vec<f64> {
    let mut queue: VecDeque<usize> = VecDeque::new();
    let mut next = 0;
    (0..positions.len())
        .map(|i| {
            while next < positions.len() && positions[next] <= positions[i] + WINDOW {
                while queue.back().is_some_and(|&b| keeps(values[next], values[b])) {
                    queue.pop_back();
                }
                queue.push_back(next);
                next += 1;
            }
            while queue.front().is_some_and(|&f| positions[f] < positions[i] - WINDOW) {
                queue.pop_front();
            }
            values[queue[0]]
        })
        .collect()
}
