/// The default method's optional stages, each switchable for the ablations that decide
/// whether it earns its place (docs/segmentation.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stages {
    /// Seeds mirrored onto pieces no seed is on (`with_mirrored_seeds`).
    pub mirrored_seeds: bool,
    /// Seeds grown over the faces clearly nearest them (`nearest_seed_cores`).
    pub cores: bool,
    /// Lens labels kept on lenses, the others off them (`keep_lens_labels_on_lenses`).
    pub lens_kinds: bool,
    /// Walk and cut again across a band around the first borders.
    pub second_band: bool,
    /// Seedless islands merged into their neighbours (`merge_seedless_regions`).
    pub merge_seedless: bool,
    /// A part's unseeded fragments take its seeded fragments' label (`label_part_fragments`).
    pub part_fragments: bool,
}

impl Stages {
    pub const ALL: Stages = Stages { mirrored_seeds: true, cores: true, second_band: true, lens_kinds: true, merge_seedless: true, part_fragments: true };

    /// Every stage but those named in `names` (comma-separated).
    pub fn without(names: &str) -> Result<Stages, String> {
        let mut s = Stages::ALL;
        for name in names.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            let flag = match name {
                "mirrored-seeds" => &mut s.mirrored_seeds,
                "cores" => &mut s.cores,
                "second-band" => &mut s.second_band,
                "lens-kinds" => &mut s.lens_kinds,
                "merge-seedless" => &mut s.merge_seedless,
                "part-fragments" => &mut s.part_fragments,
                other => return Err(format!("no stage '{other}'")),
            };
            *flag = false;
        }
        Ok(s)
    }
}
