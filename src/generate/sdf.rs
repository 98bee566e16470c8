//! Signed distances to the primitives a glasses frame is made of.

use crate::mesh::trimesh::{dot, norm, sub};

/// Distance from `p` to a tube of radius `r` around the ellipse of semi-axes (a, b) centred at
/// `c` in the z = c.z plane.
pub fn elliptic_torus(p: [f64; 3], c: [f64; 3], a: f64, b: f64, r: f64) -> f64 {
    let q = sub(p, c);
    // The nearest point on an ellipse has no closed form; a few Newton steps on the angle do.
    let mut t = (q[1] * a).atan2(q[0] * b);
    for _ in 0..4 {
        let (s, co) = t.sin_cos();
        let (ex, ey) = (a * co - q[0], b * s - q[1]);
        let (dx, dy) = (-a * s, b * co);
        let g = ex * dx + ey * dy;
        let h = dx * dx + dy * dy + ex * (-a * co) + ey * (-b * s);
        if h.abs() > 1e-12 {
            t -= g / h;
        }
    }
    let (s, co) = t.sin_cos();
    norm([q[0] - a * co, q[1] - b * s, q[2]]) - r
}

/// Distance from `p` to a capsule of radius `r` around the segment a–b.
pub fn capsule(p: [f64; 3], a: [f64; 3], b: [f64; 3], r: f64) -> f64 {
    let (pa, ba) = (sub(p, a), sub(b, a));
    let h = (dot(pa, ba) / dot(ba, ba)).clamp(0.0, 1.0);
    norm([pa[0] - ba[0] * h, pa[1] - ba[1] * h, pa[2] - ba[2] * h]) - r
}

/// Distance to a tube of radius `r` along the quadratic Bézier a–c–b (approximated by segments).
pub fn bent_tube(p: [f64; 3], a: [f64; 3], c: [f64; 3], b: [f64; 3], r: f64) -> f64 {
    const SEGMENTS: usize = 12;
    let at = |t: f64| -> [f64; 3] {
        std::array::from_fn(|k| (1.0 - t) * (1.0 - t) * a[k] + 2.0 * t * (1.0 - t) * c[k] + t * t * b[k])
    };
    (0..SEGMENTS)
        .map(|i| capsule(p, at(i as f64 / SEGMENTS as f64), at((i + 1) as f64 / SEGMENTS as f64), r))
        .fold(f64::INFINITY, f64::min)
}

/// Polynomial smooth minimum: unions that blend over a width `k`, as welded frame parts do.
pub fn smooth_min(a: f64, b: f64, k: f64) -> f64 {
    let h = (0.5 + 0.5 * (b - a) / k).clamp(0.0, 1.0);
    b * (1.0 - h) + a * h - k * h * (1.0 - h)
}
