use super::TriMesh;

/// Connectivity facts of a triangle mesh.
#[derive(Debug, Clone)]
pub struct Topology {
    /// #F×3: the face across edge k (corners k, k+1) of each face, `u32::MAX` when none or
    /// when the edge is non-manifold.
    pub face_neighbours: Vec<[u32; 3]>,
    /// #V: the connected component of each vertex (0-based, numbered by first vertex).
    pub vertex_component: Vec<u32>,
    pub components: usize,
    pub boundary_edges: usize,
    pub nonmanifold_edges: usize,
}

pub const NO_FACE: u32 = u32::MAX;

/// Edge-face incidence, components, boundary and non-manifold edge counts of `mesh`.
pub fn topology(mesh: &TriMesh) -> Topology {
    topology_in_parts(mesh, None)
}

/// As [`topology`], with `parts` (#F, the file's part of each face) pairing faces across a
/// non-manifold edge: where exactly two faces of one part meet there, they are neighbours.
/// A mesh present twice at one place (two primitives welded together) then stays two
/// surfaces, each whole, instead of falling apart at every edge the copies share.
pub fn topology_in_parts(mesh: &TriMesh, parts: Option<&[u32]>) -> Topology {
    // (min vertex, max vertex, face, corner) sorted so that faces sharing an edge are adjacent.
    let mut edges: Vec<(u32, u32, u32, u8)> = Vec::with_capacity(mesh.faces.len() * 3);
    for (f, face) in mesh.faces.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (face[k], face[(k + 1) % 3]);
            edges.push((a.min(b), a.max(b), f as u32, k as u8));
        }
    }
    edges.sort_unstable();
    let mut face_neighbours = vec![[NO_FACE; 3]; mesh.faces.len()];
    let (mut boundary_edges, mut nonmanifold_edges) = (0, 0);
    for run in edges.chunk_by(|x, y| (x.0, x.1) == (y.0, y.1)) {
        match run {
            [_] => boundary_edges += 1,
            [e0, e1] => {
                face_neighbours[e0.2 as usize][e0.3 as usize] = e1.2;
                face_neighbours[e1.2 as usize][e1.3 as usize] = e0.2;
            }
            run => {
                nonmanifold_edges += 1;
                if let Some(parts) = parts {
                    pair_within_parts(run, parts, &mut face_neighbours);
                }
            }
        }
    }
    let (vertex_component, components) = vertex_components(mesh);
    Topology { face_neighbours, vertex_component, components, boundary_edges, nonmanifold_edges }
}

/// Pairs the faces of `run` (one edge's faces) that are the only two of their part there.
fn pair_within_parts(run: &[(u32, u32, u32, u8)], parts: &[u32], face_neighbours: &mut [[u32; 3]]) {
    for (i, e0) in run.iter().enumerate() {
        let same: Vec<&(u32, u32, u32, u8)> = run.iter().filter(|e| parts[e.2 as usize] == parts[e0.2 as usize]).collect();
        if let [a, b] = same[..] {
            if a.2 == e0.2 && run[i + 1..].iter().any(|e| e.2 == b.2) {
                face_neighbours[a.2 as usize][a.3 as usize] = b.2;
                face_neighbours[b.2 as usize][b.3 as usize] = a.2;
            }
        }
    }
}

/// Labels each vertex with its connected component; unreferenced vertices are their own.
fn vertex_components(mesh: &TriMesh) -> (Vec<u32>, usize) {
    let mut parent: Vec<u32> = (0..mesh.positions.len() as u32).collect();
    fn find(parent: &mut [u32], mut x: u32) -> u32 {
        while parent[x as usize] != x {
            parent[x as usize] = parent[parent[x as usize] as usize];
            x = parent[x as usize];
        }
        x
    }
    for face in &mesh.faces {
        for k in 1..3 {
            let (a, b) = (find(&mut parent, face[0]), find(&mut parent, face[k]));
            if a != b {
                parent[a.max(b) as usize] = a.min(b);
            }
        }
    }
    let mut label = vec![u32::MAX; parent.len()];
    let mut count = 0u32;
    let mut out = Vec::with_capacity(parent.len());
    for v in 0..parent.len() as u32 {
        let root = find(&mut parent, v) as usize;
        if label[root] == u32::MAX {
            label[root] = count;
            count += 1;
        }
        out.push(label[root]);
    }
    (out, count as usize)
}
