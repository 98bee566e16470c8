use super::template_set::{TemplateSet, TemplateSetError, TEMPLATE_SET_FORMAT, TEMPLATE_SET_VERSION};
use crate::mesh::write_zip;

/// The manifest of a template set, `templates.json` in its archive.
#[derive(serde::Serialize, serde::Deserialize)]
pub(super) struct Manifest {
    pub format: String,
    pub version: u32,
    pub labels: Vec<String>,
    pub templates: Vec<ManifestEntry>,
}

#[derive(serde::Serialize, serde::Deserialize)]
pub(super) struct ManifestEntry {
    pub name: String,
    /// Paths in the archive, the mesh first.
    pub files: Vec<String>,
    /// One label per input face.
    pub labels: Vec<u32>,
}

pub(super) const MANIFEST: &str = "templates.json";

impl TemplateSet {
    /// The set as a `.zip`: `templates.json` (format, version, label names, and per template its
    /// name, files and a label per input face), each template's files in a folder of its own.
    pub fn to_zip(&self) -> Result<Vec<u8>, TemplateSetError> {
        let mut entries = Vec::new();
        let mut templates = Vec::new();
        for (i, t) in self.templates.iter().enumerate() {
            let mut files = Vec::new();
            for (name, bytes) in &t.files {
                let base = name.rsplit(['/', '\\']).next().unwrap_or(name);
                files.push(format!("{}/{base}", i + 1));
                entries.push((files[files.len() - 1].clone(), bytes.clone()));
            }
            templates.push(ManifestEntry { name: t.name.clone(), files, labels: t.labels.clone() });
        }
        let manifest = Manifest { format: TEMPLATE_SET_FORMAT.into(), version: TEMPLATE_SET_VERSION, labels: self.labels.clone(), templates };
        let json = serde_json::to_vec(&manifest).map_err(|e| TemplateSetError::Manifest(e.to_string()))?;
        entries.insert(0, (MANIFEST.to_string(), json));
        Ok(write_zip(&entries)?)
    }
}
