//! Labels carried from labelled templates: onto a posed, re-meshed, reordered copy, onto
//! generated frames of other proportions, and between different PSB frames against semantic
//! truth with labels kept as they come (front must stay front); a bridge put back on the neck.

use crate::common::{psb_off, shared};
use lunette::generate::{generate_frame, subdivide, FrameParams};
use lunette::mesh::{load_mesh, write_off, NoFiles, TriMesh};
use lunette::evaluate::{area_accuracy, class_iou, simulate_correction, splay_temples};
use lunette::segment::{argmax, user_seeds_first, FaceEdge, FaceGraph, Method, Segmenter};
use lunette::transfer::{arm_parts, copied_template, merge_stray_regions, neck_cut, neck_parts, neck_thickness, ArmPart, place_frame_arms, place_necks, transfer_labels, Template, TransferRule};
use nalgebra::DMatrix;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn prepare(mesh: &TriMesh) -> Segmenter {
    let loaded = load_mesh("m.off", write_off(mesh).as_bytes(), &NoFiles, Default::default()).unwrap();
    Segmenter::with_spectrum(loaded, &Default::default(), &mut |_| true).unwrap()
}

/// Rotated by angles `a`, scaled, mirrored in x, midpoint-subdivided if `finer`, faces
/// shuffled; returns the new mesh and each new face's parent face.
fn pose(mesh: &TriMesh, a: [f64; 3], scale: f64, finer: bool) -> (TriMesh, Vec<usize>) {
    let fine = if finer { subdivide(mesh, false) } else { mesh.clone() };
    let parent: Vec<usize> = (0..fine.face_count()).map(|f| if finer { f / 4 } else { f }).collect();
    let r = nalgebra::Rotation3::from_euler_angles(a[0], a[1], a[2]);
    let positions = fine
        .positions
        .iter()
        .map(|p| {
            let v = r * nalgebra::Vector3::new(-p[0], p[1], p[2]) * scale;
            [v.x + 3.0, v.y - 1.0, v.z + 0.5]
        })
        .collect();
    let mut order: Vec<usize> = (0..fine.face_count()).collect();
    let mut state = 99u64;
    for i in (1..order.len()).rev() {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        order.swap(i, (state >> 33) as usize % (i + 1));
    }
    let faces = order.iter().map(|&f| fine.faces[f]).collect();
    (TriMesh { positions, faces }, order.iter().map(|&f| parent[f]).collect())
}

/// Area accuracy on `target` of each rule's transfer from `template`, both prepared once.
fn transferred_accuracy(template: &TriMesh, labels: &[u32], target: &TriMesh, truth: &[u32], rules: &[TransferRule]) -> Vec<f64> {
    let (source, destination) = (prepare(template), prepare(target));
    rules.iter().map(|&rule| rule_accuracy(&source, labels, &destination, truth, rule)).collect()
}

fn rule_accuracy(source: &Segmenter, labels: &[u32], destination: &Segmenter, truth: &[u32], rule: TransferRule) -> f64 {
    let classes = *labels.iter().max().unwrap() as usize + 1;
    let got = transfer_labels(&[Template { segmenter: source, labels }], classes, destination, rule).unwrap();
    let accuracy = area_accuracy(&got.labels, truth, &destination.areas);
    eprintln!("{rule:?}: {} seeds, accuracy {accuracy:.4}", got.seeds.len());
    accuracy
}

/// A PSB model prepared (its spectrum on demand), with a semantic truth per welded face.
fn psb_semantic(id: u32, lab: &[u8]) -> (Segmenter, Vec<u32>) {
    let s = Segmenter::new(crate::common::load("m.off", psb_off(id)), &Default::default());
    let per_input: Vec<u32> = String::from_utf8_lossy(lab).split_whitespace().map(|t| t.parse().unwrap()).collect();
    let truth = s.mesh.welded.input_face.iter().map(|&f| per_input[f as usize]).collect();
    (s, truth)
}

#[test]
fn clicks_where_a_transfer_is_wrong_correct_it() {
    // 41 → 47, among the worst pairs: temples of other proportions.
    let (a, la) = psb_semantic(41, shared!("psb-glasses/semantic/41.lab"));
    let (c, truth) = psb_semantic(47, shared!("psb-glasses/semantic/47.lab"));
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 2, &c, TransferRule::Fmap).unwrap();
    let mut accuracy = vec![area_accuracy(&got.labels, &truth, &c.areas)];
    let (mut labels, mut clicks) = (got.labels.clone(), Vec::new());
    for _ in 0..2 {
        clicks.push(simulate_correction(&c.graph, &c.areas, &labels, &truth).unwrap());
        labels = c.segment_corrected(&clicks, &got.seeds, &got.labels, 2, Method::Default).unwrap();
        accuracy.push(area_accuracy(&labels, &truth, &c.areas));
        assert!(clicks.iter().all(|&(f, l)| labels[f] == l), "a user's seed keeps its label");
    }
    eprintln!("41 → 47, then clicks: {accuracy:.4?}");
    let each_better = accuracy.windows(2).all(|w| w[1] > w[0]);
    assert!(accuracy[0] < 0.95 && each_better && accuracy[2] >= 0.96, "41 → 47: {accuracy:.4?}");
}

#[test]
fn a_click_on_any_wrong_face_makes_the_transfer_no_worse() {
    // 48 from 41 and 42: a few slivers wrong at the temples' ends; a click on one, anywhere in
    // it, must not move the border past the truth (it did on 15 of 25 faces).
    let (a, la) = psb_semantic(41, shared!("psb-glasses/semantic/41.lab"));
    let (b, lb) = psb_semantic(42, shared!("psb-glasses/semantic/42.lab"));
    let (c, truth) = psb_semantic(48, shared!("psb-glasses/semantic/48.lab"));
    let templates = [Template { segmenter: &a, labels: &la }, Template { segmenter: &b, labels: &lb }];
    let got = transfer_labels(&templates, 2, &c, TransferRule::Fmap).unwrap();
    let before = area_accuracy(&got.labels, &truth, &c.areas);
    let wrong: Vec<usize> = (0..truth.len()).filter(|&f| got.labels[f] != truth[f]).collect();
    let after: Vec<f64> = wrong.iter().step_by(5).map(|&f| {
        let labels = c.segment_corrected(&[(f, truth[f])], &got.seeds, &got.labels, 2, Method::Default).unwrap();
        area_accuracy(&labels, &truth, &c.areas)
    }).collect();
    eprintln!("48 from 41 and 42: {before:.4}, after one click on a wrong face: {after:.4?}");
    assert!(!after.is_empty() && after.iter().all(|&x| x >= before - 1e-9), "{before:.4} → {after:.4?}");
}

#[test]
fn a_users_seed_overrules_the_carried_seeds_near_it() {
    let centroids: Vec<[f64; 3]> = (0..10).map(|i| [i as f64, 0.0, 0.0]).collect();
    let carried = [(1, 0), (2, 1), (3, 0), (8, 0)];
    let seeds = user_seeds_first(&[(2, 0)], &carried, &centroids, 1.5);
    // Face 2 is the user's; 1 and 3 agree with it; 8 is far.
    assert_eq!(seeds, vec![(2, 0), (1, 0), (3, 0), (8, 0)]);
    let seeds = user_seeds_first(&[(2, 1)], &carried, &centroids, 1.5);
    assert_eq!(seeds, vec![(2, 1), (8, 0)]);
}

#[test]
fn front_and_temples_keep_their_meaning_on_other_frames() {
    let (a, la) = psb_semantic(41, shared!("psb-glasses/semantic/41.lab"));
    let (b, lb) = psb_semantic(42, shared!("psb-glasses/semantic/42.lab"));
    let (c, truth) = psb_semantic(48, shared!("psb-glasses/semantic/48.lab"));
    let one = transfer_labels(&[Template { segmenter: &a, labels: &la }], 2, &c, TransferRule::Fmap).unwrap();
    let both = [Template { segmenter: &a, labels: &la }, Template { segmenter: &b, labels: &lb }];
    let fused = transfer_labels(&both, 2, &c, TransferRule::Fmap).unwrap();
    let (one_acc, fused_acc) = (area_accuracy(&one.labels, &truth, &c.areas), area_accuracy(&fused.labels, &truth, &c.areas));
    eprintln!("41 → 48: {one_acc:.4}; 41 + 42 → 48: {fused_acc:.4}");
    assert!(one_acc >= 0.95, "41 → 48: {one_acc}");
    assert!(fused_acc >= 0.95, "41 + 42 → 48: {fused_acc}");
    // Low confidence means likely wrong: the faces below 0.5 hold more of the errors than
    // their share of the surface would.
    let total: f64 = c.areas.iter().sum();
    let wrong: Vec<usize> = (0..truth.len()).filter(|&f| one.labels[f] != truth[f]).collect();
    let low_wrong: f64 = wrong.iter().filter(|&&f| one.confidence[f] < 0.5).map(|&f| c.areas[f]).sum::<f64>() / wrong.iter().map(|&f| c.areas[f]).sum::<f64>();
    let low_share: f64 = (0..truth.len()).filter(|&f| one.confidence[f] < 0.5).map(|f| c.areas[f]).sum::<f64>() / total;
    assert!(low_wrong > 3.0 * low_share, "errors below 0.5: {low_wrong:.3}, surface below 0.5: {low_share:.3}");
    assert!(one.confidence.iter().all(|c| (0.0..=1.0).contains(c)));
}

