//! The `lunette` command line, shared by the native binary and the wasm build run in Node:
//! all file access goes through [`Io`], so both builds behave the same.

mod args;
mod carry_on_threads;
mod eval;
mod eval_clicks;
mod eval_transfer;
mod generate;
mod segment;
mod info;
mod memory;
mod subdivide;
mod train;
mod transfer;
mod spectrum;

use args::{Cli, Command};
use clap::Parser;

/// File and console access for the command line.
pub trait Io {
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String>;
    fn write(&mut self, path: &str, bytes: &[u8]) -> Result<(), String>;
    fn list_dir(&mut self, path: &str) -> Result<Vec<String>, String>;
    fn stdout(&mut self, text: &str);
    fn stderr(&mut self, text: &str);
    /// `done` of `total` items, the next being `name`: a host with a terminal may show it.
    fn progress(&mut self, _done: usize, _total: usize, _name: &str) {}
}

/// Runs the command line `args` (without the program name); returns the exit code.
pub fn run(args: &[String], io: &mut dyn Io) -> i32 {
    let argv = std::iter::once("lunette".to_string()).chain(args.iter().cloned());
    let cli = match Cli::try_parse_from(argv) {
        Ok(cli) => cli,
        Err(e) => {
            let text = e.render().to_string();
            let code = if e.use_stderr() { 2 } else { 0 };
            if code == 0 { io.stdout(&text) } else { io.stderr(&text) }
            return code;
        }
    };
    let result = match cli.command {
        Command::Info { meshes } => info::run(&meshes, io),
        Command::Eval { dir, methods, budgets, models, one_part, clicks: false, without, .. } => {
            crate::segment::Stages::without(&without).and_then(|stages| eval_command(&dir, &methods, &budgets, models.as_deref(), one_part, stages, io))
        }
        Command::Eval { dir, methods, models, one_part, following, without, click_reach, .. } => {
            let mut tuning = crate::segment::FollowTuning::default();
            tuning.reach = click_reach.unwrap_or(tuning.reach);
            crate::segment::Stages::without(&without).and_then(|stages| eval_clicks_command(&dir, &methods, models.as_deref(), one_part, &following, (stages, tuning), io))
        }
        Command::EvalTransfer { dir, truth, rules, verbose, corrections, templates, score_as, splay, opaque_lenses, posed, one_part, split_at_truth } => {
            let altered = eval_transfer::Alterations { splay, opaque_lenses, posed, one_part, split_at_truth };
            eval_transfer_command(&dir, &truth, &rules, verbose, corrections, templates.as_deref().map(|t| (t, score_as)), altered, io)
        }
        Command::Segment { mesh, seeds, method, out, timings } => segment::run(&mesh, &seeds, &method, &out, timings, io),
        Command::Generate { resolution, temples, pieces: Some(style), variant, out, labels_out } => {
            let _ = (resolution, temples);
            generate::run_pieces(&style, variant, &out, labels_out.as_deref(), io)
        }
        Command::Generate { resolution, temples, pieces: None, out, labels_out, .. } => {
            generate::run(resolution, temples, &out, labels_out.as_deref(), io)
        }
        Command::Transfer { sets, targets, out, out_dir, confidence_out, confidence_out_dir, rule, timings, .. } => transfer::pair_sources(args).and_then(|sources| {
            let (out, out_dir, confidence_out, confidence_out_dir) = (out.as_deref(), out_dir.as_deref(), confidence_out.as_deref(), confidence_out_dir.as_deref());
            let args = transfer::TransferArgs { sources: &sources, sets: &sets, targets: &targets, out, out_dir, confidence_out, confidence_out_dir, rule: &rule, timings };
            transfer::run(&args, io)
        }),
        Command::Train { meshes, labels, names, method, out } => train::train(&train::TrainArgs { meshes: &meshes, labels: &labels, names: names.as_deref(), method: &method, out: &out }, io),
        Command::Apply { model, mesh, out } => train::apply(&model, &mesh, &out, io),
        Command::Subdivide { mesh, times, out } => subdivide::run(&mesh, times, &out, io),
        Command::Spectrum { mesh, k, out, vectors, timings, matrices } => {
            let (out, vectors, matrices) = (out.as_deref(), vectors.as_deref(), matrices.as_deref());
            let args = spectrum::SpectrumArgs { mesh: &mesh, k, out, vectors, timings, matrices };
            spectrum::run(&args, io)
        }
    };
    match result {
        Ok(()) => 0,
        Err(message) => {
            io.stderr(&format!("lunette: {message}\n"));
            1
        }
    }
}

