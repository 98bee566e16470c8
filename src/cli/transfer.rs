use super::{load_mesh_file, read_labels, write_labels, Io};
use crate::segment::{transfer_seeds, Method, Seeds, Segmenter, TrainedModel, TransferRule};
use crate::spectral::EigsOptions;
use web_time::Instant;

fn prepare(path: &str, io: &mut dyn Io) -> Result<Segmenter, String> {
    let mesh = load_mesh_file(path, io)?;
    Segmenter::new(mesh, &EigsOptions::default(), &mut |_| true).map_err(|e| format!("{path}: {e}"))
}

/// The template's labels per welded face: from a `.seg` file, or by segmenting it from seeds.
fn template_labels(s: &Segmenter, labels: Option<&str>, seeds: Option<&str>, io: &mut dyn Io) -> Result<(Vec<u32>, usize), String> {
    match (labels, seeds) {
        (Some(path), _) => {
            let l = read_labels(s, path, io)?;
            let classes = l.iter().copied().max().unwrap_or(0) as usize + 1;
            Ok((l, classes))
        }
        (None, Some(path)) => {
            let seeds = Seeds::from_json(&String::from_utf8_lossy(&io.read(path)?)).map_err(|e| format!("{path}: {e}"))?;
            let resolved = seeds.resolve(&s.mesh.welded.clean_face).map_err(|e| format!("{path}: {e}"))?;
            let l = s.segment(&resolved, seeds.labels.len(), Method::Default).map_err(|e| e.to_string())?;
            Ok((l, seeds.labels.len()))
        }
        (None, None) => Err("give --source-labels or --source-seeds".into()),
    }
}

pub struct TransferArgs<'a> {
    pub source: &'a str,
    pub source_labels: Option<&'a str>,
    pub source_seeds: Option<&'a str>,
    pub target: &'a str,
    pub out: &'a str,
    pub rule: &'a str,
    pub timings: bool,
}

/// Aligns the target onto the labelled source, carries seeds across and segments the target.
pub fn run(args: &TransferArgs, io: &mut dyn Io) -> Result<(), String> {
    let start = Instant::now();
    let rule: TransferRule = args.rule.parse()?;
    let source = prepare(args.source, io)?;
    let (labels, classes) = template_labels(&source, args.source_labels, args.source_seeds, io)?;
    let prepared_source = start.elapsed().as_secs_f64();
    let target = prepare(args.target, io)?;
    let prepared_target = start.elapsed().as_secs_f64();
    let (seeds, residual) = transfer_seeds(&source, &labels, &target, rule);
    let result = target.segment_carried(&seeds, classes).map_err(|e| e.to_string())?;
    write_labels(&target, &result, args.out, io)?;
    if args.timings {
        let json = serde_json::json!({
            "source": prepared_source, "target_spectrum": prepared_target - prepared_source,
            "transfer_and_segment": start.elapsed().as_secs_f64() - prepared_target,
            "total": start.elapsed().as_secs_f64(), "alignment_residual": residual, "seeds": seeds.len(),
        });
        io.stderr(&format!("{json}\n"));
    }
    Ok(())
}

/// Trains a model on pairs of meshes and `.seg` labels; writes it as JSON.
pub fn train(meshes: &[String], labels: &[String], names: Option<&[String]>, out: &str, io: &mut dyn Io) -> Result<(), String> {
    if meshes.len() != labels.len() || meshes.is_empty() {
        return Err(format!("give one --labels per --mesh ({} meshes, {} label files)", meshes.len(), labels.len()));
    }
    let mut prepared = Vec::new();
    for (mesh, seg) in meshes.iter().zip(labels) {
        let s = prepare(mesh, io)?;
        let l = read_labels(&s, seg, io)?;
        prepared.push((s, l));
    }
    let classes = prepared.iter().flat_map(|(_, l)| l.iter().copied()).max().unwrap_or(0) as usize + 1;
    let names: Vec<String> = match names {
        Some(n) if n.len() == classes => n.to_vec(),
        Some(n) => return Err(format!("{} label names for {classes} labels", n.len())),
        None => (0..classes).map(|i| format!("label{i}")).collect(),
    };
    let examples: Vec<(&Segmenter, &[u32])> = prepared.iter().map(|(s, l)| (s, l.as_slice())).collect();
    let model = TrainedModel::train(&examples, names).map_err(|e| e.to_string())?;
    io.write(out, model.to_json().as_bytes())
}

/// Labels a mesh with a trained model.
pub fn apply(model: &str, mesh: &str, out: &str, io: &mut dyn Io) -> Result<(), String> {
    let model = TrainedModel::from_json(&String::from_utf8_lossy(&io.read(model)?)).map_err(|e| format!("{model}: {e}"))?;
    let s = prepare(mesh, io)?;
    let labels = model.apply(&s).map_err(|e| e.to_string())?;
    write_labels(&s, &labels, out, io)
}
