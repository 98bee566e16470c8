use super::{argmax, changes_near_seeds, face_graph, face_parts, file_parts, merge_seedless_regions, random_walk};
use super::{CreaseSteps, FollowTuning, Stages, FaceGraph, Method, Reflection, SegmentError};
use super::{user_seeds_first, USER_SEED_RADIUS, CREASE_CONVEX_FACTOR, LAI_CONVEX_FACTOR};
use crate::features::abs_eigenfunctions;
use crate::learn::{Mlp, MlpOptions};
use crate::mesh::{lens_faces, LoadedMesh};
use crate::correspond::{FitFrame, SpectralBasis};
use crate::spectral::{spectrum, Eigen, EigsOptions, Progress};
use nalgebra::DMatrix;
use std::sync::OnceLock;

/// The share of each label's faces that seed the second walk (crease-walk, trained models).
const CORE_FRACTION: f64 = 0.1;

/// The report's MLP as trained on one mesh's seeds: inputs left in their [0, 1] and weights
/// held small, as few seeds cannot pin 12,500 weights (docs/segmentation.md, "The constants'
/// own measurements").
fn report_mlp() -> MlpOptions {
    MlpOptions { weight_decay: 0.01, standardise: false, ..MlpOptions::default() }
}

/// A mesh ready to segment: its face graphs, spectrum and features are computed once, when a
/// method first needs them, and reused by every segmentation (adding a seed and segmenting
/// again is fast). The default method never needs the spectrum.
pub struct Segmenter {
    pub mesh: LoadedMesh,
    pub(super) eigen: OnceLock<Eigen>,
    pub(super) options: EigsOptions,
    /// The crease-aware face graph the default method walks on.
    pub graph: FaceGraph,
    pub areas: Vec<f64>,
    pub(super) lai_graph: OnceLock<FaceGraph>,
    pub(super) abs_features: OnceLock<DMatrix<f64>>,
    /// `graph` as Dijkstra steps: with the cores' crease detour, and plain surface lengths.
    pub(super) core_steps: OnceLock<CreaseSteps>,
    pub(super) surface_steps: OnceLock<CreaseSteps>,
    pub(super) basis: OnceLock<SpectralBasis>,
    /// #F: each face's part as the part rules see it (`face_parts`).
    pub(super) parts: Vec<u32>,
    /// Per piece, its mirror image (`mirror_pieces`), found when a piece goes unreached.
    pub(super) mirrors: OnceLock<Vec<Option<usize>>>,
    /// #F: whether each face is in a lens (`lens_faces`), found when a piece is not reached.
    pub(super) lenses: OnceLock<Vec<bool>>,
    /// The frame's plane of symmetry, found when seeds are mirrored onto unseeded pieces.
    pub(super) reflection: OnceLock<Reflection>,
    /// The rigid fit's frames of the whole mesh and of its front, found when a transfer by
    /// alignment first needs them.
    pub(super) fits: OnceLock<(FitFrame, Option<FitFrame>)>,
    /// The default method's stages in use.
    pub stages: Stages,
    /// How labels follow a click.
    pub follow: FollowTuning,
}

impl Segmenter {
    /// The face graph of `mesh`; its spectrum (k = `options.k`) waits until a method needs it.
    pub fn new(mesh: LoadedMesh, options: &EigsOptions) -> Self {
        // The graph prices the file's own borders only: the lenses' found by shape as well cost
        // sport-b307 without parts its end pieces at 5 seeds (docs/segmentation.md).
        let file = file_parts(&mesh);
        let graph = face_graph(&mesh, &file, CREASE_CONVEX_FACTOR);
        let parts = face_parts(&mesh, file);
        let areas = mesh.welded.mesh.face_areas();
        let options = *options;
        Segmenter { mesh, eigen: OnceLock::new(), options, graph, areas, lai_graph: OnceLock::new(), abs_features: OnceLock::new(), core_steps: OnceLock::new(), surface_steps: OnceLock::new(), basis: OnceLock::new(), parts, mirrors: OnceLock::new(), lenses: OnceLock::new(), reflection: OnceLock::new(), fits: OnceLock::new(), stages: Stages::ALL, follow: FollowTuning::default() }
    }

