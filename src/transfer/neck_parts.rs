use super::neck_cut::{neck_cut, NeckCut};
use super::neck_thickness::neck_thickness;
use crate::segment::{argmax, Segmenter};
use crate::spectral::SpectralError;
use nalgebra::DMatrix;

/// A template's label that is the neck between the two sides of the labels it joins, as a
/// bridge joins two rims: small, and lying across the narrowest cut of itself and them.
#[derive(Debug, Clone, PartialEq)]
pub struct NeckPart {
    pub label: u32,
    /// The labels it borders.
    pub joins: Vec<u32>,
    /// Its share of the area of itself and `joins`.
    pub share: f64,
}

/// A neck part holds at most this share of the region it joins (the PSB bridges: 0.01–0.05).
const MAX_NECK_SHARE: f64 = 0.1;
/// ... and at least this share of its area lies within twice its own share of the cut (a
/// bridge drawn off-centre: PSB 41's, 0.77 within its share).
const ACROSS_CUT: f64 = 0.8;

/// The neck parts among `labels` (#F welded faces of `s`, labels < `classes`).
pub fn neck_parts(s: &Segmenter, labels: &[u32], classes: usize) -> Vec<NeckPart> {
    let mut parts = Vec::new();
    let borders = label_borders(s, labels, classes);
    for (label, joins) in (0..classes as u32).zip(borders) {
        let region: Vec<bool> = labels.iter().map(|l| *l == label || joins.contains(l)).collect();
        let area = |f: &dyn Fn(usize) -> bool| (0..labels.len()).filter(|&i| f(i)).map(|i| s.areas[i]).sum::<f64>();
        let own = area(&|f| labels[f] == label);
        let share = own / area(&|f| region[f]).max(f64::MIN_POSITIVE);
        if joins.is_empty() || own <= 0.0 || share > MAX_NECK_SHARE {
            continue;
        }
        let Some(cut) = sweep(neck_cut(&s.mesh.welded.mesh, &s.graph, &s.areas, &region)) else { continue };
        let across: f64 = cut.faces.iter().zip(&cut.position)
            .filter(|&(&f, &x)| labels[f] == label && (x - cut.at).abs() <= 2.0 * share)
            .map(|(&f, _)| s.areas[f])
            .sum();
        if across >= ACROSS_CUT * own {
            parts.push(NeckPart { label, joins, share });
        }
    }
    parts
}

/// Per label < `classes`: the labels of the faces across an edge from its faces, ascending.
pub(super) fn label_borders(s: &Segmenter, labels: &[u32], classes: usize) -> Vec<Vec<u32>> {
    let mut borders = vec![Vec::new(); classes];
    for e in &s.graph.edges {
        let [a, b] = e.faces.map(|f| labels[f as usize]);
        if a != b && a.max(b) < classes as u32 {
            borders[a as usize].push(b);
            borders[b as usize].push(a);
        }
    }
    for joins in &mut borders {
        joins.sort_unstable();
        joins.dedup();
    }
    borders
}

/// One entry per label among several templates' neck parts: the joins of all, the mean share.
pub fn merge_neck_parts(per_template: &[Vec<NeckPart>]) -> Vec<NeckPart> {
    let mut merged: Vec<(NeckPart, Vec<f64>)> = Vec::new();
    for part in per_template.iter().flatten() {
        match merged.iter_mut().find(|(m, _)| m.label == part.label) {
            Some((m, shares)) => {
                shares.push(part.share);
                m.joins.extend(part.joins.iter().filter(|&&j| !m.joins.contains(&j)).collect::<Vec<_>>());
            }
            None => merged.push((part.clone(), vec![part.share])),
        }
    }
    merged.into_iter().map(|(mut m, shares)| { m.share = shares.iter().sum::<f64>() / shares.len() as f64; m.joins.sort_unstable(); m }).collect()
}

