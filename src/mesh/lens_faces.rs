use super::opaque_lens::OpaqueLens;
use super::principal_spreads::principal_spreads;
use super::trimesh::dot;
use super::{part_of_faces, see_through_faces, LoadedMesh, NO_FACE};

/// A lens is round or oval: its second principal spread is at least this share of its first.
/// The shared real frames' lenses: 0.61–0.85 (a shield across both eyes, about 0.35); a
/// see-through rubber temple tip: 0.09 (docs/transfer.md, "See-through is not a lens").
const LEAST_LENS_ASPECT: f64 = 0.25;
/// Faces whose normals part by more than this (cosine below it) are not in one opaque lens: a
/// lens welded to its rim meets it at a crease (sport-b307: 46°–63°, its front's own creases
/// 13° and less at the 90th percentile), and a file without parts says no more.
const LEAST_LENS_SMOOTHNESS: f64 = 0.8;
/// A frame drawn see-through over this share of its surface or more says nothing about where
/// its lenses are (logans: one blended, transmissive material for everything).
const ALL_SEE_THROUGH: f64 = 0.95;
/// A region of one part is all lens when its lens faces cover this share of it.
const LENS_SHARE_OF_ITS_PART: f64 = 0.9;

/// #F welded faces of `mesh`: whether each lies in a lens. Where the file draws lenses
/// see-through (`Part::see_through`), a lens is a connected region of those faces shaped as a
/// lens, not as a strip (transparent temple tips and nose-pad arms are drawn see-through too).
/// A file that draws none so is looked at for opaque lenses (`OpaqueLens`): regions of one
/// part each, not crossing a sharp crease, shaped as lenses and placed as them, each with the
/// rest of its part's region when it covers most of it (a lens's bevelled edge).
pub fn lens_faces(mesh: &LoadedMesh) -> Vec<bool> {
    let m = &mesh.welded.mesh;
    let input_faces = || mesh.welded.input_face.iter().map(|&f| f as usize);
    let (areas, centroids) = (m.face_areas(), m.centroids());
    let mut see_through = see_through_faces(&mesh.parts, input_faces());
    let drawn: f64 = (0..areas.len()).filter(|&f| see_through[f]).map(|f| areas[f]).sum();
    if drawn >= ALL_SEE_THROUGH * areas.iter().sum::<f64>() {
        // One see-through material over the whole frame (its texture masks the lenses) tells
        // no part from another: look for the lenses by shape.
        see_through.iter_mut().for_each(|s| *s = false);
    }
    let marks: Vec<u32> = see_through.iter().map(|&s| s as u32).collect();
    let mut lens = see_through.clone();
    let neighbours = &mesh.topology.face_neighbours;
    for region in regions(neighbours, |f, g| marks[f] == marks[g]).into_iter().filter(|r| see_through[r[0]]) {
        if principal_spreads(&region, &areas, &centroids).aspect() < LEAST_LENS_ASPECT {
            region.iter().for_each(|&f| lens[f] = false);
        }
    }
    if lens.contains(&true) {
        return lens;
    }
    let opaque = OpaqueLens::new(mesh, &areas, &centroids);
    let part = part_of_faces(&mesh.parts, input_faces());
    let normals = m.normals();
    let smooth = |f: usize, g: usize| dot(normals[f], normals[g]) >= LEAST_LENS_SMOOTHNESS;
    for region in regions(neighbours, |f, g| part[f] == part[g] && smooth(f, g)) {
        if opaque.is_lens(&region) {
            region.iter().for_each(|&f| lens[f] = true);
        }
    }
    // A lens's own rounded or bevelled edge lies beyond its crease, in its own part; a front
    // welded to it is no small share of the part.
    for region in regions(neighbours, |f, g| part[f] == part[g]) {
        let area = |keep: &dyn Fn(usize) -> bool| region.iter().filter(|&&f| keep(f)).map(|&f| areas[f]).sum::<f64>();
        let lens_area = area(&|f| lens[f]);
        if lens_area > 0.0 && lens_area >= LENS_SHARE_OF_ITS_PART * area(&|_| true) {
            region.iter().for_each(|&f| lens[f] = true);
        }
    }
    lens
}

/// The connected regions of faces across the manifold edges of `neighbours` (#F×3) between
/// faces f, g that `joined(f, g)`.
fn regions(neighbours: &[[u32; 3]], joined: impl Fn(usize, usize) -> bool) -> Vec<Vec<usize>> {
    let mut seen = vec![false; neighbours.len()];
    let mut out = Vec::new();
    for start in 0..neighbours.len() {
        if seen[start] {
            continue;
        }
        seen[start] = true;
        let mut region = vec![start];
        let mut next = 0;
        while next < region.len() {
            for &g in &neighbours[region[next]] {
                if g != NO_FACE && !seen[g as usize] && joined(region[next], g as usize) {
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
