use nalgebra::{Matrix3, SymmetricEigen, Vector3};

/// The principal spreads of a set of faces, weighted by area.
#[derive(Debug, Clone)]
pub(crate) struct Spreads {
    /// The area-weighted mean of the faces' centroids.
    pub mean: Vector3<f64>,
    /// Standard deviations along `axes`, largest first.
    pub spread: [f64; 3],
    /// Unit principal axes, in the order of `spread`.
    pub axes: [Vector3<f64>; 3],
}

/// The principal spreads of `faces` (indices into `areas` and `centroids`, #F each).
pub(crate) fn principal_spreads(faces: &[usize], areas: &[f64], centroids: &[[f64; 3]]) -> Spreads {
    let total: f64 = faces.iter().map(|&f| areas[f]).sum::<f64>().max(f64::MIN_POSITIVE);
    let mean = faces.iter().map(|&f| Vector3::from(centroids[f]) * areas[f]).sum::<Vector3<f64>>() / total;
    let cov = faces.iter().map(|&f| {
        let d = Vector3::from(centroids[f]) - mean;
        d * d.transpose() * areas[f]
    }).sum::<Matrix3<f64>>() / total;
    let eig = SymmetricEigen::new(cov);
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    Spreads {
        mean,
        spread: order.map(|i| eig.eigenvalues[i].max(0.0).sqrt()),
        axes: order.map(|i| eig.eigenvectors.column(i).into_owned()),
    }
}

impl Spreads {
    /// The second spread over the first: 1 for a disc, near 0 for a strip.
    pub fn aspect(&self) -> f64 {
        if self.spread[0] > 0.0 { self.spread[1] / self.spread[0] } else { 0.0 }
    }

    /// The third spread over the first: near 0 for a sheet.
    pub fn thinness(&self) -> f64 {
        if self.spread[0] > 0.0 { self.spread[2] / self.spread[0] } else { 1.0 }
    }
}
