use super::segment_session::{js_error, SegmentSession};
use super::templates::TemplateLibrary;
use crate::transfer::{carry_part, transfer_labels_carried, CarriedPart, TransferRule};
use nalgebra::DMatrix;
use wasm_bindgen::prelude::*;

/// What some of a library's templates carried onto the open frame: a share of "Label from
/// templates" that a second worker computes, sent back as numbers and joined before the
/// labels are made (`SegmentSession::transfer_carried`).
#[wasm_bindgen]
pub struct CarriedShare {
    part: CarriedPart,
}

#[wasm_bindgen]
impl CarriedShare {
    /// A share sent from another worker: templates `first` to `first + count` of the library
    /// carried by `rule`, their summed label distributions `sums` (#F×`classes`, column after
    /// column).
    #[wasm_bindgen(constructor)]
    pub fn new(first: usize, count: usize, rule: &str, classes: usize, sums: Vec<f64>) -> Result<CarriedShare, JsError> {
        let rule: TransferRule = rule.parse().map_err(js_error)?;
        if classes == 0 || sums.len() % classes != 0 {
            return Err(JsError::new("the carried labels do not fit their label count"));
        }
        let sums = DMatrix::from_vec(sums.len() / classes, classes, sums);
        Ok(CarriedShare { part: CarriedPart { templates: first..first + count, rule, sums, seeds: Vec::new() } })
    }

    pub fn first(&self) -> usize {
        self.part.templates.start
    }

    pub fn count(&self) -> usize {
        self.part.templates.len()
    }

    pub fn rule(&self) -> String {
        self.part.rule.name().to_string()
    }

    /// The summed label distributions, #F×K column after column.
    pub fn sums(&self) -> Vec<f64> {
        self.part.sums.as_slice().to_vec()
    }

    /// This share and `next` (the templates right after this share's) as one.
    pub fn join(self, next: CarriedShare) -> Result<CarriedShare, JsError> {
        let part = self.part.join(next.part).ok_or_else(|| JsError::new("the shares of the transfer do not fit together: label from the templates again"))?;
        Ok(CarriedShare { part })
    }
}

#[wasm_bindgen]
impl SegmentSession {
    /// The rule "Label from templates" uses for `library` onto this mesh (`fmap` between frames
    /// in one piece, else `aligned` or `copy`): a second worker carrying a share must use it.
    pub fn transfer_rule(&self, library: &TemplateLibrary) -> Result<String, JsError> {
        if library.is_empty() {
            return Err(JsError::new("no template to transfer from"));
        }
        Ok(TransferRule::Auto.resolve(&library.templates(), &self.segmenter).name().to_string())
    }

    /// Carries templates `from` to `to` of `library` onto this mesh by `rule`, as the templates
    /// `offset + from` to `offset + to` of the whole library (a helper's library holds its share
    /// only); `progress(i)` before the whole library's template i.
    pub fn carry_share(&self, library: &TemplateLibrary, from: usize, to: usize, offset: usize, rule: &str, progress: &js_sys::Function) -> Result<CarriedShare, JsError> {
        let rule: TransferRule = rule.parse().map_err(js_error)?;
        let templates = library.templates();
        let (from, to) = (from.min(templates.len()), to.min(templates.len()));
        let mut report = |i: usize| {
            let _ = progress.call1(&JsValue::NULL, &JsValue::from(i as u32));
        };
        let part = carry_part(&templates[from..to.max(from)], offset + from, library.classes(), &self.segmenter, rule, &mut report).map_err(js_error)?;
        Ok(CarriedShare { part })
    }

    /// Labels this mesh from `carried`, the shares of every template of `library` joined:
    /// returns what `transfer_from` returns.
    pub fn transfer_carried(&self, library: &TemplateLibrary, carried: CarriedShare) -> Result<JsValue, JsError> {
        let result = transfer_labels_carried(&library.templates(), library.classes(), &self.segmenter, carried.part).map_err(js_error)?;
        Ok(super::templates::transferred_js(&result))
    }
}
