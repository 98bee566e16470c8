use crate::segment::FaceGraph;
use crate::mesh::trimesh::{norm, sub};
use crate::mesh::TriMesh;

/// A careful user's seeds for a known segmentation: per segment, `per_segment` faces by
/// farthest-point sampling over face centroids from the face nearest the segment's centroid,
/// the last `on_border` of them among faces touching another segment. `truth`: #F labels.
pub fn simulate_seeds(mesh: &TriMesh, graph: &FaceGraph, truth: &[u32], per_segment: usize, on_border: usize) -> Vec<(usize, u32)> {
    let centroids = mesh.centroids();
    let areas = mesh.face_areas();
    let labels = truth.iter().copied().max().map_or(0, |m| m + 1);
    let mut seeds = Vec::new();
    for label in 0..labels {
        let faces: Vec<usize> = (0..truth.len()).filter(|&f| truth[f] == label).collect();
        if faces.is_empty() {
            continue;
        }
        let border: Vec<usize> = faces
            .iter()
            .copied()
            .filter(|&f| graph.neighbours[f].iter().any(|&(g, _)| truth[g as usize] != label))
            .collect();
        let centre = weighted_centroid(&faces, &centroids, &areas);
        let start = *faces.iter().min_by(|&&a, &&b| dist(centroids[a], centre).total_cmp(&dist(centroids[b], centre))).unwrap_or(&faces[0]);
        let mut nearest: Vec<f64> = faces.iter().map(|&f| dist(centroids[f], centroids[start])).collect();
        let mut chosen = vec![start];
        let inner = per_segment.saturating_sub(on_border).max(1);
        let pick = |pool: &[usize], nearest: &[f64], chosen: &[usize]| -> Option<usize> {
            pool.iter()
                .copied()
                .filter(|f| !chosen.contains(f))
                .max_by(|&a, &b| nearest[index_of(&faces, a)].total_cmp(&nearest[index_of(&faces, b)]))
        };
        while chosen.len() < per_segment.min(faces.len()) {
            let pool = if chosen.len() < inner || border.is_empty() { &faces } else { &border };
            let Some(next) = pick(pool, &nearest, &chosen).or_else(|| pick(&faces, &nearest, &chosen)) else { break };
            for (i, &f) in faces.iter().enumerate() {
                nearest[i] = nearest[i].min(dist(centroids[f], centroids[next]));
            }
            chosen.push(next);
        }
        seeds.extend(chosen.into_iter().map(|f| (f, label)));
    }
    seeds
}

fn index_of(sorted: &[usize], f: usize) -> usize {
    sorted.binary_search(&f).unwrap_or(0)
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm(sub(a, b))
}

fn weighted_centroid(faces: &[usize], centroids: &[[f64; 3]], areas: &[f64]) -> [f64; 3] {
    let total: f64 = faces.iter().map(|&f| areas[f]).sum::<f64>().max(f64::MIN_POSITIVE);
    std::array::from_fn(|k| faces.iter().map(|&f| centroids[f][k] * areas[f]).sum::<f64>() / total)
}
