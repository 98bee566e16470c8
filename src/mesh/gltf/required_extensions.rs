//! Which extensions a glTF requires decide whether it opens: those Lunette reads, those that
//! concern only how it looks or what it says of itself (which labelling never reads), and
//! those that change geometry.

use crate::mesh::MeshError;

/// Extensions the reader reads (geometry) or that add nothing a view draws (metadata; an
/// animation, where the reader takes the rest pose as for every animated file).
const READ_OR_SILENT: &[&str] = &[
    "KHR_draco_mesh_compression",
    "KHR_mesh_quantization",
    "KHR_xmp",
    "KHR_xmp_json_ld",
    "KHR_animation_pointer",
    "EXT_mesh_features",
    "EXT_structural_metadata",
];

/// Families of extensions about materials, pictures and lights: none moves a vertex or
/// reorders a face, so the triangles read without them are the file's.
const LOOKS_PREFIXES: &[&str] =
    &["KHR_materials_", "KHR_texture_", "EXT_texture_", "MSFT_texture_", "MSFT_packing_", "ADOBE_materials_", "KHR_lights_", "EXT_lights_"];

/// Single extensions of the same kind.
const LOOKS: &[&str] = &["KHR_techniques_webgl"];

/// Geometry extensions met in shipped files, with what they do, for the refusal.
const GEOMETRY: &[(&str, &str)] = &[
    ("EXT_meshopt_compression", "meshopt-compressed geometry"),
    ("KHR_meshopt_compression", "meshopt-compressed geometry"),
    ("EXT_mesh_gpu_instancing", "meshes placed by GPU instancing"),
    ("KHR_gaussian_splatting", "Gaussian splats, not triangles"),
    ("MSFT_lod", "levels of detail"),
];

/// The extensions of `required` (a file's `extensionsRequired`) that only concern how the
/// frame looks, which the file opens without, in file order (metadata passes unlisted); an
/// error naming the first that changes geometry and is not read.
pub fn looks_only_extensions<'a>(required: impl IntoIterator<Item = &'a str>) -> Result<Vec<String>, MeshError> {
    let mut looks = Vec::new();
    for name in required {
        if READ_OR_SILENT.contains(&name) {
            continue;
        }
        if LOOKS.contains(&name) || LOOKS_PREFIXES.iter().any(|p| name.starts_with(p)) {
            looks.push(name.to_string());
            continue;
        }
        let what = GEOMETRY.iter().find(|(n, _)| *n == name).map_or("unknown to Lunette", |(_, what)| what);
        return Err(MeshError::UnsupportedExtension { name: name.to_string(), what });
    }
    Ok(looks)
}
