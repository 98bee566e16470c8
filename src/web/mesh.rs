use crate::generate::{generate_frame, FrameParams};
use crate::mesh::{load_mesh, FileMap, LoadedMesh, MeshFormat};
use wasm_bindgen::prelude::*;

/// A mesh loaded in wasm memory, with what the page needs to draw and report it.
#[wasm_bindgen]
pub struct MeshHandle {
    mesh: LoadedMesh,
    truth: Option<Vec<u32>>,
    label_names: Vec<String>,
}

#[wasm_bindgen]
impl MeshHandle {
    /// The statistics `lunette info` prints, as a JS object.
    pub fn summary(&self) -> Result<JsValue, JsError> {
        serde_wasm_bindgen::to_value(&self.mesh.summary()).map_err(|e| JsError::new(&e.to_string()))
    }

    /// #V×3 welded positions, flattened.
    pub fn positions(&self) -> Vec<f32> {
        self.mesh.welded.mesh.positions.iter().flatten().map(|&c| c as f32).collect()
    }

    /// #F×3 vertex indices of the welded mesh, flattened.
    pub fn indices(&self) -> Vec<u32> {
        self.mesh.welded.mesh.faces.iter().flatten().copied().collect()
    }

    /// The generator's true labels (#F), for the sample frame only.
    pub fn truth(&self) -> Option<Vec<u32>> {
        self.truth.clone()
    }

    pub fn label_names(&self) -> Vec<String> {
        self.label_names.clone()
    }

    /// The input face (file order) of each welded face in `faces`.
    pub fn input_faces_of(&self, faces: &[u32]) -> Vec<u32> {
        let map = &self.mesh.welded.input_face;
        faces.iter().map(|&f| map.get(f as usize).copied().unwrap_or(u32::MAX)).collect()
    }

    /// The welded face of each input face in `faces` (`u32::MAX` where none: dropped or absent).
    pub fn welded_faces_of(&self, faces: &[u32]) -> Vec<u32> {
        let map = &self.mesh.welded.clean_face;
        faces.iter().map(|&f| map.get(f as usize).copied().flatten().unwrap_or(u32::MAX)).collect()
    }

    /// A binary glTF of the mesh with one primitive per label (`labels`: #F welded faces,
    /// `names` and `colors` (#K×3 RGB bytes) per label).
    pub fn export_glb(&self, labels: &[u32], names: Vec<String>, colors: &[u8]) -> Result<Vec<u8>, JsError> {
        if labels.len() != self.face_count() || colors.len() != names.len() * 3 || labels.iter().any(|&l| l as usize >= names.len()) {
            return Err(JsError::new("labels, names and colours do not fit this mesh"));
        }
        let export: Vec<crate::mesh::ExportLabel> = names
            .into_iter()
            .enumerate()
            .map(|(i, name)| crate::mesh::ExportLabel { name, color: std::array::from_fn(|k| colors[3 * i + k] as f32 / 255.0) })
            .collect();
        Ok(crate::mesh::write_glb(&self.mesh.welded.mesh, Some((labels, &export))))
    }

    /// The file's named parts, in file order, as `[{name, faces}]` (faces: how many input faces).
    pub fn parts(&self) -> Result<JsValue, JsError> {
        let list: Vec<(&str, usize)> = self.mesh.parts.iter().map(|p| (p.name.as_str(), p.faces.len())).collect();
        let out = js_sys::Array::new();
        for (name, faces) in list {
            let o = js_sys::Object::new();
            js_sys::Reflect::set(&o, &"name".into(), &name.into()).map_err(|_| JsError::new("parts"))?;
            js_sys::Reflect::set(&o, &"faces".into(), &(faces as u32).into()).map_err(|_| JsError::new("parts"))?;
            out.push(&o);
        }
        Ok(out.into())
    }

    /// The part (index into `parts`) of each welded face, #F.
    pub fn face_parts(&self) -> Vec<u32> {
        crate::mesh::part_of_faces(&self.mesh.parts, self.mesh.welded.input_face.iter().map(|&f| f as usize))
    }

