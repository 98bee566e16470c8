use crate::mesh::write_zip;
use wasm_bindgen::prelude::*;

/// One `.zip` of the files `names` (each with the bytes at the same index of `contents`), as
/// the page's "Export all" downloads it.
#[wasm_bindgen]
pub fn zip_files(names: Vec<String>, contents: Vec<js_sys::Uint8Array>) -> Result<Vec<u8>, JsError> {
    if names.len() != contents.len() {
        return Err(JsError::new(&format!("{} file names for {} files", names.len(), contents.len())));
    }
    let entries: Vec<(String, Vec<u8>)> = names.into_iter().zip(contents.iter().map(|c| c.to_vec())).collect();
    write_zip(&entries).map_err(|e| JsError::new(&e.to_string()))
}
