use super::{FaceGraph, SegmentError};
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, Side};
use nalgebra::DMatrix;

/// Label probabilities (#F×K) of a random walk on `graph` that starts at the unseeded faces
/// and stops at the seeds (`seeds`: face, label): L_uu x = −L_us s.
pub fn random_walk(
    graph: &FaceGraph,
    seeds: &[(usize, u32)],
    classes: usize,
) -> Result<DMatrix<f64>, SegmentError> {
    let n = graph.neighbours.len();
    let mut seeded = vec![u32::MAX; n];
    for &(f, l) in seeds {
        seeded[f] = l;
    }
    let mut unknown = vec![usize::MAX; n];
    let mut faces = Vec::new();
    for f in 0..n {
        if seeded[f] == u32::MAX {
            unknown[f] = faces.len();
            faces.push(f);
        }
    }
    // Faces that no walk reaches (no seed in their component) still need a solvable system.
    let floor = 1e-9;
    let mut entries = Vec::new();
    let mut rhs = Mat::<f64>::zeros(faces.len(), classes);
    for (u, &f) in faces.iter().enumerate() {
        let mut degree = 0.0;
        for &(g, w) in &graph.neighbours[f] {
            degree += w;
            match unknown[g as usize] {
                usize::MAX => rhs[(u, seeded[g as usize] as usize)] += w,
                v if v < u => entries.push(Triplet::new(u as u32, v as u32, -w)),
                _ => {}
            }
        }
        entries.push(Triplet::new(u as u32, u as u32, degree + floor));
    }
    let fail = |e: &dyn std::fmt::Debug| SegmentError::Factorisation(format!("{e:?}"));
    let a = SparseColMat::<u32, f64>::try_new_from_triplets(faces.len(), faces.len(), &entries).map_err(|e| fail(&e))?;
    let symbolic = SymbolicLlt::try_new(a.symbolic(), Side::Lower).map_err(|e| fail(&e))?;
    let llt = Llt::try_new_with_symbolic(symbolic, a.as_ref(), Side::Lower).map_err(|e| fail(&e))?;
    llt.solve_in_place(rhs.as_mut());
    let mut out = DMatrix::zeros(n, classes);
    for f in 0..n {
        match unknown[f] {
            usize::MAX => out[(f, seeded[f] as usize)] = 1.0,
            u => (0..classes).for_each(|k| out[(f, k)] = rhs[(u, k)]),
        }
    }
    Ok(out)
}
