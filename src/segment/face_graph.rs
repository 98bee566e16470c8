use crate::mesh::NO_FACE;
use crate::mesh::trimesh::{cross, dot, norm, sub};
use crate::mesh::LoadedMesh;

/// The dual graph of a mesh: faces joined across manifold edges, weighted by how smoothly the
/// surface continues there (Lai et al. 2008), so that walks and labels stop at creases.
#[derive(Debug, Clone)]
pub struct FaceGraph {
    /// #F lists of (neighbour face, weight).
    pub neighbours: Vec<Vec<(u32, f64)>>,
    /// #E: each pair of neighbours once.
    pub edges: Vec<FaceEdge>,
    /// #F×3: where the nodes sit (face centroids).
    pub centroids: Vec<[f64; 3]>,
}

/// Two faces across a mesh edge.
#[derive(Debug, Clone, Copy)]
pub struct FaceEdge {
    pub faces: [u32; 2],
    /// The length of the mesh edge they share, as the cut prices it (scaled down on a border
    /// between the file's parts).
    pub length: f64,
}

/// Lai et al.'s weighting: bending across a convex edge costs a fifth of a concave one.
pub const LAI_CONVEX_FACTOR: f64 = 0.2;
/// Lunette's: parts of a frame meet at concave creases, so almost only concavity separates, but
/// not only (0 loses at 3 seeds; docs/segmentation.md, "The constants' own measurements").
pub const CREASE_CONVEX_FACTOR: f64 = 0.02;

/// Where two of the file's parts (glTF primitives: a lens and its rim welded together) meet:
/// the walk's weight and the cut's price of border length are scaled by these, a border the
/// modeller drew, which the cut takes for free (0.1 and 0 measured alike on every frame, PSB,
/// real and generated, careful and clicking: docs/segmentation.md, "Frames in many pieces" and
/// "Every click helps").
const PART_BORDER_WEIGHT: f64 = 0.01;
const PART_BORDER_LENGTH: f64 = 0.0;

/// Builds the face graph of `mesh` with w = exp(−d / mean d), d = η(1 − cos θ) the dihedral
/// distance, η = 1 across concave edges and `convex_factor` across convex ones, and lower
/// still across a border between two parts (`part`, #F: the file's, `part_of_faces`).
pub fn face_graph(mesh: &LoadedMesh, part: &[u32], convex_factor: f64) -> FaceGraph {
    let m = &mesh.welded.mesh;
    let outward = outward_signs(mesh);
    let normals: Vec<[f64; 3]> = m.normals().into_iter().zip(&outward).map(|(n, &s)| n.map(|c| c * s)).collect();
    let centroids = m.centroids();
    let mut pairs: Vec<(u32, u32, f64, f64, bool)> = Vec::new();
    for (f, across) in mesh.topology.face_neighbours.iter().enumerate() {
        let corners = m.corners(f);
        for (k, &g) in across.iter().enumerate() {
            if g != NO_FACE && (g as usize) > f {
                let g = g as usize;
                let cos = dot(normals[f], normals[g]).clamp(-1.0, 1.0);
                let concave = dot(sub(centroids[g], centroids[f]), normals[f]) > 0.0;
                let eta = if concave { 1.0 } else { convex_factor };
                let length = norm(sub(corners[k], corners[(k + 1) % 3]));
                let across = part[f] != part[g];
                pairs.push((f as u32, g as u32, eta * (1.0 - cos), length * if across { PART_BORDER_LENGTH } else { 1.0 }, across));
            }
        }
    }
    // The scale is the mean over bent edges only: flat edges (d = 0, as between the pieces of
    // a subdivided triangle) would otherwise make the same creases look sharper on a finer mesh.
    let bent: Vec<f64> = pairs.iter().map(|p| p.2).filter(|&d| d > 1e-12).collect();
    let mean = bent.iter().sum::<f64>() / bent.len().max(1) as f64;
    let mut neighbours = vec![Vec::new(); m.face_count()];
    let mut edges = Vec::with_capacity(pairs.len());
    for (f, g, d, length, across) in pairs {
        let weight = if mean > 0.0 { (-d / mean).exp() } else { 1.0 } * if across { PART_BORDER_WEIGHT } else { 1.0 };
        neighbours[f as usize].push((g, weight));
        neighbours[g as usize].push((f, weight));
        edges.push(FaceEdge { faces: [f, g], length });
    }
    FaceGraph { neighbours, edges, centroids }
}

/// +1 for faces of pieces wound outward, −1 for pieces wound inward (a mirrored export): the
/// sign of each connected piece's enclosed volume, so that concave means concave either way.
fn outward_signs(mesh: &LoadedMesh) -> Vec<f64> {
    let m = &mesh.welded.mesh;
    let piece = mesh.face_pieces();
    let mut volume = vec![0.0; mesh.topology.components];
    for f in 0..m.face_count() {
        let [a, b, c] = m.corners(f);
        volume[piece[f]] += dot(a, cross(b, c)) / 6.0;
    }
    (0..m.face_count()).map(|f| if volume[piece[f]] < 0.0 { -1.0 } else { 1.0 }).collect()
}
