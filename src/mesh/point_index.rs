use kiddo::{ImmutableKdTree, SquaredEuclidean};
use std::num::NonZeroUsize;

/// Nearest-neighbour queries over a fixed set of 3D points (a k-d tree, which copes with
/// duplicate and degenerate point sets; four times an R*-tree's speed on the alignment's
/// queries, natively and in wasm).
pub struct PointIndex {
    tree: ImmutableKdTree<f64, 3>,
}

impl PointIndex {
    /// Indexes #N×3 `points`; queries answer indices into them. The tree's indices are u32, as
    /// a mesh's are: points past the 2³²−1st, which no mesh can have, are left out.
    pub fn new(points: &[[f64; 3]]) -> Self {
        let indexed = &points[..points.len().min(u32::MAX as usize)];
        PointIndex { tree: ImmutableKdTree::new_from_slice(indexed).unwrap_or_default() }
    }

    /// The index of the point nearest to `p` (0 for an empty set).
    pub fn nearest(&self, p: [f64; 3]) -> usize {
        self.tree.query(&p).nearest_one::<SquaredEuclidean<f64>>().execute().item as usize
    }

    /// Whether some point lies within `radius` of `p`.
    pub fn any_within(&self, p: [f64; 3], radius: f64) -> bool {
        self.tree.size() > 0 && self.tree.query(&p).nearest_one::<SquaredEuclidean<f64>>().execute().distance <= radius * radius
    }

    /// The indices of the points within `radius` of `p`, in no order.
    pub fn all_within(&self, p: [f64; 3], radius: f64) -> impl Iterator<Item = usize> + '_ {
        let found: Vec<_> = self.tree.query(&p).within::<SquaredEuclidean<f64>>(radius * radius).unsorted().execute();
        found.into_iter().map(|n| n.item as usize)
    }

    /// The indices of the `k` points nearest to `p`, nearest first.
    pub fn nearest_k(&self, p: [f64; 3], k: usize) -> Vec<usize> {
        let Some(k) = NonZeroUsize::new(k) else { return Vec::new() };
        let found: Vec<_> = self.tree.query(&p).nearest_n::<SquaredEuclidean<f64>>(k).execute();
        found.into_iter().map(|n| n.item as usize).collect()
    }
}
