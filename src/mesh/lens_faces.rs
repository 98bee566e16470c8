use super::{see_through_faces, LoadedMesh, NO_FACE};
use nalgebra::{Matrix3, SymmetricEigen, Vector3};

/// A lens is round or oval: its second principal spread is at least this share of its first.
/// The shared real frames' lenses: 0.61–0.85 (a shield across both eyes, about 0.35); a
/// see-through rubber temple tip: 0.09 (docs/transfer.md, "See-through is not a lens").
const LEAST_LENS_ASPECT: f64 = 0.25;

/// #F welded faces of `mesh`: whether each lies in a lens — a connected region of the file's
/// see-through faces (`Part::see_through`) whose shape is a lens's, not a strip's (transparent
/// temple tips and nose-pad arms are drawn see-through too).
pub fn lens_faces(mesh: &LoadedMesh) -> Vec<bool> {
    let m = &mesh.welded.mesh;
    let mut lens = see_through_faces(&mesh.parts, mesh.welded.input_face.iter().map(|&f| f as usize));
    if !lens.contains(&true) {
        return lens;
    }
    let areas = m.face_areas();
    let centroids = m.centroids();
    for region in regions(&lens, &mesh.topology.face_neighbours) {
        if aspect(&region, &areas, &centroids) < LEAST_LENS_ASPECT {
            region.iter().for_each(|&f| lens[f] = false);
        }
    }
    lens
}

/// The connected regions of the marked faces, across the manifold edges of `neighbours` (#F×3).
fn regions(marked: &[bool], neighbours: &[[u32; 3]]) -> Vec<Vec<usize>> {
    let mut seen = vec![false; marked.len()];
    let mut out = Vec::new();
    for start in 0..marked.len() {
        if !marked[start] || seen[start] {
            continue;
        }
        seen[start] = true;
        let mut region = vec![start];
        let mut next = 0;
        while next < region.len() {
            for &g in &neighbours[region[next]] {
                if g != NO_FACE && marked[g as usize] && !seen[g as usize] {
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

/// The ratio of the second to the first principal spread of `faces`' centroids, by area.
fn aspect(faces: &[usize], areas: &[f64], centroids: &[[f64; 3]]) -> f64 {
    let total: f64 = faces.iter().map(|&f| areas[f]).sum::<f64>().max(f64::MIN_POSITIVE);
    let mean = faces.iter().map(|&f| Vector3::from(centroids[f]) * areas[f]).sum::<Vector3<f64>>() / total;
    let cov = faces.iter().map(|&f| {
        let d = Vector3::from(centroids[f]) - mean;
        d * d.transpose() * areas[f]
    }).sum::<Matrix3<f64>>() / total;
    let mut spread: Vec<f64> = SymmetricEigen::new(cov).eigenvalues.iter().map(|v| v.max(0.0).sqrt()).collect();
    spread.sort_by(|a, b| b.total_cmp(a));
    if spread[0] > 0.0 { spread[1] / spread[0] } else { 0.0 }
}
