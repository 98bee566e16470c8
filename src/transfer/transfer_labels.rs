use super::{drawn_labels, drop_small_piece_labels, small_piece_labels, fuse_label_sums, lens_holders, place_frame_arms, see_through_lens_labels, align_fronts, arm_parts, arm_pieces, temple_piece_labels, merge_arm_parts, place_arms, whole_lenses, whole_pieces, carried_seeds, merge_neck_parts, merge_stray_regions, one_region_labels, small_parts_of_pieces, symmetric_labels, whole_piece_labels, clear_whole_piece_labels, neck_parts, place_necks, transfer_confidence, transfer_seeds, Similarity, TransferRule};
use crate::mesh::{lens_faces, mirror_pieces, PointIndex};
use crate::evaluate::simulate_seeds;
use crate::segment::{argmax, Method, SegmentError, Segmenter};
use crate::correspond::{face_label_distribution, spectral_point_map, strided, vertex_label_distribution, PointMapOptions};
use nalgebra::DMatrix;
use web_time::Instant;

/// A labelled frame to carry labels from: its prepared mesh and #F welded-face labels.
#[derive(Clone, Copy)]
pub struct Template<'a> {
    pub segmenter: &'a Segmenter,
    pub labels: &'a [u32],
}

/// Labels carried onto a target.
#[derive(Debug, Clone)]
pub struct Transferred {
    /// #F welded faces.
    pub labels: Vec<u32>,
    /// #F in [0, 1]: how much the templates agree on each face's label.
    pub confidence: Vec<f64>,
    /// The seeds (face, label) the labels were segmented from (for `copy`, placed the same way
    /// without segmenting): a user's correction segments from them and the user's own seeds.
    pub seeds: Vec<(usize, u32)>,
    /// Seconds spent carrying the labels (correspondence or alignment), placing seeds and
    /// segmenting, and computing confidence.
    pub timings: TransferTimings,
    /// The rule used (what `Auto` resolved to).
    pub rule: TransferRule,
}

/// Seconds per stage of [`transfer_labels`].
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct TransferTimings {
    pub carry: f64,
    pub segment: f64,
    pub confidence: f64,
}

/// At most this many target vertices go through the point map.
const MAPPED_TARGET_VERTICES: usize = 6000;

/// Seeds placed per label from the carried labels: twice what a careful user places, which a
/// one-template transfer gains by (docs/transfer.md, "Seeds per label").
const SEEDS_PER_LABEL: usize = 20;
/// Seeds per label placed on a copy's labels, and how many of them on its borders: enough that
/// a correction's re-segment keeps what the copy had right (docs/transfer.md, "Lenses").
const COPY_SEEDS: (usize, usize) = (30, 10);

/// Labels for `target` (#F welded faces over `classes` labels) from `templates`, by `rule`.
/// Several templates are fused per face: their label distributions are averaged, each label
/// over the templates that draw it (`fuse_label_sums`). `fmap`
/// seeds the default segmentation where the carried labels are clear (`carried_seeds`).
pub fn transfer_labels(templates: &[Template], classes: usize, target: &Segmenter, rule: TransferRule) -> Result<Transferred, SegmentError> {
    transfer_labels_with(templates, classes, target, rule, &mut |_, _| {})
}

