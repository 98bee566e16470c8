use crate::mesh::TriMesh;
use nalgebra::DMatrix;

/// Per vertex, the share of the area around it that each label holds: `labels` #F over
/// `classes` labels → #V×K rows summing to 1 (0 for a vertex with no area).
pub fn vertex_label_distribution(mesh: &TriMesh, labels: &[u32], classes: usize) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(mesh.vertex_count(), classes);
    for (f, area) in mesh.face_areas().into_iter().enumerate() {
        for &v in &mesh.faces[f] {
            out[(v as usize, labels[f] as usize)] += area;
        }
    }
    for mut row in out.row_iter_mut() {
        let total = row.sum();
        if total > 0.0 {
            row /= total;
        }
    }
    out
}

/// Per face, the mean of its vertices' rows of `per_vertex` (#V×K) taken through `map`
/// (#V of the face's mesh ↦ a row of `per_vertex`). #F×K.
pub fn face_label_distribution(mesh: &TriMesh, map: &[usize], per_vertex: &DMatrix<f64>) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(mesh.face_count(), per_vertex.ncols());
    for (f, face) in mesh.faces.iter().enumerate() {
        for &v in face {
            let row = per_vertex.row(map[v as usize]);
            for (c, x) in row.iter().enumerate() {
                out[(f, c)] += x / 3.0;
            }
        }
    }
    out
}
