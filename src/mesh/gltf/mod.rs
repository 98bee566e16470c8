//! glTF 2.0 (.gltf with embedded or external buffers, and .glb): every triangle primitive of
//! every mesh reached from the default scene, in world space; Draco-compressed ones decoded.

mod accessor;
mod buffers;
mod draco;
mod required_extensions;
mod validate;

use super::parts::push_part;
use super::read::MeshFile;
use super::text::fan;
use super::{ExternalFiles, MeshError, TriMesh};
use accessor::{read_indices, read_positions};
use gltf::mesh::Mode;
use required_extensions::looks_only_extensions;

/// Reads a glTF or GLB from `bytes`; `external(uri)` supplies files the JSON refers to. Returns
/// the triangles, one part per primitive, and the required extensions passed over because they
/// only concern how the frame looks. A Draco primitive decodes at most `max_faces` faces.
pub fn read_gltf(bytes: &[u8], external: &dyn ExternalFiles, max_faces: usize) -> Result<MeshFile, MeshError> {
    let unchecked = gltf::Gltf::from_slice_without_validation(bytes).map_err(|e| MeshError::Gltf(e.to_string()))?;
    let looks_unread = looks_only_extensions(unchecked.extensions_required())?;
    check_position_indices(unchecked.document.as_json())?;
    let blob = unchecked.blob;
    let document = validate::validated(unchecked.document.into_json())?;
    let gltf = gltf::Gltf { document, blob };
    let buffers = buffers::load(&gltf, external)?;
    let mut mesh = TriMesh::default();
    let mut parts = Vec::new();
    for (node, world, wrapper) in scene_nodes(&gltf) {
        if let Some(m) = node.mesh() {
            for primitive in m.primitives() {
                let part = read_primitive(&gltf, &primitive, m.index(), &buffers, max_faces)?;
                let name = part_name(&node, wrapper.as_deref(), &m, &primitive, parts.len());
                push_part(&mut parts, name, part.faces.len(), see_through(&primitive.material()));
                mesh.append(&transformed(part, &world));
            }
        }
    }
    Ok(MeshFile { mesh, parts, looks_unread })
}

/// "owner (material)": the first telling name of the node, the node wrapping it alone, or its
/// mesh (exporters name meshes and their nodes "Object_12" and keep the modeller's name on the
/// wrapper), else "part N"; then the material, if named.
fn part_name(node: &gltf::Node, wrapper: Option<&str>, mesh: &gltf::Mesh, primitive: &gltf::Primitive, index: usize) -> String {
    let telling = |name: &&str| !name.is_empty() && !is_generated_name(name);
    let owner = [node.name(), wrapper, mesh.name()].into_iter().flatten().find(telling);
    let owner = owner.map_or_else(|| format!("part {}", index + 1), String::from);
    match primitive.material().name().filter(|m| telling(m)) {
        Some(material) if material != owner => format!("{owner} ({material})"),
        _ => owner,
    }
}

/// A blended or transmissive material: how lenses are drawn.
fn see_through(material: &gltf::Material) -> bool {
    material.alpha_mode() == gltf::material::AlphaMode::Blend || material.transmission().is_some_and(|t| t.transmission_factor() > 0.0)
}

type Matrix = [[f64; 4]; 4];

/// Names an exporter makes up ("Object_12", "mesh_3", "Material.001"), which tell nothing.
fn is_generated_name(name: &str) -> bool {
    let stem = name.trim_end_matches(|c: char| c.is_ascii_digit() || c == '_' || c == '.');
    stem.is_empty() || ["object", "mesh", "node", "primitive", "material", "geometry"].contains(&stem.to_ascii_lowercase().as_str())
}

