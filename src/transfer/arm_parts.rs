use super::neck_cut::{neck_cut, NeckCut};
use super::neck_parts::{give, label_borders, largest_join};
use crate::mesh::{BoundingBox, PointIndex};
use crate::segment::{argmax, label_regions, Segmenter};
use nalgebra::DMatrix;

/// A template's label whose every region is an arm, as a temple is: narrow all along, and
/// joined at one end to a far wider part (`joins`), where a person draws its end.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmPart {
    pub label: u32,
    /// The labels it borders.
    pub joins: Vec<u32>,
}

/// A region below this share of the surface is no arm (speckle, a broken tip).
const MIN_ARM_SHARE: f64 = 0.01;
/// The sweep runs over the arm and its joins' faces within this share of the frame's diagonal
/// of its border: far enough to cover the part of an arm a map carried as its join.
const JOIN_REACH: f64 = 0.15;
/// An arm's joins are at least this many times wider (median level-set lengths).
const WIDER: f64 = 2.0;
/// At most this share of an arm's faces on its joins' border lies past its middle.
const ONE_END: f64 = 0.1;
/// Level-set lengths are averaged over this share of the sweep's area (the PSB temples' lengths
/// ripple with the tessellation).
pub(super) const SMOOTHING: f64 = 0.01;

/// The arm parts among `labels` (#F welded faces of `s`, labels < `classes`).
pub fn arm_parts(s: &Segmenter, labels: &[u32], classes: usize) -> Vec<ArmPart> {
    (0..classes as u32)
        .zip(label_borders(s, labels, classes))
        .filter_map(|(label, joins)| {
            let sweeps: Vec<_> = arm_regions(s, labels, label).iter().map(|r| arm_sweep(s, labels, r, &joins)).collect();
            let arm = !joins.is_empty() && !sweeps.is_empty() && sweeps.iter().all(|w| w.as_ref().is_some_and(ArmSweep::is_arm));
            arm.then_some(ArmPart { label, joins })
        })
        .collect()
}

/// The labels that are arms in every template, with the joins of all.
pub fn merge_arm_parts(per_template: &[Vec<ArmPart>]) -> Vec<ArmPart> {
    let Some((first, rest)) = per_template.split_first() else { return Vec::new() };
    first
        .iter()
        .filter_map(|part| {
            let mut joins = part.joins.clone();
            for other in rest {
                joins.extend(other.iter().find(|o| o.label == part.label)?.joins.iter().copied());
            }
            joins.sort_unstable();
            joins.dedup();
            Some(ArmPart { label: part.label, joins })
        })
        .collect()
}

/// Where an arm's carried end lies is where a point map slides most: each region of an arm
/// label in the carried distribution `p` (#F×K over `target`'s welded faces) is made to end
/// where the target's own arm widens. From its middle towards the join, its faces are the
/// arm's for sure while the level sets stay within `KNEE` × its width; up to `WIDE` × the
/// carried labels are kept (a person's end lies there, 1.1–3 × on the PSB frames); beyond,
/// the arm's faces go to the join.
pub fn place_arms(target: &Segmenter, p: &mut DMatrix<f64>, parts: &[ArmPart]) {
    for part in parts {
        let labels = argmax(p);
        for region in arm_regions(target, &labels, part.label) {
            // A region carried as the arm that is not narrow (a patch on a lens) is left as
            // carried. Where it borders its joins is no test here: islands of the join inside
            // a carried arm border it everywhere.
            let Some(sweep) = arm_sweep(target, &labels, &region, &part.joins).filter(ArmSweep::is_narrow) else { continue };
            let fallback = largest_join(target, &labels, &sweep.cut.faces, &part.joins);
            for (&f, reach) in sweep.cut.faces.iter().zip(sweep.reaches()) {
                match reach {
                    Reach::Arm => give(p, f, part.label as usize, fallback as usize, 1.0),
                    Reach::Join if labels[f] == part.label => give(p, f, part.label as usize, fallback as usize, 0.0),
                    _ => {}
                }
            }
        }
    }
}

/// Within this many times an arm's width its faces are the arm's for sure ...
const KNEE: f64 = 1.5;
/// ... and beyond this many times, the join's.
const WIDE: f64 = 3.0;

/// Where a face of a sweep lies along the arm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Reach {
    Arm,
    /// Between the knee and the wide part: the carried labels stand.
    Knee,
    Join,
}

/// An arm region and the join faces near it, ordered along their Fiedler vector.
pub(super) struct ArmSweep {
    cut: NeckCut,
    /// Per entry of the cut's faces: the smoothed level-set length.
    smooth: Vec<f64>,
    /// Whether the arm lies at the high end of the order.
    pub(super) arm_high: bool,
    /// The arm's middle: its median position.
    middle: f64,
    /// The median smoothed length over the arm's outer half, and over the join faces.
    width: f64,
    joins_width: f64,
    /// The share of the arm's faces on its joins' border that lie past its middle: an arm is
    /// joined at one end, a bridge between two rims at both.
    border_past_middle: f64,
}

