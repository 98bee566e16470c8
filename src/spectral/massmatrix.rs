use crate::mesh::TriMesh;

/// The lumped barycentric mass matrix of `mesh` as its #V diagonal: a third of the area of
/// every face around each vertex. Strictly positive (vertices with no area get a tiny floor).
pub fn massmatrix(mesh: &TriMesh) -> Vec<f64> {
    let mut m = vec![0.0; mesh.vertex_count()];
    for (f, area) in mesh.face_areas().into_iter().enumerate() {
        for &i in &mesh.faces[f] {
            m[i as usize] += area / 3.0;
        }
    }
    let mean = m.iter().sum::<f64>() / m.len().max(1) as f64;
    let floor = if mean > 0.0 { mean * 1e-12 } else { 1.0 };
    for v in &mut m {
        *v = v.max(floor);
    }
    m
}