/// Nodes of the default scene (or the first, or every root node) with world matrices, and the
/// name of the parent node when it holds this node alone.
fn scene_nodes(gltf: &gltf::Gltf) -> Vec<(gltf::Node<'_>, Matrix, Option<String>)> {
    let roots: Vec<gltf::Node> = match gltf.default_scene().or_else(|| gltf.scenes().next()) {
        Some(scene) => scene.nodes().collect(),
        None => gltf.nodes().collect(),
    };
    let mut out = Vec::new();
    let mut stack: Vec<(gltf::Node, Matrix, usize, Option<String>)> = roots.into_iter().map(|n| (n, IDENTITY, 0, None)).collect();
    while let Some((node, parent, depth, wrapper)) = stack.pop() {
        // Malformed files can make the node graph cyclic; real scenes are never this deep.
        if depth > 64 || out.len() > 1 << 20 {
            continue;
        }
        let world = multiply(&parent, &local_matrix(&node));
        let alone = (node.children().len() == 1).then(|| node.name().map(String::from)).flatten();
        stack.extend(node.children().map(|c| (c, world, depth + 1, alone.clone())));
        out.push((node, world, wrapper));
    }
    out
}

const IDENTITY: Matrix = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

fn local_matrix(node: &gltf::Node) -> Matrix {
    node.transform().matrix().map(|col| col.map(|v| v as f64))
}

/// Column-major product a·b.
fn multiply(a: &Matrix, b: &Matrix) -> Matrix {
    std::array::from_fn(|col| std::array::from_fn(|row| (0..4).map(|k| a[k][row] * b[col][k]).sum()))
}

fn transformed(mut part: TriMesh, m: &Matrix) -> TriMesh {
    for p in &mut part.positions {
        *p = std::array::from_fn(|row| m[0][row] * p[0] + m[1][row] * p[1] + m[2][row] * p[2] + m[3][row]);
    }
    if determinant3(m) < 0.0 {
        // A mirroring transform flips winding; keep faces outward.
        for f in &mut part.faces {
            f.swap(1, 2);
        }
    }
    part
}

fn determinant3(m: &Matrix) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2]) - m[1][0] * (m[0][1] * m[2][2] - m[2][1] * m[0][2])
        + m[2][0] * (m[0][1] * m[1][2] - m[1][1] * m[0][2])
}

fn read_primitive(gltf: &gltf::Gltf, primitive: &gltf::Primitive, mesh: usize, buffers: &[Vec<u8>], max_faces: usize) -> Result<TriMesh, MeshError> {
    let mode = primitive.mode();
    if !matches!(mode, Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan) {
        return Err(MeshError::Unsupported(format!("glTF primitive mode {mode:?} (mesh {mesh}): only triangles can be segmented")));
    }
    if draco::is_compressed(primitive) {
        // A Draco stream holds triangles whatever the mode says.
        let part = draco::read_compressed(gltf, primitive, (mesh, primitive.index()), buffers, max_faces)?;
        part.validate()?;
        return Ok(part);
    }
    let position = primitive
        .get(&gltf::Semantic::Positions)
        .ok_or_else(|| MeshError::Gltf(format!("primitive {} has no POSITION attribute", primitive.index())))?;
    let positions = read_positions(&position, buffers)?;
    let indices = match primitive.indices() {
        Some(a) => read_indices(&a, buffers)?,
        None => (0..positions.len() as u32).collect(),
    };
    let faces = assemble(&indices, mode);
    let part = TriMesh { positions, faces };
    part.validate()?;
    Ok(part)
}

fn assemble(indices: &[u32], mode: Mode) -> Vec<[u32; 3]> {
    match mode {
        Mode::TriangleStrip => (2..indices.len())
            .map(|i| {
                let (a, b, c) = (indices[i - 2], indices[i - 1], indices[i]);
                if i % 2 == 0 { [a, b, c] } else { [b, a, c] }
            })
            .collect(),
        Mode::TriangleFan => {
            let mut out = Vec::new();
            fan(indices, &mut out);
            out
        }
        _ => indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
    }
}

/// gltf-json's own validation indexes the POSITION accessor without a bounds check (found by
/// fuzzing): check it first.
fn check_position_indices(json: &gltf::json::Root) -> Result<(), MeshError> {
    let positions = gltf::json::validation::Checked::Valid(gltf::json::mesh::Semantic::Positions);
    for (m, mesh) in json.meshes.iter().enumerate() {
        for p in &mesh.primitives {
            if let Some(index) = p.attributes.get(&positions) {
                if index.value() >= json.accessors.len() {
                    return Err(MeshError::Gltf(format!("mesh {m} uses accessor {} for POSITION, but there are {}", index.value(), json.accessors.len())));
                }
            }
        }
    }
    Ok(())
}
