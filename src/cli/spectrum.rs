use super::{load_mesh_file, Io};
use crate::spectral::{spectrum, EigsOptions};
use web_time::Instant;

pub struct SpectrumArgs<'a> {
    pub mesh: &'a str,
    pub k: usize,
    pub out: Option<&'a str>,
    pub vectors: Option<&'a str>,
    pub timings: bool,
    pub matrices: Option<&'a str>,
}

/// Writes the k smallest eigenvalues, one per line; optionally the eigenvectors (one line per
/// welded vertex, k columns) and the stage times as JSON on stderr.
pub fn run(args: &SpectrumArgs, io: &mut dyn Io) -> Result<(), String> {
    let start = Instant::now();
    let mesh = load_mesh_file(args.mesh, io)?;
    let read = start.elapsed().as_secs_f64();
    let options = EigsOptions { k: args.k, ..Default::default() };
    let (eigen, t) = spectrum(&mesh, &options, &mut |_| true).map_err(|e| format!("{}: {e}", args.mesh))?;
    let values: String = eigen.values.iter().map(|v| format!("{v:.17e}\n")).collect();
    match args.out {
        Some(path) => io.write(path, values.as_bytes())?,
        None => io.stdout(&values),
    }
    if let Some(path) = args.vectors {
        let mut text = String::new();
        for row in eigen.vectors.row_iter() {
            let cells: Vec<String> = row.iter().map(|x| format!("{x:.17e}")).collect();
            text.push_str(&cells.join(" "));
            text.push('\n');
        }
        io.write(path, text.as_bytes())?;
    }
    if let Some(prefix) = args.matrices {
        write_matrices(&mesh, prefix, io)?;
    }
    if args.timings {
        let json = serde_json::json!({
            "file": args.mesh, "vertices": mesh.welded.mesh.vertex_count(), "faces": mesh.welded.mesh.face_count(),
            "k": eigen.values.len(), "read": read, "build": t.build, "factorise": t.factorise, "iterate": t.iterate,
            "total": start.elapsed().as_secs_f64(), "peak_memory_bytes": super::memory::peak_memory_bytes(),
        });
        io.stderr(&format!("{json}\n"));
    }
    Ok(())
}

/// L as a Matrix Market coordinate file and the mass diagonal as text, for outside solvers.
fn write_matrices(mesh: &crate::mesh::LoadedMesh, prefix: &str, io: &mut dyn Io) -> Result<(), String> {
    use std::fmt::Write;
    let l = crate::spectral::cotmatrix(&mesh.welded.mesh);
    let mut text = format!("%%MatrixMarket matrix coordinate real general\n{} {} {}\n", l.nrows(), l.ncols(), l.nnz());
    for (i, j, v) in l.triplet_iter() {
        let _ = writeln!(text, "{} {} {v:.17e}", i + 1, j + 1);
    }
    io.write(&format!("{prefix}.L.mtx"), text.as_bytes())?;
    let mass: String = crate::spectral::massmatrix(&mesh.welded.mesh).iter().map(|m| format!("{m:.17e}\n")).collect();
    io.write(&format!("{prefix}.M.txt"), mass.as_bytes())
}
