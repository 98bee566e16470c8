use super::{crease_distance, FaceGraph};

/// A crease costs as much as this share of √(surface area) of detour (`lunette eval`: 0.01 →
/// 0.9785 / 0.9429, 0.003 → 0.9791 / 0.9523, 0.001 → 0.9788 / 0.9511, all with the rest of
/// the default method).
const CREASE_PENALTY: f64 = 0.003;
/// A face joins a label's core when that label's seeds are this much nearer than any other's
/// (0.15 → 0.979 / 0.940, 0.25 → 0.979 / 0.952, 0.5 → 0.973 / 0.923 with penalty 0.01).
const NEARER: f64 = 0.25;

/// The seeds (face, label) plus every face whose nearest label by crease distance is at least
/// 1/`NEARER` times nearer than the next: seeds with the extent of the part they sit on, so that
/// a large part seeded sparsely is not out-walked by a small part seeded densely. `areas`: #F.
pub fn nearest_seed_cores(graph: &FaceGraph, areas: &[f64], seeds: &[(usize, u32)], classes: usize) -> Vec<(usize, u32)> {
    let detour = CREASE_PENALTY * areas.iter().sum::<f64>().sqrt();
    let distances: Vec<Vec<f64>> = (0..classes as u32)
        .map(|label| {
            let own: Vec<usize> = seeds.iter().filter(|s| s.1 == label).map(|s| s.0).collect();
            crease_distance(graph, &own, detour)
        })
        .collect();
    let mut cores = seeds.to_vec();
    for f in 0..graph.neighbours.len() {
        let (mut best, mut second) = ((f64::INFINITY, 0u32), f64::INFINITY);
        for (label, d) in distances.iter().enumerate() {
            if d[f] < best.0 {
                second = best.0;
                best = (d[f], label as u32);
            } else if d[f] < second {
                second = d[f];
            }
        }
        if best.0 < NEARER * second {
            cores.push((f, best.1));
        }
    }
    cores
}
