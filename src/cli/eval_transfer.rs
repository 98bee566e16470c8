use super::{load_mesh_file, read_labels, Io};
use crate::evaluate::{area_accuracy, class_iou, pose_mesh, simulate_correction, splay_temples, split_at_labels, without_structure};
use crate::segment::{Method, Segmenter};
use crate::transfer::{transfer_labels, Template, TransferRule};
use crate::spectral::EigsOptions;

pub struct EvalTransferArgs<'a> {
    pub dir: &'a str,
    /// The truth folder under `dir`: `semantic` or `semantic3`.
    pub truth: &'a str,
    pub rules: &'a [TransferRule],
    pub verbose: bool,
    /// Clicks of a simulated user correcting each transferred result (0: none).
    pub corrections: usize,
    /// Another folder whose models are the templates of every model of `dir`, and per class of
    /// `dir`'s truth the templates' class it is scored as (`None`: left out).
    pub templates: Option<(&'a str, Vec<Option<u32>>)>,
    pub altered: Alterations,
}

/// How the models are changed before the transfer, to measure frames as a shop may receive them.
#[derive(Debug, Clone, Copy, Default)]
pub struct Alterations {
    /// Degrees each target's temple pieces (truth class 0) are turned outward about their
    /// hinges (0: as they are); needs `templates`.
    pub splay: f64,
    /// Every model's see-through marks cleared (lenses drawn opaque).
    pub opaque_lenses: bool,
    /// Every target mirrored, turned and scaled (`pose_mesh`) after any splay.
    pub posed: bool,
    /// Every model's file structure dropped (`without_structure`).
    pub one_part: bool,
    /// Every model cut into pieces where its truth changes (`split_at_labels`).
    pub split_at_truth: bool,
}

/// A model of the folder: its prepared mesh, its truth (#F welded faces) and the area each face
/// counts for in the scores (#F: its own, or 0 for a class left out).
struct Model {
    id: String,
    segmenter: Segmenter,
    truth: Vec<u32>,
    weights: Vec<f64>,
}

/// Scores transfer between frames: every model with a truth file as the template of every other
/// (labels kept as they come: a label carried with the wrong meaning counts as wrong), and every
/// model from all the others at once. Prints, per rule, mean / median / min area accuracy, the
/// mean IoU of each class, and the share of the errors (by area) that fall on faces of
/// confidence below 0.5, against the share of the surface those faces cover.
pub fn run(args: &EvalTransferArgs, io: &mut dyn Io) -> Result<(), String> {
    let mut targets = load_models(args.dir, args.truth, &args.altered, io)?;
    if args.altered.splay != 0.0 {
        if args.templates.is_none() {
            return Err("--splay-temples needs --templates: the templates keep their temples as they are".into());
        }
        for m in &mut targets {
            m.segmenter = Segmenter::new(splay_temples(&m.segmenter.mesh, &m.truth, 0, args.altered.splay), &EigsOptions::default());
        }
    }
    if args.altered.posed {
        for m in &mut targets {
            m.segmenter = Segmenter::new(pose_mesh(&m.segmenter.mesh), &EigsOptions::default());
        }
    }
    let templates = match &args.templates {
        Some((dir, classes)) => {
            targets.iter_mut().try_for_each(|m| score_as(m, classes))?;
            Some(load_models(dir, args.truth, &args.altered, io)?)
        }
        None => None,
    };
    let sources = templates.as_ref().unwrap_or(&targets);
    let classes = sources.iter().flat_map(|m| m.truth.iter().copied()).max().unwrap_or(0) as usize + 1;
    let mut out = format!(
        "Transfer onto {} models of {}/{} (labels as they come)\n\n| rule | templates | mean | median | min | {} | errors below 0.5 confidence, of the surface |\n|---|---|---:|---:|---:|{}---:|\n",
        targets.len(),
        args.dir,
        args.truth,
        (0..classes).map(|c| format!("IoU {c}")).collect::<Vec<_>>().join(" | "),
        "---:|".repeat(classes)
    );
    for &rule in args.rules {
        let mut single = Scores::default();
        let mut all = Scores::default();
        let own = templates.is_none();
        for (target, scored) in targets.iter().zip(score_targets(&targets, sources, own, classes, rule, args.corrections)?) {
            let (ones, together) = scored;
            for (source, score) in ones {
                if args.verbose {
                    io.stderr(&format!("{}\n", serde_json::json!({"rule": rule.name(), "template": source, "target": target.id, "accuracy": score.accuracy, "iou": score.iou})));
                }
                single.push(score);
            }
            if args.verbose {
                io.stderr(&format!("{}\n", serde_json::json!({"rule": rule.name(), "template": "all others", "target": target.id, "accuracy": together.accuracy, "iou": together.iou})));
            }
            all.push(together);
        }
        out.push_str(&single.row(rule.name(), "one", classes));
        out.push_str(&all.row(rule.name(), if own { "all others" } else { "all" }, classes));
    }
    io.stdout(&out);
    Ok(())
}