impl ArmSweep {
    /// An arm at one end of `cut` (high or low), with its `middle` position, its `width` and
    /// its joins' (median smoothed level-set lengths, `smooth` per entry of the cut's faces).
    pub(super) fn along(cut: NeckCut, smooth: Vec<f64>, arm_high: bool, middle: f64, width: f64, joins_width: f64) -> ArmSweep {
        ArmSweep { cut, smooth, arm_high, middle, width, joins_width, border_past_middle: 0.0 }
    }

    /// Narrow against its joins, and joined to them at one end: a template's arm.
    fn is_arm(&self) -> bool {
        self.is_narrow() && self.border_past_middle <= ONE_END
    }

    fn is_narrow(&self) -> bool {
        self.joins_width >= WIDER * self.width
    }

    /// Per entry of the cut's faces: where it lies, walking from the arm's middle to the join.
    pub(super) fn reaches(&self) -> Vec<Reach> {
        let n = self.smooth.len();
        let mut reaches = vec![Reach::Join; n];
        let order: Vec<usize> = if self.arm_high { (0..n).rev().collect() } else { (0..n).collect() };
        let mut reach = Reach::Arm;
        for i in order {
            let outer = outer_side(self.cut.position[i], self.middle, self.arm_high);
            let ratio = self.smooth[i] / self.width;
            if !outer && reach != Reach::Join && ratio > KNEE {
                reach = if ratio > WIDE { Reach::Join } else { Reach::Knee };
            }
            reaches[i] = reach;
        }
        reaches
    }
}

/// The sweep of `region` (#F) with the faces of `joins` within `JOIN_REACH` of its border.
fn arm_sweep(s: &Segmenter, labels: &[u32], region: &[bool], joins: &[u32]) -> Option<ArmSweep> {
    let selected = with_joins_near(s, labels, region, joins)?;
    let cut = neck_cut(&s.mesh.welded.mesh, &s.graph, &s.areas, &selected).ok().flatten()?;
    let smooth = cut.smoothed_lengths(SMOOTHING);
    let middle = median(cut.faces.iter().zip(&cut.position).filter(|&(&f, _)| region[f]).map(|(_, &x)| x).collect())?;
    let arm_high = middle >= 0.5;
    let outer = |x: f64| outer_side(x, middle, arm_high);
    let entries = |keep: &dyn Fn(usize, f64) -> bool| -> Vec<usize> { (0..smooth.len()).filter(|&i| keep(cut.faces[i], cut.position[i])).collect() };
    let width = median(entries(&|f, x| region[f] && outer(x)).iter().map(|&i| smooth[i]).collect())?;
    let joins_width = median(entries(&|f, _| !region[f]).iter().map(|&i| smooth[i]).collect())?;
    let on_border = |f: usize| region[f] && s.graph.neighbours[f].iter().any(|&(g, _)| !region[g as usize] && joins.contains(&labels[g as usize]));
    let border = entries(&|f, _| on_border(f));
    let border_past_middle = border.iter().filter(|&&i| outer(cut.position[i])).count() as f64 / border.len().max(1) as f64;
    (width > 0.0).then_some(ArmSweep { cut, smooth, arm_high, middle, width, joins_width, border_past_middle })
}

/// `region` (#F marks) and the faces of `joins` within `JOIN_REACH` of its border.
fn with_joins_near(s: &Segmenter, labels: &[u32], region: &[bool], joins: &[u32]) -> Option<Vec<bool>> {
    let centroids = &s.graph.centroids;
    let border: Vec<[f64; 3]> = (0..region.len())
        .filter(|&f| region[f] && s.graph.neighbours[f].iter().any(|&(g, _)| !region[g as usize]))
        .map(|f| centroids[f])
        .collect();
    if border.is_empty() {
        return None;
    }
    let reach = JOIN_REACH * BoundingBox::of(&s.mesh.welded.mesh.positions)?.diagonal();
    let tree = PointIndex::new(&border);
    Some((0..region.len()).map(|f| region[f] || (joins.contains(&labels[f]) && tree.any_within(centroids[f], reach))).collect())
}

/// Each connected region of `label` holding at least `MIN_ARM_SHARE` of the surface, as #F marks.
fn arm_regions(s: &Segmenter, labels: &[u32], label: u32) -> Vec<Vec<bool>> {
    let (region, count) = label_regions(&s.graph, labels);
    let mut area = vec![0.0; count];
    for (f, &r) in region.iter().enumerate() {
        if labels[f] == label {
            area[r as usize] += s.areas[f];
        }
    }
    let total: f64 = s.areas.iter().sum();
    (0..count as u32)
        .filter(|&r| area[r as usize] >= MIN_ARM_SHARE * total)
        .map(|r| region.iter().map(|&q| q == r).collect())
        .collect()
}

/// Whether sweep position `x` lies on the arm's outer side of its `middle` (towards its tip).
fn outer_side(x: f64, middle: f64, arm_high: bool) -> bool {
    if arm_high { x >= middle } else { x <= middle }
}

pub(super) fn median(mut values: Vec<f64>) -> Option<f64> {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied()
}