/// The mesh file of the frame folder `dir/id` (its `scene.gltf`, else its `scene.glb`).
pub(crate) fn frame_file(dir: &str, id: &str, io: &mut dyn Io) -> Result<String, String> {
    let folder = format!("{dir}/{id}");
    let entries = io.list_dir(&folder)?;
    let name = ["scene.gltf", "scene.glb", "model.glb", "model.gltf"].into_iter().find(|n| entries.iter().any(|e| e == n));
    name.map(|n| format!("{folder}/{n}")).ok_or_else(|| format!("{folder}: no scene.gltf, scene.glb or model.glb"))
}

/// Reads and loads the mesh at `path`, finding a `.gltf`'s buffers beside it.
pub(crate) fn load_mesh_file(path: &str, io: &mut dyn Io) -> Result<crate::mesh::LoadedMesh, String> {
    load_mesh_with_files(path, io).map(|(mesh, _)| mesh)
}

/// The mesh at `path` and the files it was read from: (name, bytes), the mesh first, then
/// the files beside it that it refers to.
pub(crate) fn load_mesh_with_files(path: &str, io: &mut dyn Io) -> Result<(crate::mesh::LoadedMesh, Vec<(String, Vec<u8>)>), String> {
    let bytes = io.read(path)?;
    let dir = match path.rfind('/') {
        Some(i) => &path[..=i],
        None => "",
    };
    let siblings = Siblings { dir, io: std::cell::RefCell::new(io), read: Default::default() };
    let mesh = crate::mesh::load_mesh(path, &bytes, &siblings, Default::default()).map_err(|e| format!("{path}: {e}"))?;
    let name = path.rsplit('/').next().unwrap_or(path).to_string();
    Ok((mesh, std::iter::once((name, bytes)).chain(siblings.read.into_inner()).collect()))
}

/// The files beside a mesh on disk, for a `.gltf`'s external buffers; those read are kept.
struct Siblings<'a> {
    dir: &'a str,
    io: std::cell::RefCell<&'a mut dyn Io>,
    read: std::cell::RefCell<Vec<(String, Vec<u8>)>>,
}

impl crate::mesh::ExternalFiles for Siblings<'_> {
    fn get(&self, name: &str) -> Option<Vec<u8>> {
        let bytes = self.io.borrow_mut().read(&format!("{}{name}", self.dir)).ok()?;
        let mut read = self.read.borrow_mut();
        if !read.iter().any(|(n, _)| n == name) {
            read.push((name.to_string(), bytes.clone()));
        }
        Some(bytes)
    }
    fn names(&self) -> Vec<String> {
        let dir = if self.dir.is_empty() { "." } else { self.dir };
        self.io.borrow_mut().list_dir(dir).unwrap_or_default()
    }
}

fn eval_command(dir: &str, methods: &[String], budgets: &[String], models: Option<&[String]>, one_part: bool, stages: crate::segment::Stages, io: &mut dyn Io) -> Result<(), String> {
    let methods: Vec<crate::segment::Method> = methods.iter().map(|m| m.parse().map_err(|e| format!("{e}"))).collect::<Result<_, String>>()?;
    let budgets: Vec<(usize, usize)> = budgets
        .iter()
        .map(|b| {
            let (per, border) = b.split_once(':').ok_or_else(|| format!("budget '{b}' is not PER:BORDER"))?;
            Ok((per.parse().map_err(|_| format!("bad budget '{b}'"))?, border.parse().map_err(|_| format!("bad budget '{b}'"))?))
        })
        .collect::<Result<_, String>>()?;
    eval::run(&eval::EvalArgs { dir, methods: &methods, budgets: &budgets, models, one_part, stages }, io)
}

