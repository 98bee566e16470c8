use super::FaceGraph;
use crate::mesh::PointIndex;
use nalgebra::DMatrix;
use std::collections::VecDeque;

/// Gives every face no walk reached (its row of `p`, #F×K label probabilities, all zero) a
/// label: that of the nearest reached face across the face graph, for faces the walk's
/// probabilities underflowed on (behind strong creases); else, for a piece with no seed and no
/// link to one, that of the nearest labelled face by centroid, so that no piece takes a label
/// by accident. Returns how many faces were labelled that way.
pub fn label_unreached(p: &mut DMatrix<f64>, graph: &FaceGraph) -> usize {
    let mut label: Vec<Option<usize>> = (0..p.nrows()).map(|f| (p.row(f).sum() > UNREACHED).then(|| most_probable(p, f))).collect();
    let unreached = label.iter().filter(|l| l.is_none()).count();
    if unreached == 0 || unreached == label.len() {
        return 0;
    }
    spread_over_graph(graph, &mut label);
    let labelled: Vec<usize> = (0..label.len()).filter(|&f| label[f].is_some()).collect();
    if labelled.len() < label.len() {
        let tree = PointIndex::new(&labelled.iter().map(|&f| graph.centroids[f]).collect::<Vec<_>>());
        for f in 0..label.len() {
            if label[f].is_none() {
                label[f] = label[labelled[tree.nearest(graph.centroids[f])]];
            }
        }
    }
    for f in 0..label.len() {
        if p.row(f).sum() <= UNREACHED {
            p.row_mut(f).fill(0.0);
            p[(f, label[f].unwrap_or(0))] = 1.0;
        }
    }
    unreached
}

/// Breadth-first from the labelled faces: each unlabelled face it reaches takes the label of
/// the face it was reached from.
fn spread_over_graph(graph: &FaceGraph, label: &mut [Option<usize>]) {
    let mut queue: VecDeque<usize> = (0..label.len()).filter(|&f| label[f].is_some()).collect();
    while let Some(f) = queue.pop_front() {
        for &(g, _) in &graph.neighbours[f] {
            let g = g as usize;
            if label[g].is_none() {
                label[g] = label[f];
                queue.push_back(g);
            }
        }
    }
}

fn most_probable(p: &DMatrix<f64>, f: usize) -> usize {
    (0..p.ncols()).max_by(|&a, &b| p[(f, a)].total_cmp(&p[(f, b)])).unwrap_or(0)
}

/// A walk's probabilities sum to 1 where it arrives; below this, it never did.
const UNREACHED: f64 = 1e-6;
