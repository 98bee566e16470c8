use super::align_fronts::fit_frames;
use super::Template;
use crate::correspond::{align_copy, same_spectrum, Similarity};
use crate::segment::Segmenter;

/// A rigid fit this near (RMS point-to-plane residual relative to the template's size) lays a
/// copy on its original: PSB frames posed 0, posed and subdivided 0.005–0.007 (the samples'
/// own spacing); the spectra's test is the one that tells frames apart.
const COPY_RESIDUAL: f64 = 0.02;

/// The first of `templates` of which `target` is a copy, posed, mirrored or re-meshed (the same
/// spectrum, `same_spectrum`, and a rigid fit that lays one on the other, `align_copy`), and
/// that fit (target onto template); `None` when none is. Left and right of a frame are alike
/// to the maps and to a fit among near-ties, but people label them unlike each other: a copy
/// takes its original's labels side for side.
pub fn copied_template(templates: &[Template], target: &Segmenter) -> Option<(usize, Similarity)> {
    let spectrum = target.spectrum().ok()?;
    let area: f64 = target.areas.iter().sum();
    templates.iter().enumerate().find_map(|(i, t)| {
        let theirs = t.segmenter.spectrum().ok()?;
        if !same_spectrum(&theirs.values, t.segmenter.areas.iter().sum(), &spectrum.values, area) {
            return None;
        }
        let (sim, residual) = align_copy(&fit_frames(t.segmenter).0, &fit_frames(target).0);
        (residual <= COPY_RESIDUAL).then_some((i, sim))
    })
}
