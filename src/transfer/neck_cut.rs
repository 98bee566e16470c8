use crate::mesh::TriMesh;
use crate::segment::{label_regions, FaceGraph};
use crate::spectral::{fiedler, SpectralError};

/// A region of faces ordered along its Fiedler vector, and where that order crosses the
/// region's narrowest neck.
#[derive(Debug, Clone)]
pub struct NeckCut {
    /// The region's faces (of its largest piece), in Fiedler order.
    pub faces: Vec<usize>,
    /// Per entry of `faces`: the share of the piece's area up to its middle, in [0, 1].
    pub position: Vec<f64>,
    /// The share of the area on the first side of the cut.
    pub at: f64,
    /// Per entry of `faces`: the length of the level set just after it.
    pub length: Vec<f64>,
    /// The entry the cut follows.
    pub index: usize,
}

/// Each side of a neck holds at least this share of the region: a cut beside an end is no neck.
const SIDE_SHARE: f64 = 0.2;
/// The region's largest piece must hold this share of its area for one sweep to cover it.
const PIECE_SHARE: f64 = 0.9;

/// The narrowest balanced cut of the faces marked in `region` (#F) of `mesh`, over the face
/// graph's edge lengths and #F `areas`: among the level sets of the Fiedler vector, the one of
/// least length / √(smaller side's area). `None` when the region is not one piece or is too
/// small to sweep.
pub fn neck_cut(mesh: &TriMesh, graph: &FaceGraph, areas: &[f64], region: &[bool]) -> Result<Option<NeckCut>, SpectralError> {
    let Some(faces) = largest_piece(graph, areas, region) else { return Ok(None) };
    let values = face_values(mesh, &faces)?;
    let mut order: Vec<usize> = (0..faces.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let mut rank = vec![usize::MAX; areas.len()];
    for (r, &i) in order.iter().enumerate() {
        rank[faces[i]] = r;
    }
    let faces: Vec<usize> = order.iter().map(|&i| faces[i]).collect();
    let total: f64 = faces.iter().map(|&f| areas[f]).sum();
    let mut below = 0.0;
    let mut position = Vec::with_capacity(faces.len());
    let mut side = Vec::with_capacity(faces.len());
    for &f in &faces {
        position.push((below + areas[f] / 2.0) / total);
        below += areas[f];
        side.push(below / total);
    }
    let cut = cut_lengths(graph, &rank, faces.len());
    let best = (0..faces.len())
        .filter(|&r| side[r].min(1.0 - side[r]) >= SIDE_SHARE)
        .min_by(|&a, &b| price(cut[a], side[a], total).total_cmp(&price(cut[b], side[b], total)));
    Ok(best.map(|r| NeckCut { faces, position, at: side[r], length: cut, index: r }))
}

/// Level-set lengths are averaged over this share of the area either side, against the
/// tessellation's noise.
const SMOOTHING: f64 = 0.003;
/// The thickness of a neck's sides is this percentile of theirs ...
const SIDE_PERCENTILE: f64 = 0.9;
/// ... a bridge ends this far up the rise from the neck's thickness to theirs ...
const RISE: f64 = 0.5;
/// ... and there is no rise to follow below this ratio (the PSB fronts: 1.12 to 2.05).
const LEAST_RISE: f64 = 1.05;
/// ... or, as a share of the cut's length, below this (the PSB fronts: 0.029 to 0.19).
const LEAST_RISE_OF_CUT: f64 = 0.01;

impl NeckCut {
    /// The positions (lo, hi) between which the neck stays narrow: the level sets either side
    /// of the cut no longer than `growth` × the cut's (averaged), and within `reach` of it.
    pub fn narrow_span(&self, growth: f64, reach: f64) -> (f64, f64) {
        let smooth = self.smoothed_lengths(SMOOTHING);
        let limit = growth * smooth[self.index];
        let inside = |i: usize| smooth[i] <= limit && (self.position[i] - self.at).abs() <= reach;
        let (mut lo, mut hi) = (self.index, self.index);
        while lo > 0 && inside(lo - 1) {
            lo -= 1;
        }
        while hi + 1 < smooth.len() && inside(hi + 1) {
            hi += 1;
        }
        (self.position[lo], self.position[hi])
    }

    /// The positions (lo, hi) either side of the cut where `thickness` (per entry of `faces`)
    /// has risen halfway from the neck's own (its least within `SMOOTHING` of the cut) to the
    /// side's (the `SIDE_PERCENTILE` of the entries within `reach`), or at `reach` if it has
    /// not by then. `None` when a side rises
    /// by less than `LEAST_RISE`, as on a front cut from a sheet of even thickness, or by less
    /// than `LEAST_RISE_OF_CUT` of the cut's length, as on a sheet with no thickness at all.
    pub fn thin_span(&self, thickness: &[f64], reach: f64) -> Option<(f64, f64)> {
        let offset = |i: usize| self.position[i] - self.at;
        let least = LEAST_RISE_OF_CUT * self.smoothed_lengths(SMOOTHING)[self.index];
        let neck = (0..self.faces.len()).filter(|&i| offset(i).abs() <= SMOOTHING).map(|i| thickness[i]).fold(f64::INFINITY, f64::min);
        // Positions ascend, so each side's entries, nearest the cut first, are a run of them.
        let within = |i: &usize| offset(*i).abs() <= reach;
        let before: Vec<usize> = (0..self.position.partition_point(|&x| x < self.at)).rev().take_while(within).collect();
        let after: Vec<usize> = (self.position.partition_point(|&x| x <= self.at)..self.faces.len()).take_while(within).collect();
        let end = |entries: &[usize]| {
            let mut values: Vec<f64> = entries.iter().map(|&i| thickness[i]).collect();
            values.sort_by(f64::total_cmp);
            let rim = *values.get((SIDE_PERCENTILE * (values.len() as f64 - 1.0)) as usize)?;
            let limit = neck + RISE * (rim - neck);
            (rim >= LEAST_RISE * neck && rim - neck >= least).then(|| {
                let last = *entries.last().expect("a side with a percentile has entries");
                self.position[entries.iter().copied().find(|&i| thickness[i] >= limit).unwrap_or(last)]
            })
        };
        Some((end(&before)?, end(&after)?))
    }

    /// `length` averaged over the entries within `share` of the area of each.
    pub fn smoothed_lengths(&self, share: f64) -> Vec<f64> {
        let sums: Vec<f64> = std::iter::once(0.0).chain(self.length.iter().scan(0.0, |s, l| { *s += l; Some(*s) })).collect();
        let (mut lo, mut hi) = (0, 0);
        (0..self.length.len())
            .map(|i| {
                while self.position[lo] < self.position[i] - share {
                    lo += 1;
                }
                while hi < self.length.len() && self.position[hi] <= self.position[i] + share {
                    hi += 1;
                }
                (sums[hi] - sums[lo]) / (hi - lo) as f64
            })
            .collect()
    }
}

fn price(length: f64, side: f64, total: f64) -> f64 {
    length / (side.min(1.0 - side) * total).sqrt()
}

/// The faces of the region's largest connected piece, if it holds `PIECE_SHARE` of its area.
fn largest_piece(graph: &FaceGraph, areas: &[f64], region: &[bool]) -> Option<Vec<usize>> {
    let inside: Vec<u32> = region.iter().map(|&r| r as u32).collect();
    let (piece, count) = label_regions(graph, &inside);
    let mut area = vec![0.0; count];
    for f in (0..region.len()).filter(|&f| region[f]) {
        area[piece[f] as usize] += areas[f];
    }
    let largest = (0..count).max_by(|&a, &b| area[a].total_cmp(&area[b]))?;
    let members: Vec<usize> = (0..region.len()).filter(|&f| region[f] && piece[f] as usize == largest).collect();
    (members.len() >= 3 && area[largest] >= PIECE_SHARE * area.iter().sum::<f64>()).then_some(members)
}

/// Per face of `faces`: the mean Fiedler value of its corners, on the sub-mesh they make.
fn face_values(mesh: &TriMesh, faces: &[usize]) -> Result<Vec<f64>, SpectralError> {
    let mut index = vec![u32::MAX; mesh.positions.len()];
    let mut sub = TriMesh::default();
    for &f in faces {
        let face = mesh.faces[f].map(|v| {
            if index[v as usize] == u32::MAX {
                index[v as usize] = sub.positions.len() as u32;
                sub.positions.push(mesh.positions[v as usize]);
            }
            index[v as usize]
        });
        sub.faces.push(face);
    }
    let phi = fiedler(&sub)?;
    Ok(sub.faces.iter().map(|t| t.iter().map(|&v| phi[v as usize]).sum::<f64>() / 3.0).collect())
}

/// Per rank r: the length of the graph's edges between the region's faces of rank ≤ r and
/// those of rank > r (`rank[f]` = `usize::MAX` outside the region).
fn cut_lengths(graph: &FaceGraph, rank: &[usize], count: usize) -> Vec<f64> {
    let mut step = vec![0.0; count + 1];
    for e in &graph.edges {
        let (a, b) = (rank[e.faces[0] as usize], rank[e.faces[1] as usize]);
        if a != usize::MAX && b != usize::MAX && a != b {
            step[a.min(b)] += e.length;
            step[a.max(b)] -= e.length;
        }
    }
    step.iter().scan(0.0, |sum, s| { *sum += s; Some(*sum) }).take(count).collect()
}
