//! The report's Method 2: train on labelled frames, apply to another.

use lunette::generate::{generate_frame, FrameParams, LabelledMesh};
use lunette::mesh::{load_mesh, write_off, NoFiles};
use lunette::evaluate::area_accuracy;
use lunette::learn::TrainedModel;
use lunette::segment::Segmenter;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn frame(resolution: usize, lens_width: f64, lens_height: f64, bridge_width: f64) -> (LabelledMesh, Segmenter) {
    let f = generate_frame(&FrameParams { resolution, lens_width, lens_height, bridge_width, ..Default::default() });
    let loaded = load_mesh("f.off", write_off(&f.mesh).as_bytes(), &NoFiles, Default::default()).unwrap();
    let s = Segmenter::with_spectrum(loaded, &Default::default(), &mut |_| true).unwrap();
    (f, s)
}

#[test]
fn a_model_trained_on_frames_labels_another() {
    let (a, sa) = frame(110, 0.22, 0.16, 0.12);
    let (b, sb) = frame(120, 0.25, 0.13, 0.09);
    let model = TrainedModel::train(&[(&sa, &a.labels), (&sb, &b.labels)], a.names.clone()).unwrap();
    let model = TrainedModel::from_json(&model.to_json()).unwrap();
    let (c, sc) = frame(130, 0.20, 0.17, 0.14);
    let accuracy = area_accuracy(&model.apply(&sc).unwrap(), &c.labels, &sc.areas);
    eprintln!("trained model on an unseen frame: {accuracy:.4}");
    assert!(accuracy >= 0.95, "{accuracy}");
}

#[test]
fn foreign_or_inconsistent_models_are_refused() {
    assert!(TrainedModel::from_json("{}").is_err());
    assert!(TrainedModel::from_json("{\"format\": \"other\"}").is_err());
}
