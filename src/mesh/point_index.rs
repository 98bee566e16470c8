use rstar::primitives::GeomWithData;
use rstar::RTree;

/// Nearest-neighbour queries over a fixed set of 3D points (an R*-tree, which copes with
/// duplicate and degenerate point sets).
pub struct PointIndex {
    tree: RTree<GeomWithData<[f64; 3], usize>>,
}

impl PointIndex {
    /// Indexes #N×3 `points`; queries answer indices into them.
    pub fn new(points: &[[f64; 3]]) -> Self {
        let items = points.iter().enumerate().map(|(i, &p)| GeomWithData::new(p, i)).collect();
        PointIndex { tree: RTree::bulk_load(items) }
    }

    /// The index of the point nearest to `p` (0 for an empty set).
    pub fn nearest(&self, p: [f64; 3]) -> usize {
        self.tree.nearest_neighbor(p).map_or(0, |n| n.data)
    }

    /// Whether some point lies within `radius` of `p`.
    pub fn any_within(&self, p: [f64; 3], radius: f64) -> bool {
        self.tree.locate_within_distance(p, radius * radius).next().is_some()
    }

    /// The indices of the points within `radius` of `p`, in no order.
    pub fn all_within(&self, p: [f64; 3], radius: f64) -> impl Iterator<Item = usize> + '_ {
        self.tree.locate_within_distance(p, radius * radius).map(|n| n.data)
    }

    /// The indices of the `k` points nearest to `p`, nearest first.
    pub fn nearest_k(&self, p: [f64; 3], k: usize) -> Vec<usize> {
        self.tree.nearest_neighbor_iter(p).take(k).map(|n| n.data).collect()
    }
}
