use super::segment_session::{js_error, SegmentSession};
use crate::transfer::{transfer_labels_with, Template, TransferRule, Transferred};
use wasm_bindgen::prelude::*;

/// Labelled frames to transfer from, as the page's template library holds them: each a
/// prepared mesh (with its spectrum) and its #F welded-face labels, all over the same labels.
#[wasm_bindgen]
pub struct TemplateLibrary {
    templates: Vec<(SegmentSession, Vec<u32>)>,
    classes: usize,
}

#[wasm_bindgen]
impl TemplateLibrary {
    /// An empty library of templates labelled over `classes` labels.
    #[wasm_bindgen(constructor)]
    pub fn new(classes: usize) -> TemplateLibrary {
        TemplateLibrary { templates: Vec::new(), classes }
    }

    /// Adds `template` with its labels (#F of its welded faces); refused if they do not fit it.
    pub fn add(&mut self, template: SegmentSession, labels: Vec<u32>) -> Result<(), JsError> {
        if labels.len() != template.segmenter.areas.len() || labels.iter().any(|&l| l as usize >= self.classes) {
            return Err(JsError::new("the template's labels do not fit the template mesh"));
        }
        self.templates.push((template, labels));
        Ok(())
    }

    pub fn len(&self) -> usize {
        self.templates.len()
    }

    pub fn is_empty(&self) -> bool {
        self.templates.is_empty()
    }
}

impl TemplateLibrary {
    pub(super) fn templates(&self) -> Vec<Template<'_>> {
        self.templates.iter().map(|(s, labels)| Template { segmenter: &s.segmenter, labels }).collect()
    }

    pub(super) fn classes(&self) -> usize {
        self.classes
    }
}

#[wasm_bindgen]
impl SegmentSession {
    /// Labels this mesh from every template of `library`, their carried labels fused per face,
    /// by the default rule (functional maps between the spectra; for frames in many pieces, a
    /// rigid alignment, lenses copied from lenses). Returns `{labels, confidence, seedFaces,
    /// seedLabels}`: #F labels and confidences in [0, 1], and the carried seeds a correction
    /// segments from with the user's own. `progress(i, n)` is called before template i of n.
    pub fn transfer_from(&self, library: &TemplateLibrary, progress: &js_sys::Function) -> Result<JsValue, JsError> {
        let mut report = |i: usize, n: usize| {
            let _ = progress.call2(&JsValue::NULL, &JsValue::from(i as u32), &JsValue::from(n as u32));
        };
        let result = transfer_labels_with(&library.templates(), library.classes, &self.segmenter, TransferRule::Auto, &mut report).map_err(js_error)?;
        Ok(transferred_js(&result))
    }
}

/// `{labels, confidence, seedFaces, seedLabels}` of a transfer, as typed arrays.
pub(super) fn transferred_js(result: &Transferred) -> JsValue {
    let seeds = &result.seeds;
    let out = js_sys::Object::new();
    let set = |k: &str, v: JsValue| js_sys::Reflect::set(&out, &k.into(), &v);
    let _ = set("labels", js_sys::Uint32Array::from(result.labels.as_slice()).into());
    let _ = set("confidence", js_sys::Float64Array::from(result.confidence.as_slice()).into());
    let _ = set("seedFaces", js_sys::Uint32Array::from(seeds.iter().map(|s| s.0 as u32).collect::<Vec<_>>().as_slice()).into());
    let _ = set("seedLabels", js_sys::Uint32Array::from(seeds.iter().map(|s| s.1).collect::<Vec<_>>().as_slice()).into());
    out.into()
}
