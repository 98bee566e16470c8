use nalgebra::{Matrix3, Matrix4, Perspective3, Point3, Vector3};

/// An orbit camera around `target`: yaw and pitch in radians, distance in model units. The
/// model is first turned by `orientation` about `pivot` (a front view of the frame).
#[derive(Debug, Clone, Copy)]
pub struct Camera {
    pub target: [f32; 3],
    pub yaw: f32,
    pub pitch: f32,
    pub distance: f32,
    pub aspect: f32,
    pub orientation: Matrix3<f32>,
    pub pivot: [f32; 3],
}

impl Camera {
    pub fn eye(&self) -> Point3<f32> {
        let t = Point3::from(self.target);
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        t + Vector3::new(cp * sy, sp, cp * cy) * self.distance
    }

    /// Model to world: `orientation` about `pivot`.
    pub fn model(&self) -> Matrix4<f32> {
        let pivot = Vector3::from(self.pivot);
        Matrix4::new_translation(&pivot) * self.orientation.to_homogeneous() * Matrix4::new_translation(&-pivot)
    }

    /// A world direction in model coordinates (for lighting the model's own normals).
    pub fn to_model(&self, v: Vector3<f32>) -> Vector3<f32> {
        self.orientation.transpose() * v
    }

    /// Clip-space matrix with wgpu's depth range [0, 1], of model coordinates.
    pub fn view_proj(&self) -> Matrix4<f32> {
        let view = Matrix4::look_at_rh(&self.eye(), &Point3::from(self.target), &Vector3::y()) * self.model();
        let near = (self.distance * 0.01).max(1e-6);
        let proj = Perspective3::new(self.aspect.max(1e-3), 0.8, near, self.distance * 10.0 + near).to_homogeneous();
        let gl_to_wgpu = Matrix4::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.0, 0.0, 0.0, 1.0);
        gl_to_wgpu * proj * view
    }
}
