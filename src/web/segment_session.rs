use crate::mesh::{load_mesh, NoFiles};
use crate::segment::{Method, Segmenter};
use crate::spectral::{Eigen, EigsOptions};
use nalgebra::DMatrix;
use wasm_bindgen::prelude::*;

/// A mesh prepared for segmentation in the page's worker: the face graph is built at once, the
/// spectrum only when a method needs it (or given, computed by another worker or cached), and
/// every Segment afterwards reuses both.
#[wasm_bindgen]
pub struct SegmentSession {
    pub(super) segmenter: Segmenter,
}

pub(super) fn js_error(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

#[wasm_bindgen]
impl SegmentSession {
    /// Loads the mesh in `files` (as `open_mesh`) and builds its face graph.
    pub fn open(names: Vec<String>, contents: Vec<js_sys::Uint8Array>) -> Result<SegmentSession, JsError> {
        let mesh = super::mesh::load_dropped(names, contents)?;
        Ok(SegmentSession { segmenter: Segmenter::new(mesh, &EigsOptions::default()) })
    }

    /// Prepares the page's sample frame (the same mesh `sample_frame` returns).
    pub fn sample(resolution: usize) -> Result<SegmentSession, JsError> {
        let (_, glb) = super::mesh::sample_glb(resolution);
        let mesh = load_mesh("sample-frame.glb", &glb, &NoFiles, Default::default()).map_err(js_error)?;
        Ok(SegmentSession { segmenter: Segmenter::new(mesh, &EigsOptions::default()) })
    }

    /// Computes the spectrum now if it is not there yet; `progress(stage, fraction)`.
    pub fn compute_spectrum(&self, progress: &js_sys::Function) -> Result<(), JsError> {
        let mut report = |p: crate::spectral::Progress| {
            let _ = progress.call2(&JsValue::NULL, &JsValue::from(p.stage), &JsValue::from(p.fraction));
            true
        };
        self.segmenter.spectrum_with(&mut report).map(|_| ()).map_err(js_error)
    }

    pub fn has_spectrum(&self) -> bool {
        self.segmenter.has_spectrum()
    }

    /// The k eigenvalues, ascending (computing the spectrum if needed).
    pub fn spectrum_values(&self) -> Result<Vec<f64>, JsError> {
        Ok(self.segmenter.spectrum().map_err(js_error)?.values.clone())
    }

    /// The #V×k eigenvectors, column after column (computing the spectrum if needed).
    pub fn spectrum_vectors(&self) -> Result<Vec<f64>, JsError> {
        Ok(self.segmenter.spectrum().map_err(js_error)?.vectors.as_slice().to_vec())
    }

    /// Gives the spectrum `spectrum_values` and `spectrum_vectors` returned for this same mesh.
    pub fn set_spectrum(&self, values: Vec<f64>, vectors: Vec<f64>) -> Result<(), JsError> {
        let k = values.len().max(1);
        if vectors.len() % k != 0 {
            return Err(JsError::new("the spectrum's vectors do not fit its values"));
        }
        let vectors = DMatrix::from_vec(vectors.len() / k, values.len(), vectors);
        self.segmenter.set_spectrum(Eigen { values, vectors }).map_err(js_error)
    }

    /// Labels for every welded face from the user's seeds (`faces[i]` seeded with `labels[i]`)
    /// over `classes`, with seeds carried by a transfer (`carried_faces`, `carried_labels`;
    /// empty if none), which give way near a user seed of another label; of the labels that
    /// transfer gave (`transferred`, #F, or empty), only the regions the user's seeds touch change.
    #[allow(clippy::too_many_arguments)]
    pub fn segment(&self, faces: Vec<u32>, labels: Vec<u32>, classes: usize, method: &str, carried_faces: Vec<u32>, carried_labels: Vec<u32>, transferred: Vec<u32>) -> Result<Vec<u32>, JsError> {
        let method: Method = method.parse().map_err(js_error)?;
        let user = self.seeds(&faces, &labels, classes);
        let carried = self.seeds(&carried_faces, &carried_labels, classes);
        if carried.is_empty() {
            return self.segmenter.segment(&user, classes, method).map_err(js_error);
        }
        self.segmenter.segment_corrected(&user, &carried, &transferred, classes, method).map_err(js_error)
    }

    /// Labels for every welded face after the user's seeds changed from `before_faces[i]`
    /// seeded `before_labels[i]` to `faces[i]` seeded `labels[i]`, `shown` (#F) being the labels
    /// on screen, computed from the seeds before: only the regions the change contests and the
    /// borders next to them are decided again (`Segmenter::follow_clicks`); with no labels
    /// shown yet (empty), every face is.
    #[allow(clippy::too_many_arguments)]
    pub fn follow(&self, faces: Vec<u32>, labels: Vec<u32>, before_faces: Vec<u32>, before_labels: Vec<u32>, shown: Vec<u32>, classes: usize, method: &str) -> Result<Vec<u32>, JsError> {
        let method: Method = method.parse().map_err(js_error)?;
        let seeds = self.seeds(&faces, &labels, classes);
        let before = self.seeds(&before_faces, &before_labels, classes);
        let fits = shown.len() == self.segmenter.areas.len() && shown.iter().all(|&l| (l as usize) < classes);
        let shown = if fits { shown } else { Vec::new() };
        self.segmenter.follow_clicks(&shown, &before, &seeds, classes, method).map_err(js_error)
    }

    /// The mesh's counts, as `MeshHandle::summary` gives them.
    pub fn summary(&self) -> Result<JsValue, JsError> {
        serde_wasm_bindgen::to_value(&self.segmenter.mesh.summary()).map_err(js_error)
    }

    /// Surface area of each welded face (#F), for the share of each label.
    pub fn areas(&self) -> Vec<f64> {
        self.segmenter.areas.clone()
    }
}

impl SegmentSession {
    /// (face, label) pairs of this mesh, dropping any that name no face or label.
    fn seeds(&self, faces: &[u32], labels: &[u32], classes: usize) -> Vec<(usize, u32)> {
        let n = self.segmenter.areas.len();
        faces.iter().zip(labels).filter(|(&f, &l)| (f as usize) < n && (l as usize) < classes).map(|(&f, &l)| (f as usize, l)).collect()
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