/// `transfer_labels`, calling `progress(i, n)` before carrying from template i of n (0-based):
/// each template's fit or map is most of the time, so a library's progress is counted in them.
pub fn transfer_labels_with(templates: &[Template], classes: usize, target: &Segmenter, rule: TransferRule, progress: &mut dyn FnMut(usize, usize)) -> Result<Transferred, SegmentError> {
    if templates.is_empty() {
        return Err(SegmentError::NoTemplates);
    }
    let rule = rule.resolve(templates, target);
    let start = Instant::now();
    let mut p = DMatrix::zeros(target.areas.len(), classes);
    let mut carried = Vec::new();
    let target_lenses = if rule == TransferRule::Fmap { Vec::new() } else { lens_faces(&target.mesh) };
    for (i, t) in templates.iter().enumerate() {
        progress(i, templates.len());
        p += match rule {
            TransferRule::Fmap => spectral_distribution(t, classes, target)?,
            _ => {
                let alignment = align_fronts(t.segmenter, target);
                if matches!(rule, TransferRule::Nearest | TransferRule::Eigen) {
                    carried.extend(transfer_seeds(t.segmenter, t.labels, target, alignment, rule)?);
                }
                aligned_distribution(t, classes, target, &target_lenses, &alignment.0)
            }
        };
    }
    fuse_label_sums(&mut p, &drawn_labels(templates.iter().map(|t| t.labels), classes), templates.len());
    // The rigid rules' lenses and pieces, each made one part (`whole_lenses`, `whole_pieces`).
    let rigid = matches!(rule, TransferRule::Aligned | TransferRule::Copy);
    let lenses = if rigid { target_lenses } else { Vec::new() };
    if rigid {
        drop_small_piece_labels(target, &lenses, &small_piece_labels(templates, classes), &mut p);
    }
    let (mut agreement, mut clear) = (None, None);
    if !matches!(rule, TransferRule::Nearest | TransferRule::Eigen) {
        let arms = merge_arm_parts(&templates.iter().map(|t| arm_parts(t.segmenter, t.labels, classes)).collect::<Vec<_>>());
        place_arms(target, &mut p, &arms);
        let parts: Vec<_> = templates.iter().map(|t| neck_parts(t.segmenter, t.labels, classes)).collect();
        place_necks(target, &mut p, &merge_neck_parts(&parts));
        // After the arms and necks, so that each lens keeps the one label it is given (pieces
        // are made whole around the lenses).
        let arm_labels: Vec<u32> = arms.iter().map(|a| a.label).collect();
        whole_lenses(target, &lenses, &arm_labels, &mut p);
        if rigid {
            let temples = temple_labels(templates, classes, &arm_labels);
            arm_pieces(target, &lenses, &temples, &mut p);
            // A fit askew carries an arm as its join, where `place_arms` finds no region to move.
            if largest_piece_share(target) >= ONE_PIECE_SHARE {
                place_frame_arms(target, &mut p, &temples);
            }
            // A piece's faces carried as another label stay uncertain once it is made whole,
            // and so does all of a piece carried as two labels alike.
            agreement = Some(p.clone());
            clear = Some(whole_target_pieces(templates, classes, target, &lenses, &mut p));
            clear_whole_piece_labels(target, &lenses, &only_whole_pieces(templates, classes, &temples), &mut p);
        }
    }
    let carry = start.elapsed().as_secs_f64();
    let (labels, seeds) = match rule {
        TransferRule::Nearest | TransferRule::Eigen => (target.segment_carried(&carried, classes)?, carried),
        // The copy's own labels, and the seeds a careful user would place on them, for a
        // correction to segment from.
        TransferRule::Copy => {
            let labels = argmax(&p);
            let (per_label, on_border) = COPY_SEEDS;
            let seeds = simulate_seeds(&target.mesh.welded.mesh, &target.graph, &labels, per_label, on_border);
            (labels, seeds)
        }
        TransferRule::Fmap | TransferRule::Aligned | TransferRule::Auto => {
            // Each lens has its one label already: no seed is spent on it, and it keeps it.
            let mut seeds = carried_seeds(&target.mesh.welded.mesh, &target.graph, &without_rows(&p, &lenses), SEEDS_PER_LABEL);
            let mut labels = target.segment(&seeds, classes, Method::Default)?;
            if lenses.contains(&true) {
                let whole = argmax(&p);
                for f in (0..lenses.len()).filter(|&f| lenses[f]) {
                    labels[f] = whole[f];
                }
            }
            if merge_stray_regions(&target.graph, &target.areas, &mut labels, &one_region_everywhere(templates, classes)) {
                // A carried seed left on a stray would bring it back at a correction.
                seeds.retain(|&(f, l)| labels[f] == l);
            }
            (labels, seeds)
        }
    };
    let segment = start.elapsed().as_secs_f64() - carry;
    let mut confidence = transfer_confidence(&target.graph, target.surface_steps(), &target.areas, &lenses, agreement.as_ref().unwrap_or(&p), &labels);
    if let Some(clear) = clear {
        // A piece carried 2 : 1 (a template's nose pads onto a one-piece front) is still
        // likely right; only one carried nearer half and half is in doubt.
        confidence.iter_mut().zip(clear).for_each(|(c, k)| *c = c.min(k.sqrt()));
    }
    let timings = TransferTimings { carry, segment, confidence: start.elapsed().as_secs_f64() - carry - segment };
    Ok(Transferred { labels, confidence, seeds, timings, rule })
}

/// `whole_pieces` on the target, with what every template says of small parts of pieces and
/// of labels drawn alike on both sides; returns each face's piece margin (#F).
fn whole_target_pieces(templates: &[Template], classes: usize, target: &Segmenter, lenses: &[bool], p: &mut DMatrix<f64>) -> Vec<f64> {
    let mut small = DMatrix::from_element(classes, classes, false);
    let mut symmetric = vec![true; classes];
    for t in templates {
        small.zip_apply(&small_parts_of_pieces(t.segmenter, t.labels, classes), |a, b| *a |= b);
        symmetric.iter_mut().zip(symmetric_labels(t.segmenter, t.labels, classes)).for_each(|(a, b)| *a &= b);
    }
    whole_pieces(target, lenses, &small, &mirror_pieces(&target.mesh, &target.areas), &symmetric, p)
}