    /// As [`Segmenter::new`], with the spectrum computed now, reporting to `progress`.
    pub fn with_spectrum(mesh: LoadedMesh, options: &EigsOptions, progress: &mut dyn FnMut(Progress) -> bool) -> Result<Self, SegmentError> {
        let segmenter = Self::new(mesh, options);
        segmenter.spectrum_with(progress)?;
        Ok(segmenter)
    }

    /// The spectrum: k eigenvalues and #V×k eigenvectors, computed on first use.
    pub fn spectrum(&self) -> Result<&Eigen, SegmentError> {
        self.spectrum_with(&mut |_| true)
    }

    /// As [`Segmenter::spectrum`], reporting to `progress` if it has to be computed (`progress`
    /// returning false cancels).
    pub fn spectrum_with(&self, progress: &mut dyn FnMut(Progress) -> bool) -> Result<&Eigen, SegmentError> {
        if let Some(eigen) = self.eigen.get() {
            return Ok(eigen);
        }
        let (eigen, _) = spectrum(&self.mesh, &self.options, progress)?;
        Ok(self.eigen.get_or_init(|| eigen))
    }

    /// Whether the spectrum is computed (or was given).
    pub fn has_spectrum(&self) -> bool {
        self.eigen.get().is_some()
    }

    /// Gives the spectrum computed elsewhere (a cache, another worker): `values` k ascending,
    /// `vectors` #V×k. Refused if its shape does not fit this mesh or a spectrum is already set.
    pub fn set_spectrum(&self, eigen: Eigen) -> Result<(), SegmentError> {
        let vertices = self.mesh.welded.mesh.vertex_count();
        if eigen.vectors.nrows() != vertices || eigen.vectors.ncols() != eigen.values.len() || eigen.values.is_empty() {
            return Err(SegmentError::SpectrumShape { rows: eigen.vectors.nrows(), cols: eigen.vectors.ncols(), values: eigen.values.len(), vertices });
        }
        self.eigen.set(eigen).map_err(|_| SegmentError::SpectrumSet)
    }

    /// The report's features, #F×k.
    pub fn abs_features(&self) -> Result<&DMatrix<f64>, SegmentError> {
        if let Some(f) = self.abs_features.get() {
            return Ok(f);
        }
        let features = abs_eigenfunctions(&self.mesh.welded.mesh, self.spectrum()?);
        Ok(self.abs_features.get_or_init(|| features))
    }

    /// `graph` as Dijkstra steps of plain surface length.
    pub fn surface_steps(&self) -> &CreaseSteps {
        self.surface_steps.get_or_init(|| CreaseSteps::new(&self.graph, 0.0))
    }

    /// #F flags: the faces of lenses (`lens_faces`), found on first use.
    pub fn lenses(&self) -> &[bool] {
        self.lenses.get_or_init(|| lens_faces(&self.mesh))
    }

    /// The rigid fit's frames (whole mesh, front), made by `make` on first use.
    pub fn fit_frames(&self, make: impl FnOnce(&Segmenter) -> (FitFrame, Option<FitFrame>)) -> &(FitFrame, Option<FitFrame>) {
        self.fits.get_or_init(|| make(self))
    }

    /// The spectrum at unit area, as correspondence uses it.
    pub fn basis(&self) -> Result<&SpectralBasis, SegmentError> {
        if let Some(b) = self.basis.get() {
            return Ok(b);
        }
        let basis = SpectralBasis::new(&self.mesh.welded.mesh, self.spectrum()?);
        Ok(self.basis.get_or_init(|| basis))
    }

    /// Labels (#F welded faces) from seeds carried over from a template (`transfer_seeds`):
    /// the default method, but the seeds are not grown into cores first. A carried seed may have
    /// landed across a border, and growing it spreads the mistake (docs/segmentation.md, "The
    /// constants' own measurements").
    pub fn segment_carried(&self, seeds: &[(usize, u32)], classes: usize) -> Result<Vec<u32>, SegmentError> {
        self.unless_trivial(seeds, classes, || self.shorten_from_cores(seeds, seeds, classes, false))
    }

