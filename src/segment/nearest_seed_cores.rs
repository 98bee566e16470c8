use super::{crease_distance, crease_distance_inside, CreaseSteps, FaceGraph};
use crate::mesh::trimesh::{norm, sub};

/// A crease costs as much as this share of √(surface area) of detour: enough to keep a core on
/// its side of a crease, small enough not to outweigh distance (docs/segmentation.md, "The
/// constants' own measurements").
const CREASE_PENALTY: f64 = 0.003;
/// A face joins a label's core when that label's seeds are this much nearer than any other's:
/// the best at 3 seeds per part, within 0.0005 of the best at 10 (docs/segmentation.md, "The
/// constants' own measurements").
const NEARER: f64 = 0.33;
/// Distances to a label's seeds are divided by √(their spread): a user spreads seeds over a
/// large part and bunches them on a small one, so a far face is likelier the large part's (the
/// best at 3 seeds; docs/segmentation.md, "The constants' own measurements").
const SPREAD_EXPONENT: f64 = 0.5;
/// The least spread, as a share of √(surface area), so that one seed is not a point (its value
/// hardly matters: docs/segmentation.md, "The constants' own measurements").
const LEAST_SPREAD: f64 = 0.02;

/// The seeds (face, label) plus every face whose nearest label by crease distance (scaled by
/// the spread of the label's seeds) is at least 1/`NEARER` times nearer than the next: seeds
/// with the extent of the part they sit on, so that a large part seeded sparsely is not
/// out-walked by a small part seeded densely. `steps`: from `core_steps`; `areas`: #F.
pub fn nearest_seed_cores(graph: &FaceGraph, steps: &CreaseSteps, areas: &[f64], seeds: &[(usize, u32)], classes: usize) -> Vec<(usize, u32)> {
    cores_from_distances(&label_distances(graph, steps, areas, seeds, classes), seeds)
}

/// The steps the cores' crease distances take on `graph` (`areas`: #F): a mesh's own, so
/// built once per mesh.
pub fn core_steps(graph: &FaceGraph, areas: &[f64]) -> CreaseSteps {
    CreaseSteps::new(graph, CREASE_PENALTY * areas.iter().sum::<f64>().sqrt())
}

/// K vectors of #F: each label's crease distance from its seeds, scaled by the seeds' spread.
fn label_distances(graph: &FaceGraph, steps: &CreaseSteps, areas: &[f64], seeds: &[(usize, u32)], classes: usize) -> Vec<Vec<f64>> {
    let root_area = areas.iter().sum::<f64>().sqrt();
    (0..classes as u32)
        .map(|label| {
            let own: Vec<usize> = seeds.iter().filter(|s| s.1 == label).map(|s| s.0).collect();
            let scale = spread(&graph.centroids, &own).max(LEAST_SPREAD * root_area).powf(-SPREAD_EXPONENT);
            crease_distance(steps, &own).into_iter().map(|d| d * scale).collect()
        })
        .collect()
}

/// `seeds` plus the faces whose nearest label in `distances` (K × #F) is 1/`NEARER` times
/// nearer than the next.
fn cores_from_distances(distances: &[Vec<f64>], seeds: &[(usize, u32)]) -> Vec<(usize, u32)> {
    let faces = distances.first().map_or(0, |d| d.len());
    let mut cores = seeds.to_vec();
    for f in 0..faces {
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

/// Mean distance from each of `faces` to the nearest other of them, between centroids (#F×3
/// `centroids`); 0 for fewer than two. Nearest neighbours, not the distance from the mean, so
/// that a label on two far-apart pieces (both tenons) still spreads as far as one piece.
fn spread(centroids: &[[f64; 3]], faces: &[usize]) -> f64 {
    if faces.len() < 2 {
        return 0.0;
    }
    let nearest = |&f: &usize| {
        faces.iter().filter(|&&g| g != f).map(|&g| norm(sub(centroids[f], centroids[g]))).fold(f64::INFINITY, f64::min)
    };
    faces.iter().map(nearest).sum::<f64>() / faces.len() as f64
}

/// The faces of `within` (#F flags) whose nearest seed of `seeds` (face, label) by crease
/// distance along `steps`, over the faces of `search` (#F flags), is 1/`NEARER` times nearer
/// than the nearest seed of another label, with that seed's label (seeds included). Distances
/// are not scaled by the seeds' spread: a click far from its label's other seeds would
/// otherwise reach over every other label's.
pub fn plain_cores(steps: &CreaseSteps, seeds: &[(usize, u32)], classes: usize, search: &[bool], within: &[bool]) -> Vec<(usize, u32)> {
    let distances: Vec<Vec<f64>> = (0..classes as u32)
        .map(|label| {
            let own: Vec<usize> = seeds.iter().filter(|s| s.1 == label && search[s.0]).map(|s| s.0).collect();
            if own.is_empty() { vec![f64::INFINITY; within.len()] } else { crease_distance_inside(steps, &own, search) }
        })
        .collect();
    cores_from_distances(&distances, &[]).into_iter().filter(|&(f, _)| within[f]).collect()
}
