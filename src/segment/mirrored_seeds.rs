use crate::mesh::{mirror_plane, BoundingBox, PointIndex, TriMesh};
use nalgebra::Vector3;

/// How far (share of the bounding box's diagonal) a seed's mirror image may lie from the face it
/// lands on: farther, the frame is not symmetric there.
const MIRROR_GAP: f64 = 0.02;

/// A frame's plane of symmetry (`mirror_plane`) and its faces' centroids: where each face's
/// mirror image lies.
pub struct Reflection {
    normal: Vector3<f64>,
    offset: f64,
    centroids: PointIndex,
    reach: f64,
}

impl Reflection {
    /// The plane of `mesh` (#F face `areas`) and an index over its #F face centroids.
    pub fn new(mesh: &TriMesh, areas: &[f64]) -> Self {
        let (view, middle) = mirror_plane(mesh, areas);
        let reach = MIRROR_GAP * BoundingBox::of(&mesh.positions).map_or(0.0, |b| b.diagonal());
        Reflection { normal: view.row(0).transpose(), offset: middle, centroids: PointIndex::new(&mesh.centroids()), reach }
    }

    /// The face whose centroid is nearest the mirror image of point `c`, if one lies within
    /// `MIRROR_GAP` of the frame's size.
    pub fn mirror_face(&self, c: [f64; 3]) -> Option<usize> {
        let p = Vector3::from(c);
        let image = p - 2.0 * (self.normal.dot(&p) - self.offset) * self.normal;
        let image = [image.x, image.y, image.z];
        let f = self.centroids.nearest(image);
        self.centroids.any_within(image, self.reach).then_some(f)
    }
}

/// `seeds` (face, label), then each seed's mirror image (`Reflection::mirror_face`) where it
/// lands on a piece (#F `pieces`) that holds no seed: a frame's left and right temples, nose
/// pads and screws are separate pieces that carry the same labels, and a user who labels one
/// side expects the other to follow. A piece the user seeds keeps only the user's seeds; a frame
/// in one piece gains nothing. `centroids`: #F face centroids.
pub fn with_mirrored_seeds(reflection: &Reflection, centroids: &[[f64; 3]], pieces: &[usize], seeds: &[(usize, u32)]) -> Vec<(usize, u32)> {
    let seeded: std::collections::HashSet<usize> = seeds.iter().map(|&(f, _)| pieces[f]).collect();
    let mirrored = seeds.iter().filter_map(|&(f, l)| {
        let g = reflection.mirror_face(centroids[f])?;
        (!seeded.contains(&pieces[g])).then_some((g, l))
    });
    seeds.iter().copied().chain(mirrored.collect::<Vec<_>>()).collect()
}
