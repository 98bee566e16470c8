use super::{load_mesh_file, write_labels, Io};
use crate::segment::{Method, Seeds, Segmenter};
use crate::spectral::EigsOptions;
use web_time::Instant;

/// Segments MESH from the seeds JSON and writes one label per input face (PSB `.seg`).
pub fn run(mesh: &str, seeds: &str, method: &str, out: &str, timings: bool, io: &mut dyn Io) -> Result<(), String> {
    let start = Instant::now();
    let method: Method = method.parse().map_err(|e| format!("{e}"))?;
    let text = io.read(seeds)?;
    let seeds = Seeds::from_json(&String::from_utf8_lossy(&text)).map_err(|e| format!("{seeds}: {e}"))?;
    let loaded = load_mesh_file(mesh, io)?;
    let resolved = seeds.resolve(&loaded.welded.clean_face).map_err(|e| e.to_string())?;
    let read = start.elapsed().as_secs_f64();
    let segmenter = Segmenter::new(loaded, &EigsOptions::default());
    let graph = start.elapsed().as_secs_f64();
    if method == Method::Report {
        segmenter.spectrum().map_err(|e| format!("{mesh}: {e}"))?;
    }
    let spectrum = start.elapsed().as_secs_f64();
    let labels = segmenter.segment(&resolved, seeds.labels.len(), method).map_err(|e| e.to_string())?;
    let labelled = start.elapsed().as_secs_f64();
    write_labels(&segmenter, &labels, out, io)?;
    if timings {
        // The default method never reads the spectrum: its stage is 0 unless `--method report`.
        let json = serde_json::json!({"read": read, "graph": graph - read, "spectrum": spectrum - graph, "segment": labelled - spectrum, "write": start.elapsed().as_secs_f64() - labelled, "total": start.elapsed().as_secs_f64()});
        io.stderr(&format!("{json}\n"));
    }
    Ok(())
}
