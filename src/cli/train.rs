use super::transfer::prepare;
use super::{read_labels, write_labels, Io};
use crate::learn::TrainedModel;
use crate::segment::Segmenter;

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