#[test]
fn patches_of_front_on_longer_temples_are_merged_into_them() {
    // 45's temples are short, 46's long: the maps put patches of front on 46's.
    let (a, la) = psb_semantic(45, shared!("psb-glasses/semantic/45.lab"));
    let (c, truth) = psb_semantic(46, shared!("psb-glasses/semantic/46.lab"));
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 2, &c, TransferRule::Fmap).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &c.areas);
    eprintln!("45 → 46: {accuracy:.4}");
    assert!(accuracy >= 0.95, "45 → 46: {accuracy:.4}");
    assert!(got.seeds.iter().all(|&(f, l)| got.labels[f] == l), "no carried seed left on a merged patch");
    // Faces in a row: front 0–5, temple 6–7, a patch of front 8, temple 9. The front is one
    // region in the template, the temples two: the patch joins its temple, the temples stay.
    let graph = row_graph(10);
    let mut labels = vec![0, 0, 0, 0, 0, 0, 1, 1, 0, 1];
    assert!(merge_stray_regions(&graph, &[1.0; 10], &mut labels, &[true, false]));
    assert_eq!(labels, vec![0, 0, 0, 0, 0, 0, 1, 1, 1, 1]);
}

/// Faces in a row, each of area 1, each joined to the next.
fn row_graph(count: u32) -> FaceGraph {
    let centroids = (0..count).map(|i| [i as f64, 0.0, 0.0]).collect();
    let neighbours = (0..count).map(|i: u32| [i.checked_sub(1), (i + 1 < count).then_some(i + 1)].into_iter().flatten().map(|g| (g, 1.0)).collect()).collect();
    let edges = (0..count - 1).map(|i| FaceEdge { faces: [i, i + 1], length: 1.0 }).collect();
    FaceGraph { neighbours, edges, centroids }
}

#[test]
fn a_patch_of_temple_that_cuts_the_front_in_two_joins_it() {
    // Temple 0, front 1–3, a patch of temple 4 (46 → 45 puts one on the bridge), front 5–7,
    // temple 8–9: the front is one region in every template, so the patch joins it; the
    // temples, each bordering the front once, stay.
    let graph = row_graph(10);
    let mut labels = vec![1, 0, 0, 0, 1, 0, 0, 0, 1, 1];
    assert!(merge_stray_regions(&graph, &[1.0; 10], &mut labels, &[true, false]));
    assert_eq!(labels, vec![1, 0, 0, 0, 0, 0, 0, 0, 1, 1]);
    // A part as large as the halves it lies between is no patch.
    let mut labels = vec![0, 0, 1, 1, 1, 0, 0, 0];
    assert!(!merge_stray_regions(&row_graph(8), &[1.0; 8], &mut labels, &[true, false]));
}

#[test]
fn a_temple_ends_where_the_targets_arm_widens() {
    let (a, la) = psb_semantic(43, shared!("psb-glasses/semantic/43.lab"));
    assert_eq!(arm_parts(&a, &la, 2), vec![ArmPart { label: 1, joins: vec![0] }], "the temples are 43's arms, the front is none");
    let per_input: Vec<u32> = String::from_utf8_lossy(shared!("psb-glasses/semantic3/43.lab")).split_whitespace().map(|t| t.parse().unwrap()).collect();
    let three: Vec<u32> = a.mesh.welded.input_face.iter().map(|&f| per_input[f as usize]).collect();
    let arms: Vec<u32> = arm_parts(&a, &three, 3).iter().map(|p| p.label).collect();
    assert_eq!(arms, vec![0], "of temple, rim and bridge, the temple alone is an arm");
    // The maps carry 49's front onto the start of its temples (0.9455 without).
    let (c, truth) = psb_semantic(49, shared!("psb-glasses/semantic/49.lab"));
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 2, &c, TransferRule::Fmap).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &c.areas);
    eprintln!("43 → 49: {accuracy:.4}");
    assert!(accuracy >= 0.98, "43 → 49: {accuracy:.4}");
}

#[test]
fn a_bridge_the_maps_lose_is_put_back_on_the_neck() {
    let (a, la) = psb_semantic(42, shared!("psb-glasses/semantic3/42.lab"));
    let parts = neck_parts(&a, &la, 3);
    let found: Vec<(u32, Vec<u32>)> = parts.iter().map(|p| (p.label, p.joins.clone())).collect();
    assert_eq!(found, vec![(2, vec![1])], "the bridge, joining the rims, is 42's only neck");
    let iou = bridge_placed(&parts, 45, shared!("psb-glasses/semantic3/45.lab"));
    assert!(iou[2].unwrap() >= 0.6 && iou[0].unwrap() == 1.0, "IoU {iou:.3?}");
    let (b, lb) = psb_semantic(42, shared!("psb-glasses/semantic/42.lab"));
    assert!(neck_parts(&b, &lb, 2).is_empty(), "front and temples are no necks");
}

#[test]
fn a_bridge_ends_where_the_front_thickens_into_its_rims() {
    // 49's neck narrows and widens again in waves along its whole bridge (a level set's length
    // alone stopped the band at 0.4 of it), but its rims are thicker front to back.
    let (a, la) = psb_semantic(45, shared!("psb-glasses/semantic3/45.lab"));
    let iou = bridge_placed(&neck_parts(&a, &la, 3), 49, shared!("psb-glasses/semantic3/49.lab"));
    assert!(iou[2].unwrap() >= 0.6, "IoU {iou:.3?}");
}

#[test]
fn a_neck_of_no_thickness_has_no_thin_span() {
    // A dumbbell cut from a sheet with no thickness (single-sided, as some files draw a flat
    // front): the neck is found, but there is no rise in thickness to end a bridge at.
    let kept = |i: usize, j: usize| !(20..40).contains(&i) || (12..18).contains(&j);
    let corner = |i: usize, j: usize| i * 31 + j;
    let cells: Vec<(usize, usize)> = (0..60).flat_map(|i| (0..30).map(move |j| (i, j))).filter(|&(i, j)| kept(i, j)).collect();
    let mut text = format!("OFF\n{} {} 0\n", 61 * 31, 2 * cells.len());
    for i in 0..=60 {
        for j in 0..=30 {
            text += &format!("{} {} 0\n", i as f64 / 20.0, j as f64 / 30.0);
        }
    }
    for (i, j) in cells {
        let [a, b, c, d] = [corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)];
        text += &format!("3 {a} {b} {c}\n3 {a} {c} {d}\n");
    }
    let s = Segmenter::new(load_mesh("sheet.off", text.as_bytes(), &NoFiles, Default::default()).unwrap(), &Default::default());
    let region = vec![true; s.areas.len()];
    let cut = neck_cut(&s.mesh.welded.mesh, &s.graph, &s.areas, &region).unwrap().expect("a dumbbell has a neck");
    assert!((cut.at - 0.5).abs() < 0.05, "the neck's cut at {}", cut.at);
    let thickness = neck_thickness(&cut, &s.areas, &s.graph.centroids);
    assert!(thickness.iter().all(|&t| t.abs() < 1e-9), "a flat sheet has no thickness");
    assert_eq!(cut.thin_span(&thickness, 0.2), None);
}

/// Class IoU (#K) on PSB model `id` of the band `place_necks` lays for `parts` where the point
/// maps left the bridge (truth label 2) to the rims (label 1).
fn bridge_placed(parts: &[lunette::transfer::NeckPart], id: u32, lab: &[u8]) -> Vec<Option<f64>> {
    let (c, truth) = psb_semantic(id, lab);
    let mut p = DMatrix::zeros(truth.len(), 3);
    for (f, &l) in truth.iter().enumerate() {
        p[(f, if l == 2 { 1 } else { l as usize })] = 1.0;
    }
    place_necks(&c, &mut p, parts);
    // The band where the bridge is at least as likely as the rim.
    let labels: Vec<u32> = argmax(&p).iter().enumerate().map(|(f, &l)| if p[(f, 2)] >= 0.5 { 2 } else { l }).collect();
    let iou = class_iou(&labels, &truth, &c.areas, 3);
    eprintln!("a bridge placed on {id}: IoU {iou:.3?}");
    iou
}

#[test]
fn psb_segmentation_transfers_onto_a_posed_remeshed_copy() {
    let template = crate::common::load("41.off", psb_off(41)).welded.mesh;
    let labels: Vec<u32> = String::from_utf8_lossy(shared!("psb-glasses/seg/41/41_0.seg")).split_whitespace().map(|t| t.parse().unwrap()).collect();
    let (target, parent) = pose(&template, [0.7, -1.9, 2.4], 3.7, true);
    let truth: Vec<u32> = parent.iter().map(|&p| labels[p]).collect();
    let (rules, floors) = ([TransferRule::Fmap, TransferRule::Nearest, TransferRule::Eigen], [0.99, 0.97, 0.97]);
    let accuracies = transferred_accuracy(&template, &labels, &target, &truth, &rules);
    for ((rule, floor), accuracy) in rules.iter().zip(floors).zip(accuracies) {
        assert!(accuracy >= floor, "{rule:?}: {accuracy}");
    }
}

