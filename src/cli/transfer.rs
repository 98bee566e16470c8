use super::{load_mesh_file, read_labels, write_labels, Io};
use crate::learn::TrainedModel;
use crate::segment::{Method, Seeds, Segmenter};
use crate::transfer::{transfer_labels, Template, TransferRule};
use crate::spectral::EigsOptions;
use web_time::Instant;

fn prepare(path: &str, io: &mut dyn Io) -> Result<Segmenter, String> {
    let mesh = load_mesh_file(path, io)?;
    Segmenter::with_spectrum(mesh, &EigsOptions::default(), &mut |_| true).map_err(|e| format!("{path}: {e}"))
}

/// Where a template's labels come from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TemplateLabels {
    /// A `.seg` file: one label per input face.
    Labels(String),
    /// A seeds JSON, segmented first.
    Seeds(String),
}

/// A template's labels per welded face, and the label names when the seeds file gives them.
fn template_labels(s: &Segmenter, source: &TemplateLabels, io: &mut dyn Io) -> Result<(Vec<u32>, Option<Vec<String>>), String> {
    match source {
        TemplateLabels::Labels(path) => Ok((read_labels(s, path, io)?, None)),
        TemplateLabels::Seeds(path) => {
            let seeds = Seeds::from_json(&String::from_utf8_lossy(&io.read(path)?)).map_err(|e| format!("{path}: {e}"))?;
            let resolved = seeds.resolve(&s.mesh.welded.clean_face).map_err(|e| format!("{path}: {e}"))?;
            let l = s.segment(&resolved, seeds.labels.len(), Method::Default).map_err(|e| e.to_string())?;
            Ok((l, Some(seeds.labels)))
        }
    }
}

pub struct TransferArgs<'a> {
    /// Each template mesh with where its labels come from.
    pub sources: &'a [(String, TemplateLabels)],
    pub target: &'a str,
    pub out: &'a str,
    pub confidence_out: Option<&'a str>,
    pub rule: &'a str,
    pub timings: bool,
}

/// Labels the target from the labelled (or seeded) templates; writes its labels (and, if asked,
/// one confidence in [0, 1] per input face).
pub fn run(args: &TransferArgs, io: &mut dyn Io) -> Result<(), String> {
    let start = Instant::now();
    let rule: TransferRule = args.rule.parse()?;
    if args.sources.is_empty() {
        return Err("give at least one --source with its --source-labels or --source-seeds".into());
    }
    let mut prepared = Vec::new();
    let mut names: Option<(String, Vec<String>)> = None;
    for (path, labels) in args.sources {
        let s = prepare(path, io)?;
        let (l, n) = template_labels(&s, labels, io)?;
        if let Some(n) = n {
            match &names {
                Some((first, m)) if *m != n => return Err(format!("templates name their labels differently: {first} has {m:?}, {path} has {n:?}")),
                _ => names = Some((path.clone(), n)),
            }
        }
        prepared.push((s, l));
    }
    let classes = prepared.iter().flat_map(|(_, l)| l.iter().copied()).max().unwrap_or(0) as usize + 1;
    let prepared_sources = start.elapsed().as_secs_f64();
    let target = prepare(args.target, io)?;
    let prepared_target = start.elapsed().as_secs_f64();
    let templates: Vec<Template> = prepared.iter().map(|(s, l)| Template { segmenter: s, labels: l }).collect();
    let result = transfer_labels(&templates, classes, &target, rule).map_err(|e| e.to_string())?;
    write_labels(&target, &result.labels, args.out, io)?;
    if let Some(path) = args.confidence_out {
        let text: String = target.mesh.to_input_faces(&result.confidence, 0.0).iter().map(|c| format!("{c:.4}\n")).collect();
        io.write(path, text.as_bytes())?;
    }
    if args.timings {
        let uncertain: f64 = (0..target.areas.len()).filter(|&f| result.confidence[f] < 0.5).map(|f| target.areas[f]).sum::<f64>() / target.areas.iter().sum::<f64>();
        let json = serde_json::json!({
            "rule": rule.name(), "templates": templates.len(), "fusion": "mean of the templates' label distributions",
            "source": prepared_sources, "target_spectrum": prepared_target - prepared_sources,
            "transfer_and_segment": start.elapsed().as_secs_f64() - prepared_target,
            "total": start.elapsed().as_secs_f64(), "seeds": result.seeds.len(), "uncertain_share": uncertain,
            "stages": result.timings,
        });
        io.stderr(&format!("{json}\n"));
    }
    Ok(())
}

/// Pairs each `--source` with the `--source-labels` or `--source-seeds` that follows it, in the
/// order given on the command line (`args` without the program name).
pub fn pair_sources(args: &[String]) -> Result<Vec<(String, TemplateLabels)>, String> {
    let mut out: Vec<(String, Option<TemplateLabels>)> = Vec::new();
    let mut i = 0;
    while i < args.len() {
        let (flag, inline) = match args[i].split_once('=') {
            Some((f, v)) if f.starts_with("--") => (f.to_string(), Some(v.to_string())),
            _ => (args[i].clone(), None),
        };
        let takes = matches!(flag.as_str(), "--source" | "--source-labels" | "--source-seeds");
        if takes {
            let value = match inline {
                Some(v) => v,
                None => {
                    i += 1;
                    args.get(i).cloned().ok_or_else(|| format!("{flag} needs a value"))?
                }
            };
            match flag.as_str() {
                "--source" => out.push((value, None)),
                other => {
                    let Some(last) = out.last_mut().filter(|s| s.1.is_none()) else {
                        return Err(format!("{other} {value}: give it right after its --source"));
                    };
                    last.1 = Some(if other == "--source-labels" { TemplateLabels::Labels(value) } else { TemplateLabels::Seeds(value) });
                }
            }
        }
        i += 1;
    }
    out.into_iter()
        .map(|(s, l)| l.map(|l| (s.clone(), l)).ok_or_else(|| format!("--source {s}: give its --source-labels or --source-seeds")))
        .collect()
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
