use super::SpectralBasis;
use nalgebra::DMatrix;

/// Wave Kernel Signature (Aubry et al. 2011) of each vertex at every `step`-th of `energies`
/// log-spaced energies over `range` (ln λ, unit-area eigenvalues; σ follows from `energies`):
/// Σ_i φ_i(x)² exp(−(e − ln λ_i)² / 2σ²), divided by Σ_i of the same weights, each column then
/// scaled to unit M-norm. #V×⌈energies/step⌉. Zero eigenvalues (one per connected piece) carry
/// no wave and are left out.
pub fn wks(basis: &SpectralBasis, energies: usize, step: usize, range: (f64, f64)) -> DMatrix<f64> {
    let (lo, hi) = range;
    let sigma = WKS_SIGMA * (hi - lo) / energies.max(1) as f64;
    let (lo, hi) = (lo + 2.0 * sigma, hi - 2.0 * sigma);
    let logs: Vec<Option<f64>> = basis.values.iter().map(|&l| (l > ZERO_EIGENVALUE).then(|| l.ln())).collect();
    let n = basis.vectors.nrows();
    let kept: Vec<usize> = (0..energies).step_by(step.max(1)).collect();
    let mut out = DMatrix::<f64>::zeros(n, kept.len());
    for (c, &index) in kept.iter().enumerate() {
        let e = lo + (hi - lo) * index as f64 / (energies.max(2) - 1) as f64;
        let weights: Vec<f64> = logs.iter().map(|l| l.map_or(0.0, |l| (-(e - l).powi(2) / (2.0 * sigma * sigma)).exp())).collect();
        let total = weights.iter().sum::<f64>().max(f64::MIN_POSITIVE);
        for (i, &w) in weights.iter().enumerate().filter(|(_, &w)| w > 0.0) {
            for r in 0..n {
                out[(r, c)] += w / total * basis.vectors[(r, i)].powi(2);
            }
        }
        let norm = (0..n).map(|r| out[(r, c)].powi(2) * basis.mass[r]).sum::<f64>().sqrt();
        if norm > 0.0 {
            out.column_mut(c).scale_mut(1.0 / norm);
        }
    }
    out
}

/// The energy spread of each wave, in energy steps (Aubry et al.'s choice).
const WKS_SIGMA: f64 = 7.0;
/// Unit-area eigenvalues below this are a piece's constant function.
pub const ZERO_EIGENVALUE: f64 = 1e-6;