#[test]
fn a_mirrored_copy_takes_its_originals_labels_side_for_side() {
    // 46's person ended its left and right temples at other places: the maps and a fit among
    // near-ties may lay the copy's left on the original's right (0.989 so, posed alone).
    let (s, labels) = psb_semantic(46, shared!("psb-glasses/semantic/46.lab"));
    let (posed, parent) = pose(&s.mesh.welded.mesh, [0.7, -1.9, 2.4], 3.7, true);
    let truth: Vec<u32> = parent.iter().map(|&p| labels[p]).collect();
    let copy = prepare(&posed);
    let got = transfer_labels(&[Template { segmenter: &s, labels: &labels }], 2, &copy, TransferRule::Auto).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &copy.areas);
    eprintln!("46 onto its posed, mirrored, subdivided copy: {accuracy:.4} by {:?}", got.rule);
    assert!(accuracy >= 0.995 && got.rule == TransferRule::Copy, "{accuracy:.4} by {:?}", got.rule);
    // 47, the frame whose spectrum is nearest 46's, is no copy of it.
    let (other, other_labels) = psb_semantic(47, shared!("psb-glasses/semantic/47.lab"));
    assert!(copied_template(&[Template { segmenter: &other, labels: &other_labels }], &copy).is_none());
}

#[test]
fn generated_frames_of_other_proportions_transfer() {
    let template = generate_frame(&FrameParams { resolution: 120, ..Default::default() });
    let other = generate_frame(&FrameParams { resolution: 100, lens_width: 0.25, lens_height: 0.13, bridge_width: 0.09, ..Default::default() });
    let (target, parent) = pose(&other.mesh, [-2.2, 0.4, 1.1], 0.4, false);
    let truth: Vec<u32> = parent.iter().map(|&p| other.labels[p]).collect();
    let rules = [TransferRule::Fmap, TransferRule::Nearest];
    let accuracies = transferred_accuracy(&template.mesh, &template.labels, &target, &truth, &rules);
    for (rule, accuracy) in rules.iter().zip(accuracies) {
        assert!(accuracy >= 0.97, "{rule:?}: {accuracy}");
    }
}

/// A real frame of `real-frames/` prepared (its spectrum on demand: the rigid rules need none),
/// with its hand-made truth per welded face.
fn real_frame(name: &str, gltf: &[u8], bin: &[u8], truth: &[u8]) -> (Segmenter, Vec<u32>) {
    let files = lunette::mesh::FileMap(vec![("scene.bin".into(), bin.to_vec())]);
    let loaded = load_mesh(&format!("{name}.gltf"), gltf, &files, Default::default()).unwrap();
    let s = Segmenter::new(loaded, &Default::default());
    let per_input: Vec<u32> = String::from_utf8_lossy(truth).split_whitespace().map(|t| t.parse().unwrap()).collect();
    let truth = s.mesh.welded.input_face.iter().map(|&f| per_input[f as usize]).collect();
    (s, truth)
}

/// The three frames of `real-frames/`, each prepared with its truth.
fn eyeglasses() -> (Segmenter, Vec<u32>) {
    real_frame("eyeglasses", shared!("real-frames/eyeglasses/scene.gltf"), shared!("real-frames/eyeglasses/scene.bin"), shared!("real-frames/eyeglasses/truth.seg"))
}

fn plastic_sunglasses() -> (Segmenter, Vec<u32>) {
    real_frame("sunglasses", shared!("real-frames/plastic-sunglasses/scene.gltf"), shared!("real-frames/plastic-sunglasses/scene.bin"), shared!("real-frames/plastic-sunglasses/truth.seg"))
}

fn sport_b307() -> (Segmenter, Vec<u32>) {
    real_frame("sport", shared!("real-frames/sport-b307/scene.gltf"), shared!("real-frames/sport-b307/scene.bin"), shared!("real-frames/sport-b307/truth.seg"))
}

#[test]
fn frames_in_many_pieces_transfer_lens_onto_lens_by_default() {
    let (a, la) = sport_b307();
    let (c, truth) = plastic_sunglasses();
    let template = [Template { segmenter: &a, labels: &la }];
    let auto = transfer_labels(&template, 5, &c, TransferRule::Auto).unwrap();
    let aligned = transfer_labels(&template, 5, &c, TransferRule::Aligned).unwrap();
    let (auto_acc, aligned_acc) = (area_accuracy(&auto.labels, &truth, &c.areas), area_accuracy(&aligned.labels, &truth, &c.areas));
    let lens = class_iou(&auto.labels, &truth, &c.areas, 5)[2].unwrap();
    eprintln!("sport-b307 → plastic sunglasses: auto ({:?}) {auto_acc:.4}, lens IoU {lens:.3}, aligned {aligned_acc:.4}", auto.rule);
    assert_eq!(auto.rule, TransferRule::Copy, "many pieces, both with see-through lenses");
    assert!(auto_acc >= 0.93, "auto {auto_acc}");
    assert!(lens >= 0.95, "lens IoU {lens}");
    assert!(!auto.seeds.is_empty() && aligned_acc >= 0.9, "aligned {aligned_acc}, {} seeds for corrections", auto.seeds.len());
    // Clicks where the copy is wrong: each one better, the copy kept where no click went.
    let (mut labels, mut clicks, mut accuracy) = (auto.labels.clone(), Vec::new(), vec![auto_acc]);
    for _ in 0..2 {
        clicks.push(simulate_correction(&c.graph, &c.areas, &labels, &truth).unwrap());
        labels = c.segment_corrected(&clicks, &auto.seeds, &auto.labels, 5, Method::Default).unwrap();
        accuracy.push(area_accuracy(&labels, &truth, &c.areas));
    }
    eprintln!("then clicks: {accuracy:.4?}");
    assert!(accuracy.windows(2).all(|w| w[1] > w[0]), "clicks: {accuracy:.4?}");
    // A template that marks no lens (an OFF file) is aligned and segmented from its seeds.
    let psb = Segmenter::new(crate::common::load("m.off", psb_off(41)), &Default::default());
    let labels = vec![0; psb.areas.len()];
    assert_eq!(TransferRule::Auto.resolve(&[Template { segmenter: &psb, labels: &labels }], &c), TransferRule::Aligned);
}

#[test]
fn a_psb_template_gives_a_real_frames_lenses_to_the_front() {
    // PSB fronts hold their lenses; copied rigidly, 48's temples began on the eyeglasses'
    // lenses (0.727 of the classes both have right).
    let (a, la) = psb_semantic(48, shared!("psb-glasses/semantic/48.lab"));
    let (c, truth) = eyeglasses();
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 2, &c, TransferRule::Auto).unwrap();
    assert_eq!(got.rule, TransferRule::Aligned);
    let accuracy = psb_front_temple_accuracy(&got.labels, &truth, &c.areas);
    eprintln!("48 → eyeglasses: {accuracy:.4}");
    assert!(accuracy >= 0.95, "48 → eyeglasses: {accuracy:.4}");
    let (front, lens) = (0, 2);
    assert!((0..truth.len()).filter(|&f| truth[f] == lens).all(|f| got.labels[f] == front), "every lens face is front");
}

#[test]
fn a_real_template_gives_no_lens_or_nose_pad_to_a_frame_in_one_piece() {
    // PSB 42 is one piece with open rims and no pads of its own. Copied rigidly, its rims lay
    // nearest the templates' lenses and were carried as lens (plastic sunglasses: 0.497 of the
    // surface right), and a patch behind its bridge nearest the eyeglasses' nose pads was
    // carried as nose pad (0.719 once no lens was).
    let (c, truth) = psb_semantic(42, shared!("psb-glasses/semantic/42.lab"));
    let (lens, pad) = (2, 3);
    for (name, (a, la)) in [("plastic sunglasses", plastic_sunglasses()), ("eyeglasses", eyeglasses())] {
        let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 5, &c, TransferRule::Auto).unwrap();
        assert!(!got.labels.contains(&lens) && !got.labels.contains(&pad), "{name} → 42: a lens or nose pad carried");
        // Real temple (0) against PSB temple (1), anything else against PSB front (0).
        let right: f64 = (0..truth.len()).filter(|&f| (got.labels[f] == 0) == (truth[f] == 1)).map(|f| c.areas[f]).sum();
        let accuracy = right / c.areas.iter().sum::<f64>();
        eprintln!("{name} → 42: {accuracy:.4}");
        assert!(accuracy >= 0.9, "{name} → 42: {accuracy:.4}");
    }
}

#[test]
fn a_real_template_fits_a_frame_in_one_piece_whose_temples_open_otherwise() {
    // Fitted on all of both frames, sport-b307 was turned a quarter turn onto PSB 49 (its left
    // half carried as temple, its right as front: 0.500) and laid its temples across 43's front
    // (0.546); the fit now follows the nearest seven tenths of each frame and brings plane of
    // symmetry onto plane of symmetry.
    let sport = sport_b307();
    for (id, lab) in [(49, shared!("psb-glasses/semantic/49.lab")), (43, shared!("psb-glasses/semantic/43.lab"))] {
        let (c, truth) = psb_semantic(id, lab);
        let got = transfer_labels(&[Template { segmenter: &sport.0, labels: &sport.1 }], 5, &c, TransferRule::Auto).unwrap();
        let accuracy = real_labels_on_psb_accuracy(&got.labels, &truth, &c.areas);
        eprintln!("sport-b307 → {id}: {accuracy:.4}");
        assert!(accuracy >= 0.9, "sport-b307 → {id}: {accuracy:.4}");
    }
}

