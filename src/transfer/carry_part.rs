use super::{align_fronts, lens_holders, see_through_lens_labels, transfer_seeds, Template, TransferRule, Similarity};
use crate::correspond::{face_label_distribution, spectral_point_map, strided, vertex_label_distribution, PointMapOptions};
use crate::mesh::PointIndex;
use crate::segment::{SegmentError, Segmenter};
use nalgebra::DMatrix;
use std::ops::Range;

/// At most this many target vertices go through the point map.
const MAPPED_TARGET_VERTICES: usize = 6000;

/// What some of a library's templates carried onto a target: a share of the library's work
/// that another worker can do (`carry_part`), joined (`join`) and finished by
/// `transfer_labels_carried`.
#[derive(Debug, Clone)]
pub struct CarriedPart {
    /// The templates carried, as indices into the library.
    pub templates: Range<usize>,
    /// The rule they were carried by (resolved: never `Auto`).
    pub rule: TransferRule,
    /// #F×K: the sum of their label distributions on the target's welded faces.
    pub sums: DMatrix<f64>,
    /// The seeds they carried (face, label): the `nearest` and `eigen` rules only.
    pub seeds: Vec<(usize, u32)>,
}

impl CarriedPart {
    /// Both parts' templates and sums; `None` unless they were carried by one rule onto one
    /// mesh and `other`'s templates follow `self`'s.
    pub fn join(mut self, other: CarriedPart) -> Option<CarriedPart> {
        let fits = self.rule == other.rule && self.templates.end == other.templates.start && self.sums.shape() == other.sums.shape();
        if !fits {
            return None;
        }
        self.templates.end = other.templates.end;
        self.sums += other.sums;
        self.seeds.extend(other.seeds);
        Some(self)
    }

    /// `parts` joined in the library's order (any order given); `None` if there are none or
    /// they do not follow one another.
    pub fn join_all(mut parts: Vec<CarriedPart>) -> Option<CarriedPart> {
        parts.sort_by_key(|p| p.templates.start);
        let mut parts = parts.into_iter();
        let first = parts.next()?;
        parts.try_fold(first, CarriedPart::join)
    }
}

/// Carries `templates` (the library's templates from index `first` on) onto `target` (#F welded
/// faces) over `classes` labels by `rule`, already resolved for the whole library
/// (`TransferRule::resolve`); calls `progress(i)` before the library's template i.
pub fn carry_part(templates: &[Template], first: usize, classes: usize, target: &Segmenter, rule: TransferRule, progress: &mut dyn FnMut(usize)) -> Result<CarriedPart, SegmentError> {
    let mut sums = DMatrix::zeros(target.areas.len(), classes);
    let mut seeds = Vec::new();
    let target_lenses: &[bool] = if rule == TransferRule::Fmap { &[] } else { target.lenses() };
    for (i, t) in templates.iter().enumerate() {
        progress(first + i);
        sums += match rule {
            TransferRule::Fmap | TransferRule::Auto => spectral_distribution(t, classes, target)?,
            _ => {
                let alignment = align_fronts(t.segmenter, target);
                if matches!(rule, TransferRule::Nearest | TransferRule::Eigen) {
                    seeds.extend(transfer_seeds(t.segmenter, t.labels, target, alignment, rule)?);
                }
                aligned_distribution(t, classes, target, target_lenses, &alignment.0)
            }
        };
    }
    Ok(CarriedPart { templates: first..first + templates.len(), rule, sums, seeds })
}

/// #Ft×K: each target face takes the label distribution of the template vertices its own
/// vertices map to through the spectra.
fn spectral_distribution(t: &Template, classes: usize, target: &Segmenter) -> Result<DMatrix<f64>, SegmentError> {
    let positions = &target.mesh.welded.mesh.positions;
    let rows = strided(positions.len(), MAPPED_TARGET_VERTICES);
    let tree = PointIndex::new(&rows.iter().map(|&v| positions[v]).collect::<Vec<_>>());
    let per_vertex = vertex_label_distribution(&t.segmenter.mesh.welded.mesh, t.labels, classes);
    let maps = spectral_point_map(t.segmenter.basis()?, target.basis()?, &rows, &PointMapOptions::default());
    let mut p = DMatrix::zeros(target.areas.len(), classes);
    for (mapped, _) in &maps {
        // The carried labels only place seeds and weigh confidence, so on a large target the
        // vertices between the mapped ones borrow the map of the nearest.
        let pull: Vec<usize> = positions.iter().map(|&q| mapped[tree.nearest(q)]).collect();
        p += face_label_distribution(&target.mesh.welded.mesh, &pull, &per_vertex);
    }
    Ok(p / maps.len().max(1) as f64)
}

/// #Ft×K one-hot: the label of the template face nearest each target face once `sim` (from
/// `align_frames`: principal axes with a sign search, then ICP) has brought the target onto it. When
/// both frames have lenses (`lens_faces`; the target's: `target_lenses`, #Ft), each face looks
/// among the template's faces of its own kind: a lens sits inside its rim, and rims differ in
/// width between frames. A target without lenses (a frame in one piece, open rims) takes no
/// label of the lenses its template's file draws see-through (`lens_labels`; docs/transfer.md,
/// 2026-12-20): a face nearest such a lens takes the label holding it (`lens_holders`: the
/// rim, not the nose pad behind it), any other the label of the nearest face of another label.
pub(super) fn aligned_distribution(t: &Template, classes: usize, target: &Segmenter, target_lenses: &[bool], sim: &Similarity) -> DMatrix<f64> {
    let centroids = t.segmenter.mesh.welded.mesh.centroids();
    let (kind_s, kind_t) = (t.segmenter.lenses(), target_lenses);
    let split = kind_s.contains(&true) && kind_t.contains(&true);
    let lens_label = see_through_lens_labels(t.segmenter, t.labels, kind_s, classes);
    let holders = if split { vec![None; classes] } else { lens_holders(t.segmenter, t.labels, &lens_label, classes) };
    let candidate = |f: usize, k: bool| if split { kind_s[f] == k } else { !lens_label[t.labels[f] as usize] };
    let of_kind = |k: bool| -> Vec<usize> { (0..centroids.len()).filter(|&f| candidate(f, k)).collect() };
    // Without split kinds, the second list is every face, to find those nearest a lens.
    let every = || if lens_label.contains(&true) { (0..centroids.len()).collect() } else { Vec::new() };
    let faces = if split { [of_kind(false), of_kind(true)] } else { [of_kind(false), every()] };
    // A template held wholly by lens labels leaves nothing else to look among.
    let faces = if faces[0].is_empty() { [(0..centroids.len()).collect(), Vec::new()] } else { faces };
    let trees = faces.each_ref().map(|fs| PointIndex::new(&fs.iter().map(|&f| centroids[f]).collect::<Vec<_>>()));
    let mut p = DMatrix::zeros(target.areas.len(), classes);
    for (f, c) in target.mesh.welded.mesh.centroids().into_iter().enumerate() {
        let q = sim.apply(c);
        let held = (!split && !faces[1].is_empty()).then(|| holders[t.labels[faces[1][trees[1].nearest(q)]] as usize]).flatten();
        let k = (split && kind_t[f]) as usize;
        let label = held.unwrap_or_else(|| t.labels[faces[k][trees[k].nearest(q)]]);
        p[(f, label as usize)] = 1.0;
    }
    p
}
