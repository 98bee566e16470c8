use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum SegmentError {
    #[error("seed {index} is on face {face}, but the mesh has {faces} faces")]
    NoSuchFace { index: usize, face: usize, faces: usize },
    #[error("seed {index} is on face {face}, which is degenerate (zero area) and was dropped")]
    DroppedFace { index: usize, face: usize },
    #[error("seed {index} has label {label}, but only {labels} labels are named")]
    NoSuchLabel { index: usize, label: usize, labels: usize },
    #[error("{0} labels: Lunette segments into 1 to {max} labels", max = super::MAX_LABELS)]
    LabelCount(usize),
    #[error("no template to transfer from")]
    NoTemplates,
    #[error("labels carried from templates {carried:?} cannot finish a transfer from {templates} templates: every template must be carried once, by one rule, onto this mesh")]
    CarriedPart { carried: std::ops::Range<usize>, templates: usize },
    #[error("no seeds: click at least one face of each part")]
    NoSeeds,
    #[error("seeds file: {0}")]
    Format(String),
    #[error("unknown method '{0}' (default, crease-walk, report, random-walk)")]
    UnknownMethod(String),
    #[error("a spectrum of {rows}×{cols} vectors and {values} values does not fit this mesh of {vertices} vertices")]
    SpectrumShape { rows: usize, cols: usize, values: usize, vertices: usize },
    #[error("this mesh already has its spectrum")]
    SpectrumSet,
    #[error(transparent)]
    Spectral(#[from] crate::spectral::SpectralError),
    #[error("the face graph could not be factorised ({0})")]
    Factorisation(String),
}