#[test]
fn a_frame_in_one_piece_shows_its_temples_by_its_own_shape() {
    // Carried all as circle (1), the generated frame's temples (3) are found where its sweep
    // stays narrow; a front without temples gains none (its rims' ends are no arms).
    let (circle, bridge, temple) = (1, 2, 3);
    for temples in [true, false] {
        let frame = generate_frame(&FrameParams { resolution: 80, temples, ..Default::default() });
        let s = Segmenter::new(load_mesh("m.off", write_off(&frame.mesh).as_bytes(), &NoFiles, Default::default()).unwrap(), &Default::default());
        let truth: Vec<u32> = s.mesh.welded.input_face.iter().map(|&f| frame.labels[f as usize]).collect();
        let mut p = DMatrix::from_fn(truth.len(), 4, |_, l| if l == circle as usize { 1.0 } else { 0.0 });
        place_frame_arms(&s, &mut p, &[temple]);
        let labels = argmax(&p);
        let area = |keep: &dyn Fn(usize) -> bool| (0..truth.len()).filter(|&f| keep(f)).map(|f| s.areas[f]).sum::<f64>();
        let found = area(&|f| truth[f] == temple && labels[f] == temple) / area(&|f| truth[f] == temple).max(f64::MIN_POSITIVE);
        let astray = area(&|f| truth[f] != temple && labels[f] == temple) / area(&|_| true);
        eprintln!("temples {temples}: found {found:.3}, astray {astray:.4}");
        assert!(!temples || found >= 0.9, "temples found: {found:.3}");
        // The level sets are averaged over 0.01 of the surface: so far into each tenon at most.
        assert!(astray <= 0.02, "temple label off the temples: {astray:.4}");
        assert!((0..truth.len()).all(|f| !(matches!(truth[f], 1 | 2) && labels[f] == temple)), "a rim or the bridge {circle}/{bridge} taken as temple");
    }
}

#[test]
fn a_real_template_finds_the_temples_of_a_frame_in_one_piece_opened_flat() {
    // PSB 46 and 47 open their temples flat into the front's plane: the fit scaled the span,
    // tip to tip, onto the eyeglasses' front, carried both temples as front and the nose pads
    // onto a third of the front plate (0.500 and 0.284 right).
    let eyeglasses = eyeglasses();
    let pad = 3;
    for (id, lab) in [(46, shared!("psb-glasses/semantic/46.lab")), (47, shared!("psb-glasses/semantic/47.lab"))] {
        let (c, truth) = psb_semantic(id, lab);
        let got = transfer_labels(&[Template { segmenter: &eyeglasses.0, labels: &eyeglasses.1 }], 5, &c, TransferRule::Auto).unwrap();
        let accuracy = real_labels_on_psb_accuracy(&got.labels, &truth, &c.areas);
        eprintln!("eyeglasses → {id}: {accuracy:.4}");
        assert!(accuracy >= 0.95, "eyeglasses → {id}: {accuracy:.4}");
        assert!(!got.labels.contains(&pad), "eyeglasses → {id}: nose pad carried");
    }
}

/// The share of a PSB frame's area whose real-frame `labels` (temple 0, front 1; a lens, nose
/// pad or hardware label is wrong) match its front/temple `truth` (front 0, temple 1).
fn real_labels_on_psb_accuracy(labels: &[u32], truth: &[u32], areas: &[f64]) -> f64 {
    let right: f64 = (0..truth.len()).filter(|&f| (labels[f] == 0) == (truth[f] == 1) && labels[f] <= 1).map(|f| areas[f]).sum();
    right / areas.iter().sum::<f64>()
}

/// The share of a real frame's area (hardware aside) whose PSB front/temple `labels` match
/// its `truth`: real temple (0) against PSB temple (1); front, lens and nose pad against PSB
/// front (0).
fn psb_front_temple_accuracy(labels: &[u32], truth: &[u32], areas: &[f64]) -> f64 {
    let (temple, hardware) = (1, 4);
    let (mut right, mut total) = (0.0, 0.0);
    for f in (0..truth.len()).filter(|&f| truth[f] != hardware) {
        total += areas[f];
        right += if (labels[f] == temple) == (truth[f] == 0) { areas[f] } else { 0.0 };
    }
    right / total
}

/// `psb_front_temple_accuracy` of the PSB `template` (its truth as labels) carried onto `target`
/// (its real-frame `truth`) by the default rule.
fn psb_accuracy_onto(template: &(Segmenter, Vec<u32>), target: &Segmenter, truth: &[u32]) -> f64 {
    let got = transfer_labels(&[Template { segmenter: &template.0, labels: &template.1 }], 2, target, TransferRule::Auto).unwrap();
    psb_front_temple_accuracy(&got.labels, truth, &target.areas)
}

#[test]
fn both_temples_take_one_label_when_a_template_fits_askew() {
    // 47's temples are opened flat; fitted rigidly onto the plastic sunglasses, one temple
    // piece was carried mostly as temple, the other mostly as front (0.824 right). A piece
    // and its mirror image vote together.
    let template = psb_semantic(47, shared!("psb-glasses/semantic/47.lab"));
    let (c, truth) = plastic_sunglasses();
    let accuracy = psb_accuracy_onto(&template, &c, &truth);
    eprintln!("47 → plastic sunglasses: {accuracy:.4}");
    assert!(accuracy >= 0.95, "47 → plastic sunglasses: {accuracy:.4}");
}

#[test]
fn a_piece_shaped_as_a_temple_takes_a_temple_label() {
    // 47's flat temples fitted askew onto the eyeglasses' straight wire temples carried both as
    // front (0.805 right).
    let template = psb_semantic(47, shared!("psb-glasses/semantic/47.lab"));
    let (c, truth) = eyeglasses();
    let accuracy = psb_accuracy_onto(&template, &c, &truth);
    eprintln!("47 → eyeglasses: {accuracy:.4}");
    assert!(accuracy >= 0.95, "47 → eyeglasses: {accuracy:.4}");
}

#[test]
fn temple_pieces_are_the_long_thin_pieces_going_back() {
    let frames = [
        eyeglasses(),
        plastic_sunglasses(),
    ];
    for (s, truth) in frames {
        let temple = lunette::mesh::temple_pieces(&s.mesh, &s.areas);
        let piece = s.mesh.face_pieces();
        let wrong: f64 = (0..truth.len()).filter(|&f| temple[piece[f]] != (truth[f] == 0)).map(|f| s.areas[f]).sum();
        assert_eq!(wrong, 0.0, "{}: the temple pieces are the true temples", s.mesh.name);
    }
    // Temples folded across the front run along it, not back.
    let (s, truth) = eyeglasses();
    let folded = Segmenter::new(splay_temples(&s.mesh, &truth, 0, -80.0), &Default::default());
    assert!(!lunette::mesh::temple_pieces(&folded.mesh, &folded.areas).contains(&true));
}

#[test]
fn temples_folded_behind_the_front_are_found() {
    use lunette::mesh::{folded_temple_pieces, temple_pieces};
    let frames = [
        eyeglasses(),
        plastic_sunglasses(),
        sport_b307(),
    ];
    let temple = 0;
    for (s, truth) in &frames {
        assert!(!folded_temple_pieces(&s.mesh, &s.areas).contains(&true), "{}: open temples are not folded ones", s.mesh.name);
        let folded = Segmenter::new(splay_temples(&s.mesh, truth, temple, -80.0), &Default::default());
        let found = folded_temple_pieces(&folded.mesh, &folded.areas);
        assert!(!temple_pieces(&folded.mesh, &folded.areas).contains(&true));
        let piece = folded.mesh.face_pieces();
        let area_where = |keep: &dyn Fn(usize) -> bool| (0..truth.len()).filter(|&f| keep(f)).map(|f| folded.areas[f]).sum::<f64>();
        let (false_found, true_found, temples) = (area_where(&|f| found[piece[f]] && truth[f] != temple), area_where(&|f| found[piece[f]] && truth[f] == temple), area_where(&|f| truth[f] == temple));
        eprintln!("{}: folded temples found {:.3} of the temples' area", s.mesh.name, true_found / temples);
        // Sport-b307's rubber tips, pieces of their own hanging on its wires, are found with
        // them (alone, 0.79 of its temples' area); its hinge parts, touching the front too, not.
        assert!(false_found == 0.0 && true_found >= 0.95 * temples, "{}: {false_found} wrongly, {true_found} of {temples}", s.mesh.name);
    }
}

/// Area accuracy of `template` (its truth as labels) carried onto `target` with its temple
/// pieces turned outward by `degrees` (inward when negative).
fn accuracy_onto_turned(template: &(Segmenter, Vec<u32>), target: &(Segmenter, Vec<u32>), degrees: f64) -> f64 {
    let ((a, la), (c, truth)) = (template, target);
    let turned = Segmenter::new(splay_temples(&c.mesh, truth, 0, degrees), &Default::default());
    let got = transfer_labels(&[Template { segmenter: a, labels: la }], 5, &turned, TransferRule::Auto).unwrap();
    area_accuracy(&got.labels, truth, &turned.areas)
}

/// Asserts that `template` carried onto `target` with its temples turned by `degrees` (as
/// `accuracy_onto_turned`) is right on at least 0.95 of the surface; `what` names the case.
fn at_least_095_onto_turned(template: &(Segmenter, Vec<u32>), target: &(Segmenter, Vec<u32>), degrees: f64, what: &str) {
    let accuracy = accuracy_onto_turned(template, target, degrees);
    eprintln!("{what}: {accuracy:.4}");
    assert!(accuracy >= 0.95, "{what}: {accuracy:.4}");
}

