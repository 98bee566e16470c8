//! The command line end to end on shared data (native only: it reads files from disk).
#![cfg(not(target_arch = "wasm32"))]

use lunette::cli::{run, Io};
use std::collections::HashMap;

#[derive(Default)]
struct DiskIo {
    out: String,
    err: String,
    written: HashMap<String, Vec<u8>>,
}

impl Io for DiskIo {
    fn read(&mut self, path: &str) -> Result<Vec<u8>, String> {
        match self.written.get(path) {
            Some(b) => Ok(b.clone()),
            None => std::fs::read(path).map_err(|e| format!("{path}: {e}")),
        }
    }
    fn write(&mut self, path: &str, bytes: &[u8]) -> Result<(), String> {
        self.written.insert(path.to_string(), bytes.to_vec());
        Ok(())
    }
    fn list_dir(&mut self, path: &str) -> Result<Vec<String>, String> {
        let mut names: Vec<String> = std::fs::read_dir(path).map_err(|e| e.to_string())?.filter_map(|e| e.ok()?.file_name().into_string().ok()).collect();
        names.sort();
        Ok(names)
    }
    fn stdout(&mut self, text: &str) {
        self.out.push_str(text);
    }
    fn stderr(&mut self, text: &str) {
        self.err.push_str(text);
    }
}

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/psb-glasses");

fn lunette(args: &str, io: &mut DiskIo) -> i32 {
    run(&args.split_whitespace().map(String::from).collect::<Vec<_>>(), io)
}

#[test]
fn eval_scores_every_human_segmentation_of_a_model() {
    let mut io = DiskIo::default();
    assert_eq!(lunette(&format!("eval {DATA} --models 45 --methods default,random-walk --budgets 3:1"), &mut io), 0, "{}", io.err);
    // 45 has a 20-segment human segmentation: it must be scored, not refused.
    assert_eq!(io.err.lines().count(), 13, "{}", io.err);
    let score = |method: &str| -> f64 {
        let row = io.out.lines().find(|l| l.starts_with(&format!("| {method} |"))).unwrap();
        row.split('|').nth(2).unwrap().trim().parse().unwrap()
    };
    assert!(score("default") > score("random-walk"), "{}", io.out);
    // The human reference: model 45's 13 segmentations agree with their closest other at 0.929
    // on average (scipy's linear_sum_assignment gives the same).
    let human = io.out.split("agrees at ").nth(1).and_then(|t| t.split(' ').next()).unwrap();
    assert!((human.parse::<f64>().unwrap() - 0.9291).abs() < 1e-3, "{}", io.out);
}

#[test]
fn segment_then_transfer_write_one_label_per_input_face() {
    let mut io = DiskIo::default();
    let seeds = r#"{"labels": ["a", "b"], "seeds": [{"face": 0, "label": 0}, {"face": 3000, "label": 1}]}"#;
    io.written.insert("seeds.json".into(), seeds.as_bytes().to_vec());
    assert_eq!(lunette(&format!("segment {DATA}/off/46.off --seeds seeds.json --out a.seg"), &mut io), 0, "{}", io.err);
    assert_eq!(String::from_utf8_lossy(&io.written["a.seg"]).lines().count(), 4784);
    let cmd = format!("transfer --source {DATA}/off/46.off --source-labels {DATA}/seg/46/46_0.seg --target {DATA}/off/46.off --out t.seg");
    assert_eq!(lunette(&cmd, &mut io), 0, "{}", io.err);
    let truth = std::fs::read_to_string(format!("{DATA}/seg/46/46_0.seg")).unwrap();
    let got = String::from_utf8_lossy(&io.written["t.seg"]).to_string();
    let same = truth.lines().zip(got.lines()).filter(|(a, b)| a == b).count();
    assert!(same as f64 / 4784.0 > 0.97, "a mesh transferred onto itself: {same} of 4784");
}

