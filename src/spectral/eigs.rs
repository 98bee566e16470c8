use super::components::{split_blocks, Block};
use super::eigs_dense::eigs_dense;
use super::lanczos::{lanczos, LanczosOptions};
use super::shift_invert::ShiftInvert;
use super::SpectralError;
use nalgebra::DMatrix;
use nalgebra_sparse::CscMatrix;
use web_time::Instant;

/// Eigenpairs of L x = λ M x.
#[derive(Debug, Clone)]
pub struct Eigen {
    /// k eigenvalues, ascending.
    pub values: Vec<f64>,
    /// #V×k eigenvectors, M-orthonormal, one per column; the largest entry of each is positive.
    pub vectors: DMatrix<f64>,
}

#[derive(Debug, Clone, Copy)]
pub struct EigsOptions {
    pub k: usize,
    /// Shift in units of 1/total area (eigenvalues scale as 1/area): −0.01 for a unit-area mesh.
    pub shift: f64,
    pub tolerance: f64,
    pub max_restarts: usize,
    /// Components with at most this many vertices are solved densely.
    pub dense_below: usize,
}

impl Default for EigsOptions {
    fn default() -> Self {
        EigsOptions { k: 50, shift: -0.01, tolerance: 1e-11, max_restarts: 300, dense_below: 400 }
    }
}

/// Where `eigs` is: the fraction done, for a progress bar.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    pub stage: &'static str,
    pub fraction: f64,
}

/// Seconds spent factorising and iterating.
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct Timings {
    pub factorise: f64,
    pub iterate: f64,
}

/// The `options.k` smallest eigenpairs of L x = λ M x, for the #V×#V cotangent Laplacian `l`,
/// #V lumped `mass`, and #V `component` labels (0..components) of the mesh's connected pieces.
/// Returns fewer pairs only when the mesh has fewer than k vertices.
pub fn eigs(
    l: &CscMatrix<f64>,
    mass: &[f64],
    component: &[u32],
    components: usize,
    options: &EigsOptions,
    progress: &mut dyn FnMut(Progress) -> bool,
) -> Result<(Eigen, Timings), SpectralError> {
    let n = mass.len();
    let k = options.k.min(n);
    let area: f64 = mass.iter().sum();
    let blocks = split_blocks(l, mass, component, components);
    let mut timings = Timings::default();
    let mut pairs: Vec<(f64, usize, Vec<f64>)> = Vec::new();
    let total: usize = blocks.iter().map(|b| b.vertices.len()).sum();
    let mut done = 0;
    for (b, block) in blocks.iter().enumerate() {
        let kb = k.min(block.vertices.len());
        let mut report = |fraction: f64| {
            let overall = (done as f64 + fraction * block.vertices.len() as f64) / total as f64;
            progress(Progress { stage: "spectrum", fraction: overall })
        };
        let (values, vectors) = solve_block(block, kb, options.shift / area, options, &mut timings, &mut report)?;
        pairs.extend(values.into_iter().zip(vectors).map(|(v, x)| (v, b, x)));
        done += block.vertices.len();
    }
    // Stable by eigenvalue, then component: deterministic even among repeated eigenvalues.
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    pairs.truncate(k);
    let mut vectors = DMatrix::zeros(n, pairs.len());
    for (c, (_, b, x)) in pairs.iter().enumerate() {
        for (&v, &xv) in blocks[*b].vertices.iter().zip(x) {
            vectors[(v, c)] = xv;
        }
    }
    fix_signs(&mut vectors);
    Ok((Eigen { values: pairs.iter().map(|p| p.0).collect(), vectors }, timings))
}

/// The kb smallest eigenpairs of one connected block, as (values, local vectors).
fn solve_block(
    block: &Block,
    kb: usize,
    sigma: f64,
    options: &EigsOptions,
    timings: &mut Timings,
    report: &mut dyn FnMut(f64) -> bool,
) -> Result<(Vec<f64>, Vec<Vec<f64>>), SpectralError> {
    let nb = block.vertices.len();
    if nb <= options.dense_below.max(3 * kb) {
        let (values, vectors) = eigs_dense(&block.l, &block.mass);
        let cols = (0..kb).map(|c| vectors.column(c).iter().copied().collect()).collect();
        return Ok((values[..kb].to_vec(), cols));
    }
    let start = Instant::now();
    let op = ShiftInvert::new(&block.l, &block.mass, sigma)?;
    timings.factorise += start.elapsed().as_secs_f64();
    let start = Instant::now();
    let lanczos_options = LanczosOptions {
        basis: 2 * kb + 1,
        tolerance: options.tolerance,
        max_restarts: options.max_restarts,
        seed: 0x6c75_6e65_7474_65,
    };
    let apply = |x: &[f64], out: &mut [f64]| op.apply(x, out);
    let (thetas, flat) = lanczos(&apply, &block.mass, kb, &lanczos_options, &mut |c| report(c as f64 / kb as f64))?;
    timings.iterate += start.elapsed().as_secs_f64();
    let values = thetas.iter().map(|t| sigma + 1.0 / t).collect();
    Ok((values, flat.chunks_exact(nb).map(<[f64]>::to_vec).collect()))
}

/// Makes the largest-magnitude entry of each column positive: eigenvectors are only defined up
/// to sign, and this makes runs comparable.
fn fix_signs(vectors: &mut DMatrix<f64>) {
    for mut col in vectors.column_iter_mut() {
        let big = col.iter().copied().fold(0.0f64, |a, x| if x.abs() > a.abs() { x } else { a });
        if big < 0.0 {
            col.neg_mut();
        }
    }
}