#[test]
fn frames_with_their_temples_folded_or_turned_keep_their_parts() {
    // Folded behind the front, the eyeglasses' temples were copied from the plastic
    // sunglasses' front (0.788).
    let sunglasses = plastic_sunglasses();
    let eyeglasses = eyeglasses();
    at_least_095_onto_turned(&sunglasses, &eyeglasses, -80.0, "plastic sunglasses → eyeglasses folded");
    // Turned 30° inward, the plastic sunglasses' temples were no temple pieces (their long axes
    // under 0.85 of the depth), and a fit askew carried its front as temple (0.711).
    at_least_095_onto_turned(&eyeglasses, &sunglasses, -30.0, "eyeglasses → plastic sunglasses, temples 30° in");
    // Turned 45° in, they were neither open (within 45° of the depth) nor folded; a fit askew
    // carried the front onto the whole frame (0.367).
    at_least_095_onto_turned(&eyeglasses, &sunglasses, -45.0, "eyeglasses → plastic sunglasses, temples 45° in");
    // Turned 30° out, the eyeglasses' temple tips made the frame 1.9 times as wide as its front,
    // so its temples were too short to be temples and the copy swapped front and temple (0.746).
    at_least_095_onto_turned(&sunglasses, &eyeglasses, 30.0, "plastic sunglasses → eyeglasses, temples 30° out");
}

#[test]
fn pieces_ahead_of_the_hinges_are_front_and_well_behind_them_temple() {
    // Sport B307's end pieces (the front's hinge blocks) straddle its temples' front ends; its
    // rubber temple tips are pieces of their own far behind them.
    use lunette::mesh::{hinge_sides, temple_pieces, HingeSide};
    let frames = [
        eyeglasses(),
        plastic_sunglasses(),
        sport_b307(),
    ];
    let temple = 0;
    for (s, truth) in &frames {
        let side = hinge_sides(&s.mesh, &s.areas, &temple_pieces(&s.mesh, &s.areas));
        let piece = s.mesh.face_pieces();
        let area_where = |keep: &dyn Fn(usize) -> bool| (0..truth.len()).filter(|&f| keep(f)).map(|f| s.areas[f]).sum::<f64>();
        let temple_ahead = area_where(&|f| side[piece[f]] == HingeSide::Ahead && truth[f] == temple);
        let front_behind = area_where(&|f| side[piece[f]] == HingeSide::Behind && truth[f] != temple);
        let behind = area_where(&|f| side[piece[f]] == HingeSide::Behind);
        eprintln!("{}: behind the hinges {behind:.4}", s.mesh.name);
        assert_eq!((temple_ahead, front_behind), (0.0, 0.0), "{}: no temple ahead of the hinges, nothing else well behind", s.mesh.name);
    }
    let (sport, truth) = &frames[2];
    let (side, piece) = (hinge_sides(&sport.mesh, &sport.areas, &temple_pieces(&sport.mesh, &sport.areas)), sport.mesh.face_pieces());
    let ahead: f64 = (0..truth.len()).filter(|&f| side[piece[f]] == HingeSide::Ahead).map(|f| sport.areas[f]).sum();
    let front: f64 = (0..truth.len()).filter(|&f| truth[f] != temple).map(|f| sport.areas[f]).sum();
    assert!(ahead >= 0.999 * front, "sport B307: all its front ahead of the hinges ({ahead} of {front})");
    assert!((0..truth.len()).any(|f| side[piece[f]] == HingeSide::Behind), "sport B307: its temple tips behind");
}

#[test]
fn nothing_ahead_of_a_hinge_is_carried_as_temple() {
    // The plastic sunglasses' temples begin where sport B307's end pieces do: copied rigidly,
    // those pieces were carried part temple, part front, and made whole as temple (0.9424).
    let (a, la) = plastic_sunglasses();
    let (c, truth) = sport_b307();
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 5, &c, TransferRule::Auto).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &c.areas);
    eprintln!("plastic sunglasses → sport-b307: {accuracy:.4}");
    assert!(accuracy >= 0.99, "plastic sunglasses → sport-b307: {accuracy:.4}");
}

#[test]
fn a_real_frame_turned_mirrored_and_scaled_transfers_as_it_is() {
    // PSB 46's temples open flat: its rigid fit onto any real frame is poor, and onto the
    // plastic sunglasses turned and mirrored it carried much of the front as temple (0.539).
    let template = psb_semantic(46, shared!("psb-glasses/semantic/46.lab"));
    let (c, truth) = plastic_sunglasses();
    let posed = Segmenter::new(lunette::evaluate::pose_mesh(&c.mesh), &Default::default());
    for (name, target) in [("as it is", &c), ("posed", &posed)] {
        let accuracy = psb_accuracy_onto(&template, target, &truth);
        eprintln!("46 → plastic sunglasses {name}: {accuracy:.4}");
        assert!(accuracy >= 0.95, "46 → plastic sunglasses {name}: {accuracy:.4}");
    }
}

#[test]
fn a_left_temple_labelled_apart_keeps_its_own_label() {
    // A shop that labels the left temple apart (5) must get two temples of two labels: the
    // mirror images vote together only for labels drawn alike on both sides.
    let (a, mut la) = plastic_sunglasses();
    let (c, truth) = eyeglasses();
    let (temple, left_temple) = (0, 5);
    let view = lunette::mesh::front_view(&a.mesh.welded.mesh);
    for (f, p) in a.mesh.welded.mesh.centroids().into_iter().enumerate() {
        if la[f] == temple && (view * nalgebra::Vector3::from(p)).x < 0.0 {
            la[f] = left_temple;
        }
    }
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 6, &c, TransferRule::Auto).unwrap();
    // Each of the target's temple pieces: the label most of it took.
    let pieces = c.mesh.face_pieces();
    let mut held = std::collections::BTreeMap::<usize, [f64; 6]>::new();
    for f in (0..truth.len()).filter(|&f| truth[f] == temple) {
        held.entry(pieces[f]).or_default()[got.labels[f] as usize] += c.areas[f];
    }
    let taken: std::collections::BTreeSet<usize> = held.values().map(|h| (0..6).max_by(|&x, &y| h[x].total_cmp(&h[y])).unwrap()).collect();
    eprintln!("temple pieces' labels: {taken:?} ({} pieces)", held.len());
    assert_eq!(taken, [temple as usize, left_temple as usize].into(), "one temple each side");
}

#[test]
fn a_see_through_temple_tip_is_no_lens() {
    // Sport B307 draws its lenses and its rubber temple tips see-through.
    let (s, truth) = sport_b307();
    let lens = lunette::mesh::lens_faces(&s.mesh);
    let marked = lunette::mesh::see_through_faces(&s.mesh.parts, s.mesh.welded.input_face.iter().map(|&f| f as usize));
    let area = |keep: &dyn Fn(usize) -> bool| (0..truth.len()).filter(|&f| keep(f)).map(|f| s.areas[f]).sum::<f64>();
    assert!(area(&|f| marked[f] && truth[f] == 0) > 0.01 * area(&|_| true), "the tips are drawn see-through");
    assert_eq!(area(&|f| lens[f] != (truth[f] == 2)), 0.0, "lens faces are exactly the true lenses");
}

/// `s` as a file whose lenses are drawn opaque: its see-through marks cleared.
fn opaque(mut s: Segmenter) -> Segmenter {
    s.mesh.parts.iter_mut().for_each(|p| p.see_through = false);
    s
}

/// `s` as a file with no structure holds it (OFF, STL): one part, nothing see-through.
fn one_part(s: &Segmenter) -> Segmenter {
    Segmenter::new(lunette::evaluate::without_structure(s.mesh.clone()), &Default::default())
}

#[test]
fn lenses_drawn_opaque_are_found_by_their_shape() {
    let frames = [
        eyeglasses(),
        plastic_sunglasses(),
        sport_b307(),
    ];
    for (s, truth) in frames {
        // With no parts (as an STL export), then opaque: sport-b307's lenses are welded to its
        // front, so only a crease divides them (its lens faces were 0.74 of the lenses and 0.12
        // of the front).
        for s in [one_part(&s), opaque(s)] {
            let lens = lunette::mesh::lens_faces(&s.mesh);
            let wrong: f64 = (0..truth.len()).filter(|&f| lens[f] != (truth[f] == 2)).map(|f| s.areas[f]).sum();
            eprintln!("{} ({} parts): lens faces not the true lenses on {:.4} of the surface", s.mesh.name, s.mesh.parts.len(), wrong / s.areas.iter().sum::<f64>());
            // Without parts, sport-b307 loses a strip of its front (0.0003 of the surface) to
            // the lens it borders.
            let most = if s.mesh.parts.len() == 1 { 0.001 } else { 0.0 };
            assert!(wrong <= most * s.areas.iter().sum::<f64>(), "{} ({} parts): lens faces are the true lenses", s.mesh.name, s.mesh.parts.len());
        }
    }
    for id in 41..=50 {
        let s = Segmenter::new(crate::common::load("m.off", psb_off(id)), &Default::default());
        assert!(!lunette::mesh::lens_faces(&s.mesh).contains(&true), "PSB {id} is one piece: no lens of its own");
    }
}

