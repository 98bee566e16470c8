use super::wks::ZERO_EIGENVALUE;
use super::{functional_maps, nearest_rows, wks, FmapOptions, SpectralBasis};
use nalgebra::DMatrix;

/// Settings of [`spectral_point_map`].
#[derive(Debug, Clone, Copy)]
pub struct PointMapOptions {
    pub fmap: FmapOptions,
    /// Wave Kernel Signature energies, of which every `descriptor_step`-th is used.
    pub energies: usize,
    pub descriptor_step: usize,
    /// At most this many source vertices are candidates of the point map.
    pub samples: usize,
    /// Basis sizes of the maps made (one point map each). Several: the last eigenpairs of a
    /// symmetric frame come in near-equal pairs that rounding splits one way or another, so a
    /// single truncation makes the map hostage to rounding (docs/transfer.md).
    pub sizes: &'static [usize],
}

impl Default for PointMapOptions {
    fn default() -> Self {
        PointMapOptions { fmap: FmapOptions::default(), energies: 100, descriptor_step: 5, samples: 2500, sizes: &[45, 50] }
    }
}

/// Point maps from `target` to `source` for the target vertices `target_rows` (their source
/// vertex indices, in order), one per basis size of `options.sizes`: WKS descriptors on a
/// shared energy range, a functional map C from them, then each of those vertices sent to the
/// nearest source sample in the spectral embedding. Each with its map C.
/// ZoomOut refinement (Melzi et al. 2019) was measured worse on glasses (docs/transfer.md).
pub fn spectral_point_map(source: &SpectralBasis, target: &SpectralBasis, target_rows: &[usize], options: &PointMapOptions) -> Vec<(Vec<usize>, DMatrix<f64>)> {
    let range = shared_energy_range(&source.values, &target.values);
    let d_s = wks(source, options.energies, options.descriptor_step, range);
    let d_t = wks(target, options.energies, options.descriptor_step, range);
    let source_samples = strided(source.vectors.nrows(), options.samples);
    functional_maps(source, target, &d_s, &d_t, &options.fmap, options.sizes)
        .into_iter()
        .map(|c| {
            let (kt, ks) = (c.nrows(), c.ncols());
            let mapped = rows_of(&source.first(ks), &source_samples) * c.transpose();
            let nearest = nearest_rows(&rows_of(&target.first(kt), target_rows), &mapped);
            (nearest.into_iter().map(|i| source_samples[i]).collect(), c)
        })
        .collect()
}

/// The log-eigenvalue range both spectra cover (unit-area eigenvalues, zeros left out).
fn shared_energy_range(a: &[f64], b: &[f64]) -> (f64, f64) {
    let first = |v: &[f64]| v.iter().copied().find(|&l| l > ZERO_EIGENVALUE).unwrap_or(1.0);
    let last = |v: &[f64]| v.last().copied().unwrap_or(10.0);
    let lo = first(a).max(first(b)).ln();
    let hi = last(a).min(last(b)).ln();
    if hi > lo { (lo, hi) } else { (lo, lo + 1.0) }
}

/// Up to `count` indices of 0..n, evenly strided (all of them when n ≤ count).
pub fn strided(n: usize, count: usize) -> Vec<usize> {
    let step = n.div_ceil(count.max(1)).max(1);
    (0..n).step_by(step).collect()
}


/// The rows `rows` of `m`.
fn rows_of(m: &DMatrix<f64>, rows: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), m.ncols(), |r, c| m[(rows[r], c)])
}
