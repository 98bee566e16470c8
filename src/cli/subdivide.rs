use super::{load_mesh_file, Io};
use crate::generate::subdivide;
use crate::mesh::write_off;

/// Splits every triangle in four, `times` times over, and writes the result as OFF.
pub fn run(mesh: &str, times: usize, out: &str, io: &mut dyn Io) -> Result<(), String> {
    let mut m = load_mesh_file(mesh, io)?.welded.mesh;
    for _ in 0..times {
        m = subdivide(&m, false);
    }
    io.write(out, write_off(&m).as_bytes())
}
