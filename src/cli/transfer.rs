use super::{load_mesh_file, read_labels, write_labels, Io};
use crate::mesh::LoadedMesh;
use crate::segment::{Method, Seeds, Segmenter};
use super::carry_on_threads::transfer_on_threads;
use crate::transfer::{Template, TemplateSet, TransferRule, Transferred};
use crate::spectral::EigsOptions;
use web_time::Instant;

pub(super) fn prepare(path: &str, io: &mut dyn Io) -> Result<Segmenter, String> {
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
    /// Template sets, each of whose templates is one more.
    pub sets: &'a [String],
    pub targets: &'a [String],
    /// The labels of a single target.
    pub out: Option<&'a str>,
    /// Or a folder for every target's `<stem>.seg`.
    pub out_dir: Option<&'a str>,
    pub confidence_out: Option<&'a str>,
    pub confidence_out_dir: Option<&'a str>,
    pub rule: &'a str,
    pub timings: bool,
}

/// The prepared templates, with their labels per welded face.
struct Templates {
    prepared: Vec<(Segmenter, Vec<u32>)>,
    classes: usize,
    seconds: f64,
}

/// Labels every target from the labelled (or seeded) templates, prepared once; writes each
/// target's labels (and, if asked, one confidence in [0, 1] per input face). A target that
/// fails is reported by name and the others still get labelled; the run then fails.
pub fn run(args: &TransferArgs, io: &mut dyn Io) -> Result<(), String> {
    let rule: TransferRule = args.rule.parse()?;
    let outputs = output_paths(args)?;
    let templates = prepare_templates(args.sources, args.sets, io)?;
    let total = args.targets.len();
    let mut failed = Vec::new();
    let mut done = 0;
    let mut finish = |i: usize, labelled: Result<Labelled, String>, io: &mut dyn Io| {
        let target = &args.targets[i];
        done += 1;
        io.progress(done, total, target);
        let (out, confidence) = &outputs[i];
        match labelled.and_then(|l| write_target(&l, target, out, confidence.as_deref(), io)) {
            Ok(json) if args.timings => io.stderr(&format!("{json}\n")),
            Ok(_) => {}
            Err(e) => {
                io.stderr(&format!("{target}: not labelled: {e}\n"));
                failed.push(target.clone());
            }
        }
    };
    io.progress(0, total, &args.targets[0]);
    label_targets(&templates, args.targets, rule, io, &mut finish);
    match failed.len() {
        0 => Ok(()),
        n => Err(format!("{n} of {} targets could not be labelled: {}", args.targets.len(), failed.join(", "))),
    }
}

/// Where each target's labels and confidence go: `--out` for a single target, else
/// `--out-dir/<stem>.seg` (refusing two targets of one stem).
fn output_paths(args: &TransferArgs) -> Result<Vec<(String, Option<String>)>, String> {
    if args.targets.is_empty() {
        return Err("give at least one --target".into());
    }
    if args.sources.is_empty() && args.sets.is_empty() {
        return Err("give at least one --source with its --source-labels or --source-seeds, or --templates".into());
    }
    let several = args.targets.len() > 1;
    if several && (args.out.is_some() || args.confidence_out.is_some()) {
        return Err(format!("{} targets: give --out-dir (and --confidence-out-dir), not --out", args.targets.len()));
    }
    let mut seen = std::collections::HashMap::new();
    args.targets
        .iter()
        .map(|t| {
            let stem = stem_of(t);
            if let Some(other) = seen.insert(stem.clone(), t) {
                return Err(format!("{other} and {t} would both write {stem}.seg"));
            }
            let out = match (args.out, args.out_dir) {
                (Some(out), _) => out.to_string(),
                (None, Some(dir)) => format!("{dir}/{stem}.seg"),
                (None, None) => return Err("give --out (one target) or --out-dir".into()),
            };
            let confidence = args.confidence_out.map(String::from).or_else(|| args.confidence_out_dir.map(|d| format!("{d}/{stem}.txt")));
            Ok((out, confidence))
        })
        .collect()
}

/// A file's name without its folder and last extension.
fn stem_of(path: &str) -> String {
    let name = path.rsplit(['/', '\\']).next().unwrap_or(path);
    name.rsplit_once('.').map_or(name, |(s, _)| s).to_string()
}

/// Label names met so far: the first file that named them, and the names.
type Names = Option<(String, Vec<String>)>;

/// Prepares each template and its labels, refusing templates that name labels differently.
fn prepare_templates(sources: &[(String, TemplateLabels)], sets: &[String], io: &mut dyn Io) -> Result<Templates, String> {
    let start = Instant::now();
    let mut prepared = Vec::new();
    let mut names: Names = None;
    for (path, labels) in sources {
        let s = prepare(path, io)?;
        let (l, n) = template_labels(&s, labels, io)?;
        if let Some(n) = n {
            same_names(&mut names, path, n)?;
        }
        prepared.push((s, l));
    }
    for path in sets {
        let set = TemplateSet::from_zip(&io.read(path)?).map_err(|e| format!("{path}: {e}"))?;
        same_names(&mut names, path, set.labels.clone())?;
        for i in 0..set.templates.len() {
            let (mesh, labels) = set.load(i).map_err(|e| format!("{path}: {e}"))?;
            let s = Segmenter::with_spectrum(mesh, &EigsOptions::default(), &mut |_| true).map_err(|e| format!("{path}: template {}: {e}", set.templates[i].name))?;
            prepared.push((s, labels));
        }
    }
    let named = names.map_or(0, |(_, n)| n.len());
    let classes = (prepared.iter().flat_map(|(_, l)| l.iter().copied()).max().unwrap_or(0) as usize + 1).max(named);
    Ok(Templates { prepared, classes, seconds: start.elapsed().as_secs_f64() })
}

