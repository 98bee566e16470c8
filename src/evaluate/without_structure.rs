use crate::mesh::{LoadedMesh, Part};

/// `mesh` as a file with no structure holds it (OFF, STL): every input face in one part, named
/// after the file, nothing marked see-through. Positions and face order unchanged.
pub fn without_structure(mut mesh: LoadedMesh) -> LoadedMesh {
    let faces = mesh.input.faces.len();
    mesh.parts = vec![Part { name: mesh.name.clone(), faces: 0..faces, see_through: false }];
    mesh
}
