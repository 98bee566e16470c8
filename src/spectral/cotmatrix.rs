use crate::mesh::trimesh::{cross, dot, norm, sub};
use crate::mesh::TriMesh;
use nalgebra_sparse::{CooMatrix, CscMatrix};

/// Beyond this |cot θ| (an angle under about 0.06°) a triangle is treated as degenerate.
const MAX_COT: f64 = 1e3;

/// The cotangent Laplacian of `mesh`: a #V×#V symmetric positive semi-definite matrix with
/// L_ij = −(cot α_ij + cot β_ij)/2 and rows summing to zero (the negative of libigl's sign).
/// Near-degenerate triangles get non-negative clamped weights instead, which keeps L positive
/// semi-definite and free of inf/NaN.
pub fn cotmatrix(mesh: &TriMesh) -> CscMatrix<f64> {
    let n = mesh.vertex_count();
    let mut coo = CooMatrix::new(n, n);
    for f in 0..mesh.face_count() {
        let ids = mesh.faces[f].map(|i| i as usize);
        let weights = triangle_weights(&mesh.corners(f));
        for k in 0..3 {
            // Edge opposite corner k joins corners k+1 and k+2.
            let (i, j) = (ids[(k + 1) % 3], ids[(k + 2) % 3]);
            let w = 0.5 * weights[k];
            coo.push(i, j, -w);
            coo.push(j, i, -w);
            coo.push(i, i, w);
            coo.push(j, j, w);
        }
    }
    CscMatrix::from(&coo)
}

/// cot of each corner's angle; clamped to [0, MAX_COT] if any is out of range.
fn triangle_weights(t: &[[f64; 3]; 3]) -> [f64; 3] {
    let cot = |k: usize| {
        let (a, b) = (sub(t[(k + 1) % 3], t[k]), sub(t[(k + 2) % 3], t[k]));
        let s = norm(cross(a, b));
        let c = dot(a, b);
        if s > 0.0 { c / s } else { f64::INFINITY.copysign(c) }
    };
    let w = [cot(0), cot(1), cot(2)];
    if w.iter().all(|c| c.is_finite() && c.abs() <= MAX_COT) {
        w
    } else {
        // Any PSD choice works here; non-negative weights make this triangle a graph Laplacian.
        w.map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, MAX_COT) })
    }
}
