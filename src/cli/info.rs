use super::{load_mesh_file, Io};

pub fn run(meshes: &[String], io: &mut dyn Io) -> Result<(), String> {
    let mut failed = Vec::new();
    for path in meshes {
        match load_mesh_file(path, io) {
            Ok(mesh) => {
                let line = serde_json::to_string(&mesh.summary()).map_err(|e| e.to_string())?;
                io.stdout(&format!("{line}\n"));
            }
            Err(message) => {
                io.stderr(&format!("lunette: {message}\n"));
                failed.push(path.as_str());
            }
        }
    }
    match failed.len() {
        0 => Ok(()),
        _ => Err(format!("could not read {}", failed.join(", "))),
    }
}