fn eval_clicks_command(dir: &str, methods: &[String], models: Option<&[String]>, one_part: bool, following: &str, (stages, tuning): (crate::segment::Stages, crate::segment::FollowTuning), io: &mut dyn Io) -> Result<(), String> {
    let methods: Vec<crate::segment::Method> = methods.iter().map(|m| m.parse().map_err(|e| format!("{e}"))).collect::<Result<_, String>>()?;
    let following = match following {
        "local" => crate::evaluate::Following::Local,
        "full" => crate::evaluate::Following::Full,
        other => return Err(format!("--following '{other}': local or full")),
    };
    eval_clicks::run(&eval_clicks::ClickArgs { dir, methods: &methods, models, one_part, following, stages, tuning }, io)
}

#[allow(clippy::too_many_arguments)]
fn eval_transfer_command(dir: &str, truth: &str, rules: &[String], verbose: bool, corrections: usize, templates: Option<(&str, Vec<String>)>, altered: eval_transfer::Alterations, io: &mut dyn Io) -> Result<(), String> {
    let rules: Vec<crate::transfer::TransferRule> = rules.iter().map(|r| r.parse()).collect::<Result<_, String>>()?;
    let templates = match templates {
        Some((_, classes)) if classes.is_empty() => return Err("--templates needs --as: per class of the folder's truth, the templates' class or -".into()),
        Some((t, classes)) => Some((t, classes.iter().map(|c| score_class(c)).collect::<Result<_, _>>()?)),
        None => None,
    };
    eval_transfer::run(&eval_transfer::EvalTransferArgs { dir, truth, rules: &rules, verbose, corrections, templates, altered }, io)
}

/// One entry of `--as`: a class number, or `-` for none.
fn score_class(c: &str) -> Result<Option<u32>, String> {
    match c.trim() {
        "-" => Ok(None),
        n => n.parse().map(Some).map_err(|_| format!("--as: '{n}' is neither a class number nor -")),
    }
}

/// Labels per welded face from a `.seg` file (one label per input face).
pub(crate) fn read_labels(s: &crate::segment::Segmenter, path: &str, io: &mut dyn Io) -> Result<Vec<u32>, String> {
    read_mesh_labels(&s.mesh, path, io)
}

/// Labels per welded face of `mesh` from a `.seg` file (one label per input face).
pub(crate) fn read_mesh_labels(mesh: &crate::mesh::LoadedMesh, path: &str, io: &mut dyn Io) -> Result<Vec<u32>, String> {
    let text = io.read(path)?;
    let per_input: Vec<u32> = String::from_utf8_lossy(&text)
        .split_whitespace()
        .map(|t| t.parse::<u32>().map_err(|_| format!("{path}: '{t}' is not a label")))
        .collect::<Result<_, _>>()?;
    let welded = &mesh.welded;
    if per_input.len() != welded.input_faces() {
        return Err(format!("{path}: {} labels for {} faces", per_input.len(), welded.input_faces()));
    }
    // Human segmentations reach 20 segments; far more would only be a corrupt file.
    const MAX_SEGMENT_ID: u32 = 255;
    if let Some(&l) = per_input.iter().find(|&&l| l > MAX_SEGMENT_ID) {
        return Err(format!("{path}: segment id {l} is above {MAX_SEGMENT_ID}"));
    }
    Ok(welded.input_face.iter().map(|&f| per_input[f as usize]).collect())
}

/// Writes per-welded-face `labels` as a `.seg`: one label per input face, input order.
pub(crate) fn write_labels(s: &crate::segment::Segmenter, labels: &[u32], path: &str, io: &mut dyn Io) -> Result<(), String> {
    let text: String = s.mesh.to_input_faces(labels, 0).iter().map(|l| format!("{l}\n")).collect();
    io.write(path, text.as_bytes())
}
