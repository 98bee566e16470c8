use std::io::{Cursor, Read};
use zip::ZipArchive;

/// Why an archive could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ReadZipError {
    #[error("it is not a zip archive ({0})")]
    NotZip(String),
    #[error("{0} in the archive could not be read ({1})")]
    Entry(String, String),
    #[error("{0} in the archive unpacks to more than {limit} MiB", limit = MAX_UNPACKED >> 20)]
    TooLarge(String),
}

/// The most an archive may unpack to: far beyond any frame, short of a browser tab's memory.
pub const MAX_UNPACKED: u64 = 1 << 30;

/// The files of a `.zip` (stored or deflated): (name, bytes) in the archive's order, folders
/// left out. Refuses an archive that would unpack to more than [`MAX_UNPACKED`] bytes.
pub fn read_zip(bytes: &[u8]) -> Result<Vec<(String, Vec<u8>)>, ReadZipError> {
    let mut archive = ZipArchive::new(Cursor::new(bytes)).map_err(|e| ReadZipError::NotZip(e.to_string()))?;
    let mut files = Vec::new();
    let mut unpacked = 0u64;
    for i in 0..archive.len() {
        let entry = archive.by_index(i).map_err(|e| ReadZipError::Entry(format!("entry {i}"), e.to_string()))?;
        let name = entry.name().map_err(|e| ReadZipError::Entry(format!("entry {i}"), e.to_string()))?.to_string();
        if entry.is_dir() {
            continue;
        }
        // The declared size may lie: the read itself is capped too.
        let room = MAX_UNPACKED - unpacked;
        let mut content = Vec::new();
        entry.take(room + 1).read_to_end(&mut content).map_err(|e| ReadZipError::Entry(name.clone(), e.to_string()))?;
        if content.len() as u64 > room {
            return Err(ReadZipError::TooLarge(name));
        }
        unpacked += content.len() as u64;
        files.push((name, content));
    }
    Ok(files)
}
