use crate::mesh::TriMesh;
use std::collections::HashMap;

/// A unit sphere: an icosahedron with each triangle split in four `subdivisions` times
/// (10·4ˢ + 2 vertices), vertices projected onto the sphere.
pub fn icosphere(subdivisions: usize) -> TriMesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let raw = [
        [-1.0, t, 0.0], [1.0, t, 0.0], [-1.0, -t, 0.0], [1.0, -t, 0.0],
        [0.0, -1.0, t], [0.0, 1.0, t], [0.0, -1.0, -t], [0.0, 1.0, -t],
        [t, 0.0, -1.0], [t, 0.0, 1.0], [-t, 0.0, -1.0], [-t, 0.0, 1.0],
    ];
    let mut mesh = TriMesh {
        positions: raw.iter().map(|&p| unit(p)).collect(),
        faces: vec![
            [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2],
            [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5],
            [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
        ],
    };
    for _ in 0..subdivisions {
        mesh = subdivide(&mesh, true);
    }
    mesh
}

/// Splits every triangle into four at its edge midpoints (projected to the unit sphere when
/// `spherical`). #F faces become 4·#F; shared edges share their midpoint.
pub fn subdivide(mesh: &TriMesh, spherical: bool) -> TriMesh {
    let mut out = TriMesh { positions: mesh.positions.clone(), faces: Vec::with_capacity(mesh.faces.len() * 4) };
    let mut midpoints: HashMap<(u32, u32), u32> = HashMap::new();
    let mut mid = |a: u32, b: u32, out: &mut TriMesh| -> u32 {
        *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
            let (p, q) = (out.positions[a as usize], out.positions[b as usize]);
            let m = std::array::from_fn(|k| (p[k] + q[k]) / 2.0);
            out.positions.push(if spherical { unit(m) } else { m });
            out.positions.len() as u32 - 1
        })
    };
    for &[a, b, c] in &mesh.faces {
        let (ab, bc, ca) = (mid(a, b, &mut out), mid(b, c, &mut out), mid(c, a, &mut out));
        out.faces.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
    }
    out
}

fn unit(p: [f64; 3]) -> [f64; 3] {
    let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    p.map(|c| c / n)
}
