use crate::mesh::TriMesh;

/// A lens: a closed plate bounded by the ellipse of semi-axes (`a`, `b`) around `centre` in its
/// z plane, `thickness` thick, bowed forward by `bow` at its centre (a lens's base curve), with
/// `around` vertices per ring and `rings` rings per face. Coarse, as exported lenses are.
/// Returns the mesh (#V×3, #F×3).
pub fn lens_plate(centre: [f64; 3], (a, b): (f64, f64), thickness: f64, bow: f64, around: usize, rings: usize) -> TriMesh {
    let mut mesh = TriMesh::default();
    for side in [1.0, -1.0] {
        let z = |rho: f64| centre[2] + bow * (1.0 - rho * rho) + side * thickness / 2.0;
        mesh.positions.push([centre[0], centre[1], z(0.0)]);
        for i in 1..=rings {
            let rho = i as f64 / rings as f64;
            for k in 0..around {
                let (s, c) = (std::f64::consts::TAU * k as f64 / around as f64).sin_cos();
                mesh.positions.push([centre[0] + a * rho * c, centre[1] + b * rho * s, z(rho)]);
            }
        }
    }
    let per_side = 1 + rings * around;
    let at = |side: usize, i: usize, k: usize| (side * per_side + 1 + (i - 1) * around + k % around) as u32;
    for side in 0..2 {
        let flip = |t: [u32; 3]| if side == 0 { t } else { [t[0], t[2], t[1]] };
        let centre_vertex = (side * per_side) as u32;
        for k in 0..around {
            mesh.faces.push(flip([centre_vertex, at(side, 1, k), at(side, 1, k + 1)]));
        }
        for i in 1..rings {
            for k in 0..around {
                mesh.faces.push(flip([at(side, i, k), at(side, i + 1, k), at(side, i + 1, k + 1)]));
                mesh.faces.push(flip([at(side, i, k), at(side, i + 1, k + 1), at(side, i, k + 1)]));
            }
        }
    }
    for k in 0..around {
        let (f0, f1, b0, b1) = (at(0, rings, k), at(0, rings, k + 1), at(1, rings, k), at(1, rings, k + 1));
        mesh.faces.push([f0, b0, b1]);
        mesh.faces.push([f0, b1, f1]);
    }
    mesh
}