    /// The connected piece of each welded face, #F (pieces numbered from 0).
    pub fn face_pieces(&self) -> Vec<u32> {
        let component = &self.mesh.topology.vertex_component;
        self.mesh.welded.mesh.faces.iter().map(|f| component[f[0] as usize]).collect()
    }

    /// #F×3 face centroids of the welded mesh, flattened.
    pub fn centroids(&self) -> Vec<f32> {
        self.mesh.welded.mesh.centroids().iter().flatten().map(|&c| c as f32).collect()
    }

    pub fn face_count(&self) -> usize {
        self.mesh.welded.mesh.face_count()
    }

    /// Welded-face labels (#F) as one label per input face, the `.seg` text.
    pub fn labels_to_seg(&self, labels: &[u32]) -> String {
        self.mesh.to_input_faces(labels, 0).iter().map(|l| format!("{l}\n")).collect()
    }
}

impl MeshHandle {
    pub(crate) fn welded(&self) -> &crate::mesh::TriMesh {
        &self.mesh.welded.mesh
    }
}

/// Loads the mesh in `files` (name and bytes pairs, as dropped together): the first file in a
/// mesh format is the mesh, the others are what a `.gltf` may refer to.
#[wasm_bindgen]
pub fn open_mesh(names: Vec<String>, contents: Vec<js_sys::Uint8Array>) -> Result<MeshHandle, JsError> {
    let mesh = load_dropped(names, contents)?;
    Ok(MeshHandle { mesh, truth: None, label_names: default_label_names() })
}

/// Reads and welds the mesh among files dropped together (the page and its worker alike).
pub(crate) fn load_dropped(names: Vec<String>, contents: Vec<js_sys::Uint8Array>) -> Result<LoadedMesh, JsError> {
    load_files(&mesh_first(names, contents)?)
}

/// The mesh in `files` as `mesh_first` orders them: the first, the others what it refers to.
pub(crate) fn load_files(files: &[(String, Vec<u8>)]) -> Result<LoadedMesh, JsError> {
    let ((name, bytes), rest) = files.split_first().ok_or_else(|| JsError::new("no mesh file"))?;
    load_mesh(name, bytes, &FileMap(rest.to_vec()), Default::default()).map_err(|e| JsError::new(&format!("{name}: {e}")))
}

/// Files dropped together as (name, bytes), the mesh first: the first file in a mesh format
/// that is not a buffer; refused if there is none.
pub(crate) fn mesh_first(names: Vec<String>, contents: Vec<js_sys::Uint8Array>) -> Result<Vec<(String, Vec<u8>)>, JsError> {
    let mut files: Vec<(String, Vec<u8>)> = names.into_iter().zip(contents.iter().map(|c| c.to_vec())).collect();
    let main = files
        .iter()
        .position(|(n, b)| MeshFormat::detect(n, b).is_some() && !n.to_ascii_lowercase().ends_with(".bin"))
        .ok_or_else(|| JsError::new("none of the files is a mesh Lunette reads (glTF, GLB, OFF, OBJ, STL, PLY)"))?;
    let mesh = files.remove(main);
    files.insert(0, mesh);
    Ok(files)
}

/// The page's sample frame at `resolution` as a binary glTF (what `sample_frame` opens).
pub(crate) fn sample_glb(resolution: usize) -> (crate::generate::LabelledMesh, Vec<u8>) {
    let frame = generate_frame(&FrameParams { resolution, ..Default::default() });
    let glb = crate::mesh::write_glb(&frame.mesh, None);
    (frame, glb)
}

/// The page's sample: a generated glasses frame at `resolution`, with its true labels.
#[wasm_bindgen]
pub fn sample_frame(resolution: usize) -> Result<MeshHandle, JsError> {
    let (frame, glb) = sample_glb(resolution);
    let mesh = load_mesh("sample-frame.glb", &glb, &crate::mesh::NoFiles, Default::default())
        .map_err(|e| JsError::new(&e.to_string()))?;
    Ok(MeshHandle { mesh, truth: Some(frame.labels), label_names: frame.names })
}

fn default_label_names() -> Vec<String> {
    ["tenon", "circle", "bridge"].map(String::from).to_vec()
}
