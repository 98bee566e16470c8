use nalgebra::{DMatrix, DVector};
use rand_core::{Rng, SeedableRng};

#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct MlpOptions {
    pub hidden: usize,
    pub steps: usize,
    /// Samples per Adam step (all of them when there are fewer).
    pub batch: usize,
    pub learning_rate: f64,
    pub weight_decay: f64,
    pub seed: u64,
    /// Standardise inputs by the training samples' mean and deviation. Off for inputs already
    /// on a common scale when the samples are few: a feature nearly constant over 30 seeds
    /// would otherwise be blown up everywhere else.
    #[serde(default = "yes")]
    pub standardise: bool,
}

fn yes() -> bool {
    true
}

impl Default for MlpOptions {
    fn default() -> Self {
        MlpOptions { hidden: 250, steps: 250, batch: 128, learning_rate: 0.01, weight_decay: 1e-4, seed: 7, standardise: true }
    }
}

/// Inputs → sigmoid hidden layer → softmax over K classes. Inputs are standardised with the
/// mean and deviation stored in the model.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Mlp {
    pub mean: Vec<f64>,
    pub scale: Vec<f64>,
    /// D×H, H, H×K, K
    pub w1: DMatrix<f64>,
    pub b1: DVector<f64>,
    pub w2: DMatrix<f64>,
    pub b2: DVector<f64>,
}

struct Adam {
    m: Vec<f64>,
    v: Vec<f64>,
    t: i32,
}

impl Adam {
    fn new(len: usize) -> Self {
        Adam { m: vec![0.0; len], v: vec![0.0; len], t: 0 }
    }
    fn step(&mut self, params: &mut [f64], grads: &[f64], lr: f64) {
        const B1: f64 = 0.9;
        const B2: f64 = 0.999;
        self.t += 1;
        let (c1, c2) = (1.0 - B1.powi(self.t), 1.0 - B2.powi(self.t));
        for i in 0..params.len() {
            self.m[i] = B1 * self.m[i] + (1.0 - B1) * grads[i];
            self.v[i] = B2 * self.v[i] + (1.0 - B2) * grads[i] * grads[i];
            params[i] -= lr * (self.m[i] / c1) / ((self.v[i] / c2).sqrt() + 1e-8);
        }
    }
}

/// Gradients of the mean cross-entropy (plus weight decay) for one batch.
pub struct Gradients {
    pub loss: f64,
    pub w1: DMatrix<f64>,
    pub b1: DVector<f64>,
    pub w2: DMatrix<f64>,
    pub b2: DVector<f64>,
}

