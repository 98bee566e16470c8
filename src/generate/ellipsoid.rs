use crate::mesh::TriMesh;

/// A closed ellipsoid of semi-axes `axes` centred at `centre`, `rings` latitude bands of
/// 2·`rings` vertices each. Returns the mesh (#V×3, #F×3).
pub fn ellipsoid(centre: [f64; 3], axes: [f64; 3], rings: usize) -> TriMesh {
    let around = 2 * rings;
    let mut mesh = TriMesh::default();
    mesh.positions.push([centre[0], centre[1], centre[2] - axes[2]]);
    for i in 1..rings {
        let (sp, cp) = (std::f64::consts::PI * i as f64 / rings as f64).sin_cos();
        for k in 0..around {
            let (st, ct) = (std::f64::consts::TAU * k as f64 / around as f64).sin_cos();
            mesh.positions.push([centre[0] + axes[0] * sp * ct, centre[1] + axes[1] * sp * st, centre[2] - axes[2] * cp]);
        }
    }
    let top = mesh.positions.len() as u32;
    mesh.positions.push([centre[0], centre[1], centre[2] + axes[2]]);
    let at = |i: usize, k: usize| (1 + (i - 1) * around + k % around) as u32;
    for k in 0..around {
        mesh.faces.push([0, at(1, k + 1), at(1, k)]);
        mesh.faces.push([top, at(rings - 1, k), at(rings - 1, k + 1)]);
    }
    for i in 1..rings - 1 {
        for k in 0..around {
            mesh.faces.push([at(i, k), at(i, k + 1), at(i + 1, k + 1)]);
            mesh.faces.push([at(i, k), at(i + 1, k + 1), at(i + 1, k)]);
        }
    }
    mesh
}
