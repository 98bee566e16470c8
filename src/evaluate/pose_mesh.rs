use crate::mesh::LoadedMesh;
use nalgebra::{Rotation3, Vector3};

/// Euler angles (radians) of the turn `pose_mesh` applies: no axis of the file stays near one
/// it had, so nothing may rely on the file's up or forward.
const ANGLES: [f64; 3] = [0.7, -1.1, 2.3];
/// Metres to millimetres, as files of the same frame differ.
const SCALE: f64 = 1000.0;

/// `mesh` mirrored in x, turned by `ANGLES`, scaled by `SCALE` and moved: the same frame as
/// another file may hold it. Only the welded positions (#V×3) change; pieces, parts and face
/// order are kept.
pub fn pose_mesh(mesh: &LoadedMesh) -> LoadedMesh {
    let turn = Rotation3::from_euler_angles(ANGLES[0], ANGLES[1], ANGLES[2]);
    let mut out = mesh.clone();
    for p in &mut out.welded.mesh.positions {
        let v = turn * Vector3::new(-p[0], p[1], p[2]) * SCALE + Vector3::new(3.0, -1.0, 0.5);
        *p = [v.x, v.y, v.z];
    }
    out
}