/// The labels the templates give their temples: their arm labels (`arm_parts`, found on
/// frames in one piece) and what their pieces shaped as temples hold (`temple_piece_labels`).
fn temple_labels(templates: &[Template], classes: usize, arms: &[u32]) -> Vec<u32> {
    let mut labels = arms.to_vec();
    templates.iter().for_each(|t| labels.extend(temple_piece_labels(t.segmenter, t.labels, classes)));
    labels.sort_unstable();
    labels.dedup();
    labels
}

/// K flags: the labels every template that holds them draws only as whole pieces
/// (`whole_piece_labels`), the temples (`temples`) aside: their arms are placed by `place_arms`.
fn only_whole_pieces(templates: &[Template], classes: usize, temples: &[u32]) -> Vec<bool> {
    let mut only = vec![true; classes];
    for t in templates {
        only.iter_mut().zip(whole_piece_labels(t.segmenter, t.labels, classes)).for_each(|(a, b)| *a &= b);
    }
    temples.iter().for_each(|&l| only[l as usize] = false);
    only
}

/// `p` (#F×K) with the rows of the faces `drop` marks (#F, or empty for none) zeroed: no label
/// is clear there.
fn without_rows(p: &DMatrix<f64>, drop: &[bool]) -> DMatrix<f64> {
    let mut kept = p.clone();
    for f in (0..drop.len()).filter(|&f| drop[f]) {
        kept.row_mut(f).fill(0.0);
    }
    kept
}

/// Per label: whether every template has it as one connected region.
fn one_region_everywhere(templates: &[Template], classes: usize) -> Vec<bool> {
    let mut all = vec![true; classes];
    for t in templates {
        for (a, one) in all.iter_mut().zip(one_region_labels(t.segmenter, t.labels, classes)) {
            *a &= one;
        }
    }
    all
}

/// A frame is one piece for the spectrum when its largest connected piece holds this share of
/// its area: the shared real frames' largest pieces hold 0.27–0.58 (docs/transfer.md, "Frames
/// in many pieces"), every PSB and generated frame 1.
pub(super) const ONE_PIECE_SHARE: f64 = 0.9;

impl TransferRule {
    /// The rule `Auto` stands for on these meshes; any other rule is itself. Frames in one
    /// piece: `fmap`. In many pieces: `copy` when every frame marks its lenses (see-through
    /// regions shaped as lenses, `lens_faces`), whose per-face copy then keeps the lens borders that the seeds' segmentation
    /// blurs where a lens is welded to its rim; `aligned` otherwise (docs/transfer.md).
    pub fn resolve(self, templates: &[Template], target: &Segmenter) -> TransferRule {
        let one_piece = |s: &Segmenter| largest_piece_share(s) >= ONE_PIECE_SHARE;
        let marks_lenses = |s: &Segmenter| lens_faces(&s.mesh).contains(&true);
        let all = |test: &dyn Fn(&Segmenter) -> bool| test(target) && templates.iter().all(|t| test(t.segmenter));
        match self {
            TransferRule::Auto if all(&one_piece) => TransferRule::Fmap,
            TransferRule::Auto if all(&marks_lenses) => TransferRule::Copy,
            TransferRule::Auto => TransferRule::Aligned,
            rule => rule,
        }
    }
}

impl TransferRule {
    /// Whether the rule reads the spectra (the others align rigidly).
    pub fn needs_spectrum(self) -> bool {
        matches!(self, TransferRule::Fmap | TransferRule::Eigen | TransferRule::Auto)
    }
}

/// The share of the surface its largest connected piece holds.
fn largest_piece_share(s: &Segmenter) -> f64 {
    let mut area = vec![0.0; s.mesh.topology.components.max(1)];
    for (f, piece) in s.mesh.face_pieces().into_iter().enumerate() {
        area[piece] += s.areas[f];
    }
    area.iter().copied().fold(0.0, f64::max) / area.iter().sum::<f64>().max(f64::MIN_POSITIVE)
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
fn aligned_distribution(t: &Template, classes: usize, target: &Segmenter, target_lenses: &[bool], sim: &Similarity) -> DMatrix<f64> {
    let centroids = t.segmenter.mesh.welded.mesh.centroids();
    let (kind_s, kind_t) = (lens_faces(&t.segmenter.mesh), target_lenses);
    let split = kind_s.contains(&true) && kind_t.contains(&true);
    let lens_label = see_through_lens_labels(t.segmenter, t.labels, &kind_s, classes);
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