#[test]
fn bad_arguments_and_files_fail_with_a_message() {
    let mut io = DiskIo::default();
    assert_eq!(lunette("info /nonexistent.off", &mut io), 1);
    assert!(io.err.contains("/nonexistent.off"));
    assert_eq!(lunette("segment", &mut io), 2);
    assert_eq!(lunette(&format!("segment {DATA}/off/46.off --seeds /nonexistent.json --out x.seg"), &mut io), 1);
    assert_eq!(lunette(&format!("eval-transfer {DATA} --templates {DATA}"), &mut io), 1);
    assert!(io.err.contains("--templates needs --as"), "{}", io.err);
    assert_eq!(lunette(&format!("eval-transfer {DATA} --templates {DATA} --as 1,x"), &mut io), 1);
    assert!(io.err.contains("'x' is neither a class number nor -"), "{}", io.err);
}

#[test]
fn transfer_from_two_templates_writes_labels_and_confidence() {
    let mut io = DiskIo::default();
    let cmd = format!(
        "transfer --source {DATA}/off/41.off --source-labels {DATA}/semantic/41.lab --source {DATA}/off/42.off --source-labels {DATA}/semantic/42.lab --target {DATA}/off/48.off --out t.seg --confidence-out c.txt --timings"
    );
    assert_eq!(lunette(&cmd, &mut io), 0, "{}", io.err);
    let truth = std::fs::read_to_string(format!("{DATA}/semantic/48.lab")).unwrap();
    let got = String::from_utf8_lossy(&io.written["t.seg"]).to_string();
    let confidence: Vec<f64> = String::from_utf8_lossy(&io.written["c.txt"]).lines().map(|l| l.parse().unwrap()).collect();
    assert_eq!((got.lines().count(), confidence.len()), (truth.lines().count(), truth.lines().count()));
    assert!(confidence.iter().all(|c| (0.0..=1.0).contains(c)));
    let same = truth.lines().zip(got.lines()).filter(|(a, b)| a == b).count();
    assert!(same as f64 / truth.lines().count() as f64 > 0.95, "{same} of {} faces", truth.lines().count());
    let timings: serde_json::Value = serde_json::from_str(io.err.lines().last().unwrap()).unwrap();
    assert_eq!((timings["rule"].as_str(), timings["templates"].as_u64()), (Some("fmap"), Some(2)));
}

