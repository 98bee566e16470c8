use crate::mesh::{topology, LoadedMesh, TriMesh};
use std::collections::HashMap;

/// `mesh` cut apart where `labels` (#F welded faces) change: each vertex shared by faces of
/// several labels is copied once per label, so that every label's region is pieces of its own —
/// a one-piece frame as a file in many pieces holds it (a front, two temples). Face order,
/// positions and the file's parts are kept; the topology is found again, and each input vertex
/// maps to one copy of its vertex.
pub fn split_at_labels(mesh: &LoadedMesh, labels: &[u32]) -> LoadedMesh {
    let old = &mesh.welded.mesh;
    let mut copy = HashMap::<(u32, u32), u32>::new();
    let mut split = TriMesh { positions: Vec::with_capacity(old.positions.len()), faces: Vec::with_capacity(old.faces.len()) };
    for (face, &label) in old.faces.iter().zip(labels) {
        let corners = face.map(|v| {
            *copy.entry((v, label)).or_insert_with(|| {
                split.positions.push(old.positions[v as usize]);
                split.positions.len() as u32 - 1
            })
        });
        split.faces.push(corners);
    }
    // An input vertex stands for the first copy of its welded vertex.
    let mut first = vec![u32::MAX; old.positions.len()];
    for (&(v, _), &c) in &copy {
        first[v as usize] = first[v as usize].min(c);
    }
    let mut out = mesh.clone();
    out.welded.clean_vertex.iter_mut().filter(|c| **c != u32::MAX).for_each(|c| *c = first[*c as usize]);
    out.topology = topology(&split);
    out.welded.mesh = split;
    out
}