#[test]
fn a_frame_with_opaque_lenses_transfers_as_one_with_see_through_lenses() {
    // With the marks cleared, the lenses were carried as front (0.238 right).
    let (a, la) = sport_b307();
    let (c, truth) = eyeglasses();
    let (a, c) = (opaque(a), opaque(c));
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 5, &c, TransferRule::Auto).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &c.areas);
    let lens = class_iou(&got.labels, &truth, &c.areas, 5)[2].unwrap();
    eprintln!("sport-b307 → eyeglasses, lenses opaque: {:?} {accuracy:.4}, lens IoU {lens:.3}", got.rule);
    assert_eq!(got.rule, TransferRule::Copy, "both frames' lenses found");
    assert!(accuracy >= 0.95 && lens >= 0.99, "{accuracy}, lens IoU {lens}");
    // Both without parts: sport-b307's lenses, welded to its front, were found with an eighth
    // of the front and carried the front onto the eyeglasses' lenses (0.238 right).
    let (a, c) = (one_part(&a), one_part(&c));
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 5, &c, TransferRule::Auto).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &c.areas);
    eprintln!("sport-b307 → eyeglasses, one part each: {accuracy:.4}");
    assert!(accuracy >= 0.95, "{accuracy}");
}

#[test]
fn a_templates_nose_pads_stay_off_a_front_that_has_none() {
    // The eyeglasses' pads are pieces of their own behind its bridge; a rigid copy put them
    // on a third of the plastic sunglasses' front, one piece (0.884 right).
    let (a, la) = eyeglasses();
    let (c, truth) = plastic_sunglasses();
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 5, &c, TransferRule::Auto).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &c.areas);
    let pad: f64 = (0..truth.len()).filter(|&f| got.labels[f] == 3).map(|f| c.areas[f]).sum::<f64>() / c.areas.iter().sum::<f64>();
    eprintln!("eyeglasses → plastic sunglasses: {accuracy:.4}, nose pad on {pad:.4} of the surface");
    assert!(accuracy >= 0.97, "{accuracy}");
    assert_eq!(pad, 0.0);
}

#[test]
fn a_frame_with_its_temples_splayed_is_aligned_front_to_front() {
    // Its temples turned 15° outward, the eyeglasses lay sideways along the plastic sunglasses' front, one
    // temple on it (0.843 right): a thin frame fits snugly onto part of a thick one. The
    // alignment that leaves the least distance both ways is the upright one.
    let (a, la) = plastic_sunglasses();
    let (c, truth) = eyeglasses();
    let splayed = Segmenter::new(splay_temples(&c.mesh, &truth, 0, 15.0), &Default::default());
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 5, &splayed, TransferRule::Auto).unwrap();
    let (accuracy, iou) = (area_accuracy(&got.labels, &truth, &c.areas), class_iou(&got.labels, &truth, &c.areas, 5));
    eprintln!("plastic sunglasses → eyeglasses splayed 15°: {accuracy:.4}, IoU {iou:.3?}");
    assert!(iou[0].unwrap() >= 0.95 && iou[1].unwrap() >= 0.6, "temple and front IoU {iou:.3?}");
}

#[test]
fn a_frame_in_one_piece_keeps_its_parts_under_a_rigid_copy() {
    // Pieces are made whole only below half the frame: a PSB frame is one piece.
    let (a, la) = psb_semantic(42, shared!("psb-glasses/semantic/42.lab"));
    let (c, truth) = psb_semantic(41, shared!("psb-glasses/semantic/41.lab"));
    let accuracy = rule_accuracy(&a, &la, &c, &truth, TransferRule::Copy);
    assert!(accuracy >= 0.9, "42 → 41 by copy: {accuracy}");
}

#[test]
fn a_piece_carried_as_two_labels_alike_is_uncertain() {
    // A generated aviator whose left rim is drawn half front, half hardware, carried onto
    // itself: the rim is made one label, so half of it is wrong, and that half must be in doubt.
    use lunette::generate::PiecesStyle;
    let (mesh, mut labels) = generated_in_pieces(PiecesStyle::Aviator);
    let s = Segmenter::new(mesh, &Default::default());
    let centroids = s.mesh.welded.mesh.centroids();
    let pieces = s.mesh.piece_faces();
    let rim = pieces.iter().filter(|p| labels[p[0]] == 1 && centroids[p[0]][0] < 0.0).max_by_key(|p| p.len()).unwrap();
    let mut xs: Vec<f64> = rim.iter().map(|&f| centroids[f][0]).collect();
    xs.sort_by(f64::total_cmp);
    rim.iter().filter(|&&f| centroids[f][0] < xs[xs.len() / 2]).for_each(|&f| labels[f] = 4);
    let got = transfer_labels(&[Template { segmenter: &s, labels: &labels }], 5, &s, TransferRule::Auto).unwrap();
    let (wrong, flagged, uncertain) = error_shares(&got.labels, &got.confidence, &labels, &s.areas);
    eprintln!("aviator, a rim drawn as two labels, onto itself: {:.4}, {flagged:.2} of the errors below 0.5 confidence, {uncertain:.3} of the surface", 1.0 - wrong);
    assert!(wrong > 0.005 && flagged >= 0.8, "{flagged} of {wrong}");
    // A front carried 2 : 1 as front and as the template's nose pads is not in doubt.
    let (a, la) = eyeglasses();
    let (c, truth) = plastic_sunglasses();
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 5, &c, TransferRule::Auto).unwrap();
    let (wrong, _, uncertain) = error_shares(&got.labels, &got.confidence, &truth, &c.areas);
    eprintln!("eyeglasses → plastic sunglasses: {:.4}, {uncertain:.3} of the surface below 0.5 confidence", 1.0 - wrong);
    assert!(uncertain <= 0.1, "{uncertain} of the surface uncertain");
}

/// Pieces the template has nothing like — the eyeglasses' nose pads onto a frame without pads,
/// the plastic sunglasses' hinges and screws onto frames without hardware — are carried as the
/// front around them, and must be in doubt (they were all above 0.5 confidence), while the
/// rest of the frame is not.
#[test]
fn pieces_the_template_has_nothing_like_are_uncertain() {
    let (eyeglasses, plastic, sport) = (eyeglasses(), plastic_sunglasses(), sport_b307());
    for ((a, la), (c, truth), what) in [(&plastic, &eyeglasses, "plastic sunglasses → eyeglasses"), (&sport, &plastic, "sport-b307 → plastic sunglasses")] {
        let got = transfer_labels(&[Template { segmenter: a, labels: la }], 5, c, TransferRule::Auto).unwrap();
        let (wrong, flagged, uncertain) = error_shares(&got.labels, &got.confidence, truth, &c.areas);
        eprintln!("{what}: {:.4}, {flagged:.2} of the errors below 0.5 confidence, {uncertain:.3} of the surface", 1.0 - wrong);
        assert!(wrong > 0.005 && flagged >= 0.9, "{what}: {flagged:.2} of the errors ({wrong:.4}) flagged");
        assert!(uncertain <= 2.0 * wrong + 0.01, "{what}: {uncertain:.3} of the surface uncertain for {wrong:.4} wrong");
    }
}

#[test]
fn a_frames_end_pieces_are_not_hardware_far_smaller_than_them() {
    // Sport B307 with its temples turned 15° outward: its end pieces, where the plastic
    // sunglasses' hinges are, were carried part hardware, part front, and made whole the wrong
    // way (0.98 of the surface right); the hinges are a tenth of an end piece's length.
    let (a, la) = plastic_sunglasses();
    let (c, truth) = sport_b307();
    let c = Segmenter::new(splay_temples(&c.mesh, &truth, 0, 15.0), &Default::default());
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 5, &c, TransferRule::Auto).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &c.areas);
    eprintln!("plastic sunglasses → sport-b307 splayed: {accuracy:.4}");
    assert!(accuracy >= 0.999, "{accuracy:.4}");
}

/// The share of the surface `labels` (#F) get wrong against `truth`, the share of that below 0.5
/// `confidence`, and the share of the surface below it.
fn error_shares(labels: &[u32], confidence: &[f64], truth: &[u32], areas: &[f64]) -> (f64, f64, f64) {
    let total: f64 = areas.iter().sum();
    let share = |keep: &dyn Fn(usize) -> bool| (0..areas.len()).filter(|&f| keep(f)).map(|f| areas[f]).sum::<f64>() / total;
    let wrong = share(&|f| labels[f] != truth[f]);
    let flagged = share(&|f| labels[f] != truth[f] && confidence[f] < 0.5);
    (wrong, flagged / wrong.max(f64::MIN_POSITIVE), share(&|f| confidence[f] < 0.5))
}

#[test]
fn a_bridge_drawn_on_a_one_piece_front_is_carried() {
    // The plastic sunglasses' front is one piece; a shop labels its middle "bridge". Sport
    // B307's front is a piece (with its lenses) under half the frame: it must not go whole to the
    // front's label, which would wipe the bridge out.
    let (a, mut la) = plastic_sunglasses();
    let (front, bridge) = (1, 5);
    let centroids = a.mesh.welded.mesh.centroids();
    let half_width = centroids.iter().map(|c| c[0].abs()).fold(0.0, f64::max);
    let middle: Vec<usize> = (0..la.len()).filter(|&f| la[f] == front && centroids[f][0].abs() < 0.1 * half_width).collect();
    middle.into_iter().for_each(|f| la[f] = bridge);
    let (c, _) = sport_b307();
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 6, &c, TransferRule::Auto).unwrap();
    let share = |labels: &[u32], areas: &[f64], l: u32| (0..labels.len()).filter(|&f| labels[f] == l).map(|f| areas[f]).sum::<f64>() / areas.iter().sum::<f64>();
    let (carried, drawn) = (share(&got.labels, &c.areas, bridge), share(&la, &a.areas, bridge));
    eprintln!("bridge: {drawn:.4} of the template, {carried:.4} of the target");
    assert!(carried >= 0.3 * drawn, "bridge {carried} of the target, {drawn} of the template");
}