fn sigmoid(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

fn softmax_rows(z: &mut DMatrix<f64>) {
    for mut row in z.row_iter_mut() {
        let max = row.max();
        row.apply(|x| *x = (*x - max).exp());
        let sum = row.sum();
        row /= sum;
    }
}

impl Mlp {
    /// Trains on N×D `x` with N labels `y` in 0..classes. Deterministic for a given seed.
    pub fn train(x: &DMatrix<f64>, y: &[u32], classes: usize, options: &MlpOptions) -> Mlp {
        let (n, d) = x.shape();
        let (mean, scale) = if options.standardise { standardisation(x) } else { (vec![0.0; d], vec![1.0; d]) };
        let xs = standardise(x, &mean, &scale);
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(options.seed);
        let mut uniform = |limit: f64| ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * limit;
        let h = options.hidden;
        let (l1, l2) = ((6.0 / (d + h) as f64).sqrt(), (6.0 / (h + classes) as f64).sqrt());
        let mut model = Mlp {
            mean,
            scale,
            w1: DMatrix::from_fn(d, h, |_, _| uniform(l1)),
            b1: DVector::zeros(h),
            w2: DMatrix::from_fn(h, classes, |_, _| uniform(l2)),
            b2: DVector::zeros(classes),
        };
        let mut adams = [Adam::new(d * h), Adam::new(h), Adam::new(h * classes), Adam::new(classes)];
        let batch = options.batch.min(n).max(1);
        let mut order: Vec<usize> = (0..n).collect();
        let mut cursor = n;
        for _ in 0..options.steps {
            if cursor + batch > n {
                shuffle(&mut order, &mut rng);
                cursor = 0;
            }
            let rows = &order[cursor..cursor + batch];
            cursor += batch;
            let xb = DMatrix::from_fn(batch, d, |r, c| xs[(rows[r], c)]);
            let yb: Vec<u32> = rows.iter().map(|&r| y[r]).collect();
            let g = model.gradients(&xb, &yb, options.weight_decay);
            let lr = options.learning_rate;
            adams[0].step(model.w1.as_mut_slice(), g.w1.as_slice(), lr);
            adams[1].step(model.b1.as_mut_slice(), g.b1.as_slice(), lr);
            adams[2].step(model.w2.as_mut_slice(), g.w2.as_slice(), lr);
            adams[3].step(model.b2.as_mut_slice(), g.b2.as_slice(), lr);
        }
        model
    }

    /// Class probabilities, N×K, for N×D raw (unstandardised) inputs.
    pub fn predict(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        self.forward(&standardise(x, &self.mean, &self.scale)).1
    }

    /// Hidden activations (N×H) and probabilities (N×K) for standardised inputs.
    fn forward(&self, xs: &DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
        let mut a = xs * &self.w1;
        for mut row in a.row_iter_mut() {
            row += self.b1.transpose();
            row.apply(|v| *v = sigmoid(*v));
        }
        let mut z = &a * &self.w2;
        for mut row in z.row_iter_mut() {
            row += self.b2.transpose();
        }
        softmax_rows(&mut z);
        (a, z)
    }

    /// Loss and gradients on a batch of standardised inputs (public for the gradient check).
    pub fn gradients(&self, xs: &DMatrix<f64>, y: &[u32], weight_decay: f64) -> Gradients {
        let n = xs.nrows() as f64;
        let (a, p) = self.forward(xs);
        let mut loss = 0.0;
        let mut dz = p;
        for (r, &label) in y.iter().enumerate() {
            loss -= dz[(r, label as usize)].max(1e-300).ln();
            dz[(r, label as usize)] -= 1.0;
        }
        dz /= n;
        loss = loss / n + 0.5 * weight_decay * (self.w1.norm_squared() + self.w2.norm_squared());
        let w2 = a.transpose() * &dz + &self.w2 * weight_decay;
        let b2 = dz.row_sum().transpose();
        let mut da = &dz * self.w2.transpose();
        da.zip_apply(&a, |g, s| *g *= s * (1.0 - s));
        let w1 = xs.transpose() * &da + &self.w1 * weight_decay;
        let b1 = da.row_sum().transpose();
        Gradients { loss, w1, b1, w2, b2 }
    }
}

fn standardisation(x: &DMatrix<f64>) -> (Vec<f64>, Vec<f64>) {
    let n = x.nrows().max(1) as f64;
    let mean: Vec<f64> = x.column_iter().map(|c| c.sum() / n).collect();
    let scale = x
        .column_iter()
        .zip(&mean)
        .map(|(c, m)| {
            let sd = (c.iter().map(|v| (v - m).powi(2)).sum::<f64>() / n).sqrt();
            if sd > 1e-12 { 1.0 / sd } else { 0.0 }
        })
        .collect();
    (mean, scale)
}

fn standardise(x: &DMatrix<f64>, mean: &[f64], scale: &[f64]) -> DMatrix<f64> {
    DMatrix::from_fn(x.nrows(), x.ncols(), |r, c| (x[(r, c)] - mean[c]) * scale[c])
}

fn shuffle(order: &mut [usize], rng: &mut impl Rng) {
    for i in (1..order.len()).rev() {
        let j = (rng.next_u64() % (i as u64 + 1)) as usize;
        order.swap(i, j);
    }
}
