//! The archive "Export all" downloads: a zip that any reader opens to the same files.

use lunette::mesh::{write_zip, ZipError};
use std::io::Read;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

#[test]
fn a_zip_reads_back_to_its_files_deflated() {
    let seg: Vec<u8> = (0..5000).map(|f| format!("{}\n", f % 3)).collect::<String>().into_bytes();
    let entries = vec![("41.seg".to_string(), seg.clone()), ("labels.json".to_string(), br#"{"labels": ["front", "temple"]}"#.to_vec())];
    let bytes = write_zip(&entries).unwrap();
    assert!(bytes.len() < seg.len() / 4, "deflate: {} bytes for {}", bytes.len(), seg.len());
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes.clone())).unwrap();
    assert_eq!(archive.len(), 2);
    for (i, (name, content)) in entries.iter().enumerate() {
        let mut file = archive.by_index(i).unwrap();
        assert_eq!(file.name().unwrap(), name.as_str());
        let mut read = Vec::new();
        file.read_to_end(&mut read).unwrap();
        assert_eq!(&read, content);
    }
    assert_eq!(write_zip(&entries).unwrap(), bytes, "the same files give the same archive");
}

#[test]
fn two_files_of_one_name_are_refused() {
    let entries = vec![("a.seg".to_string(), vec![1]), ("a.seg".to_string(), vec![2])];
    assert!(matches!(write_zip(&entries), Err(ZipError::DuplicateName(n)) if n == "a.seg"));
}
