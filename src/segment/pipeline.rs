use super::{face_graph, merge_seedless_regions, random_walk, FaceGraph, Method, SegmentError};
use super::{CREASE_CONVEX_FACTOR, LAI_CONVEX_FACTOR};
use crate::features::abs_eigenfunctions;
use crate::learn::{Mlp, MlpOptions};
use crate::mesh::LoadedMesh;
use crate::spectral::{spectrum, Eigen, EigsOptions, Progress};
use nalgebra::DMatrix;
use std::cell::OnceCell;

/// A mesh ready to segment: its spectrum, face graphs and features are computed once and
/// reused by every segmentation (adding a seed and segmenting again is fast).
pub struct Segmenter {
    pub mesh: LoadedMesh,
    pub eigen: Eigen,
    /// The crease-aware face graph the default method walks on.
    pub graph: FaceGraph,
    pub areas: Vec<f64>,
    lai_graph: OnceCell<FaceGraph>,
    abs_features: OnceCell<DMatrix<f64>>,
}

impl Segmenter {
    /// Computes the spectrum (k = `options.k`) and the face graph of `mesh`.
    pub fn new(mesh: LoadedMesh, options: &EigsOptions, progress: &mut dyn FnMut(Progress) -> bool) -> Result<Self, SegmentError> {
        let (eigen, _) = spectrum(&mesh, options, progress)?;
        let graph = face_graph(&mesh, CREASE_CONVEX_FACTOR);
        let areas = mesh.welded.mesh.face_areas();
        Ok(Segmenter { mesh, eigen, graph, areas, lai_graph: OnceCell::new(), abs_features: OnceCell::new() })
    }

    /// The report's features, #F×k.
    pub fn abs_features(&self) -> &DMatrix<f64> {
        self.abs_features.get_or_init(|| abs_eigenfunctions(&self.mesh.welded.mesh, &self.eigen))
    }

    /// Labels (#F welded faces) from `seeds` (welded face, label) over `classes` labels.
    pub fn segment(&self, seeds: &[(usize, u32)], classes: usize, method: Method) -> Result<Vec<u32>, SegmentError> {
        if seeds.is_empty() {
            return Err(SegmentError::NoSeeds);
        }
        if classes == 1 {
            return Ok(vec![0; self.areas.len()]);
        }
        let labels = match method {
            Method::Report => argmax(&self.classify(self.abs_features(), seeds, classes)),
            Method::RandomWalk => {
                let graph = self.lai_graph.get_or_init(|| face_graph(&self.mesh, LAI_CONVEX_FACTOR));
                argmax(&random_walk(graph, seeds, classes, None)?)
            }
            Method::Default => {
                let mut labels = argmax(&random_walk(&self.graph, seeds, classes, None)?);
                merge_seedless_regions(&self.graph, &mut labels, seeds);
                labels
            }
        };
        Ok(labels)
    }

    /// MLP probabilities (#F×K) trained on the seed faces' rows of `features`.
    fn classify(&self, features: &DMatrix<f64>, seeds: &[(usize, u32)], classes: usize) -> DMatrix<f64> {
        let x = DMatrix::from_fn(seeds.len(), features.ncols(), |r, c| features[(seeds[r].0, c)]);
        let y: Vec<u32> = seeds.iter().map(|s| s.1).collect();
        Mlp::train(&x, &y, classes, &MlpOptions::default()).predict(features)
    }
}

/// The most probable label of each row.
fn argmax(p: &DMatrix<f64>) -> Vec<u32> {
    p.row_iter()
        .map(|row| (0..row.len()).max_by(|&a, &b| row[a].total_cmp(&row[b]).then(b.cmp(&a))).unwrap_or(0) as u32)
        .collect()
}
