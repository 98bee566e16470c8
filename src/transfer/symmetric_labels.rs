use crate::correspond::strided;
use crate::mesh::{mirror_plane, PointIndex};
use crate::segment::Segmenter;
use nalgebra::Vector3;

/// A label is drawn alike on both sides when this share of its area mirrors onto itself.
const MIRRORED: f64 = 0.8;
/// Faces whose mirror images are looked up (evenly strided): a share, not every face, is needed.
const SAMPLED_FACES: usize = 5000;

/// K flags: whether each label of a template (`labels`, #F welded faces of `template`, below
/// `classes`) is drawn alike on both sides of the frame's plane of symmetry (temples, rims), as
/// opposed to one side's own label (a left temple). A label no sampled face holds counts as
/// alike.
pub fn symmetric_labels(template: &Segmenter, labels: &[u32], classes: usize) -> Vec<bool> {
    let mesh = &template.mesh.welded.mesh;
    let (view, middle) = mirror_plane(mesh, &template.areas);
    let centroids: Vec<Vector3<f64>> = mesh.centroids().into_iter().map(|c| view * Vector3::from(c)).collect();
    let index = PointIndex::new(&centroids.iter().map(|c| [c.x, c.y, c.z]).collect::<Vec<_>>());
    let (mut area, mut alike) = (vec![0.0; classes], vec![0.0; classes]);
    for f in strided(centroids.len(), SAMPLED_FACES) {
        let c = centroids[f];
        let mirror = index.nearest([2.0 * middle - c.x, c.y, c.z]);
        let l = labels[f] as usize;
        area[l] += template.areas[f];
        alike[l] += if labels[mirror] == labels[f] { template.areas[f] } else { 0.0 };
    }
    (0..classes).map(|l| area[l] == 0.0 || alike[l] >= MIRRORED * area[l]).collect()
}
