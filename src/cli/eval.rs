use super::{load_mesh_file, read_labels, Io};
use crate::evaluate::{area_accuracy, matched_agreement, simulate_seeds, without_structure};
use crate::segment::{Method, Segmenter, Stages};
use crate::spectral::EigsOptions;

pub struct EvalArgs<'a> {
    pub dir: &'a str,
    pub methods: &'a [Method],
    /// (seeds per segment, of which on the border)
    pub budgets: &'a [(usize, usize)],
    pub models: Option<&'a [String]>,
    /// Every model's file structure dropped (`without_structure`).
    pub one_part: bool,
    /// The default method's stages in use.
    pub stages: Stages,
}

/// Scores every method on every human segmentation under `dir` (PSB layout: off/ID.off,
/// seg/ID/ID_K.seg; or one folder per frame, ID/scene.gltf (or .glb) with ID/truth.seg) with a simulated user's seeds; prints the mean area accuracy per method and
/// budget as a Markdown table, and one JSON line per segmentation on stderr.
pub fn run(args: &EvalArgs, io: &mut dyn Io) -> Result<(), String> {
    let cells = args.methods.len() * args.budgets.len();
    let mut sums = vec![0.0; cells];
    let (mut count, mut human) = (0usize, Vec::new());
    for frame in frames(args.dir, args.models, io)? {
        let (segmenter, segs, truths) = match frame.load(args.one_part, args.stages, io) {
            Ok(loaded) => loaded,
            Err(e) => {
                io.stderr(&format!("{}: not scored: {e}\n", frame.id));
                continue;
            }
        };
        for (k, (seg, truth)) in segs.iter().zip(&truths).enumerate() {
            let classes = truth.iter().copied().max().unwrap_or(0) as usize + 1;
            let mut line = serde_json::json!({"model": frame.id, "segmentation": seg, "segments": classes});
            if let Some(other) = nearest_other_human(&truths, k, &segmenter.areas) {
                line["human"] = serde_json::json!(other);
                human.push(other);
            }
            for (b, &(per, border)) in args.budgets.iter().enumerate() {
                let seeds = simulate_seeds(&segmenter.mesh.welded.mesh, &segmenter.graph, truth, per, border);
                for (m, &method) in args.methods.iter().enumerate() {
                    let labels = segmenter.segment(&seeds, classes, method).map_err(|e| format!("{seg}: {e}"))?;
                    let accuracy = area_accuracy(&labels, truth, &segmenter.areas);
                    sums[m * args.budgets.len() + b] += accuracy;
                    line[format!("{}@{per}", method.name())] = serde_json::json!(accuracy);
                }
            }
            count += 1;
            io.stderr(&format!("{line}\n"));
        }
    }
    io.stdout(&table(args, &sums, count));
    io.stdout(&human_line(&mut human));
    Ok(())
}

/// One model of an evaluation folder: its mesh file and the folder of its segmentations.
pub(crate) struct Frame {
    pub id: String,
    mesh_path: String,
    seg_dir: String,
}

/// The models under `dir` (PSB layout: off/ID.off, seg/ID/ID_K.seg; or one folder per frame,
/// ID/ with its mesh and truth.seg), sorted by id, only `models` if given.
pub(crate) fn frames(dir: &str, models: Option<&[String]>, io: &mut dyn Io) -> Result<Vec<Frame>, String> {
    let psb = io.list_dir(dir)?.iter().any(|e| e == "off");
    let mut ids: Vec<String> = if psb {
        io.list_dir(&format!("{dir}/off"))?.into_iter().filter_map(|f| f.strip_suffix(".off").map(String::from)).collect()
    } else {
        io.list_dir(dir)?.into_iter().filter(|e| !e.contains('.')).collect()
    };
    ids.retain(|id| models.is_none_or(|m| m.contains(id)));
    ids.sort();
    ids.into_iter()
        .map(|id| {
            let (mesh_path, seg_dir) = if psb {
                (format!("{dir}/off/{id}.off"), format!("{dir}/seg/{id}"))
            } else {
                (super::frame_file(dir, &id, io)?, format!("{dir}/{id}"))
            };
            Ok(Frame { id, mesh_path, seg_dir })
        })
        .collect()
}

impl Frame {
    /// The frame ready to segment (its file structure dropped if `one_part`), its segmentation
    /// files' names (in the order of their number) and their labels per welded face.
    pub(crate) fn load(&self, one_part: bool, stages: Stages, io: &mut dyn Io) -> Result<(Segmenter, Vec<String>, Vec<Vec<u32>>), String> {
        let mesh = load_mesh_file(&self.mesh_path, io)?;
        let mesh = if one_part { without_structure(mesh) } else { mesh };
        let mut segmenter = Segmenter::new(mesh, &EigsOptions::default());
        segmenter.stages = stages;
        let mut segs: Vec<String> = io.list_dir(&self.seg_dir)?.into_iter().filter(|f| f.ends_with(".seg")).collect();
        segs.sort_by_key(|s| s.trim_end_matches(".seg").rsplit('_').next().and_then(|k| k.parse::<u32>().ok()));
        let truths = segs.iter().map(|seg| read_labels(&segmenter, &format!("{}/{seg}", self.seg_dir), io)).collect::<Result<Vec<_>, _>>()?;
        Ok((segmenter, segs, truths))
    }
}

/// How well the closest of the model's other human segmentations agrees with segmentation `k`
/// of `truths` (labels matched one-to-one); None for a model segmented once.
fn nearest_other_human(truths: &[Vec<u32>], k: usize, areas: &[f64]) -> Option<f64> {
    let others = truths.iter().enumerate().filter(|&(j, _)| j != k);
    others.map(|(_, other)| matched_agreement(&truths[k], other, areas)).max_by(f64::total_cmp)
}

/// The reference the table is read against: people's segmentations of one model differ.
fn human_line(human: &mut [f64]) -> String {
    if human.is_empty() {
        return String::new();
    }
    human.sort_by(f64::total_cmp);
    let mean = human.iter().sum::<f64>() / human.len() as f64;
    format!(
        "\nAgainst the closest other human segmentation of the same model (labels matched one-to-one), \
         a human segmentation agrees at {mean:.4} on average (median {:.4}, {} segmentations).\n",
        human[human.len() / 2],
        human.len()
    )
}

fn table(args: &EvalArgs, sums: &[f64], count: usize) -> String {
    let mut out = format!("Mean area accuracy over {count} human segmentations\n\n| method |");
    for (per, border) in args.budgets {
        out.push_str(&format!(" {per} seeds/segment ({border} on border) |"));
    }
    out.push_str(&format!("\n|---|{}\n", "---:|".repeat(args.budgets.len())));
    for (m, method) in args.methods.iter().enumerate() {
        out.push_str(&format!("| {} |", method.name()));
        for b in 0..args.budgets.len() {
            out.push_str(&format!(" {:.4} |", sums[m * args.budgets.len() + b] / count.max(1) as f64));
        }
        out.push('\n');
    }
    out
}
