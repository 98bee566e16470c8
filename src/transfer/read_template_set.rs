use super::template_set::{TemplateFile, TemplateSet, TemplateSetError, TEMPLATE_SET_FORMAT, TEMPLATE_SET_VERSION};
use super::write_template_set::{Manifest, MANIFEST};
use crate::mesh::read_zip;

impl TemplateSet {
    /// Reads a set that [`TemplateSet::to_zip`] wrote (this version or an older one), refusing
    /// anything else with what is wrong: not a zip, no or another manifest, a newer version, a
    /// file missing, a label the set does not name. Meshes are opened only by `load`.
    pub fn from_zip(bytes: &[u8]) -> Result<Self, TemplateSetError> {
        let mut files = read_zip(bytes)?;
        let at = files.iter().position(|(n, _)| n == MANIFEST).ok_or(TemplateSetError::NoManifest)?;
        let json = files.swap_remove(at).1;
        let head: serde_json::Value = serde_json::from_slice(&json).map_err(|e| TemplateSetError::Manifest(e.to_string()))?;
        let format = head.get("format").and_then(|f| f.as_str()).unwrap_or("unknown");
        if format != TEMPLATE_SET_FORMAT {
            return Err(TemplateSetError::Format(format.into()));
        }
        match head.get("version").and_then(|v| v.as_u64()) {
            Some(v) if v > TEMPLATE_SET_VERSION as u64 => return Err(TemplateSetError::Version(v as u32)),
            _ => {}
        }
        let manifest: Manifest = serde_json::from_value(head).map_err(|e| TemplateSetError::Manifest(e.to_string()))?;
        let mut set = TemplateSet::new(manifest.labels)?;
        for entry in manifest.templates {
            let mut held = Vec::new();
            for path in &entry.files {
                let (_, bytes) = files.iter().find(|(n, _)| n == path).ok_or_else(|| TemplateSetError::MissingFile(entry.name.clone(), path.clone()))?;
                let base = path.rsplit('/').next().unwrap_or(path);
                held.push((base.to_string(), bytes.clone()));
            }
            let template = TemplateFile { name: entry.name, files: held, labels: entry.labels };
            set.check(&template)?;
            set.templates.push(template);
        }
        if set.templates.is_empty() {
            return Err(TemplateSetError::Empty);
        }
        Ok(set)
    }
}
