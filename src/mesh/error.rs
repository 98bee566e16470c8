use thiserror::Error;

/// Every way reading or cleaning a mesh can fail.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MeshError {
    #[error("{format}: the file is truncated ({detail})")]
    Truncated { format: &'static str, detail: String },
    #[error("{format}: not a valid file header ({detail})")]
    BadHeader { format: &'static str, detail: String },
    #[error("{format}: line {line}: {detail}")]
    Parse { format: &'static str, line: usize, detail: String },
    #[error("face {face} refers to vertex {index}, but there are only {count} vertices")]
    IndexOutOfRange { face: usize, index: u64, count: usize },
    #[error("vertex {vertex} has a coordinate that is not a finite number")]
    NonFinite { vertex: usize },
    #[error("the mesh has no usable triangles")]
    Empty,
    #[error("the mesh has {faces} faces, more than the limit of {limit}")]
    TooLarge { faces: usize, limit: usize },
    #[error("unsupported {0}")]
    Unsupported(String),
    #[error("'{0}' is not a mesh format Lunette reads (glTF, GLB, OFF, OBJ, STL, PLY)")]
    UnknownFormat(String),
    #[error("the glTF refers to the file '{0}', which was not given; drop it together with the .gltf")]
    MissingFile(String),
    #[error("glTF: {0}")]
    Gltf(String),
    /// A required glTF extension that changes geometry and that Lunette does not read.
    #[error("unsupported glTF extension {name} ({what}), which the file requires; export the file without it")]
    UnsupportedExtension { name: String, what: &'static str },
    #[error("glTF: the Draco-compressed geometry of mesh {mesh}, primitive {primitive} could not be decoded ({detail})")]
    Draco { mesh: usize, primitive: usize, detail: String },
}

impl MeshError {
    pub(crate) fn parse(format: &'static str, line: usize, detail: impl Into<String>) -> Self {
        MeshError::Parse { format, line, detail: detail.into() }
    }
    pub(crate) fn truncated(format: &'static str, detail: impl Into<String>) -> Self {
        MeshError::Truncated { format, detail: detail.into() }
    }
    pub(crate) fn header(format: &'static str, detail: impl Into<String>) -> Self {
        MeshError::BadHeader { format, detail: detail.into() }
    }
}
