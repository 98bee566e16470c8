use super::transfer::{label_with_set, prepare};
use super::{load_mesh_with_files, read_labels, read_mesh_labels, write_labels, Io};
use crate::learn::TrainedModel;
use crate::segment::Segmenter;
use crate::transfer::TemplateSet;

pub struct TrainArgs<'a> {
    pub meshes: &'a [String],
    /// One `.seg` per mesh.
    pub labels: &'a [String],
    pub names: Option<&'a [String]>,
    /// `templates` or `report`.
    pub method: &'a str,
    pub out: &'a str,
}

/// Makes one file from meshes and their `.seg` labels: a template set (zip) or the report's
/// trained model (JSON).
pub fn train(args: &TrainArgs, io: &mut dyn Io) -> Result<(), String> {
    if args.meshes.len() != args.labels.len() || args.meshes.is_empty() {
        return Err(format!("give one --labels per --mesh ({} meshes, {} label files)", args.meshes.len(), args.labels.len()));
    }
    match args.method {
        "templates" => template_set(args, io),
        "report" => report_model(args, io),
        other => Err(format!("--method {other}: give templates or report")),
    }
}

/// Label names: those given (one per label) or label0, label1, ...
fn label_names(names: Option<&[String]>, classes: usize) -> Result<Vec<String>, String> {
    match names {
        Some(n) if n.len() >= classes => Ok(n.to_vec()),
        Some(n) => Err(format!("{} label names for {classes} labels", n.len())),
        None => Ok((0..classes).map(|i| format!("label{i}")).collect()),
    }
}

/// Every mesh with its files and labels, as a template set: nothing is computed, so `train`
/// is as quick as reading the files.
fn template_set(args: &TrainArgs, io: &mut dyn Io) -> Result<(), String> {
    let mut loaded = Vec::new();
    for (path, seg) in args.meshes.iter().zip(args.labels) {
        let (mesh, files) = load_mesh_with_files(path, io)?;
        let labels = read_mesh_labels(&mesh, seg, io)?;
        loaded.push((path, mesh, files, labels));
    }
    let classes = loaded.iter().flat_map(|l| l.3.iter().copied()).max().unwrap_or(0) as usize + 1;
    let mut set = TemplateSet::new(label_names(args.names, classes)?).map_err(|e| e.to_string())?;
    // Exports often share a file name (scene.gltf): such templates take their folder's too.
    let shared = |path: &str| loaded.iter().filter(|l| path_tail(l.0, 1) == path_tail(path, 1)).count() > 1;
    let names: Vec<String> = loaded.iter().map(|l| path_tail(l.0, if shared(l.0) { 2 } else { 1 })).collect();
    for ((_, mesh, files, labels), name) in loaded.into_iter().zip(names) {
        set.push(&name, files, &mesh, &labels).map_err(|e| e.to_string())?;
    }
    io.write(args.out, &set.to_zip().map_err(|e| e.to_string())?)
}

/// The last `parts` components of `path` ("eyeglasses/scene.gltf" for 2).
fn path_tail(path: &str, parts: usize) -> String {
    let all: Vec<&str> = path.split(['/', '\\']).filter(|c| !c.is_empty()).collect();
    all[all.len().saturating_sub(parts)..].join("/")
}

fn report_model(args: &TrainArgs, io: &mut dyn Io) -> Result<(), String> {
    let mut prepared = Vec::new();
    for (mesh, seg) in args.meshes.iter().zip(args.labels) {
        let s = prepare(mesh, io)?;
        let l = read_labels(&s, seg, io)?;
        prepared.push((s, l));
    }
    let classes = prepared.iter().flat_map(|(_, l)| l.iter().copied()).max().unwrap_or(0) as usize + 1;
    let names = label_names(args.names, classes)?;
    let examples: Vec<(&Segmenter, &[u32])> = prepared.iter().map(|(s, l)| (s, l.as_slice())).collect();
    let model = TrainedModel::train(&examples, names).map_err(|e| e.to_string())?;
    io.write(args.out, model.to_json().as_bytes())
}

/// Labels a mesh with what `train` made: a template set (a zip) by transfer, else a model.
pub fn apply(model: &str, mesh: &str, out: &str, io: &mut dyn Io) -> Result<(), String> {
    let bytes = io.read(model)?;
    if bytes.starts_with(b"PK") {
        return label_with_set(model, mesh, out, io);
    }
    let model = TrainedModel::from_json(&String::from_utf8_lossy(&bytes)).map_err(|e| format!("{model}: {e}"))?;
    let s = prepare(mesh, io)?;
    let labels = model.apply(&s).map_err(|e| e.to_string())?;
    write_labels(&s, &labels, out, io)
}