/// Keeps `names` (from `path`) as the templates' label names, or refuses them if others came first.
fn same_names(names: &mut Names, path: &str, n: Vec<String>) -> Result<(), String> {
    match names {
        Some((first, m)) if *m != n => Err(format!("templates name their labels differently: {first} has {m:?}, {path} has {n:?}")),
        Some(_) => Ok(()),
        None => {
            *names = Some((path.to_string(), n));
            Ok(())
        }
    }
}

/// Labels `mesh` from the template set `set` by the default rule; writes `out` (`apply`).
pub(super) fn label_with_set(set: &str, mesh: &str, out: &str, io: &mut dyn Io) -> Result<(), String> {
    let (sets, targets) = ([set.to_string()], [mesh.to_string()]);
    let args = TransferArgs { sources: &[], sets: &sets, targets: &targets, out: Some(out), out_dir: None, confidence_out: None, confidence_out_dir: None, rule: "auto", timings: false };
    run(&args, io)
}

/// One target labelled: its prepared mesh, the result, and seconds spent preparing it (the
/// spectrum) and in all.
struct Labelled {
    target: Segmenter,
    result: Transferred,
    templates: usize,
    seconds: (f64, f64),
    template_seconds: f64,
}

/// Labels the loaded target `mesh` from `templates`, their fits or maps shared among `threads`.
fn label_target(templates: &Templates, mesh: LoadedMesh, rule: TransferRule, threads: usize) -> Result<Labelled, String> {
    let start = Instant::now();
    let target = Segmenter::new(mesh, &EigsOptions::default());
    let list: Vec<Template> = templates.prepared.iter().map(|(s, l)| Template { segmenter: s, labels: l }).collect();
    // A frame in many pieces is aligned, not mapped: its spectrum would go unused.
    if rule.resolve(&list, &target).needs_spectrum() {
        target.spectrum().map_err(|e| e.to_string())?;
    }
    let prepared = start.elapsed().as_secs_f64();
    let result = transfer_on_threads(&list, templates.classes, &target, rule, threads).map_err(|e| e.to_string())?;
    Ok(Labelled { target, result, templates: list.len(), seconds: (prepared, start.elapsed().as_secs_f64()), template_seconds: templates.seconds })
}

/// Labels every target, calling `finish(index, labelled, io)` as each is done (in any order):
/// the meshes are read here, in order, and labelled on every core the machine has (one target:
/// its templates shared among them).
fn label_targets(templates: &Templates, targets: &[String], rule: TransferRule, io: &mut dyn Io, finish: &mut dyn FnMut(usize, Result<Labelled, String>, &mut dyn Io)) {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let workers = cores.min(targets.len());
    if workers < 2 || cfg!(target_arch = "wasm32") {
        for (i, t) in targets.iter().enumerate() {
            let labelled = load_mesh_file(t, io).and_then(|mesh| label_target(templates, mesh, rule, cores));
            finish(i, labelled, io);
        }
        return;
    }
    let (jobs, queue) = std::sync::mpsc::sync_channel::<(usize, LoadedMesh)>(workers);
    let queue = std::sync::Mutex::new(queue);
    let (results, done) = std::sync::mpsc::channel::<(usize, Result<Labelled, String>)>();
    std::thread::scope(|scope| {
        for _ in 0..workers {
            let (queue, results) = (&queue, results.clone());
            scope.spawn(move || loop {
                // The queue is locked only while taking a job, not while labelling it.
                let job = match queue.lock() {
                    Ok(q) => q.recv(),
                    Err(_) => return,
                };
                let Ok((i, mesh)) = job else { return };
                let _ = results.send((i, label_target(templates, mesh, rule, 1)));
            });
        }
        drop(results);
        for (i, t) in targets.iter().enumerate() {
            match load_mesh_file(t, io) {
                Ok(mesh) => {
                    let _ = jobs.send((i, mesh));
                }
                Err(e) => finish(i, Err(e), io),
            }
            while let Ok((i, labelled)) = done.try_recv() {
                finish(i, labelled, io);
            }
        }
        drop(jobs);
        for (i, labelled) in done.iter() {
            finish(i, labelled, io);
        }
    });
}

/// Writes a labelled target's files; returns its `--timings` JSON.
fn write_target(l: &Labelled, target: &str, out: &str, confidence: Option<&str>, io: &mut dyn Io) -> Result<serde_json::Value, String> {
    let s = &l.target;
    write_labels(s, &l.result.labels, out, io)?;
    if let Some(path) = confidence {
        let text: String = s.mesh.to_input_faces(&l.result.confidence, 0.0).iter().map(|c| format!("{c:.4}\n")).collect();
        io.write(path, text.as_bytes())?;
    }
    let uncertain: f64 = (0..s.areas.len()).filter(|&f| l.result.confidence[f] < 0.5).map(|f| s.areas[f]).sum::<f64>() / s.areas.iter().sum::<f64>();
    let (prepared, total) = l.seconds;
    Ok(serde_json::json!({
        "target": target, "rule": l.result.rule.name(), "templates": l.templates, "fusion": "mean of the templates' label distributions, each label over the templates that draw it",
        "source": l.template_seconds, "target_spectrum": prepared, "transfer_and_segment": total - prepared,
        "total": l.template_seconds + total, "seeds": l.result.seeds.len(), "uncertain_share": uncertain,
        "stages": l.result.timings,
    }))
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

