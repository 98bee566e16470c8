//! Labels carried from labelled templates: onto a posed, re-meshed, reordered copy, onto
//! generated frames of other proportions, and between different PSB frames against semantic
//! truth with labels kept as they come (front must stay front).

use crate::common::{psb_off, shared};
use lunette::generate::{generate_frame, subdivide, FrameParams};
use lunette::mesh::{load_mesh, write_off, NoFiles, TriMesh};
use lunette::evaluate::area_accuracy;
use lunette::segment::Segmenter;
use lunette::transfer::{transfer_labels, Template, TransferRule};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn prepare(mesh: &TriMesh) -> Segmenter {
    let loaded = load_mesh("m.off", write_off(mesh).as_bytes(), &NoFiles, Default::default()).unwrap();
    Segmenter::new(loaded, &Default::default(), &mut |_| true).unwrap()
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

fn transferred_accuracy(template: &TriMesh, labels: &[u32], target: &TriMesh, truth: &[u32], rule: TransferRule) -> f64 {
    let (source, destination) = (prepare(template), prepare(target));
    let classes = *labels.iter().max().unwrap() as usize + 1;
    let got = transfer_labels(&[Template { segmenter: &source, labels }], classes, &destination, rule).unwrap();
    let accuracy = area_accuracy(&got.labels, truth, &destination.areas);
    eprintln!("{rule:?}: {} seeds, accuracy {accuracy:.4}", got.seeds.len());
    accuracy
}

/// A PSB model prepared, with its front/temple truth per welded face.
fn psb_semantic(id: u32, lab: &[u8]) -> (Segmenter, Vec<u32>) {
    let s = Segmenter::new(crate::common::load("m.off", psb_off(id)), &Default::default(), &mut |_| true).unwrap();
    let per_input: Vec<u32> = String::from_utf8_lossy(lab).split_whitespace().map(|t| t.parse().unwrap()).collect();
    let truth = s.mesh.welded.input_face.iter().map(|&f| per_input[f as usize]).collect();
    (s, truth)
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
fn psb_segmentation_transfers_onto_a_posed_remeshed_copy() {
    let template = crate::common::load("41.off", psb_off(41)).welded.mesh;
    let labels: Vec<u32> = String::from_utf8_lossy(shared!("psb-glasses/seg/41/41_0.seg")).split_whitespace().map(|t| t.parse().unwrap()).collect();
    let (target, parent) = pose(&template, [0.7, -1.9, 2.4], 3.7, true);
    let truth: Vec<u32> = parent.iter().map(|&p| labels[p]).collect();
    for (rule, floor) in [(TransferRule::Fmap, 0.99), (TransferRule::Nearest, 0.97), (TransferRule::Eigen, 0.97)] {
        let accuracy = transferred_accuracy(&template, &labels, &target, &truth, rule);
        assert!(accuracy >= floor, "{rule:?}: {accuracy}");
    }
}

#[test]
fn generated_frames_of_other_proportions_transfer() {
    let template = generate_frame(&FrameParams { resolution: 120, ..Default::default() });
    let other = generate_frame(&FrameParams { resolution: 100, lens_width: 0.25, lens_height: 0.13, bridge_width: 0.09, ..Default::default() });
    let (target, parent) = pose(&other.mesh, [-2.2, 0.4, 1.1], 0.4, false);
    let truth: Vec<u32> = parent.iter().map(|&p| other.labels[p]).collect();
    for rule in [TransferRule::Fmap, TransferRule::Nearest] {
        let accuracy = transferred_accuracy(&template.mesh, &template.labels, &target, &truth, rule);
        assert!(accuracy >= 0.97, "{rule:?}: {accuracy}");
    }
}
