use super::FaceGraph;

/// Connected regions of equal label over `graph`: #F region ids (`labels` #F) and their count,
/// numbered in the order of each region's first face.
pub fn label_regions(graph: &FaceGraph, labels: &[u32]) -> (Vec<u32>, usize) {
    // Union–find over the neighbour lists read in order: a depth-first walk that jumps about
    // the lists took 2–6 times as long on a 56k-face frame (docs/segmentation.md).
    let mut parent: Vec<u32> = (0..labels.len() as u32).collect();
    for (f, neighbours) in graph.neighbours.iter().enumerate() {
        for &(g, _) in neighbours {
            if g as usize > f && labels[g as usize] == labels[f] {
                join(&mut parent, f as u32, g);
            }
        }
    }
    let mut region = vec![u32::MAX; labels.len()];
    let mut count = 0u32;
    for f in 0..labels.len() {
        let root = root(&mut parent, f as u32) as usize;
        if region[root] == u32::MAX {
            region[root] = count;
            count += 1;
        }
        region[f] = region[root];
    }
    (region, count as usize)
}

/// Joins the sets of `a` and `b`, the smaller root becoming the set's: a root is then always
/// its set's first face.
fn join(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (root(parent, a), root(parent, b));
    parent[ra.max(rb) as usize] = ra.min(rb);
}

/// The root of `x`'s set, halving the path there.
fn root(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let grandparent = parent[parent[x as usize] as usize];
        parent[x as usize] = grandparent;
        x = grandparent;
    }
    x
}

