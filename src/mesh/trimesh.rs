use super::MeshError;

/// A triangle soup or mesh: #V×3 positions and #F×3 vertex indices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriMesh {
    pub positions: Vec<[f64; 3]>,
    pub faces: Vec<[u32; 3]>,
}

/// Axis-aligned bounds of a point set.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BoundingBox {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

impl BoundingBox {
    /// Bounds of #V×3 points; `None` when there are none.
    pub fn of(points: &[[f64; 3]]) -> Option<Self> {
        let first = *points.first()?;
        let mut b = BoundingBox { min: first, max: first };
        for p in points {
            for a in 0..3 {
                b.min[a] = b.min[a].min(p[a]);
                b.max[a] = b.max[a].max(p[a]);
            }
        }
        Some(b)
    }

    pub fn diagonal(&self) -> f64 {
        (0..3).map(|a| (self.max[a] - self.min[a]).powi(2)).sum::<f64>().sqrt()
    }
}

impl TriMesh {
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    pub fn face_count(&self) -> usize {
        self.faces.len()
    }

    /// Checks what every reader promises: finite coordinates, indices in range.
    pub fn validate(&self) -> Result<(), MeshError> {
        if let Some(v) = self.positions.iter().position(|p| p.iter().any(|c| !c.is_finite())) {
            return Err(MeshError::NonFinite { vertex: v });
        }
        let count = self.positions.len();
        for (f, face) in self.faces.iter().enumerate() {
            if let Some(&i) = face.iter().find(|&&i| i as usize >= count) {
                return Err(MeshError::IndexOutOfRange { face: f, index: i as u64, count });
            }
        }
        Ok(())
    }

    /// The three corner positions of face `f`.
    pub fn corners(&self, f: usize) -> [[f64; 3]; 3] {
        let [a, b, c] = self.faces[f];
        [self.positions[a as usize], self.positions[b as usize], self.positions[c as usize]]
    }

    /// #F×3 face centroids.
    pub fn centroids(&self) -> Vec<[f64; 3]> {
        (0..self.faces.len())
            .map(|f| {
                let [a, b, c] = self.corners(f);
                std::array::from_fn(|k| (a[k] + b[k] + c[k]) / 3.0)
            })
            .collect()
    }

    /// #F×3 unit face normals (right-handed in each face's corner order; zero for a face of no
    /// area).
    pub fn normals(&self) -> Vec<[f64; 3]> {
        (0..self.faces.len())
            .map(|f| {
                let [a, b, c] = self.corners(f);
                let n = cross(sub(b, a), sub(c, a));
                let l = norm(n);
                if l > 0.0 { n.map(|x| x / l) } else { [0.0; 3] }
            })
            .collect()
    }

    /// #F face areas.
    pub fn face_areas(&self) -> Vec<f64> {
        (0..self.faces.len()).map(|f| triangle_area(&self.corners(f))).collect()
    }

    /// Appends `other`, offsetting its indices.
    pub fn append(&mut self, other: &TriMesh) {
        let base = self.positions.len() as u32;
        self.positions.extend_from_slice(&other.positions);
        self.faces.extend(other.faces.iter().map(|f| f.map(|i| i + base)));
    }
}

pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

pub fn triangle_area(t: &[[f64; 3]; 3]) -> f64 {
    0.5 * norm(cross(sub(t[1], t[0]), sub(t[2], t[0])))
}
