use super::TriMesh;
use std::fmt::Write;

/// Writes `mesh` as OFF text (#V positions, #F triangles), full f64 precision.
pub fn write_off(mesh: &TriMesh) -> String {
    let mut out = format!("OFF\n{} {} 0\n", mesh.vertex_count(), mesh.face_count());
    for p in &mesh.positions {
        let _ = writeln!(out, "{} {} {}", p[0], p[1], p[2]);
    }
    for f in &mesh.faces {
        let _ = writeln!(out, "3 {} {} {}", f[0], f[1], f[2]);
    }
    out
}
