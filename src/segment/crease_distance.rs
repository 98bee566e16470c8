use super::FaceGraph;
use crate::mesh::trimesh::{norm, sub};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// The face graph's edges as Dijkstra steps (CSR over #F faces): centroid-to-centroid length
/// plus `detour` per unit of crease strength crossed (−ln w of the graph's weight), so that a
/// crease counts as a detour. Built once and shared by every label's distances.
pub struct CreaseSteps {
    offsets: Vec<usize>,
    steps: Vec<(u32, f64)>,
}

impl CreaseSteps {
    pub fn new(graph: &FaceGraph, detour: f64) -> Self {
        let centroids = &graph.centroids;
        let mut offsets = Vec::with_capacity(graph.neighbours.len() + 1);
        let mut steps = Vec::new();
        offsets.push(0);
        for (f, across) in graph.neighbours.iter().enumerate() {
            for &(g, w) in across {
                let length = norm(sub(centroids[f], centroids[g as usize]));
                steps.push((g, length + detour * -w.max(f64::MIN_POSITIVE).ln()));
            }
            offsets.push(steps.len());
        }
        CreaseSteps { offsets, steps }
    }

    fn from(&self, f: usize) -> &[(u32, f64)] {
        &self.steps[self.offsets[f]..self.offsets[f + 1]]
    }
}

/// Distance (#F) from the nearest of `sources` (faces) along `steps`.
pub fn crease_distance(steps: &CreaseSteps, sources: &[usize]) -> Vec<f64> {
    crease_distance_within(steps, sources, f64::INFINITY)
}

/// Distance (#F) from the nearest of `sources` (faces) along `steps` for the faces nearer than
/// `limit`; infinite for the rest. A band around borders needs no more, and finding it so
/// leaves the rest of the surface unsearched.
pub fn crease_distance_within(steps: &CreaseSteps, sources: &[usize], limit: f64) -> Vec<f64> {
    let starts: Vec<(usize, f64)> = sources.iter().map(|&f| (f, 0.0)).collect();
    dijkstra(steps, &starts, limit, |_| true)
}

/// Distance (#F) along `steps` from `starts` (face, the distance it starts at, which may be
/// below zero) for the faces at `limit` or nearer, infinite for the rest: several searches
/// with their own reach, as one.
pub fn crease_distance_from(steps: &CreaseSteps, starts: &[(usize, f64)], limit: f64) -> Vec<f64> {
    dijkstra(steps, starts, limit.next_up(), |_| true)
}

/// Distance (#F) from the nearest of `sources` along `steps` over paths that stay on faces
/// flagged in `inside` (#F); infinite elsewhere. What a click may change is searched, not the
/// whole surface.
pub fn crease_distance_inside(steps: &CreaseSteps, sources: &[usize], inside: &[bool]) -> Vec<f64> {
    let starts: Vec<(usize, f64)> = sources.iter().map(|&f| (f, 0.0)).collect();
    dijkstra(steps, &starts, f64::INFINITY, |g| inside[g])
}

fn dijkstra(steps: &CreaseSteps, starts: &[(usize, f64)], limit: f64, allowed: impl Fn(usize) -> bool) -> Vec<f64> {
    let mut dist = vec![f64::INFINITY; steps.offsets.len() - 1];
    let mut heap = BinaryHeap::new();
    for &(f, d) in starts {
        if d < dist[f] {
            dist[f] = d;
            heap.push(Reverse((Ordered(d), f)));
        }
    }
    while let Some(Reverse((Ordered(d), f))) = heap.pop() {
        if d >= limit {
            break;
        }
        if d > dist[f] {
            continue;
        }
        for &(g, cost) in steps.from(f) {
            let (g, next) = (g as usize, d + cost);
            if next < dist[g] && allowed(g) {
                dist[g] = next;
                heap.push(Reverse((Ordered(next), g)));
            }
        }
    }
    dist.iter_mut().filter(|d| **d >= limit).for_each(|d| *d = f64::INFINITY);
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
