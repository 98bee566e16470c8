use std::io::{Cursor, Write};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// Why an archive could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ZipError {
    #[error("two files of the archive are both named {0}")]
    DuplicateName(String),
    #[error("the archive could not be written ({0})")]
    Write(String),
}

/// A `.zip` (deflate) holding `entries`: (file name, bytes) in order. Names must differ; the
/// timestamps are the format's epoch, so the same entries give the same bytes.
pub fn write_zip(entries: &[(String, Vec<u8>)]) -> Result<Vec<u8>, ZipError> {
    let mut seen = std::collections::HashSet::new();
    if let Some((name, _)) = entries.iter().find(|(name, _)| !seen.insert(name.as_str())) {
        return Err(ZipError::DuplicateName(name.clone()));
    }
    let failed = |e: &dyn std::fmt::Display| ZipError::Write(e.to_string());
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    let options = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options).map_err(|e| failed(&e))?;
        zip.write_all(bytes).map_err(|e| failed(&e))?;
    }
    Ok(zip.finish().map_err(|e| failed(&e))?.into_inner())
}
