//! Seeds carried from a labelled template to a posed, re-meshed, reordered target.

mod common;
use common::{psb_off, shared};
use lunette::generate::{generate_frame, subdivide, FrameParams};
use lunette::mesh::{load_mesh, write_off, NoFiles, TriMesh};
use lunette::segment::{area_accuracy, transfer_seeds, Segmenter, TransferRule};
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
    let (seeds, _) = transfer_seeds(&source, labels, &destination, rule);
    let classes = *labels.iter().max().unwrap() as usize + 1;
    let got = destination.segment_carried(&seeds, classes).unwrap();
    let accuracy = area_accuracy(&got, truth, &destination.areas);
    eprintln!("{rule:?}: {} seeds carried, accuracy {accuracy:.4}", seeds.len());
    accuracy
}

#[test]
fn psb_segmentation_transfers_onto_a_posed_remeshed_copy() {
    let template = common::load("41.off", psb_off(41)).welded.mesh;
    let labels: Vec<u32> = String::from_utf8_lossy(shared!("psb-glasses/seg/41/41_0.seg")).split_whitespace().map(|t| t.parse().unwrap()).collect();
    let (target, parent) = pose(&template, [0.7, -1.9, 2.4], 3.7, true);
    let truth: Vec<u32> = parent.iter().map(|&p| labels[p]).collect();
    for rule in [TransferRule::Nearest, TransferRule::Eigen] {
        let accuracy = transferred_accuracy(&template, &labels, &target, &truth, rule);
        assert!(accuracy >= 0.97, "{rule:?}: {accuracy}");
    }
}

#[test]
fn generated_frames_of_other_proportions_transfer() {
    let template = generate_frame(&FrameParams { resolution: 120, ..Default::default() });
    let other = generate_frame(&FrameParams { resolution: 100, lens_width: 0.25, lens_height: 0.13, bridge_width: 0.09, ..Default::default() });
    let (target, parent) = pose(&other.mesh, [-2.2, 0.4, 1.1], 0.4, false);
    let truth: Vec<u32> = parent.iter().map(|&p| other.labels[p]).collect();
    let accuracy = transferred_accuracy(&template.mesh, &template.labels, &target, &truth, TransferRule::Nearest);
    assert!(accuracy >= 0.97, "{accuracy}");
}
