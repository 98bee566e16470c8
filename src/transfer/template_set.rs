use crate::mesh::{load_mesh, FileMap, LoadedMesh, MeshError, ReadZipError, ZipError};
use crate::segment::MAX_LABELS;

/// What a template set's manifest says it is, and the version this code writes and reads.
pub const TEMPLATE_SET_FORMAT: &str = "lunette-templates";
pub const TEMPLATE_SET_VERSION: u32 = 1;

/// Labelled frames to transfer from, kept as one file: every template over the same labels.
#[derive(Debug, Clone, PartialEq)]
pub struct TemplateSet {
    /// #K label names, shared by every template.
    pub labels: Vec<String>,
    pub templates: Vec<TemplateFile>,
}

/// One labelled frame of a set: the files it was opened from and a label per input face.
#[derive(Debug, Clone, PartialEq)]
pub struct TemplateFile {
    pub name: String,
    /// (file name, bytes): the mesh first, then the files it refers to (a `.gltf`'s buffers).
    pub files: Vec<(String, Vec<u8>)>,
    /// One label (< #K) per face of the input file, in its order, as a `.seg` holds them.
    pub labels: Vec<u32>,
}

/// Why a template set could not be made, read or used.
#[derive(Debug, thiserror::Error)]
pub enum TemplateSetError {
    #[error("{0} labels: a template set names 1 to {MAX_LABELS}")]
    LabelCount(usize),
    #[error("the file is not a template set: {0}")]
    Zip(#[from] ReadZipError),
    #[error("the template set could not be written: {0}")]
    Write(#[from] ZipError),
    #[error("the archive holds no templates.json: it is not a Lunette template set")]
    NoManifest,
    #[error("its templates.json cannot be read ({0})")]
    Manifest(String),
    #[error("it is a \"{0}\" file, not a Lunette template set")]
    Format(String),
    #[error("it was written by a newer Lunette (template set version {0}; this one reads {TEMPLATE_SET_VERSION})")]
    Version(u32),
    #[error("it holds no template")]
    Empty,
    #[error("template {0}: {1} is not in the archive")]
    MissingFile(String, String),
    #[error("template {0}: no mesh file")]
    NoMesh(String),
    #[error("template {0}: {1}")]
    Mesh(String, MeshError),
    #[error("template {name}: {labels} labels for {faces} faces")]
    FaceCount { name: String, labels: usize, faces: usize },
    #[error("template {name}: label {label} is not one of the set's {classes}")]
    UnknownLabel { name: String, label: u32, classes: usize },
}

impl TemplateSet {
    /// An empty set over `labels` (1 to `MAX_LABELS` names).
    pub fn new(labels: Vec<String>) -> Result<Self, TemplateSetError> {
        if labels.is_empty() || labels.len() > MAX_LABELS {
            return Err(TemplateSetError::LabelCount(labels.len()));
        }
        Ok(TemplateSet { labels, templates: Vec::new() })
    }

    /// Adds the frame `mesh`, opened from `files` (mesh first), with its #F welded-face labels.
    pub fn push(&mut self, name: &str, files: Vec<(String, Vec<u8>)>, mesh: &LoadedMesh, labels: &[u32]) -> Result<(), TemplateSetError> {
        let faces = mesh.welded.mesh.face_count();
        if labels.len() != faces {
            return Err(TemplateSetError::FaceCount { name: name.into(), labels: labels.len(), faces });
        }
        let template = TemplateFile { name: name.into(), files, labels: mesh.to_input_faces(labels, 0) };
        self.check(&template)?;
        self.templates.push(template);
        Ok(())
    }

    /// Template `i` opened: its mesh and #F welded-face labels.
    pub fn load(&self, i: usize) -> Result<(LoadedMesh, Vec<u32>), TemplateSetError> {
        let t = &self.templates[i];
        let ((main, bytes), rest) = t.files.split_first().ok_or_else(|| TemplateSetError::NoMesh(t.name.clone()))?;
        let mesh = load_mesh(main, bytes, &FileMap(rest.to_vec()), Default::default()).map_err(|e| TemplateSetError::Mesh(t.name.clone(), e))?;
        let faces = mesh.welded.input_faces();
        if t.labels.len() != faces {
            return Err(TemplateSetError::FaceCount { name: t.name.clone(), labels: t.labels.len(), faces });
        }
        let welded = mesh.welded.input_face.iter().map(|&f| t.labels[f as usize]).collect();
        Ok((mesh, welded))
    }

    /// Refuses a template whose labels the set does not name.
    pub(super) fn check(&self, t: &TemplateFile) -> Result<(), TemplateSetError> {
        match t.labels.iter().find(|&&l| l as usize >= self.labels.len()) {
            Some(&label) => Err(TemplateSetError::UnknownLabel { name: t.name.clone(), label, classes: self.labels.len() }),
            None => Ok(()),
        }
    }
}
