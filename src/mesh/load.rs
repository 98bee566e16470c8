use super::{read_mesh_file, part_of_faces, topology_in_parts, Part, ExternalFiles, TriMesh, weld, BoundingBox, MeshError, ReadOptions, Topology, Welded};

/// A mesh as every later stage wants it: read, welded, with its topology.
#[derive(Debug, Clone)]
pub struct LoadedMesh {
    pub name: String,
    /// The triangles as the file has them, in its face order.
    pub input: TriMesh,
    pub welded: Welded,
    pub topology: Topology,
    /// The file's named parts (glTF primitives, OBJ objects), over input faces.
    pub parts: Vec<Part>,
    /// Required glTF extensions passed over because they only concern how the frame looks.
    pub looks_unread: Vec<String>,
}

/// What `lunette info` and the page report about a loaded mesh.
#[derive(Debug, Clone, serde::Serialize)]
pub struct MeshSummary {
    pub file: String,
    pub input_faces: usize,
    pub faces: usize,
    pub vertices: usize,
    pub components: usize,
    /// Named parts of the file (glTF primitives, OBJ objects; 1 for other formats).
    pub parts: usize,
    pub dropped_faces: usize,
    /// Input faces on the same vertices as another (kept once, labelled alike).
    pub coincident_faces: usize,
    pub boundary_edges: usize,
    pub nonmanifold_edges: usize,
    pub bbox: BoundingBox,
    /// Required glTF extensions passed over because they only concern how the frame looks
    /// (materials, textures, lights): the view draws faces by label whatever they say.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub looks_unread: Vec<String>,
}

/// Reads, welds and analyses the file `name` with contents `bytes`; `external` supplies the
/// other files a `.gltf` refers to.
pub fn load_mesh(
    name: &str,
    bytes: &[u8],
    external: &dyn ExternalFiles,
    options: ReadOptions,
) -> Result<LoadedMesh, MeshError> {
    let file = read_mesh_file(name, bytes, external, options)?;
    let welded = weld(&file.mesh)?;
    let parts = part_of_faces(&file.parts, welded.input_face.iter().map(|&f| f as usize));
    let topology = topology_in_parts(&welded.mesh, Some(&parts));
    Ok(LoadedMesh { name: name.to_string(), input: file.mesh, welded, topology, parts: file.parts, looks_unread: file.looks_unread })
}

impl LoadedMesh {
    /// Per-input-face values (#F_input) from per-welded-face `values` (#F).
    pub fn to_input_faces<T: Copy>(&self, values: &[T], fallback: T) -> Vec<T> {
        self.welded.to_input_faces(&self.input, values, fallback)
    }

    /// #F welded faces: the connected piece each lies in (< `topology.components`).
    pub fn face_pieces(&self) -> Vec<usize> {
        self.welded.mesh.faces.iter().map(|f| self.topology.vertex_component[f[0] as usize] as usize).collect()
    }

    /// #P lists of welded faces, one per connected piece (`face_pieces` inverted).
    pub fn piece_faces(&self) -> Vec<Vec<usize>> {
        let mut faces = vec![Vec::new(); self.topology.components];
        for (f, piece) in self.face_pieces().into_iter().enumerate() {
            faces[piece].push(f);
        }
        faces
    }

    pub fn summary(&self) -> MeshSummary {
        let mesh = &self.welded.mesh;
        MeshSummary {
            file: self.name.clone(),
            input_faces: self.welded.input_faces(),
            faces: mesh.face_count(),
            vertices: mesh.vertex_count(),
            components: self.topology.components,
            parts: self.parts.len(),
            dropped_faces: self.welded.dropped_faces(),
            coincident_faces: self.welded.coincident_faces(),
            boundary_edges: self.topology.boundary_edges,
            nonmanifold_edges: self.topology.nonmanifold_edges,
            bbox: BoundingBox::of(&mesh.positions).unwrap_or(BoundingBox { min: [0.0; 3], max: [0.0; 3] }),
            looks_unread: self.looks_unread.clone(),
        }
    }
}