#[test]
fn templates_with_other_label_names_are_refused() {
    let mut io = DiskIo::default();
    io.written.insert("a.json".into(), br#"{"labels": ["front", "temple"], "seeds": [{"face": 0, "label": 0}, {"face": 3000, "label": 1}]}"#.to_vec());
    io.written.insert("b.json".into(), br#"{"labels": ["rim", "arm"], "seeds": [{"face": 0, "label": 0}, {"face": 3000, "label": 1}]}"#.to_vec());
    let cmd = format!("transfer --source {DATA}/off/46.off --source-seeds a.json --source {DATA}/off/47.off --source-seeds b.json --target {DATA}/off/48.off --out t.seg");
    assert_eq!(lunette(&cmd, &mut io), 1);
    assert!(io.err.contains("name their labels differently"), "{}", io.err);
    let cmd = format!("transfer --source {DATA}/off/46.off --target {DATA}/off/48.off --out t.seg");
    assert_eq!(lunette(&cmd, &mut io), 1);
    assert!(io.err.contains("--source-labels or --source-seeds"), "{}", io.err);
}

#[test]
fn several_targets_are_labelled_in_one_call_and_a_bad_one_does_not_stop_the_others() {
    let mut io = DiskIo::default();
    io.written.insert("broken.off".into(), b"OFF\n3 1 0\n0 0 0\n".to_vec());
    // Two templates: a target alone has them carried on threads of their own, a catalogue's
    // targets each on one thread; the labels must not depend on it.
    let template = format!("--source {DATA}/off/41.off --source-labels {DATA}/semantic/41.lab --source {DATA}/off/42.off --source-labels {DATA}/semantic/42.lab");
    let cmd = format!("transfer {template} --target {DATA}/off/47.off broken.off {DATA}/off/48.off --out-dir cat --confidence-out-dir conf --timings");
    assert_eq!(lunette(&cmd, &mut io), 1, "a target that cannot be read fails the run");
    assert!(io.err.contains("broken.off: not labelled") && io.err.contains("1 of 3 targets could not be labelled: broken.off"), "{}", io.err);
    let summaries: Vec<serde_json::Value> = io.err.lines().filter_map(|l| serde_json::from_str(l).ok()).collect();
    assert_eq!(summaries.len(), 2, "one JSON summary per labelled target: {}", io.err);
    for id in [47, 48] {
        let mut alone = DiskIo::default();
        assert_eq!(lunette(&format!("transfer {template} --target {DATA}/off/{id}.off --out one.seg"), &mut alone), 0, "{}", alone.err);
        assert_eq!(io.written[&format!("cat/{id}.seg")], alone.written["one.seg"], "{id}: the same labels as a call of its own");
        assert!(io.written.contains_key(&format!("conf/{id}.txt")));
    }
    let mut io = DiskIo::default();
    assert_eq!(lunette(&format!("transfer {template} --target {DATA}/off/47.off {DATA}/off/48.off --out t.seg"), &mut io), 1);
    assert!(io.err.contains("give --out-dir"), "{}", io.err);
}

#[test]
fn a_trained_template_set_labels_as_transfer_from_its_frames_does() {
    let mut io = DiskIo::default();
    let train = format!("train --mesh {DATA}/off/41.off --labels {DATA}/semantic/41.lab --mesh {DATA}/off/42.off --labels {DATA}/semantic/42.lab --names front,temple --out set.zip");
    assert_eq!(lunette(&train, &mut io), 0, "{}", io.err);
    assert_eq!(lunette(&format!("apply --model set.zip {DATA}/off/48.off --out a.seg"), &mut io), 0, "{}", io.err);
    let transfer = format!("transfer --source {DATA}/off/41.off --source-labels {DATA}/semantic/41.lab --source {DATA}/off/42.off --source-labels {DATA}/semantic/42.lab --target {DATA}/off/48.off --out t.seg");
    assert_eq!(lunette(&transfer, &mut io), 0, "{}", io.err);
    assert_eq!(io.written["a.seg"], io.written["t.seg"], "apply labels as transfer from the set's frames");
    assert_eq!(lunette(&format!("transfer --templates set.zip --target {DATA}/off/48.off --out s.seg"), &mut io), 0, "{}", io.err);
    assert_eq!(io.written["s.seg"], io.written["t.seg"], "transfer --templates takes the set's frames");
    // Seeds naming other labels than the set's are refused.
    io.written.insert("b.json".into(), br#"{"labels": ["rim", "arm"], "seeds": [{"face": 0, "label": 0}, {"face": 3000, "label": 1}]}"#.to_vec());
    assert_eq!(lunette(&format!("transfer --source {DATA}/off/46.off --source-seeds b.json --templates set.zip --target {DATA}/off/48.off --out s.seg"), &mut io), 1);
    assert!(io.err.contains("name their labels differently"), "{}", io.err);
    // The report's model is still made on asking, and applied.
    let report = format!("train --method report --mesh {DATA}/off/41.off --labels {DATA}/semantic/41.lab --names front,temple --out m.json");
    assert_eq!(lunette(&report, &mut io), 0, "{}", io.err);
    assert!(String::from_utf8_lossy(&io.written["m.json"]).contains("lunette-model"));
    assert_eq!(lunette(&format!("apply --model m.json {DATA}/off/48.off --out m.seg"), &mut io), 0, "{}", io.err);
    assert_eq!(String::from_utf8_lossy(&io.written["m.seg"]).lines().count(), String::from_utf8_lossy(&io.written["t.seg"]).lines().count());
    io.written.insert("bad.zip".into(), b"PK\x03\x04 not really".to_vec());
    assert_eq!(lunette(&format!("apply --model bad.zip {DATA}/off/48.off --out m.seg"), &mut io), 1);
    assert!(io.err.contains("bad.zip: the file is not a template set"), "{}", io.err);
}
