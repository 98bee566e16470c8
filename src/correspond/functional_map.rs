use super::{product, symmetric_product, SpectralBasis};
use nalgebra::DMatrix;

/// Settings of [`functional_maps`] (the basis sizes are its argument).
#[derive(Debug, Clone, Copy)]
pub struct FmapOptions {
    /// Relative weights of the descriptors' fit, commutativity with the Laplacians and with
    /// the descriptors' multiplication operators (each term first scaled to a comparable size).
    pub descriptor_weight: f64,
    pub laplacian_weight: f64,
    pub commutativity_weight: f64,
}

impl Default for FmapOptions {
    fn default() -> Self {
        FmapOptions { descriptor_weight: 1.0, laplacian_weight: 1e-2, commutativity_weight: 1e-1 }
    }
}

/// Functional maps C (k×k, one per k in `sizes`) taking coefficients on `source`'s basis to
/// `target`'s, from descriptors that should agree at corresponding points
/// (`source_descriptors` #Vs×d, `target_descriptors` #Vt×d):
/// min w₁‖C A − B‖² + w₂ Σ_ij (λt_i − λs_j)² C_ij² + w₃ Σ_d ‖C Dₛ − Dₜ C‖²,
/// A, B the descriptors' coefficients and Dₛ, Dₜ the multiplication by descriptor d in each
/// basis (Nogneng & Ovsjanikov 2017: without it, descriptors alone leave a symmetric frame's
/// front and temples interchangeable). The energy is quadratic: conjugate gradients solve it.
/// The coefficients and operators are computed once, for the largest size.
pub fn functional_maps(
    source: &SpectralBasis,
    target: &SpectralBasis,
    source_descriptors: &DMatrix<f64>,
    target_descriptors: &DMatrix<f64>,
    options: &FmapOptions,
    sizes: &[usize],
) -> Vec<DMatrix<f64>> {
    let available = source.values.len().min(target.values.len());
    let largest = sizes.iter().copied().max().unwrap_or(0).min(available);
    let a = source.project(source_descriptors, largest);
    let b = target.project(target_descriptors, largest);
    let ops_s = multiplication_operators(source, source_descriptors, largest);
    let ops_t = multiplication_operators(target, target_descriptors, largest);
    sizes
        .iter()
        .map(|&size| {
            let k = size.min(largest);
            let top = |m: &DMatrix<f64>| m.view((0, 0), (k, k)).into_owned();
            let mask = DMatrix::from_fn(k, k, |i, j| (target.values[i] - source.values[j]).powi(2));
            let (a, b) = (a.rows(0, k).into_owned(), b.rows(0, k).into_owned());
            let energy = Energy::new(&a, &b, ops_s.iter().map(top).collect(), ops_t.iter().map(top).collect(), mask, options);
            conjugate_gradients(&energy, k)
        })
        .collect()
}

/// The quadratic energy's parts, each weight already divided by the term's typical size.
struct Energy {
    gram: DMatrix<f64>,
    rhs: DMatrix<f64>,
    mask: DMatrix<f64>,
    ops: Vec<(DMatrix<f64>, DMatrix<f64>)>,
    weights: [f64; 3],
}

impl Energy {
    fn new(a: &DMatrix<f64>, b: &DMatrix<f64>, ops_s: Vec<DMatrix<f64>>, ops_t: Vec<DMatrix<f64>>, mask: DMatrix<f64>, o: &FmapOptions) -> Self {
        let (k, p) = (a.nrows() as f64, a.ncols().max(1) as f64);
        let total = o.descriptor_weight + o.laplacian_weight + o.commutativity_weight;
        // Sizes of each term for a map of unit-norm rows (the normalisation pyFM calls canonical).
        let tau_descr = a.norm_squared() / p;
        let tau_lap = mask.sum() / k;
        let op_size: f64 = ops_s.iter().zip(&ops_t).map(|(s, t)| s.norm_squared() + t.norm_squared() - 2.0 * s.trace() * t.trace() / k).sum::<f64>() / p;
        let guard = |x: f64| if x > 0.0 { x } else { 1.0 };
        let weights = [
            o.descriptor_weight / total / guard(tau_descr),
            o.laplacian_weight / total / guard(tau_lap),
            o.commutativity_weight / total / guard(op_size),
        ];
        let gram = a * a.transpose() * weights[0];
        let rhs = b * a.transpose() * weights[0];
        Energy { gram, rhs, mask, ops: ops_s.into_iter().zip(ops_t).collect(), weights }
    }

    /// Half the energy's Hessian applied to C.
    fn apply(&self, c: &DMatrix<f64>) -> DMatrix<f64> {
        let mut out = product(c, false, &self.gram, false) + self.mask.component_mul(c) * self.weights[1];
        for (s, t) in &self.ops {
            let residual = product(c, false, s, false) - product(t, false, c, false);
            out += (product(&residual, false, s, true) - product(t, true, &residual, false)) * self.weights[2];
        }
        out
    }
}

/// Conjugate gradients on `energy` from C = 0.
fn conjugate_gradients(energy: &Energy, k: usize) -> DMatrix<f64> {
    let mut x = DMatrix::zeros(k, k);
    let mut r = energy.rhs.clone();
    let mut p = r.clone();
    let mut rr = r.norm_squared();
    let stop = rr * CG_TOLERANCE * CG_TOLERANCE;
    for _ in 0..CG_ITERATIONS {
        if rr <= stop || rr == 0.0 {
            break;
        }
        let hp = energy.apply(&p);
        let curvature = p.dot(&hp);
        if curvature <= 0.0 {
            break;
        }
        let alpha = rr / curvature;
        x += &p * alpha;
        r -= &hp * alpha;
        let next = r.norm_squared();
        p = &r + &p * (next / rr);
        rr = next;
    }
    x
}

const CG_ITERATIONS: usize = 2000;
/// Residual reduction at which CG stops: a point map needs the map's shape, not its last digits
/// (docs/transfer.md: 1e-4 takes a third of the iterations of 1e-8 and labels as well).
const CG_TOLERANCE: f64 = 1e-4;

/// For each descriptor column d, Φᵀ M diag(d) Φ over the first k functions (k×k).
fn multiplication_operators(basis: &SpectralBasis, descriptors: &DMatrix<f64>, k: usize) -> Vec<DMatrix<f64>> {
    let phi = basis.first(k);
    descriptors
        .column_iter()
        .map(|d| {
            let weighted = DMatrix::from_fn(phi.nrows(), k, |r, c| phi[(r, c)] * basis.mass[r] * d[r]);
            symmetric_product(&phi, &weighted)
        })
        .collect()
}
