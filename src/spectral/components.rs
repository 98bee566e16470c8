use nalgebra_sparse::{CooMatrix, CscMatrix};

/// One connected piece of a block-diagonal L, M: its vertices and its own blocks.
pub struct Block {
    /// Global vertex index of each local vertex.
    pub vertices: Vec<usize>,
    pub l: CscMatrix<f64>,
    pub mass: Vec<f64>,
}

/// Splits #V×#V `l` and #V `mass` into the blocks of the connected components given by
/// `component` (#V labels 0..count). Pieces are solved apart because each contributes its own
/// zero eigenvalue and a single Krylov space cannot hold two copies of one eigenvalue.
pub fn split_blocks(l: &CscMatrix<f64>, mass: &[f64], component: &[u32], count: usize) -> Vec<Block> {
    let mut vertices: Vec<Vec<usize>> = vec![Vec::new(); count];
    let mut local = vec![0usize; mass.len()];
    for (v, &c) in component.iter().enumerate() {
        local[v] = vertices[c as usize].len();
        vertices[c as usize].push(v);
    }
    let mut coos: Vec<CooMatrix<f64>> = vertices.iter().map(|vs| CooMatrix::new(vs.len(), vs.len())).collect();
    for (i, j, &v) in l.triplet_iter() {
        let c = component[i] as usize;
        debug_assert_eq!(c, component[j] as usize, "L couples two components");
        coos[c].push(local[i], local[j], v);
    }
    vertices
        .into_iter()
        .zip(coos)
        .map(|(vs, coo)| Block { mass: vs.iter().map(|&v| mass[v]).collect(), l: CscMatrix::from(&coo), vertices: vs })
        .collect()
}
