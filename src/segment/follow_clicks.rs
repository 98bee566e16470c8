use super::{clicked_regions, core_steps, plain_cores, Method, SegmentError, Segmenter};

/// How labels follow a click (docs/segmentation.md, "Every click helps", for what each value
/// was measured on).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FollowTuning {
    /// How far a click reaches, as a multiple of its distance from its region's rim.
    pub reach: f64,
    /// Half-width of the band around the contested faces whose labels may move too, as a
    /// share of √(surface area).
    pub band: f64,
}

impl Default for FollowTuning {
    /// Reach 2 (1.5 / 2.5 / 3 measured beside it), band 0.03 (0.015 and 0.05 alike).
    fn default() -> Self {
        FollowTuning { reach: 2.0, band: 0.03 }
    }
}

impl Segmenter {
    /// Labels (#F welded faces) after the user's seeds changed from `before` to `seeds` (welded
    /// face, label), `labels` (#F) being the ones on screen, which the user has seen: only the
    /// faces the change contests (`clicked_regions`) and the band around them are decided
    /// again, with the pieces no seed is on; everything else keeps its label. Inside, the
    /// seeds compete with the labels around as the default method's walk and cut decide
    /// (cores from the seeds and the kept faces at the rim, without the spread of a label's
    /// seeds, so a click far from its label's others does not reach over the frame). Another
    /// method, or no labels yet, segments from scratch.
    pub fn follow_clicks(&self, labels: &[u32], before: &[(usize, u32)], seeds: &[(usize, u32)], classes: usize, method: Method) -> Result<Vec<u32>, SegmentError> {
        if labels.len() != self.areas.len() || before.is_empty() || method != Method::Default || seeds.is_empty() || classes < 2 {
            return self.segment(seeds, classes, method);
        }
        let (before, seeds) = (self.with_mirrored_seeds(before), self.with_mirrored_seeds(seeds));
        let band = self.follow.band * self.areas.iter().sum::<f64>().sqrt();
        let clicked = clicked_regions(&self.graph, self.surface_steps(), labels, &before, &seeds, self.follow.reach, band);
        if !clicked.open.contains(&true) {
            return Ok(labels.to_vec());
        }
        let open = self.with_unseeded_pieces(clicked.open, &seeds);
        let kept: Vec<(usize, u32)> = (0..labels.len()).filter(|&f| !open[f]).map(|f| (f, labels[f])).collect();
        let rim = kept.iter().copied().filter(|&(f, _)| self.graph.neighbours[f].iter().any(|&(g, _)| open[g as usize]));
        let mut sources: Vec<(usize, u32)> = seeds.iter().copied().filter(|s| open[s.0]).collect();
        sources.extend(rim);
        let mut search = open.clone();
        sources.iter().for_each(|s| search[s.0] = true);
        let steps = self.core_steps.get_or_init(|| core_steps(&self.graph, &self.areas));
        let mut fixed = kept;
        fixed.extend(plain_cores(steps, &sources, classes, &search, &clicked.contested));
        fixed.extend(seeds.iter().filter(|s| open[s.0]));
        let mut out = self.walk_and_cut(&fixed, Some(&seeds), classes)?;
        let mut parted = out.clone();
        self.keep_to_parts(&seeds, &mut parted);
        (0..out.len()).filter(|&f| open[f]).for_each(|f| out[f] = parted[f]);
        Ok(out)
    }

    /// `open` (#F flags) with every face of a piece that holds none of `seeds`: such a piece
    /// took its label from its neighbours, and takes it again from what they are now.
    fn with_unseeded_pieces(&self, mut open: Vec<bool>, seeds: &[(usize, u32)]) -> Vec<bool> {
        let pieces = self.mesh.face_pieces();
        let mut seeded = vec![false; self.mesh.topology.components];
        seeds.iter().for_each(|s| seeded[pieces[s.0]] = true);
        (0..open.len()).filter(|&f| !seeded[pieces[f]]).for_each(|f| open[f] = true);
        open
    }
}
