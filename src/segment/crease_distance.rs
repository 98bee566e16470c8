use super::FaceGraph;
use crate::mesh::trimesh::{norm, sub};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Distance (#F) from the nearest of `sources` (faces) along the face graph: centroid-to-centroid
/// length plus `detour` per unit of crease strength crossed (−ln w of the graph's weight), so
/// that a crease counts as a detour.
pub fn crease_distance(graph: &FaceGraph, sources: &[usize], detour: f64) -> Vec<f64> {
    let centroids = &graph.centroids;
    let mut dist = vec![f64::INFINITY; graph.neighbours.len()];
    let mut heap = BinaryHeap::new();
    for &f in sources {
        dist[f] = 0.0;
        heap.push(Reverse((Ordered(0.0), f)));
    }
    while let Some(Reverse((Ordered(d), f))) = heap.pop() {
        if d > dist[f] {
            continue;
        }
        for &(g, w) in &graph.neighbours[f] {
            let g = g as usize;
            let next = d + norm(sub(centroids[f], centroids[g])) + detour * -w.max(f64::MIN_POSITIVE).ln();
            if next < dist[g] {
                dist[g] = next;
                heap.push(Reverse((Ordered(next), g)));
            }
        }
    }
    dist
}

/// An f64 ordered by `total_cmp`, for the heap.
#[derive(PartialEq, Clone, Copy)]
struct Ordered(f64);
impl Eq for Ordered {}
impl PartialOrd for Ordered {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Ordered {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0)
    }
}
