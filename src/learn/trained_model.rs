//! The report's Method 2: an MLP trained once on Heat Kernel Signatures of labelled meshes,
//! applied to new ones, then the same spatial clean-up as seeded segmentation.

use crate::segment::{SegmentError, Segmenter, MAX_LABELS};
use crate::features::{hks, hks_times};
use crate::learn::{Mlp, MlpOptions};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

pub const MODEL_FORMAT: &str = "lunette-model";
pub const MODEL_VERSION: u32 = 1;
/// Heat Kernel Signature times, as in the report.
pub const HKS_TIMES: usize = 50;
/// Faces sampled per label and mesh for training (the report's 750).
pub const FACES_PER_LABEL: usize = 750;

/// A trained model as saved to JSON.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TrainedModel {
    pub format: String,
    pub version: u32,
    pub labels: Vec<String>,
    pub hks_times: usize,
    pub mlp: Mlp,
}

/// The per-face features a model sees: HKS at `HKS_TIMES` times over the mesh's own time range
/// (so that scale does not matter). #F×HKS_TIMES.
pub fn model_features(s: &Segmenter) -> Result<DMatrix<f64>, SegmentError> {
    let eigen = s.spectrum()?;
    Ok(hks(&s.mesh.welded.mesh, eigen, &hks_times(eigen, HKS_TIMES)))
}

impl TrainedModel {
    /// Trains on `examples` (a prepared mesh and its #F welded-face labels) for `labels`.
    pub fn train(examples: &[(&Segmenter, &[u32])], labels: Vec<String>) -> Result<Self, SegmentError> {
        if labels.is_empty() || labels.len() > MAX_LABELS {
            return Err(SegmentError::LabelCount(labels.len()));
        }
        let mut rows: Vec<Vec<f64>> = Vec::new();
        let mut y = Vec::new();
        for (s, truth) in examples {
            let features = model_features(s)?;
            for label in 0..labels.len() as u32 {
                let faces: Vec<usize> = (0..truth.len()).filter(|&f| truth[f] == label).collect();
                let stride = faces.len().div_ceil(FACES_PER_LABEL).max(1);
                for &f in faces.iter().step_by(stride) {
                    rows.push(features.row(f).iter().copied().collect());
                    y.push(label);
                }
            }
        }
        if rows.is_empty() {
            return Err(SegmentError::NoSeeds);
        }
        let x = DMatrix::from_fn(rows.len(), HKS_TIMES, |r, c| rows[r][c]);
        let options = MlpOptions { steps: 1500, ..Default::default() };
        let mlp = Mlp::train(&x, &y, labels.len(), &options);
        Ok(TrainedModel { format: MODEL_FORMAT.into(), version: MODEL_VERSION, labels, hks_times: HKS_TIMES, mlp })
    }

    /// Labels (#F welded faces) of a new mesh.
    pub fn apply(&self, s: &Segmenter) -> Result<Vec<u32>, SegmentError> {
        let p = self.mlp.predict(&model_features(s)?);
        s.walk_from_cores(&p, &[], self.labels.len())
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Reads a model, refusing other formats, versions and inconsistent shapes.
    pub fn from_json(text: &str) -> Result<Self, SegmentError> {
        let model: TrainedModel = serde_json::from_str(text).map_err(|e| SegmentError::Format(format!("model: {e}")))?;
        let m = &model.mlp;
        let consistent = model.format == MODEL_FORMAT
            && model.version == MODEL_VERSION
            && model.hks_times == HKS_TIMES
            && m.mean.len() == HKS_TIMES
            && m.scale.len() == HKS_TIMES
            && m.w1.nrows() == HKS_TIMES
            && m.b1.len() == m.w1.ncols()
            && m.w2.nrows() == m.w1.ncols()
            && m.w2.ncols() == model.labels.len()
            && m.b2.len() == model.labels.len()
            && (1..=MAX_LABELS).contains(&model.labels.len());
        if !consistent {
            return Err(SegmentError::Format(format!("not a {MODEL_FORMAT} version {MODEL_VERSION} file, or its shapes disagree")));
        }
        Ok(model)
    }
}
