use super::trimesh::{cross, norm, sub};
use super::{BoundingBox, MeshError, TriMesh};
use std::collections::HashMap;

/// A cleaned mesh and the way back to the input it came from.
#[derive(Debug, Clone)]
pub struct Welded {
    /// Welded, compacted mesh without degenerate faces.
    pub mesh: TriMesh,
    /// #F_clean: the input face each clean face came from.
    pub input_face: Vec<u32>,
    /// #F_input: the clean face of each input face, `None` where it was dropped. Input faces
    /// on the same three welded vertices (a mesh present several times at one place, a sheet
    /// drawn from both sides) share one clean face.
    pub clean_face: Vec<Option<u32>>,
    /// #V_input: the clean vertex each input vertex became, `u32::MAX` where none uses it.
    pub clean_vertex: Vec<u32>,
}

impl Welded {
    pub fn input_faces(&self) -> usize {
        self.clean_face.len()
    }

    pub fn dropped_faces(&self) -> usize {
        self.clean_face.iter().filter(|f| f.is_none()).count()
    }

    /// How many input faces lie on the vertices of another, earlier one (and share its clean
    /// face).
    pub fn coincident_faces(&self) -> usize {
        self.clean_face.iter().flatten().count() - self.input_face.len()
    }

    /// Per-input-face values from per-clean-face `values`: a dropped face takes the value of a
    /// clean face that shares one of its vertices (`fallback` when none does).
    pub fn to_input_faces<T: Copy>(&self, input: &TriMesh, values: &[T], fallback: T) -> Vec<T> {
        let mut face_at_vertex = vec![u32::MAX; self.mesh.vertex_count()];
        for (f, face) in self.mesh.faces.iter().enumerate() {
            for &v in face {
                face_at_vertex[v as usize] = f as u32;
            }
        }
        self.clean_face
            .iter()
            .enumerate()
            .map(|(i, clean)| match clean {
                Some(f) => values[*f as usize],
                None => input.faces[i]
                    .iter()
                    .map(|&v| self.clean_vertex[v as usize])
                    .filter(|&c| c != u32::MAX)
                    .map(|c| face_at_vertex[c as usize])
                    .find(|&f| f != u32::MAX)
                    .map_or(fallback, |f| values[f as usize]),
            })
            .collect()
    }
}

/// Relative tolerance: vertices closer than this fraction of the bounding-box diagonal merge.
pub const WELD_TOLERANCE: f64 = 1e-6;

/// A face whose area is below this fraction of the diagonal squared has no area to speak of
/// (rounding noise of collinear corners); any real face, however small a screw it belongs to,
/// is far above it.
pub const MIN_RELATIVE_AREA: f64 = 1e-14;

/// Merges vertices of `input` closer than `WELD_TOLERANCE`×diagonal, drops faces that become
/// degenerate (repeated vertex, zero area) and vertices no face uses, and keeps one face of
/// each set on the same three vertices (whatever their winding): copies of a face would make
/// every edge they share non-manifold and split the surface apart.
pub fn weld(input: &TriMesh) -> Result<Welded, MeshError> {
    let bbox = BoundingBox::of(&input.positions).ok_or(MeshError::Empty)?;
    let diag = bbox.diagonal();
    let eps = (diag * WELD_TOLERANCE).max(f64::MIN_POSITIVE);
    let merged = merge_positions(&input.positions, eps);
    // Twice the area, against the diagonal squared: the test must not depend on the file's unit.
    let min_double_area = (diag * diag * MIN_RELATIVE_AREA).max(f64::MIN_POSITIVE);
    let mut used = vec![u32::MAX; input.positions.len()];
    let mut mesh = TriMesh::default();
    let mut input_face = Vec::new();
    let mut clean_face = vec![None; input.faces.len()];
    let mut seen: HashMap<[u32; 3], u32> = HashMap::new();
    for (f, face) in input.faces.iter().enumerate() {
        let [a, b, c] = face.map(|i| merged[i as usize]);
        if a == b || b == c || a == c {
            continue;
        }
        let [pa, pb, pc] = [a, b, c].map(|i| input.positions[i as usize]);
        if norm(cross(sub(pb, pa), sub(pc, pa))) <= min_double_area {
            continue;
        }
        let mut key = [a, b, c];
        key.sort_unstable();
        if let Some(&same) = seen.get(&key) {
            clean_face[f] = Some(same);
            continue;
        }
        seen.insert(key, mesh.faces.len() as u32);
        let ids = [a, b, c].map(|i| {
            if used[i as usize] == u32::MAX {
                used[i as usize] = mesh.positions.len() as u32;
                mesh.positions.push(input.positions[i as usize]);
            }
            used[i as usize]
        });
        clean_face[f] = Some(mesh.faces.len() as u32);
        input_face.push(f as u32);
        mesh.faces.push(ids);
    }
    if mesh.faces.is_empty() {
        return Err(MeshError::Empty);
    }
    let clean_vertex = merged.iter().map(|&r| used[r as usize]).collect();
    Ok(Welded { mesh, input_face, clean_face, clean_vertex })
}

/// For each vertex, the index of the first vertex within `eps` of it (itself if none).
fn merge_positions(points: &[[f64; 3]], eps: f64) -> Vec<u32> {
    let cell = |p: &[f64; 3]| p.map(|c| (c / eps).floor() as i64);
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    let mut rep = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        let c = cell(p);
        let found = neighbours(c).find_map(|n| {
            grid.get(&n)?.iter().copied().find(|&j| norm(sub(points[j as usize], *p)) <= eps)
        });
        match found {
            Some(j) => rep.push(j),
            None => {
                grid.entry(c).or_default().push(i as u32);
                rep.push(i as u32);
            }
        }
    }
    rep
}

fn neighbours(c: [i64; 3]) -> impl Iterator<Item = [i64; 3]> {
    (0..27).map(move |k| [c[0] + k % 3 - 1, c[1] + (k / 3) % 3 - 1, c[2] + k / 9 - 1])
}