/// Moves each neck part of the carried label distribution `p` (#F×K over `target`'s welded
/// faces) onto the target's own neck: a band across the narrowest cut of the faces carried as
/// the part or its joins, as far as the neck stays thin front to back (`NeckCut::thin_span`:
/// up to halfway from its own thickness to its sides') or, on a front of even thickness,
/// narrow (`NeckCut::narrow_span`). It reaches at most three times the part's half-share of
/// area from the cut (a thin neck at least `THIN_REACH`) and no less than half of it. Point maps
/// place a part of a few percent of the surface poorly (docs/transfer.md, "The bridge"); the
/// neck itself is plain in the target's shape.
pub fn place_necks(target: &Segmenter, p: &mut DMatrix<f64>, parts: &[NeckPart]) {
    for part in parts {
        let labels = argmax(p);
        let region: Vec<bool> = labels.iter().map(|l| *l == part.label || part.joins.contains(l)).collect();
        let Some(cut) = sweep(neck_cut(&target.mesh.welded.mesh, &target.graph, &target.areas, &region)) else { continue };
        // The band runs while the target's neck stays thin (or narrow); the template's share
        // bounds it where the shape says too little. Its core is the part's for sure; its rim
        // is shared with the joins, so that the segmentation draws the part's ends.
        let reach = NECK_REACH * part.share / 2.0;
        let thickness = neck_thickness(&cut, &target.areas, &target.graph.centroids);
        let thin = cut.thin_span(&thickness, reach.max(THIN_REACH));
        let (lo, hi) = thin.unwrap_or_else(|| cut.narrow_span(NECK_GROWTH, reach));
        let (mid, half) = ((lo + hi) / 2.0, ((hi - lo) / 2.0).max(part.share / 4.0));
        let reach: Vec<f64> = cut.position.iter().map(|&x| (x - mid).abs() / half).collect();
        let band: Vec<bool> = reach.iter().map(|&r| r <= 1.0).collect();
        let outside: Vec<usize> = cut.faces.iter().zip(&band).filter(|&(_, &b)| !b).map(|(&f, _)| f).collect();
        let fallback = largest_join(target, &labels, &outside, &part.joins);
        for (&f, &r) in cut.faces.iter().zip(&reach) {
            if r <= 1.0 || labels[f] == part.label {
                give(p, f, part.label as usize, fallback as usize, if r <= CORE { 1.0 } else if r <= 1.0 { 0.5 } else { 0.0 });
            }
        }
    }
}

/// A cut, or none where the region has no neck or its Fiedler vector was not found: placing a
/// neck refines a transfer and never stops one.
fn sweep(cut: Result<Option<NeckCut>, SpectralError>) -> Option<NeckCut> {
    cut.ok().flatten()
}

/// Within this fraction of the band's half-width a face is the part's for sure.
const CORE: f64 = 0.75;
/// The neck's part reaches as far as its level sets stay this narrow relative to the cut ...
const NECK_GROWTH: f64 = 1.4;
/// ... and at most this many times the template's half-share from it ...
const NECK_REACH: f64 = 3.0;
/// ... or, as far as it stays thin, at least this share of the area from it.
const THIN_REACH: f64 = 0.05;

/// Sets face f's probability of `label` to `weight`, the rest in proportion to the other labels
/// it had (all to `fallback` if it had none).
pub(super) fn give(p: &mut DMatrix<f64>, f: usize, label: usize, fallback: usize, weight: f64) {
    let mut row = p.row_mut(f);
    row[label] = 0.0;
    let rest = row.sum();
    if rest > 0.0 {
        row.scale_mut((1.0 - weight) / rest);
    } else {
        row[fallback] = 1.0 - weight;
    }
    row[label] = weight;
}

/// The join label holding most area among `faces`.
pub(super) fn largest_join(target: &Segmenter, labels: &[u32], faces: &[usize], joins: &[u32]) -> u32 {
    let area = |j: u32| faces.iter().filter(|&&f| labels[f] == j).map(|&f| target.areas[f]).sum::<f64>();
    joins.iter().copied().max_by(|&a, &b| area(a).total_cmp(&area(b))).unwrap_or(0)
}
