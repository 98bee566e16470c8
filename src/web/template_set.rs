use super::mesh::{load_files, mesh_first, sample_glb};
use super::segment_session::{js_error, SegmentSession};
use crate::mesh::{load_mesh, NoFiles};
use crate::segment::Segmenter;
use crate::spectral::EigsOptions;
use crate::transfer::TemplateSet;
use wasm_bindgen::prelude::*;

/// A template library as one file (the CLI's template set): the page's "Export library" fills
/// one and writes it, "Import library" reads one and opens its templates.
#[wasm_bindgen]
pub struct TemplateSetFile {
    set: TemplateSet,
}

#[wasm_bindgen]
impl TemplateSetFile {
    /// An empty set over `labels` (1 to 64 names).
    #[wasm_bindgen(constructor)]
    pub fn new(labels: Vec<String>) -> Result<TemplateSetFile, JsError> {
        Ok(TemplateSetFile { set: TemplateSet::new(labels).map_err(js_error)? })
    }

    /// Reads a set file (`to_zip`'s bytes, or `lunette train`'s), refusing anything else.
    pub fn read(bytes: &[u8]) -> Result<TemplateSetFile, JsError> {
        Ok(TemplateSetFile { set: TemplateSet::from_zip(bytes).map_err(js_error)? })
    }

    /// Adds the frame opened from `names`/`contents` (as dropped) with its #F welded-face labels.
    pub fn add(&mut self, name: &str, names: Vec<String>, contents: Vec<js_sys::Uint8Array>, labels: &[u32]) -> Result<(), JsError> {
        let files = mesh_first(names, contents)?;
        let mesh = load_files(&files)?;
        self.set.push(name, files, &mesh, labels).map_err(js_error)
    }

    /// Adds the page's sample frame at `resolution` with its #F welded-face labels.
    pub fn add_sample(&mut self, name: &str, resolution: usize, labels: &[u32]) -> Result<(), JsError> {
        let (_, glb) = sample_glb(resolution);
        let mesh = load_mesh("sample-frame.glb", &glb, &NoFiles, Default::default()).map_err(js_error)?;
        self.set.push(name, vec![("sample-frame.glb".into(), glb)], &mesh, labels).map_err(js_error)
    }

    /// The set as a `.zip`.
    pub fn to_zip(&self) -> Result<Vec<u8>, JsError> {
        self.set.to_zip().map_err(js_error)
    }

    pub fn labels(&self) -> Vec<String> {
        self.set.labels.clone()
    }

    pub fn len(&self) -> usize {
        self.set.templates.len()
    }

    pub fn is_empty(&self) -> bool {
        self.set.templates.is_empty()
    }

    pub fn name(&self, i: usize) -> String {
        self.set.templates.get(i).map_or_else(String::new, |t| t.name.clone())
    }

    /// Template `i`'s file names, the mesh first.
    pub fn file_names(&self, i: usize) -> Vec<String> {
        self.set.templates.get(i).map_or_else(Vec::new, |t| t.files.iter().map(|f| f.0.clone()).collect())
    }

    /// Template `i`'s file contents, in `file_names`' order.
    pub fn file_contents(&self, i: usize) -> Vec<js_sys::Uint8Array> {
        self.set.templates.get(i).map_or_else(Vec::new, |t| t.files.iter().map(|f| js_sys::Uint8Array::from(f.1.as_slice())).collect())
    }

    /// Template `i` opened: `{mesh, labels}`, its prepared mesh (no spectrum yet) and #F
    /// welded-face labels.
    pub fn open(&self, i: usize) -> Result<JsValue, JsError> {
        if i >= self.set.templates.len() {
            return Err(JsError::new(&format!("the set has {} templates", self.set.templates.len())));
        }
        let (mesh, labels) = self.set.load(i).map_err(js_error)?;
        let prepared = SegmentSession { segmenter: Segmenter::new(mesh, &EigsOptions::default()) };
        let out = js_sys::Object::new();
        let _ = js_sys::Reflect::set(&out, &"mesh".into(), &prepared.into());
        let _ = js_sys::Reflect::set(&out, &"labels".into(), &js_sys::Uint32Array::from(labels.as_slice()).into());
        Ok(out.into())
    }
}
