use crate::mesh::trimesh::{cross, dot, norm, sub};
use crate::mesh::TriMesh;

/// A closed tube swept along `path` (#P×3 points, at least 2): an elliptic cross-section of
/// semi-axes `rx` (along the transported normal, which starts as the component of `up`
/// across the path) and `ry`, `around` vertices per ring. A `closed` path joins its last ring
/// to its first; an open one is capped flat at both ends. Returns the mesh (#V×3, #F×3).
pub fn tube(path: &[[f64; 3]], closed: bool, (rx, ry): (f64, f64), around: usize, up: [f64; 3]) -> TriMesh {
    let n = path.len();
    let tangents: Vec<[f64; 3]> = (0..n).map(|i| tangent(path, i, closed)).collect();
    let mut normal = unit(across(up, tangents[0]));
    let mut mesh = TriMesh::default();
    for i in 0..n {
        // Parallel transport: the previous normal made perpendicular to the new tangent.
        normal = unit(across(normal, tangents[i]));
        let binormal = cross(tangents[i], normal);
        for k in 0..around {
            let (s, c) = (k as f64 * std::f64::consts::TAU / around as f64).sin_cos();
            mesh.positions.push(std::array::from_fn(|d| path[i][d] + rx * c * normal[d] + ry * s * binormal[d]));
        }
    }
    let rings = if closed { n } else { n - 1 };
    let at = |i: usize, k: usize| ((i % n) * around + k % around) as u32;
    for i in 0..rings {
        for k in 0..around {
            let (a, b, c, d) = (at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k));
            mesh.faces.push([a, b, c]);
            mesh.faces.push([a, c, d]);
        }
    }
    if !closed {
        cap(&mut mesh, path[0], 0, around, true);
        cap(&mut mesh, path[n - 1], (n - 1) * around, around, false);
    }
    mesh
}

/// A fan from `centre` to the ring starting at vertex `first`, facing back along the path at
/// the start (`reversed`) and forward at the end.
fn cap(mesh: &mut TriMesh, centre: [f64; 3], first: usize, around: usize, reversed: bool) {
    let c = mesh.positions.len() as u32;
    mesh.positions.push(centre);
    for k in 0..around {
        let (a, b) = ((first + k) as u32, (first + (k + 1) % around) as u32);
        mesh.faces.push(if reversed { [c, b, a] } else { [c, a, b] });
    }
}

fn tangent(path: &[[f64; 3]], i: usize, closed: bool) -> [f64; 3] {
    let n = path.len();
    let (prev, next) = match (closed, i) {
        (true, _) => (path[(i + n - 1) % n], path[(i + 1) % n]),
        (false, 0) => (path[0], path[1]),
        (false, _) if i == n - 1 => (path[n - 2], path[n - 1]),
        _ => (path[i - 1], path[i + 1]),
    };
    unit(sub(next, prev))
}

/// The part of `v` across the unit vector `t`.
fn across(v: [f64; 3], t: [f64; 3]) -> [f64; 3] {
    let along = dot(v, t);
    std::array::from_fn(|d| v[d] - along * t[d])
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let l = norm(v).max(1e-300);
    v.map(|x| x / l)
}
