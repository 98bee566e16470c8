use super::FaceGraph;
use crate::mesh::trimesh::{norm, sub};
use crate::mesh::{BoundingBox, PointIndex};
use nalgebra::DMatrix;
use std::collections::{HashMap, VecDeque};

/// Gives every face no walk reached (its row of `p`, #F×K label probabilities, all zero) a
/// label: that of the nearest reached face across the face graph, for faces the walk's
/// probabilities underflowed on (behind strong creases); else, for a piece with no seed and no
/// link to one, one label for all of them in each connected piece (`pieces()`, #F, asked for
/// only then) — the one their nearest labelled faces by centroid give most of their area
/// (`areas`, #F), counting only the faces that touch a labelled face where some do (a rim takes
/// the label of the bridge bar it holds, not that of a hinge beyond its end piece) — so that
/// no piece takes a label by accident and none is split between two (a temple half front
/// where it nears the hinge); a piece whose mirror image across the frame's
/// plane of symmetry was reached takes instead the label most of its partner's area holds (a
/// temple seeded on one side only). A label held on lenses only is a lens's: a piece that is no
/// lens does not take it from a lens beside it (a rim around its lens), and a lens takes it
/// where one is seeded. `structure()` gives, per face, its piece and whether it is in a lens
/// (`lens_faces`), and per piece its mirror partner (`mirror_pieces`). Returns how many faces
/// were labelled that way.
pub fn label_unreached(p: &mut DMatrix<f64>, graph: &FaceGraph, areas: &[f64], structure: impl FnOnce() -> PieceStructure) -> usize {
    let mut label: Vec<Option<usize>> = (0..p.nrows()).map(|f| (p.row(f).sum() > UNREACHED).then(|| most_probable(p, f))).collect();
    let unreached = label.iter().filter(|l| l.is_none()).count();
    if unreached == 0 || unreached == label.len() {
        return 0;
    }
    let PieceStructure { pieces, mirrors, lenses, lenses_apart } = structure();
    spread_over_graph(graph, &mut label, lenses_apart.then_some(&lenses[..]));
    if label.iter().any(Option::is_none) {
        let group = unreached_groups(graph, &label, &pieces);
        let votes = group_votes(graph, &label, &group, &lenses, areas, p.ncols());
        let held = labels_held(&label, &pieces, areas, p.ncols());
        let mut most: HashMap<usize, usize> = votes.into_iter().map(|(k, v)| (k, largest(&v))).collect();
        // A group below the pieces' count is a whole piece no walk reached.
        for (k, l) in most.iter_mut().filter(|(&k, _)| k < mirrors.len()) {
            if let Some(j) = mirrors[*k].filter(|&j| held.get(j).is_some_and(|h| h.iter().any(|&a| a > 0.0))) {
                *l = largest(&held[j]);
            }
        }
        for (f, l) in label.iter_mut().enumerate().filter(|(_, l)| l.is_none()) {
            *l = most.get(&group[f]).copied();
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

/// Per group of unreached faces (`group`, #F), the area each label gets: each face's nearest
/// labelled face by centroid votes with its area, a lens's label (`lens_labels`) only for lenses
/// and another only for the rest where they have one; only the faces touching their nearest
/// labelled face (within `CONTACT_GAP` of the diagonal) vote where any does.
fn group_votes(graph: &FaceGraph, label: &[Option<usize>], group: &[usize], lenses: &[bool], areas: &[f64], classes: usize) -> HashMap<usize, Vec<f64>> {
    let lens_label = lens_labels(label, lenses, areas, classes);
    let [others, lensy] = [false, true].map(|lens| Nearest::new(graph, label, |l| lens_label[l] == lens));
    let all = Nearest::new(graph, label, |_| true);
    let contact = CONTACT_GAP * BoundingBox::of(&graph.centroids).map_or(0.0, |b| b.diagonal());
    let mut votes = HashMap::<usize, [Vec<f64>; 2]>::new();
    for f in (0..label.len()).filter(|&f| label[f].is_none()) {
        let own = if lenses[f] { &lensy } else { &others };
        let (nearest, distance) = own.label(graph.centroids[f]).or_else(|| all.label(graph.centroids[f])).unwrap_or((0, 0.0));
        let [anywhere, touching] = votes.entry(group[f]).or_insert_with(|| [vec![0.0; classes], vec![0.0; classes]]);
        anywhere[nearest] += areas[f];
        if distance <= contact {
            touching[nearest] += areas[f];
        }
    }
    votes.into_iter().map(|(k, [anywhere, touching])| (k, if touching.iter().any(|&a| a > 0.0) { touching } else { anywhere })).collect()
}

/// What [`label_unreached`] needs of a frame's structure, each asked for only when a piece
/// was not reached.
pub struct PieceStructure {
    /// #F: each face's connected piece.
    pub pieces: Vec<usize>,
    /// #P: each piece's mirror image across the frame's plane of symmetry.
    pub mirrors: Vec<Option<usize>>,
    /// #F: whether each face is in a lens.
    pub lenses: Vec<bool>,
    /// Whether labels keep to lenses or off them (`keep_lens_labels_on_lenses` applied): then
    /// no label spreads across a lens's rim either.
    pub lenses_apart: bool,
}

/// The labelled faces whose label passes a test, for the nearest of them by centroid.
struct Nearest {
    labels: Vec<usize>,
    points: Vec<[f64; 3]>,
    tree: Option<PointIndex>,
}

impl Nearest {
    fn new(graph: &FaceGraph, label: &[Option<usize>], keep: impl Fn(usize) -> bool) -> Self {
        let faces: Vec<usize> = (0..label.len()).filter(|&f| label[f].is_some_and(&keep)).collect();
        let labels = faces.iter().map(|&f| label[f].unwrap_or(0)).collect();
        let points: Vec<[f64; 3]> = faces.iter().map(|&f| graph.centroids[f]).collect();
        let tree = (!faces.is_empty()).then(|| PointIndex::new(&points));
        Nearest { labels, points, tree }
    }

    fn label(&self, at: [f64; 3]) -> Option<(usize, f64)> {
        self.tree.as_ref().map(|t| {
            let i = t.nearest(at);
            (self.labels[i], norm(sub(self.points[i], at)))
        })
    }
}

/// #K: whether each label lies on lenses (`lenses`, #F) for at least `LENS_LABEL_SHARE` of
/// its labelled area.
fn lens_labels(label: &[Option<usize>], lenses: &[bool], areas: &[f64], classes: usize) -> Vec<bool> {
    let (mut on_lens, mut total) = (vec![0.0; classes], vec![0.0; classes]);
    for f in (0..label.len()).filter(|&f| label[f].is_some()) {
        let l = label[f].unwrap_or(0);
        total[l] += areas[f];
        if lenses[f] {
            on_lens[l] += areas[f];
        }
    }
    (0..classes).map(|l| total[l] > 0.0 && on_lens[l] >= LENS_LABEL_SHARE * total[l]).collect()
}

/// Touching, as a share of the frame's diagonal: 0.002 and 0.02 measure within 0.0015 of it
/// (docs/segmentation.md, 2026-12-20).
const CONTACT_GAP: f64 = 0.005;

/// A lens welded to its rim may lend a little of the lens label to the rim's edge.
const LENS_LABEL_SHARE: f64 = 0.9;

/// Per piece (#P), the area each label holds on it among the labelled faces.
fn labels_held(label: &[Option<usize>], pieces: &[usize], areas: &[f64], classes: usize) -> Vec<Vec<f64>> {
    let mut held = vec![vec![0.0; classes]; pieces.iter().max().map_or(0, |&k| k + 1)];
    for f in (0..label.len()).filter(|&f| label[f].is_some()) {
        held[pieces[f]][label[f].unwrap_or(0)] += areas[f];
    }
    held
}

fn largest(v: &[f64]) -> usize {
    (0..v.len()).max_by(|&a, &b| v[a].total_cmp(&v[b])).unwrap_or(0)
}

/// Breadth-first from the labelled faces: each unlabelled face it reaches takes the label of
/// the face it was reached from, never across a lens's rim when `lenses` (#F) is given.
fn spread_over_graph(graph: &FaceGraph, label: &mut [Option<usize>], lenses: Option<&[bool]>) {
    let mut queue: VecDeque<usize> = (0..label.len()).filter(|&f| label[f].is_some()).collect();
    let apart = |f: usize, g: usize| lenses.is_some_and(|l| l[f] != l[g]);
    while let Some(f) = queue.pop_front() {
        for &(g, _) in &graph.neighbours[f] {
            let g = g as usize;
            if label[g].is_none() && !apart(f, g) {
                label[g] = label[f];
                queue.push_back(g);
            }
        }
    }
}

/// #F: which faces still without a label vote together — all of a piece none of whose faces
/// has a label (`pieces`, #F), else each connected set of them across the face graph (a
/// piece's sheets that no walk reached may be parts of their own).
fn unreached_groups(graph: &FaceGraph, label: &[Option<usize>], pieces: &[usize]) -> Vec<usize> {
    let count = pieces.iter().max().map_or(0, |&k| k + 1);
    let mut reached = vec![false; count];
    (0..label.len()).filter(|&f| label[f].is_some()).for_each(|f| reached[pieces[f]] = true);
    let mut group: Vec<usize> = pieces.to_vec();
    let mut next = count;
    for start in (0..label.len()).filter(|&f| label[f].is_none() && reached[pieces[f]]) {
        if group[start] >= count {
            continue;
        }
        group[start] = next;
        let mut stack = vec![start];
        while let Some(f) = stack.pop() {
            for &(g, _) in &graph.neighbours[f] {
                let g = g as usize;
                if label[g].is_none() && group[g] < count {
                    group[g] = next;
                    stack.push(g);
                }
            }
        }
        next += 1;
    }
    group
}

fn most_probable(p: &DMatrix<f64>, f: usize) -> usize {
    (0..p.ncols()).max_by(|&a, &b| p[(f, a)].total_cmp(&p[(f, b)])).unwrap_or(0)
}

/// A walk's probabilities sum to 1 where it arrives; below this, it never did.
const UNREACHED: f64 = 1e-6;
