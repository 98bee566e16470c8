use super::carry_part::aligned_distribution;
use super::{carry_part, copied_template, CarriedPart, Similarity, drawn_labels, drop_small_piece_labels, small_piece_labels, fuse_label_sums, place_frame_arms, arm_parts, arm_pieces, temple_piece_labels, merge_arm_parts, place_arms, whole_lenses, whole_pieces, carried_seeds, merge_neck_parts, merge_stray_regions, one_region_labels, small_parts_of_pieces, symmetric_labels, whole_piece_labels, clear_whole_piece_labels, neck_parts, place_necks, transfer_confidence, unmatched_pieces, TransferRule};
use crate::mesh::mirror_pieces;
use crate::evaluate::simulate_seeds;
use crate::segment::{argmax, Method, SegmentError, Segmenter};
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
    let start = Instant::now();
    let rule = rule.resolve(templates, target);
    let n = templates.len();
    let carried = carry_part(templates, 0, classes, target, rule, &mut |i| progress(i, n))?;
    let carrying = start.elapsed().as_secs_f64();
    let mut out = transfer_labels_carried(templates, classes, target, carried)?;
    out.timings.carry += carrying;
    Ok(out)
}

/// Labels for `target` from what all of `templates` carried onto it (`carried`: `carry_part`'s
/// parts joined, covering the library), fused per face as `transfer_labels` does.
pub fn transfer_labels_carried(templates: &[Template], classes: usize, target: &Segmenter, carried: CarriedPart) -> Result<Transferred, SegmentError> {
    if templates.is_empty() {
        return Err(SegmentError::NoTemplates);
    }
    if carried.templates != (0..templates.len()) || carried.sums.shape() != (target.areas.len(), classes) {
        return Err(SegmentError::CarriedPart { carried: carried.templates, templates: templates.len() });
    }
    let CarriedPart { rule, sums: mut p, seeds: carried, .. } = carried;
    let start = Instant::now();
    if rule == TransferRule::Fmap {
        if let Some((i, sim)) = copied_template(templates, target) {
            return Ok(copied_labels(&templates[i], classes, target, &sim, start));
        }
    }
    fuse_label_sums(&mut p, &drawn_labels(templates.iter().map(|t| t.labels), classes), templates.len());
    // The rigid rules' lenses and pieces, each made one part (`whole_lenses`, `whole_pieces`).
    let rigid = matches!(rule, TransferRule::Aligned | TransferRule::Copy);
    let lenses = if rigid { target.lenses().to_vec() } else { Vec::new() };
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
        let unmatched = unmatched_pieces(templates, classes, target, &lenses, &labels);
        let piece = target.mesh.face_pieces();
        confidence.iter_mut().enumerate().filter(|&(f, _)| unmatched[piece[f]]).for_each(|(_, c)| *c = c.min(UNMATCHED_CONFIDENCE));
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

/// The confidence at most of a piece unlike any the templates draw as its label
/// (`unmatched_pieces`).
const UNMATCHED_CONFIDENCE: f64 = 0.4;

/// A frame is one piece for the spectrum when its largest connected piece holds this share of
/// its area: the shared real frames' largest pieces hold 0.27–0.58 (docs/transfer.md, "Frames
/// in many pieces"), every PSB and generated frame 1.
pub(super) const ONE_PIECE_SHARE: f64 = 0.9;

/// `target` labelled as the copy it is of `template` (`copied_template`, `sim` the fit of the
/// one onto the other): each face takes the label of the template's face it lies on, with the
/// seeds a careful user would place on them, for a correction to segment from.
fn copied_labels(template: &Template, classes: usize, target: &Segmenter, sim: &Similarity, start: Instant) -> Transferred {
    let p = aligned_distribution(template, classes, target, &[], sim);
    let labels = argmax(&p);
    let (per_label, on_border) = COPY_SEEDS;
    let seeds = simulate_seeds(&target.mesh.welded.mesh, &target.graph, &labels, per_label, on_border);
    let carry = start.elapsed().as_secs_f64();
    let confidence = transfer_confidence(&target.graph, target.surface_steps(), &target.areas, &[], &p, &labels);
    let timings = TransferTimings { carry, segment: 0.0, confidence: start.elapsed().as_secs_f64() - carry };
    Transferred { labels, confidence, seeds, timings, rule: TransferRule::Copy }
}

impl TransferRule {
    /// The rule `Auto` stands for on these meshes; any other rule is itself. Frames in one
    /// piece: `fmap`. In many pieces: `copy` when every frame marks its lenses (see-through
    /// regions shaped as lenses, `lens_faces`), whose per-face copy then keeps the lens borders that the seeds' segmentation
    /// blurs where a lens is welded to its rim; `aligned` otherwise (docs/transfer.md).
    pub fn resolve(self, templates: &[Template], target: &Segmenter) -> TransferRule {
        let one_piece = |s: &Segmenter| largest_piece_share(s) >= ONE_PIECE_SHARE;
        let marks_lenses = |s: &Segmenter| s.lenses().contains(&true);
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