/// `psb_semantic` cut into a front and two temples, pieces of their own (`split_at_labels`).
fn psb_in_pieces(id: u32, lab: &[u8]) -> (Segmenter, Vec<u32>) {
    let (s, truth) = psb_semantic(id, lab);
    (Segmenter::new(lunette::evaluate::split_at_labels(&s.mesh, &truth), &Default::default()), truth)
}

#[test]
fn frames_in_pieces_whose_temples_open_flat_transfer_by_their_fronts() {
    // PSB 47's temples open flat, in the front's plane. Cut into pieces, the rigid fit of whole
    // frames matched temples with fronts (41 → 47 0.606, 47 → 44 0.638), and 47's temples, which
    // do not run backwards, were no temples.
    let (flat, flat_truth) = psb_in_pieces(47, shared!("psb-glasses/semantic/47.lab"));
    let temples = lunette::mesh::temple_pieces(&flat.mesh, &flat.areas);
    assert_eq!(temples.iter().filter(|&&t| t).count(), 2, "47's two temples opened flat: {temples:?}");
    let sides = lunette::mesh::hinge_sides(&flat.mesh, &flat.areas, &temples);
    assert!(!sides.contains(&lunette::mesh::HingeSide::Behind), "nothing lies behind temples opened flat: {sides:?}");
    let (open, open_truth) = psb_in_pieces(41, shared!("psb-glasses/semantic/41.lab"));
    for (source, labels, target, truth, pair) in [(&open, &open_truth, &flat, &flat_truth, "41 → 47"), (&flat, &flat_truth, &open, &open_truth, "47 → 41")] {
        let got = transfer_labels(&[Template { segmenter: source, labels }], 2, target, TransferRule::Auto).unwrap();
        let accuracy = area_accuracy(&got.labels, truth, &target.areas);
        assert!(accuracy >= 0.99, "{pair}, in pieces ({:?}): {accuracy:.4}", got.rule);
    }
}

#[test]
fn temples_turned_at_their_hinges_take_their_tips_with_them() {
    // A generated aviator's temples are a wire and a tip sleeve, two pieces each: turned one by
    // one about its own front end, a tip left its wire.
    use lunette::generate::PiecesStyle;
    let (mesh, truth) = generated_in_pieces(PiecesStyle::Aviator);
    let folded = splay_temples(&mesh, &truth, 0, -80.0);
    let centres = |m: &lunette::mesh::LoadedMesh| -> Vec<[f64; 3]> {
        let mut sums = vec![([0.0; 3], 0.0); m.topology.components];
        for (v, p) in m.welded.mesh.positions.iter().enumerate() {
            let s = &mut sums[m.topology.vertex_component[v] as usize];
            (0..3).for_each(|k| s.0[k] += p[k]);
            s.1 += 1.0;
        }
        sums.into_iter().map(|(c, n)| c.map(|x| x / n)).collect()
    };
    let (before, after) = (centres(&mesh), centres(&folded));
    let piece = mesh.face_pieces();
    let temples: std::collections::BTreeSet<usize> = (0..truth.len()).filter(|&f| truth[f] == 0).map(|f| piece[f]).collect();
    let temples: Vec<usize> = temples.into_iter().collect();
    assert_eq!(temples.len(), 4, "two wires and two tips");
    let apart = |c: &[[f64; 3]], a: usize, b: usize| (0..3).map(|k| (c[a][k] - c[b][k]).powi(2)).sum::<f64>().sqrt();
    let mut moved = 0;
    for &a in &temples {
        moved += usize::from(apart(&[before[a], after[a]], 0, 1) > 1e-3);
        for &b in temples.iter().filter(|&&b| b != a && before[b][0].signum() == before[a][0].signum()) {
            let (was, is) = (apart(&before, a, b), apart(&after, a, b));
            assert!((was - is).abs() < 1e-9, "pieces {a} and {b}: {was} apart, then {is}");
        }
    }
    assert_eq!(moved, 4, "every temple piece turned");
}

#[test]
fn opaque_lenses_are_found_with_the_temples_folded_behind_them() {
    // Folded behind a generated browline's front, its temples made the frame's height and
    // depth alike (variances 0.98 of each other): the front view's depth came out tilted by 55°
    // and neither opaque lens was found (from sport-b307, 0.5523 of the surface right).
    use lunette::generate::PiecesStyle;
    let (mesh, truth) = generated_in_pieces(PiecesStyle::Browline);
    for degrees in [0.0, -80.0] {
        let turned = splay_temples(&mesh, &truth, 0, degrees);
        let found = lunette::mesh::lens_faces(&turned);
        let areas = turned.welded.mesh.face_areas();
        let area_where = |keep: &dyn Fn(usize) -> bool| (0..truth.len()).filter(|&f| keep(f)).map(|f| areas[f]).sum::<f64>();
        let (right, wrong, lenses) = (area_where(&|f| found[f] && truth[f] == 2), area_where(&|f| found[f] && truth[f] != 2), area_where(&|f| truth[f] == 2));
        assert!(wrong == 0.0 && right >= 0.99 * lenses, "temples turned {degrees}°: {right} of {lenses} found, {wrong} wrongly");
    }
}

#[test]
fn a_label_only_one_template_draws_is_carried_from_all_templates_at_once() {
    // Only the eyeglasses draw nose pads: fused with two templates without them, the pads'
    // share was a third at most and generated aviator and round frames got none (nose pad
    // IoU 0, 0.9814 and 0.9766 of the surface right; from the eyeglasses alone 1.000).
    use lunette::generate::PiecesStyle;
    let frames = [eyeglasses(), plastic_sunglasses(), sport_b307()];
    let templates: Vec<Template> = frames.iter().map(|(s, l)| Template { segmenter: s, labels: l }).collect();
    for style in [PiecesStyle::Aviator, PiecesStyle::Round] {
        let (mesh, truth) = generated_in_pieces(style);
        let target = Segmenter::new(mesh, &Default::default());
        let got = transfer_labels(&templates, 5, &target, TransferRule::Auto).unwrap();
        let accuracy = area_accuracy(&got.labels, &truth, &target.areas);
        let pads = class_iou(&got.labels, &truth, &target.areas, 5)[3].unwrap();
        eprintln!("{style:?} from all three: {accuracy:.4}, nose pad IoU {pads:.3}");
        assert!(pads >= 0.9 && accuracy >= 0.98, "{style:?}: {accuracy:.4}, nose pad IoU {pads:.3}");
    }
}

#[test]
fn a_templates_nose_pads_go_onto_no_piece_far_longer_than_they_are() {
    // A generated browline's lower wires, under its lenses, lie nearest the eyeglasses' nose
    // pads once aligned: carried as pads, 0.9209 of the surface right.
    use lunette::generate::PiecesStyle;
    let (a, la) = eyeglasses();
    let (mesh, truth) = generated_in_pieces(PiecesStyle::Browline);
    let target = Segmenter::new(mesh, &Default::default());
    let got = transfer_labels(&[Template { segmenter: &a, labels: &la }], 5, &target, TransferRule::Auto).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &target.areas);
    let pads: f64 = (0..truth.len()).filter(|&f| got.labels[f] == 3).map(|f| target.areas[f]).sum();
    eprintln!("eyeglasses → browline: {accuracy:.4}, carried as nose pad {pads:.2e}");
    assert!(pads == 0.0 && accuracy >= 0.98, "{accuracy:.4}, {pads:.2e} carried as nose pad (the browline has none)");
}



#[test]
fn a_rimless_templates_front_of_short_pieces_is_still_a_front() {
    // A generated rimless frame's front is its bridge and end pieces (0.12 and 0.05 of its
    // diagonal); its lens screws sit where other frames have rims. Its screws carried onto
    // sport-b307's rims gave 0.6371 of the surface right; its front counted as small pieces
    // as well, onto the plastic sunglasses' rims, 0.7326.
    use lunette::generate::PiecesStyle;
    let (mesh, labels) = generated_in_pieces(PiecesStyle::Rimless);
    let template = Segmenter::new(mesh, &Default::default());
    for (name, (c, truth)) in [("sport-b307", sport_b307()), ("plastic sunglasses", plastic_sunglasses())] {
        let accuracy = rule_accuracy(&template, &labels, &c, &truth, TransferRule::Auto);
        assert!(accuracy >= 0.97, "rimless → {name}: {accuracy:.4}");
    }
}

