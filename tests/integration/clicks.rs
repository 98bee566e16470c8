//! The clicking user (`lunette eval --clicks`): one click at the centre of each true part, then
//! one in the largest wrong region each time. Labels follow each click, and a click changes
//! what it lands in, not what the user already saw right.

use crate::common::{load, psb_off, shared, PSB_IDS};
use crate::real_frames::{frames, Frame};
use lunette::evaluate::{click_session, ClickSession, Following};
use lunette::mesh::{load_mesh, FileMap, NoFiles};
use lunette::segment::{Method, Segmenter};
use lunette::spectral::EigsOptions;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn truth_of(text: &[u8]) -> Vec<u32> {
    std::str::from_utf8(text).unwrap().split_whitespace().map(|t| t.parse().unwrap()).collect()
}

/// A shared real frame prepared, with its truth per welded face.
fn real_frame((dir, name, bytes, bin, truth): Frame) -> (Segmenter, Vec<u32>) {
    let files = bin.map_or(FileMap(Vec::new()), |b| FileMap(vec![("scene.bin".into(), b.to_vec())]));
    let mesh = match bin {
        Some(_) => load_mesh(name, bytes, &files, Default::default()),
        None => load_mesh(name, bytes, &NoFiles, Default::default()),
    };
    let s = Segmenter::new(mesh.unwrap_or_else(|e| panic!("{dir}: {e}")), &EigsOptions::default());
    let per_input = truth_of(truth);
    let truth = s.mesh.welded.input_face.iter().map(|&f| per_input[f as usize]).collect();
    (s, truth)
}

fn session(s: &Segmenter, truth: &[u32]) -> ClickSession {
    click_session(s, truth, Method::Default, Following::Local, 0.98, 20).unwrap()
}

#[test]
fn every_shared_real_frame_reaches_98_percent_in_few_clicks_and_no_click_undoes_right_labels() {
    let (mut beyond, mut worst) = (0.0, (0.0, ""));
    let all = frames();
    for frame in all {
        let (s, truth) = real_frame(frame);
        let run = session(&s, &truth);
        let clicks = run.clicks_to(0.98).unwrap_or(20);
        eprintln!("{}: {} parts, 98 % after {clicks} clicks, largest fall {:.4}", frame.0, run.first, run.largest_fall());
        beyond += (clicks - run.first) as f64 / all.len() as f64;
        if run.largest_fall() > worst.0 {
            worst = (run.largest_fall(), frame.0);
        }
        assert!(clicks <= run.first + 8, "{}: 98 % only after {clicks} clicks for {} parts", frame.0, run.first);
    }
    // 0.76 beyond one click per part on average when measured (17 frames); 3.8 on frames kept
    // aside before labels followed each click locally.
    assert!(beyond <= 1.2, "{beyond:.2} clicks beyond one per part on average");
    assert!(worst.0 <= 0.02, "a click lowered {} by {:.4}", worst.1, worst.0);
}

#[test]
fn on_benchmark_frames_a_corrective_click_never_undoes_right_labels() {
    // Each model's first human segmentation (the others are scored by `lunette eval --clicks`).
    let mut to98 = 0.0;
    for id in PSB_IDS {
        let s = Segmenter::new(load(&format!("{id}.off"), psb_off(id)), &EigsOptions::default());
        let truth = truth_of(first_segmentation(id));
        let run = session(&s, &truth);
        let fall = run.largest_fall();
        to98 += run.clicks_to(0.98).unwrap_or(20) as f64 / PSB_IDS.len() as f64;
        eprintln!("PSB {id}: {} parts, {:?} / {:?} clicks to 95 / 98 %, largest fall {fall:.4}", run.first, run.clicks_to(0.95), run.clicks_to(0.98));
        assert!(fall <= 0.02, "PSB {id}: a click lowered the accuracy by {fall:.4}");
    }
    assert!(to98 <= 9.0, "{to98:.2} clicks to 98 % on average");
}

fn first_segmentation(id: u32) -> &'static [u8] {
    match id {
        41 => shared!("psb-glasses/seg/41/41_0.seg"),
        42 => shared!("psb-glasses/seg/42/42_0.seg"),
        43 => shared!("psb-glasses/seg/43/43_0.seg"),
        44 => shared!("psb-glasses/seg/44/44_0.seg"),
        45 => shared!("psb-glasses/seg/45/45_0.seg"),
        46 => shared!("psb-glasses/seg/46/46_0.seg"),
        47 => shared!("psb-glasses/seg/47/47_0.seg"),
        48 => shared!("psb-glasses/seg/48/48_0.seg"),
        49 => shared!("psb-glasses/seg/49/49_0.seg"),
        50 => shared!("psb-glasses/seg/50/50_0.seg"),
        _ => panic!("no PSB glasses model {id}"),
    }
}

#[test]
fn a_click_changes_only_the_region_it_lands_in_and_the_borders_next_to_it() {
    // PSB 41, one click per part, then the corrective click: every face that changes lies in
    // the region of the labels on screen that the click landed in, or next to its border.
    let s = Segmenter::new(load("41.off", psb_off(41)), &EigsOptions::default());
    let truth = truth_of(shared!("psb-glasses/seg/41/41_9.seg"));
    let classes = 5;
    let mut clicks = lunette::evaluate::first_clicks(&s.graph, s.surface_steps(), &s.areas, &truth);
    let shown = s.segment(&clicks, classes, Method::Default).unwrap();
    let click = lunette::evaluate::correcting_click(&s.graph, s.surface_steps(), &s.areas, &shown, &truth).unwrap();
    let before = clicks.clone();
    clicks.push(click);
    let followed = s.follow_clicks(&shown, &before, &clicks, classes, Method::Default).unwrap();
    assert_eq!(followed[click.0], click.1, "the clicked face takes its label");
    let region = region_of(&s, &shown, click.0);
    let sources: Vec<usize> = (0..shown.len()).filter(|&f| region[f]).collect();
    let near = lunette::segment::crease_distance(s.surface_steps(), &sources);
    let reach = 0.05 * s.areas.iter().sum::<f64>().sqrt();
    let far: Vec<usize> = (0..shown.len()).filter(|&f| followed[f] != shown[f] && near[f] > reach).collect();
    assert!(far.is_empty(), "{} faces changed away from the clicked region", far.len());
    let accuracy = |l: &[u32]| lunette::evaluate::area_accuracy(l, &truth, &s.areas);
    assert!(accuracy(&followed) > accuracy(&shown) + 0.01, "{:.4} → {:.4}", accuracy(&shown), accuracy(&followed));
    // Undo gives the labels before the click back: the same seeds label the same.
    assert_eq!(s.segment(&before, classes, Method::Default).unwrap(), shown);
}

/// #F flags: the connected region of `labels` holding `face`.
fn region_of(s: &Segmenter, labels: &[u32], face: usize) -> Vec<bool> {
    let mut inside = vec![false; labels.len()];
    let mut stack = vec![face];
    inside[face] = true;
    while let Some(f) = stack.pop() {
        for &(g, _) in &s.graph.neighbours[f] {
            let g = g as usize;
            if !inside[g] && labels[g] == labels[face] {
                inside[g] = true;
                stack.push(g);
            }
        }
    }
    inside
}