    /// Labels (#F welded faces) for a transferred result the user corrected: `method` from the
    /// user's seeds and the `carried` ones, less the carried seeds a user seed of another label
    /// overrules (`user_seeds_first`, within `USER_SEED_RADIUS` × √area); of the `transferred`
    /// labels (#F, or empty for none), only the regions the user's seeds touch change
    /// (`changes_near_seeds`).
    pub fn segment_corrected(&self, user: &[(usize, u32)], carried: &[(usize, u32)], transferred: &[u32], classes: usize, method: Method) -> Result<Vec<u32>, SegmentError> {
        let radius = USER_SEED_RADIUS * self.areas.iter().sum::<f64>().sqrt();
        let seeds = user_seeds_first(user, carried, &self.graph.centroids, radius);
        let labels = self.segment(&seeds, classes, method)?;
        if transferred.len() != labels.len() {
            return Ok(labels);
        }
        Ok(changes_near_seeds(&self.graph, self.surface_steps(), transferred, &labels, user))
    }

    /// Labels (#F welded faces) from `seeds` (welded face, label) over `classes` labels.
    pub fn segment(&self, seeds: &[(usize, u32)], classes: usize, method: Method) -> Result<Vec<u32>, SegmentError> {
        self.unless_trivial(seeds, classes, || self.segment_by(seeds, classes, method))
    }

    /// No seeds is an error and one label needs no method; anything else goes to `segment`.
    fn unless_trivial(&self, seeds: &[(usize, u32)], classes: usize, segment: impl FnOnce() -> Result<Vec<u32>, SegmentError>) -> Result<Vec<u32>, SegmentError> {
        if seeds.is_empty() {
            return Err(SegmentError::NoSeeds);
        }
        if classes == 1 {
            return Ok(vec![0; self.areas.len()]);
        }
        segment()
    }

    fn segment_by(&self, seeds: &[(usize, u32)], classes: usize, method: Method) -> Result<Vec<u32>, SegmentError> {
        let labels = match method {
            Method::Report => argmax(&self.classify(self.abs_features()?, seeds, classes)),
            Method::RandomWalk => {
                let graph = self.lai_graph.get_or_init(|| face_graph(&self.mesh, &file_parts(&self.mesh), LAI_CONVEX_FACTOR));
                argmax(&random_walk(graph, seeds, classes)?)
            }
            Method::Default => self.walk_and_shorten(seeds, classes)?,
            Method::CreaseWalk => {
                // A walk favours labels with many seeds nearby. Walking again from the most
                // confident tenth of each label's faces evens that out.
                let first = random_walk(&self.graph, seeds, classes)?;
                self.walk_from_cores(&first, seeds, classes)?
            }
        };
        Ok(labels)
    }

    /// Labels (#F) from per-face label probabilities `p` (#F×K): a crease-aware walk from each
    /// label's most confident faces and `seeds`, then seedless islands merged away.
    pub fn walk_from_cores(&self, p: &DMatrix<f64>, seeds: &[(usize, u32)], classes: usize) -> Result<Vec<u32>, SegmentError> {
        let mut cores = confident_cores(p, classes, CORE_FRACTION);
        cores.extend_from_slice(seeds);
        let mut labels = argmax(&random_walk(&self.graph, &cores, classes)?);
        merge_seedless_regions(&self.graph, &mut labels, &cores);
        Ok(labels)
    }

    /// MLP probabilities (#F×K) trained on the seed faces' rows of `features`.
    fn classify(&self, features: &DMatrix<f64>, seeds: &[(usize, u32)], classes: usize) -> DMatrix<f64> {
        let x = DMatrix::from_fn(seeds.len(), features.ncols(), |r, c| features[(seeds[r].0, c)]);
        let y: Vec<u32> = seeds.iter().map(|s| s.1).collect();
        Mlp::train(&x, &y, classes, &report_mlp()).predict(features)
    }
}

/// Per label, the `fraction` of the faces the walk gives it where it is most confident.
fn confident_cores(p: &DMatrix<f64>, classes: usize, fraction: f64) -> Vec<(usize, u32)> {
    let labels = argmax(p);
    let mut out = Vec::new();
    for label in 0..classes as u32 {
        let mut faces: Vec<(usize, f64)> = (0..labels.len())
            .filter(|&f| labels[f] == label)
            .map(|f| {
                let row = p.row(f);
                let second = (0..classes).filter(|&k| k != label as usize).map(|k| row[k]).fold(0.0, f64::max);
                (f, row[label as usize] - second)
            })
            .collect();
        faces.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        faces.truncate((faces.len() as f64 * fraction) as usize);
        out.extend(faces.into_iter().map(|(f, _)| (f, label)));
    }
    out
}
