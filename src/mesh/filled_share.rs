use super::principal_spreads::Spreads;
use super::TriMesh;

/// Cells across the longer side of the grid the faces are drawn on.
const GRID: usize = 48;

/// The share of the convex hull of `faces` of `mesh`, seen along their thinnest axis
/// (`spreads`), that they cover, drawn on a grid of `GRID` cells: about 1 for a disc or a
/// lens, small for a ring such as a rim around its hole.
pub(crate) fn filled_share(mesh: &TriMesh, faces: &[usize], spreads: &Spreads) -> f64 {
    let flat = |v: u32| {
        let d = nalgebra::Vector3::from(mesh.positions[v as usize]) - spreads.mean;
        [d.dot(&spreads.axes[0]), d.dot(&spreads.axes[1])]
    };
    let triangles: Vec<[[f64; 2]; 3]> = faces.iter().map(|&f| mesh.faces[f].map(flat)).collect();
    let points: Vec<[f64; 2]> = triangles.iter().flatten().copied().collect();
    let hull = convex_hull(points.clone());
    let (lo, hi) = bounds(&points);
    let cell = (hi[0] - lo[0]).max(hi[1] - lo[1]) / GRID as f64;
    if hull.len() < 3 || cell <= 0.0 {
        return 0.0;
    }
    let n = [0, 1].map(|k| ((hi[k] - lo[k]) / cell).ceil() as usize + 1);
    let (nx, ny) = (n[0], n[1]);
    let cell_of = |p: [f64; 2]| [0, 1].map(|k| (((p[k] - lo[k]) / cell).floor().max(0.0) as usize).min(n[k] - 1));
    let centre = |i: usize, j: usize| [lo[0] + (i as f64 + 0.5) * cell, lo[1] + (j as f64 + 0.5) * cell];
    let mut covered = vec![false; nx * ny];
    for t in &triangles {
        let t = counter_clockwise(*t);
        let (t_lo, t_hi) = bounds(&t);
        let (first, last) = (cell_of(t_lo), cell_of(t_hi));
        for i in first[0]..=last[0] {
            for j in first[1]..=last[1] {
                covered[i * ny + j] |= inside(&t, centre(i, j));
            }
        }
        // A triangle smaller than a cell still covers the cells of its corners.
        for c in t.map(cell_of) {
            covered[c[0] * ny + c[1]] = true;
        }
    }
    let in_hull: Vec<usize> = (0..nx * ny).filter(|&c| inside(&hull, centre(c / ny, c % ny))).collect();
    in_hull.iter().filter(|&&c| covered[c]).count() as f64 / in_hull.len().max(1) as f64
}

/// The lower and upper corners of the box around `points`.
fn bounds(points: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    points.iter().fold(([f64::MAX; 2], [f64::MIN; 2]), |(lo, hi), p| {
        ([lo[0].min(p[0]), lo[1].min(p[1])], [hi[0].max(p[0]), hi[1].max(p[1])])
    })
}

/// The convex hull of `points`, counter-clockwise (Andrew's monotone chain).
fn convex_hull(mut points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    points.dedup();
    let mut hull: Vec<[f64; 2]> = Vec::new();
    for pass in [points.clone(), points.into_iter().rev().collect()] {
        let start = hull.len();
        for q in pass {
            while hull.len() >= start + 2 && turn(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0 {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

fn turn(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

fn counter_clockwise(t: [[f64; 2]; 3]) -> [[f64; 2]; 3] {
    if turn(t[0], t[1], t[2]) < 0.0 { [t[0], t[2], t[1]] } else { t }
}

/// Whether `q` lies in the counter-clockwise convex `polygon`.
fn inside(polygon: &[[f64; 2]], q: [f64; 2]) -> bool {
    (0..polygon.len()).all(|i| turn(polygon[i], polygon[(i + 1) % polygon.len()], q) >= 0.0)
}
