use crate::mesh::{lens_faces, part_of_faces, LoadedMesh};

/// #F: the part of each welded face of `mesh` as the default method's part rules see it — the file's
/// (glTF primitives, OBJ objects) when it has two or more; else, for a file of one part (STL,
/// OFF, an export merged into one mesh), 1 on the lenses found by shape (`lens_faces`) and 0
/// elsewhere, so that such an export of a frame is divided where its parts' file would be.
pub fn face_parts(mesh: &LoadedMesh) -> Vec<u32> {
    if mesh.parts.len() > 1 {
        return part_of_faces(&mesh.parts, mesh.welded.input_face.iter().map(|&f| f as usize));
    }
    lens_faces(mesh).into_iter().map(u32::from).collect()
}
