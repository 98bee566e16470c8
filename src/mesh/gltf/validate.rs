//! gltf-json's validation of a glTF's cross-references, less two refusals glTF does not make.

use crate::mesh::MeshError;
use gltf::json::validation::{Error, Validate};

/// `json` as a document whose every cross-reference has been checked, which the document's
/// accessors otherwise unwrap. Two of gltf-json's reports are let through: a required
/// extension it does not implement (whether the file opens without it is decided by the
/// extension's kind, before), and an accessor without a buffer view, which glTF reads as
/// zeros and every Draco primitive's accessors are.
pub fn validated(json: gltf::json::Root) -> Result<gltf::Document, MeshError> {
    let mut errors = Vec::new();
    json.validate(&json, gltf::json::Path::new, &mut |path, error| {
        let path = path();
        let at = path.as_str();
        let unimplemented = error == Error::Unsupported && at.starts_with("extensionsRequired[");
        let zeros = error == Error::Missing && at.starts_with("accessors[") && at.ends_with("].bufferView");
        if !unimplemented && !zeros {
            errors.push(format!("{at}: {error}"));
        }
    });
    match errors.is_empty() {
        true => Ok(gltf::Document::from_json_without_validation(json)),
        false => Err(MeshError::Gltf(format!("invalid file: {}", errors.join("; ")))),
    }
}
