use crate::generate::{generate_frame, FrameParams};
use crate::mesh::{load_mesh, NoFiles};
use crate::segment::{Method, Segmenter};
use crate::transfer::{transfer_labels, Template, TransferRule};
use crate::spectral::EigsOptions;
use wasm_bindgen::prelude::*;

/// A mesh prepared for segmentation in the page's worker: the spectrum is computed once, every
/// Segment afterwards reuses it.
#[wasm_bindgen]
pub struct SegmentSession {
    segmenter: Segmenter,
}

fn prepare(mesh: crate::mesh::LoadedMesh, progress: &js_sys::Function) -> Result<SegmentSession, JsError> {
    let mut report = |p: crate::spectral::Progress| {
        let _ = progress.call2(&JsValue::NULL, &JsValue::from(p.stage), &JsValue::from(p.fraction));
        true
    };
    let segmenter = Segmenter::new(mesh, &EigsOptions::default(), &mut report).map_err(|e| JsError::new(&e.to_string()))?;
    Ok(SegmentSession { segmenter })
}

#[wasm_bindgen]
impl SegmentSession {
    /// Loads and prepares the mesh in `files` (as `open_mesh`); `progress(stage, fraction)`.
    pub fn open(names: Vec<String>, contents: Vec<js_sys::Uint8Array>, progress: &js_sys::Function) -> Result<SegmentSession, JsError> {
        prepare(super::mesh::load_dropped(names, contents)?, progress)
    }

    /// Prepares the page's sample frame (the same mesh `sample_frame` returns).
    pub fn sample(resolution: usize, progress: &js_sys::Function) -> Result<SegmentSession, JsError> {
        let frame = generate_frame(&FrameParams { resolution, ..Default::default() });
        let glb = crate::mesh::write_glb(&frame.mesh, None);
        let mesh = load_mesh("sample-frame.glb", &glb, &NoFiles, Default::default()).map_err(|e| JsError::new(&e.to_string()))?;
        prepare(mesh, progress)
    }

    /// Labels for every welded face from `faces[i]` seeded with `labels[i]`, over `classes`.
    pub fn segment(&self, faces: Vec<u32>, labels: Vec<u32>, classes: usize, method: &str) -> Result<Vec<u32>, JsError> {
        let method: Method = method.parse().map_err(|e: crate::segment::SegmentError| JsError::new(&e.to_string()))?;
        let n = self.segmenter.areas.len();
        let seeds: Vec<(usize, u32)> = faces
            .iter()
            .zip(&labels)
            .filter(|(&f, &l)| (f as usize) < n && (l as usize) < classes)
            .map(|(&f, &l)| (f as usize, l))
            .collect();
        self.segmenter.segment(&seeds, classes, method).map_err(|e| JsError::new(&e.to_string()))
    }

    /// Labels this mesh from a labelled `template` session (`labels`: #F of the template's
    /// welded faces, over `classes`) through a functional map between the two spectra.
    /// Returns `{labels, confidence, seedFaces, seedLabels}` (#F labels and confidences in
    /// [0, 1]; the carried seeds a correction segments from with the user's own).
    pub fn transfer_from(&self, template: &SegmentSession, labels: Vec<u32>, classes: usize) -> Result<JsValue, JsError> {
        if labels.len() != template.segmenter.areas.len() || labels.iter().any(|&l| l as usize >= classes) {
            return Err(JsError::new("the template's labels do not fit the template mesh"));
        }
        let templates = [Template { segmenter: &template.segmenter, labels: &labels }];
        let result = transfer_labels(&templates, classes, &self.segmenter, TransferRule::Fmap).map_err(|e| JsError::new(&e.to_string()))?;
        let seeds = &result.seeds;
        let out = js_sys::Object::new();
        let set = |k: &str, v: JsValue| js_sys::Reflect::set(&out, &k.into(), &v);
        let _ = set("labels", js_sys::Uint32Array::from(result.labels.as_slice()).into());
        let _ = set("confidence", js_sys::Float64Array::from(result.confidence.as_slice()).into());
        let _ = set("seedFaces", js_sys::Uint32Array::from(seeds.iter().map(|s| s.0 as u32).collect::<Vec<_>>().as_slice()).into());
        let _ = set("seedLabels", js_sys::Uint32Array::from(seeds.iter().map(|s| s.1).collect::<Vec<_>>().as_slice()).into());
        Ok(out.into())
    }

    /// Surface area of each welded face (#F), for the share of each label.
    pub fn areas(&self) -> Vec<f64> {
        self.segmenter.areas.clone()
    }
}

/// Allocates until the wasm memory cannot grow, as a mesh too large for the browser would: the
/// allocation failure traps. For the page's test that a worker out of memory is replaced.
#[wasm_bindgen]
pub fn exhaust_memory() {
    let mut held: Vec<Vec<u8>> = Vec::new();
    loop {
        held.push(Vec::with_capacity(256 << 20));
    }
}