/// Re-labels `m`'s truth in the templates' classes (`classes[c]` for its class c), leaving out
/// (weight 0) the faces of classes mapped to none.
fn score_as(m: &mut Model, classes: &[Option<u32>]) -> Result<(), String> {
    for (t, w) in m.truth.iter_mut().zip(&mut m.weights) {
        match classes.get(*t as usize) {
            Some(Some(c)) => *t = *c,
            Some(None) => (*t, *w) = (0, 0.0),
            None => return Err(format!("{}: class {t} of its truth has no counterpart in --as", m.id)),
        }
    }
    Ok(())
}

fn load_models(dir: &str, truth: &str, altered: &Alterations, io: &mut dyn Io) -> Result<Vec<Model>, String> {
    let entries = io.list_dir(dir)?;
    // Two layouts: PSB's (off/ID.off, TRUTH/ID.lab) and one folder per frame (ID/scene.gltf
    // with its buffers, or ID/scene.glb, and ID/truth.seg, as real-frames/ holds them).
    let psb = entries.iter().any(|e| e == "off");
    let truth_dir = format!("{dir}/{truth}");
    let mut ids: Vec<String> = if psb {
        io.list_dir(&truth_dir)?.into_iter().filter_map(|f| f.strip_suffix(".lab").map(String::from)).collect()
    } else {
        entries.into_iter().filter(|e| !e.contains('.')).collect()
    };
    ids.sort();
    if ids.len() < 2 {
        return Err(format!("{dir}: transfer needs at least two models with truth"));
    }
    let mut models = Vec::new();
    for id in ids {
        let (mesh_path, truth_path) = if psb {
            (format!("{dir}/off/{id}.off"), format!("{truth_dir}/{id}.lab"))
        } else {
            (super::frame_file(dir, &id, io)?, format!("{dir}/{id}/truth.seg"))
        };
        let mut mesh = load_mesh_file(&mesh_path, io)?;
        if altered.one_part {
            mesh = without_structure(mesh);
        }
        if altered.opaque_lenses {
            mesh.parts.iter_mut().for_each(|p| p.see_through = false);
        }
        let mut segmenter = Segmenter::new(mesh, &EigsOptions::default());
        let truth = read_labels(&segmenter, &truth_path, io)?;
        if altered.split_at_truth {
            segmenter = Segmenter::new(split_at_labels(&segmenter.mesh, &truth), &EigsOptions::default());
        }
        let weights = segmenter.areas.clone();
        models.push(Model { id, segmenter, truth, weights });
    }
    Ok(models)
}

/// One transfer's scores.
struct Score {
    accuracy: f64,
    iou: Vec<Option<f64>>,
    /// Area of wrong faces, and of wrong faces below 0.5 confidence.
    wrong: (f64, f64),
    /// Share of the surface below 0.5 confidence.
    uncertain: f64,
}

