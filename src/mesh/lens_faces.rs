use super::opaque_lens::OpaqueLens;
use super::principal_spreads::principal_spreads;
use super::{part_of_faces, see_through_faces, LoadedMesh, NO_FACE};

/// A lens is round or oval: its second principal spread is at least this share of its first.
/// The shared real frames' lenses: 0.61–0.85 (a shield across both eyes, about 0.35); a
/// see-through rubber temple tip: 0.09 (docs/transfer.md, "See-through is not a lens").
const LEAST_LENS_ASPECT: f64 = 0.25;

/// #F welded faces of `mesh`: whether each lies in a lens. Where the file draws lenses
/// see-through (`Part::see_through`), a lens is a connected region of those faces shaped as a
/// lens, not as a strip (transparent temple tips and nose-pad arms are drawn see-through too).
/// A file that draws none so is looked at for opaque lenses (`OpaqueLens`): regions of one
/// part each shaped as lenses and placed as them.
pub fn lens_faces(mesh: &LoadedMesh) -> Vec<bool> {
    let m = &mesh.welded.mesh;
    let input_faces = || mesh.welded.input_face.iter().map(|&f| f as usize);
    let see_through = see_through_faces(&mesh.parts, input_faces());
    let (areas, centroids) = (m.face_areas(), m.centroids());
    let marks: Vec<u32> = see_through.iter().map(|&s| s as u32).collect();
    let mut lens = see_through.clone();
    for region in regions(&marks, &mesh.topology.face_neighbours).into_iter().filter(|r| see_through[r[0]]) {
        if principal_spreads(&region, &areas, &centroids).aspect() < LEAST_LENS_ASPECT {
            region.iter().for_each(|&f| lens[f] = false);
        }
    }
    if lens.contains(&true) {
        return lens;
    }
    let opaque = OpaqueLens::new(mesh, &areas, &centroids);
    for region in regions(&part_of_faces(&mesh.parts, input_faces()), &mesh.topology.face_neighbours) {
        if opaque.is_lens(&region) {
            region.iter().for_each(|&f| lens[f] = true);
        }
    }
    lens
}

/// The connected regions of faces of one key each (#F `keys`), across the manifold edges of
/// `neighbours` (#F×3).
fn regions(keys: &[u32], neighbours: &[[u32; 3]]) -> Vec<Vec<usize>> {
    let mut seen = vec![false; keys.len()];
    let mut out = Vec::new();
    for start in 0..keys.len() {
        if seen[start] {
            continue;
        }
        seen[start] = true;
        let mut region = vec![start];
        let mut next = 0;
        while next < region.len() {
            for &g in &neighbours[region[next]] {
                if g != NO_FACE && keys[g as usize] == keys[start] && !seen[g as usize] {
                    seen[g as usize] = true;
                    region.push(g as usize);
                }
            }
            next += 1;
        }
        out.push(region);
    }
    out
}
