use crate::mesh::{weld, TriMesh};
use fast_surface_nets::ndshape::{RuntimeShape, Shape};
use fast_surface_nets::{surface_nets, SurfaceNetsBuffer};

/// Meshes the zero level of the signed distance `field` inside the box `lo`–`hi` by surface
/// nets on a grid of cell size `h`, welded and relaxed onto the exact surface. Returns the
/// closed triangle mesh (#V×3 positions, #F×3 faces); empty if the box holds no surface.
pub fn mesh_field(field: &dyn Fn([f64; 3]) -> f64, lo: [f64; 3], hi: [f64; 3], h: f64) -> TriMesh {
    let dims: [u32; 3] = std::array::from_fn(|k| ((hi[k] - lo[k]) / h).ceil() as u32 + 1);
    let shape = RuntimeShape::<u32, 3>::new(dims);
    let sdf: Vec<f32> = (0..shape.size())
        .map(|i| {
            let [x, y, z] = shape.delinearize(i);
            field([lo[0] + x as f64 * h, lo[1] + y as f64 * h, lo[2] + z as f64 * h]) as f32
        })
        .collect();
    let mut buffer = SurfaceNetsBuffer::default();
    surface_nets(&sdf, &shape, [0; 3], dims.map(|d| d - 1), &mut buffer);
    let soup = TriMesh {
        positions: buffer.positions.iter().map(|p| std::array::from_fn(|k| lo[k] + p[k] as f64 * h)).collect(),
        faces: buffer.indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
    };
    let mut mesh = weld(&soup).map(|w| w.mesh).unwrap_or(soup);
    relax_onto_surface(&mut mesh, field, h);
    mesh
}

/// Surface nets leave a staircase at grid scale, whose false creases would mislead every
/// crease-aware method: smooth the vertices tangentially, then pull them back onto the exact
/// surface with Newton steps on the distance field.
fn relax_onto_surface(mesh: &mut TriMesh, field: &dyn Fn([f64; 3]) -> f64, h: f64) {
    let n = mesh.vertex_count();
    let mut neighbours: Vec<Vec<u32>> = vec![Vec::new(); n];
    for f in &mesh.faces {
        for k in 0..3 {
            neighbours[f[k] as usize].push(f[(k + 1) % 3]);
        }
    }
    for _ in 0..4 {
        let smoothed: Vec<[f64; 3]> = (0..n)
            .map(|v| {
                let p = mesh.positions[v];
                let ns = &neighbours[v];
                if ns.is_empty() {
                    return p;
                }
                let avg: [f64; 3] = std::array::from_fn(|k| ns.iter().map(|&u| mesh.positions[u as usize][k]).sum::<f64>() / ns.len() as f64);
                std::array::from_fn(|k| 0.5 * p[k] + 0.5 * avg[k])
            })
            .collect();
        mesh.positions = smoothed.into_iter().map(|p| project(p, field, h)).collect();
    }
}

fn project(mut p: [f64; 3], field: &dyn Fn([f64; 3]) -> f64, h: f64) -> [f64; 3] {
    let e = h * 1e-3;
    for _ in 0..3 {
        let d = field(p);
        let g: [f64; 3] = std::array::from_fn(|k| {
            let (mut a, mut b) = (p, p);
            a[k] += e;
            b[k] -= e;
            (field(a) - field(b)) / (2.0 * e)
        });
        let g2 = g.iter().map(|x| x * x).sum::<f64>();
        if g2 < 1e-12 {
            break;
        }
        let step = (d / g2).clamp(-h, h);
        p = std::array::from_fn(|k| p[k] - step * g[k]);
    }
    p
}
