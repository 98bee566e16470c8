/// How far a user's seed overrules carried seeds of another label, as a share of √(surface
/// area): a click clears the wrong region around it but not the next part (docs/transfer.md,
/// "Corrections").
pub const USER_SEED_RADIUS: f64 = 0.1;

/// Seeds to segment a transferred result again once the user has corrected it: the user's own
/// seeds and the carried ones (both welded face, label), less every carried seed a user seed of
/// another label overrules: one closer to it than `radius` and than the nearest carried seed of
/// its own label, so that a user's seed always wins near it but a small part's tight cluster of
/// seeds is not wiped out by a click beside it. `centroids`: #F×3 face centroids; `radius` in
/// the same units.
pub fn user_seeds_first(user: &[(usize, u32)], carried: &[(usize, u32)], centroids: &[[f64; 3]], radius: f64) -> Vec<(usize, u32)> {
    let distance = |a: usize, b: usize| {
        let (p, q) = (centroids[a], centroids[b]);
        (0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f64>().sqrt()
    };
    let reach = |&(face, label): &(usize, u32)| {
        let spacing = carried.iter().filter(|&&(g, l)| l == label && g != face).map(|&(g, _)| distance(face, g)).fold(f64::INFINITY, f64::min);
        radius.min(spacing)
    };
    let overruled = |c: &(usize, u32)| {
        let reach = reach(c);
        user.iter().any(|&(u, l)| u == c.0 || (l != c.1 && distance(u, c.0) < reach))
    };
    let mut seeds = user.to_vec();
    seeds.extend(carried.iter().filter(|c| !overruled(c)));
    seeds
}
