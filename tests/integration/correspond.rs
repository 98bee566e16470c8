//! The building blocks of correspondence against plain definitions.

use lunette::correspond::{nearest_rows, symmetric_product};
use nalgebra::DMatrix;
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// Deterministic values in [-1, 1).
fn noise(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

#[test]
fn nearest_rows_are_the_exact_nearest_even_among_near_ties() {
    let mut next = noise(7);
    let (d, n) = (50, 2000);
    // Far from the origin (so |p|² − 2 q·p cancels badly in single precision), and every
    // point has a twin 1e-7 away that single precision cannot tell from it.
    let base = DMatrix::from_fn(n / 2, d, |_, _| 30.0 + next());
    let points = DMatrix::from_fn(n, d, |r, c| base[(r / 2, c)] + if r % 2 == 1 && c == r % d { 1e-7 } else { 0.0 });
    let queries = DMatrix::from_fn(300, d, |r, c| points[(r * 5 % n, c)] + 1e-8 * next());
    let got = nearest_rows(&queries, &points);
    for (q, &j) in got.iter().enumerate() {
        let distance = |p: usize| (points.row(p) - queries.row(q)).norm_squared();
        let best = (0..n).min_by(|&a, &b| distance(a).total_cmp(&distance(b)).then(a.cmp(&b))).unwrap();
        assert_eq!(j, best, "query {q}: {} against {}", distance(j), distance(best));
    }
}

#[test]
fn symmetric_product_is_the_full_product() {
    let mut next = noise(3);
    let phi = DMatrix::from_fn(500, 20, |_, _| next());
    let weights: Vec<f64> = (0..500).map(|_| next()).collect();
    let weighted = DMatrix::from_fn(500, 20, |r, c| phi[(r, c)] * weights[r]);
    let got = symmetric_product(&phi, &weighted);
    let want = phi.transpose() * &weighted;
    assert!((&got - &want).amax() < 1e-12 * want.amax(), "{}", (&got - &want).amax());
    assert_eq!(got, got.transpose());
}