#[test]
fn a_library_of_frames_in_one_piece_and_one_with_lenses_labels_a_real_frames_lenses() {
    // Two PSB frames (temple and front only) and the eyeglasses, all at once, onto the plastic
    // sunglasses: averaged over all three the eyeglasses' lens had a third of each face's vote
    // and the lenses came out front (0.6114 of the surface right with all ten PSB frames).
    let psb: Vec<(Segmenter, Vec<u32>)> = [(41, shared!("psb-glasses/semantic/41.lab")), (42, shared!("psb-glasses/semantic/42.lab"))]
        .into_iter()
        .map(|(id, lab)| {
            let (s, front_temple) = psb_semantic(id, lab);
            // The real frames' numbering: 0 temple, 1 front.
            (s, front_temple.iter().map(|&l| 1 - l).collect())
        })
        .collect();
    let (e, le) = eyeglasses();
    let (c, truth) = plastic_sunglasses();
    let mut templates: Vec<Template> = psb.iter().map(|(s, l)| Template { segmenter: s, labels: l }).collect();
    templates.push(Template { segmenter: &e, labels: &le });
    let got = transfer_labels(&templates, 5, &c, TransferRule::Auto).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &c.areas);
    let lens = class_iou(&got.labels, &truth, &c.areas, 5)[2].unwrap();
    eprintln!("PSB 41, 42 and the eyeglasses → plastic sunglasses: {accuracy:.4}, lens IoU {lens:.3}");
    assert!(accuracy >= 0.95 && lens >= 0.95, "{accuracy:.4}, lens IoU {lens:.3}");
}

/// A generated frame in pieces as a glTF file gives it (named parts), with its classes per
/// welded face.
fn generated_in_pieces(style: lunette::generate::PiecesStyle) -> (lunette::mesh::LoadedMesh, Vec<u32>) {
    let frame = lunette::generate::generate_frame_in_pieces(style);
    let mesh = crate::common::load("f.glb", &lunette::mesh::write_glb_parts(&frame.mesh, &frame.parts));
    let classes = mesh.welded.input_face.iter().map(|&f| frame.classes[f as usize]).collect();
    (mesh, classes)
}

/// `generated_in_pieces`, prepared for segmentation and transfer.
fn prepared_in_pieces(style: lunette::generate::PiecesStyle) -> (Segmenter, Vec<u32>) {
    let (mesh, classes) = generated_in_pieces(style);
    (Segmenter::new(mesh, &Default::default()), classes)
}

/// The page's bar counts a library's templates: each is announced once, in order, before it is
/// carried, and announcing them changes no label.
#[test]
fn a_transfer_reports_each_template_before_carrying_from_it() {
    use lunette::generate::PiecesStyle;
    let (a, b, (target, _)) = (prepared_in_pieces(PiecesStyle::Aviator), prepared_in_pieces(PiecesStyle::Round), prepared_in_pieces(PiecesStyle::Rimless));
    let templates = [Template { segmenter: &a.0, labels: &a.1 }, Template { segmenter: &b.0, labels: &b.1 }];
    let mut announced = Vec::new();
    let reported = lunette::transfer::transfer_labels_with(&templates, 5, &target, TransferRule::Auto, &mut |i, n| announced.push((i, n))).unwrap();
    assert_eq!(announced, [(0, 2), (1, 2)]);
    assert_eq!(reported.labels, transfer_labels(&templates, 5, &target, TransferRule::Auto).unwrap().labels);
}

#[test]
fn a_library_carried_in_shares_labels_as_it_does_whole() {
    use lunette::generate::PiecesStyle;
    use lunette::transfer::{carry_part, transfer_labels_carried};
    let (a, b, (target, _)) = (prepared_in_pieces(PiecesStyle::Aviator), prepared_in_pieces(PiecesStyle::Browline), prepared_in_pieces(PiecesStyle::Round));
    let templates = [Template { segmenter: &a.0, labels: &a.1 }, Template { segmenter: &b.0, labels: &b.1 }];
    let rule = TransferRule::Auto.resolve(&templates, &target);
    let mut announced = Vec::new();
    let first = carry_part(&templates[..1], 0, 5, &target, rule, &mut |i| announced.push(i)).unwrap();
    // The second share as another worker carries it: its own library holds that template only.
    let second = carry_part(&templates[1..], 1, 5, &target, rule, &mut |i| announced.push(i)).unwrap();
    assert_eq!(announced, [0, 1]);
    assert!(second.clone().join(first.clone()).is_none(), "shares join in the library's order");
    let short = transfer_labels_carried(&templates, 5, &target, first.clone());
    assert!(matches!(short, Err(lunette::segment::SegmentError::CarriedPart { .. })), "half a library cannot finish a transfer");
    let shared = transfer_labels_carried(&templates, 5, &target, first.join(second).unwrap()).unwrap();
    let whole = transfer_labels(&templates, 5, &target, TransferRule::Auto).unwrap();
    assert_eq!(shared.labels, whole.labels);
    assert_eq!(shared.confidence, whole.confidence);
}

/// Frames of one design differ between makers: an aviator of other proportions (lenses, bridge
/// and wire redrawn) is labelled from the design's own as its truth has it.
#[test]
fn an_aviator_of_other_proportions_is_labelled_from_the_design() {
    use lunette::generate::{generate_frame_in_pieces_varied, PiecesStyle};
    let prepared = |variant| {
        let frame = generate_frame_in_pieces_varied(PiecesStyle::Aviator, variant);
        let mesh = crate::common::load("f.glb", &lunette::mesh::write_glb_parts(&frame.mesh, &frame.parts));
        let classes: Vec<u32> = mesh.welded.input_face.iter().map(|&f| frame.classes[f as usize]).collect();
        (Segmenter::new(mesh, &Default::default()), classes, frame.mesh.positions)
    };
    let (template, labels, design) = prepared(0);
    let (target, truth, other) = prepared(1);
    assert_ne!(design, other, "variant 1 redraws the design");
    let got = transfer_labels(&[Template { segmenter: &template, labels: &labels }], 5, &target, TransferRule::Auto).unwrap();
    let accuracy = area_accuracy(&got.labels, &truth, &target.areas);
    assert!(accuracy >= 0.99, "aviator onto its variant 1: {accuracy:.4}");
}

/// A frame's up comes from its temples' ends bending down, whatever the file's axes: upright,
/// turned upside down and posed, and for frames in one piece (no temple pieces) not at all.
#[test]
fn the_temples_ends_tell_a_frames_up() {
    use lunette::mesh::temples_up;
    let up_of = |s: &Segmenter| temples_up(&s.mesh, &s.areas);
    for (s, _) in [eyeglasses(), plastic_sunglasses(), prepared_in_pieces(lunette::generate::PiecesStyle::Rimless)] {
        let up = up_of(&s).expect("open temple pieces bending down");
        assert!(up.y > 0.9, "{}: up {up:?}, the file's up being +y", s.mesh.name);
        let mut turned = s.mesh.clone();
        turned.welded.mesh.positions.iter_mut().for_each(|p| *p = [-p[0], -p[1], p[2]]);
        let turned_up = up_of(&Segmenter::new(turned, &Default::default())).unwrap();
        assert!(turned_up.y < -0.9, "{} upside down: up {turned_up:?}", s.mesh.name);
        let posed = lunette::evaluate::pose_mesh(&s.mesh);
        let posed_up = up_of(&Segmenter::new(posed, &Default::default())).unwrap();
        let expected = posed_direction(&s.mesh, &up);
        assert!(posed_up.dot(&expected) > 0.9, "{} posed: up {posed_up:?}, {expected:?} expected", s.mesh.name);
    }
    let (psb, _) = psb_semantic(41, shared!("psb-glasses/semantic/41.lab"));
    assert_eq!(up_of(&psb), None, "a frame in one piece has no temple pieces");
}

/// `direction` turned as `pose_mesh` turns `mesh`.
fn posed_direction(mesh: &lunette::mesh::LoadedMesh, direction: &nalgebra::Vector3<f64>) -> nalgebra::Vector3<f64> {
    let mut two = mesh.clone();
    two.welded.mesh.positions = vec![[0.0; 3], (*direction).into()];
    let posed = lunette::evaluate::pose_mesh(&two).welded.mesh.positions;
    (nalgebra::Vector3::from(posed[1]) - nalgebra::Vector3::from(posed[0])).normalize()
}

/// A front is nearly as alike upside down, so between frames of other designs the fit's up
/// was decided by noise: the eyeglasses carried the bridge bars of an aviator of other
/// proportions as nose pads (0.957), upright and posed alike.
#[test]
fn a_template_of_another_design_is_fitted_right_side_up() {
    use lunette::generate::{generate_frame_in_pieces_varied, PiecesStyle};
    let frame = generate_frame_in_pieces_varied(PiecesStyle::Aviator, 2);
    let mesh = crate::common::load("f.glb", &lunette::mesh::write_glb_parts(&frame.mesh, &frame.parts));
    let truth: Vec<u32> = mesh.welded.input_face.iter().map(|&f| frame.classes[f as usize]).collect();
    let (template, labels) = eyeglasses();
    let posed = lunette::evaluate::pose_mesh(&mesh);
    for (name, target) in [("upright", mesh), ("posed", posed)] {
        let target = Segmenter::new(target, &Default::default());
        let got = transfer_labels(&[Template { segmenter: &template, labels: &labels }], 5, &target, TransferRule::Auto).unwrap();
        let accuracy = area_accuracy(&got.labels, &truth, &target.areas);
        eprintln!("eyeglasses → aviator variant 2 {name}: {accuracy:.4}");
        assert!(accuracy >= 0.98, "eyeglasses → aviator variant 2 {name}: {accuracy:.4}");
    }
}
