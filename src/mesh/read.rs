use super::gltf::read_gltf;
use super::Part;
use super::obj::read_obj;
use super::off::read_off;
use super::ply::read_ply;
use super::stl::read_stl;
use super::{ExternalFiles, MeshError, TriMesh};

/// File formats Lunette reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    Gltf,
    Glb,
    Off,
    Obj,
    Stl,
    Ply,
}

impl MeshFormat {
    /// Guesses the format from the file name, then from the first bytes.
    pub fn detect(name: &str, bytes: &[u8]) -> Option<Self> {
        let ext = name.rsplit_once('.').map(|(_, e)| e.to_ascii_lowercase());
        let by_name = match ext.as_deref() {
            Some("gltf") => Some(MeshFormat::Gltf),
            Some("glb") => Some(MeshFormat::Glb),
            Some("off") => Some(MeshFormat::Off),
            Some("obj") => Some(MeshFormat::Obj),
            Some("stl") => Some(MeshFormat::Stl),
            Some("ply") => Some(MeshFormat::Ply),
            _ => None,
        };
        by_name.or_else(|| Self::sniff(bytes))
    }

    fn sniff(bytes: &[u8]) -> Option<Self> {
        let head = bytes.trim_ascii_start();
        if bytes.starts_with(b"glTF") {
            Some(MeshFormat::Glb)
        } else if head.starts_with(b"{") {
            Some(MeshFormat::Gltf)
        } else if bytes.starts_with(b"ply") {
            Some(MeshFormat::Ply)
        } else if head.starts_with(b"OFF") || head.starts_with(b"COFF") || head.starts_with(b"NOFF") {
            Some(MeshFormat::Off)
        } else if head.starts_with(b"solid") {
            Some(MeshFormat::Stl)
        } else {
            None
        }
    }
}

/// Limits that protect the page and the CLI from files too large to process.
#[derive(Debug, Clone, Copy)]
pub struct ReadOptions {
    pub max_faces: usize,
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions { max_faces: 5_000_000 }
    }
}

/// What reading a file gives: #F triangles in file order, the file's named parts over them,
/// and the extensions it requires that were passed over because they only concern how it
/// looks (glTF materials, textures, lights; empty for other formats), in file order.
#[derive(Debug, Clone)]
pub struct MeshFile {
    pub mesh: TriMesh,
    pub parts: Vec<Part>,
    pub looks_unread: Vec<String>,
}

/// Reads the mesh in `bytes`, named `name`; `external(uri)` supplies the other files a `.gltf`
/// refers to. Returns the input triangles in file order, validated (finite, indices in range),
/// and the file's named parts (one, named after the file, for formats without parts).
pub fn read_mesh(
    name: &str,
    bytes: &[u8],
    external: &dyn ExternalFiles,
    options: ReadOptions,
) -> Result<(TriMesh, Vec<Part>), MeshError> {
    read_mesh_file(name, bytes, external, options).map(|file| (file.mesh, file.parts))
}

/// As `read_mesh`, with the required extensions passed over.
pub fn read_mesh_file(name: &str, bytes: &[u8], external: &dyn ExternalFiles, options: ReadOptions) -> Result<MeshFile, MeshError> {
    if bytes.is_empty() {
        return Err(MeshError::truncated("file", format!("'{name}' is empty (0 bytes)")));
    }
    let format = MeshFormat::detect(name, bytes).ok_or_else(|| MeshError::UnknownFormat(name.to_string()))?;
    let whole = |mesh: TriMesh| {
        let parts = vec![Part { name: name.to_string(), faces: 0..mesh.faces.len(), see_through: false }];
        MeshFile { mesh, parts, looks_unread: Vec::new() }
    };
    let file = match format {
        MeshFormat::Gltf | MeshFormat::Glb => read_gltf(bytes, external, options.max_faces)?,
        MeshFormat::Off => whole(read_off(bytes)?),
        MeshFormat::Obj => {
            let (mesh, parts) = read_obj(bytes)?;
            MeshFile { mesh, parts, looks_unread: Vec::new() }
        }
        MeshFormat::Stl => whole(read_stl(bytes)?),
        MeshFormat::Ply => whole(read_ply(bytes)?),
    };
    if file.mesh.faces.len() > options.max_faces {
        return Err(MeshError::TooLarge { faces: file.mesh.faces.len(), limit: options.max_faces });
    }
    file.mesh.validate()?;
    if file.mesh.faces.is_empty() {
        return Err(MeshError::Empty);
    }
    Ok(file)
}
