/// Eigenvalues compared, after the first (zero on a connected mesh).
const COMPARED: usize = 20;
/// Copies of one frame, posed and subdivided, differ by at most 0.013 (PSB); two different PSB
/// frames by 0.039 or more (docs/transfer.md, 2026-12-21).
const SAME: f64 = 0.02;

/// Whether two meshes' spectra are one shape's: `a` and `b` (ascending eigenvalues, at least
/// `COMPARED` + 1 each) of meshes of areas `area_a` and `area_b`, their eigenvalues 1 to
/// `COMPARED` times the area (which a scale leaves as they are) within `SAME` of each other,
/// relative to the larger.
pub fn same_spectrum(a: &[f64], area_a: f64, b: &[f64], area_b: f64) -> bool {
    a.len() > COMPARED && b.len() > COMPARED && (1..=COMPARED).all(|i| {
        let (x, y) = (a[i] * area_a, b[i] * area_b);
        x > 0.0 && y > 0.0 && (x - y).abs() <= SAME * x.max(y)
    })
}
