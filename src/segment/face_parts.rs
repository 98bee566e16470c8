use crate::mesh::{lens_faces, part_of_faces, LoadedMesh};

/// #F: the part of each welded face of `mesh` as the default method's part rules see it — the file's
/// (glTF primitives, OBJ objects) when it has two or more; else, for a file of one part (STL,
/// OFF, an export merged into one mesh), 1 on the lenses found by shape (`lens_faces`) and 0
/// elsewhere, so that such an export of a frame is divided where its parts' file would be.
/// `file_parts`: #F, the file's part of each face (`file_parts`), returned as it is when the
/// file has two parts or more.
pub fn face_parts(mesh: &LoadedMesh, file_parts: Vec<u32>) -> Vec<u32> {
    if mesh.parts.len() > 1 {
        return file_parts;
    }
    lens_faces(mesh).into_iter().map(u32::from).collect()
}

/// #F: each welded face's part in the file (all 0 for a file of one part).
pub fn file_parts(mesh: &LoadedMesh) -> Vec<u32> {
    part_of_faces(&mesh.parts, mesh.welded.input_face.iter().map(|&f| f as usize))
}
