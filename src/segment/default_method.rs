use super::{argmax, core_steps, keep_lens_labels_on_lenses, label_part_fragments, label_unreached};
use super::{merge_seedless_regions, nearest_seed_cores, outside_border_band, random_walk, shorten_borders, with_mirrored_seeds};
use super::{PieceStructure, Reflection, SegmentError, Segmenter};
use crate::mesh::mirror_pieces;

/// λ of the graph cut, the price of border length: the best at 3 seeds per part
/// (docs/segmentation.md, "The constants' own measurements").
const BORDER_COST: f64 = 0.25;
/// Half-width of the band around the first borders that is walked and cut again, as a share of
/// √(surface area): wide enough to let a border move to its crease, narrow enough to keep what
/// the first pass settled (docs/segmentation.md, "The constants' own measurements").
const SECOND_BAND: f64 = 0.03;

/// The default method, stage by stage (each but the walk and cut can be switched off in
/// `Segmenter::stages`, for the ablations of docs/segmentation.md):
///
/// | stage | what it does |
/// |---|---|
/// | mirrored seeds | each seed's mirror image on a piece no seed is on |
/// | cores | the faces clearly nearest each label's seeds join them |
/// | walk and cut | a crease-aware walk, lens labels kept on lenses, unreached pieces labelled, borders shortened, seedless islands merged |
/// | second band | walk and cut again across a band around those borders |
/// | part fragments | a part's unseeded fragments take the label of its seeded ones |
impl Segmenter {
    pub(super) fn walk_and_shorten(&self, seeds: &[(usize, u32)], classes: usize) -> Result<Vec<u32>, SegmentError> {
        let seeds = &self.with_mirrored_seeds(seeds);
        let cores = if self.stages.cores {
            let steps = self.core_steps.get_or_init(|| core_steps(&self.graph, &self.areas));
            nearest_seed_cores(&self.graph, steps, &self.areas, seeds, classes)
        } else {
            seeds.to_vec()
        };
        let mut labels = self.shorten_from_cores(&cores, seeds, classes, true)?;
        self.keep_to_parts(seeds, &mut labels);
        Ok(labels)
    }

    /// A part's unseeded fragments take its seeded fragments' label (`labels` #F changed in
    /// place), if that stage is on.
    pub(super) fn keep_to_parts(&self, seeds: &[(usize, u32)], labels: &mut [u32]) {
        if self.stages.part_fragments {
            label_part_fragments(&self.graph, &self.parts, &self.areas, seeds, labels);
        }
    }

    /// `seeds` and their mirror images on the pieces no seed is on (`with_mirrored_seeds`); a
    /// frame in one piece has none.
    pub(super) fn with_mirrored_seeds(&self, seeds: &[(usize, u32)]) -> Vec<(usize, u32)> {
        if self.mesh.topology.components < 2 || !self.stages.mirrored_seeds {
            return seeds.to_vec();
        }
        let reflection = self.reflection.get_or_init(|| Reflection::new(&self.mesh.welded.mesh, &self.areas));
        with_mirrored_seeds(reflection, &self.graph.centroids, &self.mesh.face_pieces(), seeds)
    }

    /// The default method from `cores` on: walk and cut, then again across the border band.
    /// `lens_kinds`: whether `seeds` tell lens labels from the others.
    pub(super) fn shorten_from_cores(&self, cores: &[(usize, u32)], seeds: &[(usize, u32)], classes: usize, lens_kinds: bool) -> Result<Vec<u32>, SegmentError> {
        let kinds = lens_kinds.then_some(seeds);
        let first = self.walk_and_cut(cores, kinds, classes)?;
        if !self.stages.second_band {
            return Ok(first);
        }
        // The first walk starts from small cores and leans towards the larger ones; from
        // everything the first labels settled, the walk across a border band is even-handed.
        let mut settled = outside_border_band(&self.graph, self.surface_steps(), &first, SECOND_BAND * self.areas.iter().sum::<f64>().sqrt());
        settled.extend_from_slice(seeds);
        self.walk_and_cut(&settled, kinds, classes)
    }

    /// Labels (#F): a crease-aware walk from `fixed` (face, label), lens labels kept on lenses
    /// where `kinds` (the seeds) tell them apart, unreached faces labelled, borders made short
    /// by the graph cut (`fixed` faces keep their label), seedless islands merged.
    pub(super) fn walk_and_cut(&self, fixed: &[(usize, u32)], kinds: Option<&[(usize, u32)]>, classes: usize) -> Result<Vec<u32>, SegmentError> {
        let mut p = random_walk(&self.graph, fixed, classes)?;
        let lenses_apart = match kinds {
            Some(seeds) if self.stages.lens_kinds => keep_lens_labels_on_lenses(&mut p, self.lenses(), seeds),
            _ => false,
        };
        let mirrors = || self.mirrors.get_or_init(|| mirror_pieces(&self.mesh, &self.areas)).clone();
        label_unreached(&mut p, &self.graph, &self.areas, || PieceStructure { pieces: self.mesh.face_pieces(), mirrors: mirrors(), lenses: self.lenses().to_vec(), lenses_apart });
        let mut labels = argmax(&p);
        shorten_borders(&self.graph, &self.areas, &p, fixed, BORDER_COST, &mut labels);
        if self.stages.merge_seedless {
            merge_seedless_regions(&self.graph, &mut labels, fixed);
        }
        Ok(labels)
    }
}