/// Each target's scores, in `targets`' order: from each of the other `sources` (named by id;
/// every source if they are not the targets themselves, `own` false), then from all of them at
/// once. The targets are shared among the machine's cores; each is scored as alone.
#[allow(clippy::type_complexity)]
fn score_targets(targets: &[Model], sources: &[Model], own: bool, classes: usize, rule: TransferRule, corrections: usize) -> Result<Vec<(Vec<(String, Score)>, Score)>, String> {
    let score_target = |target: &Model| -> Result<(Vec<(String, Score)>, Score), String> {
        let others: Vec<&Model> = sources.iter().filter(|m| !own || m.id != target.id).collect();
        let ones = others.iter().map(|&source| Ok((source.id.clone(), score_pair(&[source], target, classes, rule, corrections)?))).collect::<Result<Vec<_>, String>>()?;
        Ok((ones, score_pair(&others, target, classes, rule, corrections)?))
    };
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(targets.len());
    if threads < 2 || cfg!(target_arch = "wasm32") {
        return targets.iter().map(score_target).collect();
    }
    let mut scored: Vec<(usize, Result<_, String>)> = std::thread::scope(|scope| {
        let running: Vec<_> = (0..threads)
            .map(|t| {
                let score_target = &score_target;
                scope.spawn(move || (t..targets.len()).step_by(threads).map(|i| (i, score_target(&targets[i]))).collect::<Vec<_>>())
            })
            .collect();
        running.into_iter().flat_map(|r| r.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic))).collect()
    });
    scored.sort_by_key(|(i, _)| *i);
    scored.into_iter().map(|(_, s)| s).collect()
}

fn score_pair(sources: &[&Model], target: &Model, classes: usize, rule: TransferRule, corrections: usize) -> Result<Score, String> {
    let templates: Vec<Template> = sources.iter().map(|m| Template { segmenter: &m.segmenter, labels: &m.truth }).collect();
    let mut got = transfer_labels(&templates, classes, &target.segmenter, rule).map_err(|e| format!("{}: {e}", target.id))?;
    let s = &target.segmenter;
    let mut clicks = Vec::new();
    // Rules that carry no seeds (`nearest` found none): a correction would segment from the clicks alone.
    let corrections = if got.seeds.is_empty() { 0 } else { corrections };
    let transferred = got.labels.clone();
    for _ in 0..corrections {
        let Some(click) = simulate_correction(&s.graph, &target.weights, &got.labels, &target.truth) else { break };
        clicks.push(click);
        got.labels = s.segment_corrected(&clicks, &got.seeds, &transferred, classes, Method::Default).map_err(|e| format!("{}: {e}", target.id))?;
    }
    let areas = &target.weights;
    let wrong_faces = (0..areas.len()).filter(|&f| got.labels[f] != target.truth[f]);
    let wrong = wrong_faces.fold((0.0, 0.0), |(all, low), f| (all + areas[f], low + if got.confidence[f] < 0.5 { areas[f] } else { 0.0 }));
    let uncertain = (0..areas.len()).filter(|&f| got.confidence[f] < 0.5).map(|f| areas[f]).sum::<f64>() / areas.iter().sum::<f64>();
    Ok(Score { accuracy: area_accuracy(&got.labels, &target.truth, areas), iou: class_iou(&got.labels, &target.truth, areas, classes), wrong, uncertain })
}

#[derive(Default)]
struct Scores {
    accuracy: Vec<f64>,
    iou: Vec<Vec<Option<f64>>>,
    wrong: (f64, f64),
    uncertain: Vec<f64>,
}

impl Scores {
    fn push(&mut self, s: Score) {
        self.accuracy.push(s.accuracy);
        self.iou.push(s.iou);
        self.wrong = (self.wrong.0 + s.wrong.0, self.wrong.1 + s.wrong.1);
        self.uncertain.push(s.uncertain);
    }

    fn row(&self, rule: &str, templates: &str, classes: usize) -> String {
        let mut sorted = self.accuracy.clone();
        sorted.sort_by(f64::total_cmp);
        let n = sorted.len().max(1);
        let mean = sorted.iter().sum::<f64>() / n as f64;
        let ious: Vec<String> = (0..classes)
            .map(|c| {
                let v: Vec<f64> = self.iou.iter().filter_map(|i| i[c]).collect();
                format!("{:.3}", v.iter().sum::<f64>() / v.len().max(1) as f64)
            })
            .collect();
        let share = if self.wrong.0 > 0.0 { self.wrong.1 / self.wrong.0 } else { 1.0 };
        let uncertain = self.uncertain.iter().sum::<f64>() / n as f64;
        format!(
            "| {rule} | {templates} | {mean:.4} | {:.4} | {:.4} | {} | {share:.2} of {uncertain:.3} |\n",
            sorted.get(sorted.len() / 2).copied().unwrap_or(0.0),
            sorted.first().copied().unwrap_or(0.0),
            ious.join(" | ")
        )
    }
}
