use crate::mesh::TriMesh;
use nalgebra::DMatrix;

/// Per-face values from #V×d per-vertex values: the mean over each face's 3 vertices (#F×d).
pub fn face_average(mesh: &TriMesh, per_vertex: &DMatrix<f64>) -> DMatrix<f64> {
    let d = per_vertex.ncols();
    let mut out = DMatrix::zeros(mesh.face_count(), d);
    for (f, face) in mesh.faces.iter().enumerate() {
        for c in 0..d {
            out[(f, c)] = face.iter().map(|&v| per_vertex[(v as usize, c)]).sum::<f64>() / 3.0;
        }
    }
    out
}
