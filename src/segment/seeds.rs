use super::SegmentError;
use serde::{Deserialize, Serialize};

/// One seeded face: an input face index and a label index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Seed {
    pub face: usize,
    pub label: usize,
}

/// The seeds JSON the CLI and the page exchange:
/// `{"labels": ["tenon", "circle", "bridge"], "seeds": [{"face": 12, "label": 0}]}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Seeds {
    pub labels: Vec<String>,
    pub seeds: Vec<Seed>,
}

/// The most labels a segmentation takes: the benchmark's human segmentations of other objects
/// reach 30 segments; a frame's parts are far fewer.
pub const MAX_LABELS: usize = 64;

impl Seeds {
    pub fn from_json(text: &str) -> Result<Self, SegmentError> {
        serde_json::from_str(text).map_err(|e| SegmentError::Format(e.to_string()))
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Checks labels and faces against a mesh of `input_faces` faces; `clean_face` maps input
    /// faces to welded ones. Returns (welded face, label) pairs.
    pub fn resolve(&self, clean_face: &[Option<u32>]) -> Result<Vec<(usize, u32)>, SegmentError> {
        if self.labels.is_empty() || self.labels.len() > MAX_LABELS {
            return Err(SegmentError::LabelCount(self.labels.len()));
        }
        if self.seeds.is_empty() {
            return Err(SegmentError::NoSeeds);
        }
        self.seeds
            .iter()
            .enumerate()
            .map(|(index, s)| {
                if s.label >= self.labels.len() {
                    return Err(SegmentError::NoSuchLabel { index, label: s.label, labels: self.labels.len() });
                }
                match clean_face.get(s.face) {
                    None => Err(SegmentError::NoSuchFace { index, face: s.face, faces: clean_face.len() }),
                    Some(None) => Err(SegmentError::DroppedFace { index, face: s.face }),
                    Some(Some(f)) => Ok((*f as usize, s.label as u32)),
                }
            })
            .collect()
    }
}
