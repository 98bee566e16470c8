use super::max_flow::FlowNetwork;
use super::FaceGraph;
use nalgebra::DMatrix;

/// A face that keeps its label in the cut.
const FIXED: u32 = u32::MAX;

/// Borders made short: α-expansion (Boykov et al. 2001) of
/// E = Σ_f a_f·(−ln p_f(l_f)) + λ Σ_{f~g, l_f≠l_g} length_fg, with areas a and lengths relative
/// to the surface (a / A, length / √A). `areas`: #F; `p`: #F×K label probabilities; `labels`:
/// #F, the start, changed in place; `fixed` (face, label) faces keep their label.
/// The length is plain, not weighted by the crease across it: the walk that gives p already
/// stops at creases, and weighting again drew borders along any crease however long. Every face
/// outside `fixed` may move: limiting the cut to a band around the walk's borders cost a point
/// at 3 seeds (docs/segmentation.md, "The constants' own measurements").
pub fn shorten_borders(graph: &FaceGraph, areas: &[f64], p: &DMatrix<f64>, fixed: &[(usize, u32)], lambda: f64, labels: &mut [u32]) {
    let total: f64 = areas.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let unary = |f: usize, l: u32| areas[f] / total * -p[(f, l as usize)].clamp(1e-6, 1.0).ln();
    let node = free_nodes(labels.len(), fixed);
    let active: Vec<usize> = (0..labels.len()).filter(|&f| node[f] != FIXED).collect();
    if active.is_empty() {
        return;
    }
    let scale = lambda / total.sqrt();
    let pairs: Vec<(usize, usize, f64)> = graph
        .edges
        .iter()
        .map(|e| (e.faces[0] as usize, e.faces[1] as usize, scale * e.length))
        .filter(|&(f, g, _)| node[f] != FIXED || node[g] != FIXED)
        .collect();
    for _sweep in 0..2 {
        let mut changed = false;
        for alpha in 0..p.ncols() as u32 {
            let mut net = FlowNetwork::new(active.len());
            for (v, &f) in active.iter().enumerate() {
                if labels[f] != alpha {
                    net.add_terminal(v, unary(f, alpha), unary(f, labels[f]));
                }
            }
            for &(f, g, c) in &pairs {
                add_border_cost(&mut net, &node, labels, alpha, f, g, c);
            }
            let keep = net.min_cut();
            for (v, &f) in active.iter().enumerate() {
                if !keep[v] && labels[f] != alpha {
                    labels[f] = alpha;
                    changed = true;
                }
            }
        }
        if !changed {
            break;
        }
    }
}

/// Node index (#F; `FIXED` for faces that keep their label) of every face not in `fixed`.
fn free_nodes(faces: usize, fixed: &[(usize, u32)]) -> Vec<u32> {
    let mut node = vec![0; faces];
    fixed.iter().for_each(|&(f, _)| node[f] = FIXED);
    node.iter_mut().filter(|n| **n != FIXED).zip(0..).for_each(|(n, i)| *n = i);
    node
}

/// The Potts border cost `c` between faces f and g in the expansion move of `alpha`: a pair
/// term if both may move, a unary one if only one may (x = 1: the face switches to α).
fn add_border_cost(net: &mut FlowNetwork, node: &[u32], labels: &[u32], alpha: u32, f: usize, g: usize, c: f64) {
    let (lf, lg) = (labels[f], labels[g]);
    let cost = |a: u32, b: u32| if a != b { c } else { 0.0 };
    match (node[f], node[g]) {
        (FIXED, FIXED) => {}
        (v, FIXED) => switch_cost(net, v as usize, cost(alpha, lg) - cost(lf, lg)),
        (FIXED, v) => switch_cost(net, v as usize, cost(lf, alpha) - cost(lf, lg)),
        (vf, vg) => {
            // E00 = a, E01 = b, E10 = d, E11 = 0, by Kolmogorov–Zabih:
            // a + (d − a)·x_f − d·x_g + (b + d − a)·(1 − x_f)·x_g.
            let (a, b, d) = (cost(lf, lg), cost(lf, alpha), cost(alpha, lg));
            switch_cost(net, vf as usize, d - a);
            switch_cost(net, vg as usize, -d);
            net.add_edge(vf as usize, vg as usize, b + d - a, 0.0);
        }
    }
}

/// Adds cost `k` to node v's switching (k > 0), or −k to its keeping (k < 0), up to a constant.
fn switch_cost(net: &mut FlowNetwork, v: usize, k: f64) {
    if k > 0.0 {
        net.add_terminal(v, k, 0.0);
    } else if k < 0.0 {
        net.add_terminal(v, 0.0, -k);
    }
}
