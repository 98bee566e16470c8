use super::{part_label_regions, FaceGraph};

/// Keeps a part seeded with one label for that label: when every seed in a part carries the same
/// label (a lens seeded only as lens), a region of another label inside it that holds no seed and
/// borders another part in `graph` — reached across the part's border — takes the part's label.
/// The walk from a front's seeds on the border otherwise crosses a weak crease into its lens.
/// `part`: #F welded faces' part; `seeds`: (face, label); `labels`: #F, changed in place.
pub fn keep_parts_to_their_label(graph: &FaceGraph, part: &[u32], seeds: &[(usize, u32)], labels: &mut [u32]) {
    let parts = part.iter().map(|&p| p as usize + 1).max().unwrap_or(0);
    // Per part: its seeds' one label, or None (no seed, or seeds of two labels).
    let mut owner: Vec<Option<Option<u32>>> = vec![None; parts];
    for &(f, l) in seeds {
        let o = &mut owner[part[f] as usize];
        *o = match *o {
            None => Some(Some(l)),
            Some(Some(m)) if m == l => Some(Some(l)),
            _ => Some(None),
        };
    }
    let (members, region) = part_label_regions(graph, part, labels);
    let mut seeded = vec![false; members.len()];
    seeds.iter().for_each(|&(f, _)| seeded[region[f] as usize] = true);
    for (r, faces) in members.into_iter().enumerate() {
        let p = part[faces[0]];
        let Some(Some(l)) = owner[p as usize] else { continue };
        let crosses = || faces.iter().any(|&f| graph.neighbours[f].iter().any(|&(g, _)| part[g as usize] != p));
        if labels[faces[0]] != l && !seeded[r] && crosses() {
            faces.iter().for_each(|&f| labels[f] = l);
        }
    }
}
