//! Template sets: labelled frames kept as one file, read back to the same templates, and
//! anything else refused with what is wrong.

use crate::common::{load, psb_off};
use lunette::mesh::{write_zip, FileMap};
use lunette::transfer::{TemplateSet, TemplateSetError};
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// A set of PSB frames 41 and 42, labelled by the parity of each welded face's index.
fn psb_set() -> (TemplateSet, Vec<Vec<u32>>) {
    let mut set = TemplateSet::new(vec!["front".into(), "temple".into()]).unwrap();
    let mut labels = Vec::new();
    for id in [41, 42] {
        let mesh = load(&format!("{id}.off"), psb_off(id));
        let l: Vec<u32> = (0..mesh.welded.mesh.face_count() as u32).map(|f| f % 2).collect();
        set.push(&format!("{id}.off"), vec![(format!("{id}.off"), psb_off(id).to_vec())], &mesh, &l).unwrap();
        labels.push(l);
    }
    (set, labels)
}

#[test]
fn a_template_set_reads_back_to_its_templates_and_labels() {
    let (set, labels) = psb_set();
    let bytes = set.to_zip().unwrap();
    let read = TemplateSet::from_zip(&bytes).unwrap();
    assert_eq!(read, set);
    for (i, l) in labels.iter().enumerate() {
        let (mesh, welded) = read.load(i).unwrap();
        assert_eq!(&welded, l, "template {i}'s labels per welded face");
        assert_eq!(mesh.welded.mesh.face_count(), l.len());
    }
    assert_eq!(set.to_zip().unwrap(), bytes, "the same set gives the same file");
}

#[test]
fn a_gltf_template_keeps_its_buffers() {
    let gltf = crate::common::shared!("psb-glasses/gltf/43.gltf");
    let buffers = [("gltf_buffer_0.bin", crate::common::shared!("psb-glasses/gltf/gltf_buffer_0.bin")), ("gltf_buffer_1.bin", crate::common::shared!("psb-glasses/gltf/gltf_buffer_1.bin"))];
    let files: Vec<(String, Vec<u8>)> = buffers.iter().map(|(n, b)| (n.to_string(), b.to_vec())).collect();
    let mesh = lunette::mesh::load_mesh("43.gltf", gltf, &FileMap(files.clone()), Default::default()).unwrap();
    let labels = vec![1; mesh.welded.mesh.face_count()];
    let mut set = TemplateSet::new(vec!["a".into(), "b".into()]).unwrap();
    set.push("43", std::iter::once(("43.gltf".to_string(), gltf.to_vec())).chain(files).collect(), &mesh, &labels).unwrap();
    let (read, welded) = TemplateSet::from_zip(&set.to_zip().unwrap()).unwrap().load(0).unwrap();
    assert_eq!(read.welded.mesh.positions, mesh.welded.mesh.positions);
    assert_eq!(welded, labels);
}

/// A zip of `templates.json` = `manifest` and the files given.
fn archive(manifest: &str, files: &[(&str, &[u8])]) -> Vec<u8> {
    let mut entries = vec![("templates.json".to_string(), manifest.as_bytes().to_vec())];
    entries.extend(files.iter().map(|(n, b)| (n.to_string(), b.to_vec())));
    write_zip(&entries).unwrap()
}

#[test]
fn what_is_not_a_template_set_is_refused_saying_why() {
    let off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    let manifest = |version: u32, labels: &str, files: &str| format!(r#"{{"format": "lunette-templates", "version": {version}, "labels": ["a", "b"], "templates": [{{"name": "t", "files": [{files}], "labels": [{labels}]}}]}}"#);
    let refused = |bytes: &[u8]| TemplateSet::from_zip(bytes).map(|_| ()).unwrap_err();
    assert!(matches!(refused(b"OFF\n"), TemplateSetError::Zip(_)));
    assert!(matches!(refused(&write_zip(&[("a.off".into(), off.into())]).unwrap()), TemplateSetError::NoManifest));
    assert!(matches!(refused(&archive("not json", &[])), TemplateSetError::Manifest(_)));
    assert!(matches!(refused(&archive(r#"{"format": "lunette-model", "version": 1}"#, &[])), TemplateSetError::Format(f) if f == "lunette-model"));
    assert!(matches!(refused(&archive(&manifest(2, "0", r#""1/t.off""#), &[("1/t.off", off.as_bytes())])), TemplateSetError::Version(2)));
    assert!(matches!(refused(&archive(&manifest(1, "0", r#""1/u.off""#), &[("1/t.off", off.as_bytes())])), TemplateSetError::MissingFile(t, f) if t == "t" && f == "1/u.off"));
    assert!(matches!(refused(&archive(&manifest(1, "2", r#""1/t.off""#), &[("1/t.off", off.as_bytes())])), TemplateSetError::UnknownLabel { label: 2, .. }));
    let message = refused(&archive(&manifest(2, "0", r#""1/t.off""#), &[])).to_string();
    assert!(message.contains("newer Lunette"), "{message}");
    // Two labels for a mesh of one face: refused when the template is opened.
    let set = TemplateSet::from_zip(&archive(&manifest(1, "0, 1", r#""1/t.off""#), &[("1/t.off", off.as_bytes())])).unwrap();
    assert!(matches!(set.load(0).map(|_| ()).unwrap_err(), TemplateSetError::FaceCount { labels: 2, faces: 1, .. }));
    assert!(matches!(TemplateSet::new(Vec::new()), Err(TemplateSetError::LabelCount(0))));
}
